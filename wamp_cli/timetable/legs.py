"""A timetable's legs: what each leg of an assignment may take, from the estimates and bounds.

Paper, "Generating a Timetable": each leg i has a *reduction duration* between its fastest and
its cheapest path's durations, priced at minus its improvement slope, and a *free duration*
beyond the cheapest path. A router bound ("When Routing Fails") raises the leg's minimum; when
it exceeds the cheapest duration, the excess is free time (the estimate's cost never falls below
its cheapest path's).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ..compiled import kernel
from ..model import Instance
from ..stages import Assignment, Bounds, Estimates, LegEstimate, Timetable, TimetableStatus

# Feasibility tolerance relative to the time scale (`time_scale`), in HiGHS and the STN.
REL_TOL = 1e-9


@dataclass(frozen=True)
class TimetableLeg:
    """One leg of an assignment with the durations the timetable may give it."""

    vehicle: int
    index: int  # position in the vehicle's route
    node: int  # from-node (docs/design.md)
    waypoint: int
    est: LegEstimate
    t_bound: float  # minimum duration: max(estimate, router bound)
    red_lo: float  # reduction duration bounds
    red_hi: float
    free_lo: float  # free duration lower bound (> 0 only when a bound passes the cheapest duration)
    kept: bool = False  # its bound is a duration already flown (`Bounds.kept`)

    @property
    def slope(self) -> float:
        return self.est.slope


def legs_of(
    instance: Instance, estimates: Estimates, assignment: Assignment, bounds: Bounds
) -> tuple[list[TimetableLeg], str]:
    """The legs of `assignment` in route order, or ([], why) when no timetable can exist (a
    waypoint assigned twice, a leg no path reaches)."""
    n_v = estimates.n_vehicles
    seen: dict[int, int] = {}
    legs: list[TimetableLeg] = []
    for v, route in enumerate(assignment.routes):
        for k, j in enumerate(route):
            if j in seen:
                return [], f"waypoint {instance.waypoints[j].id!r} is assigned twice"
            seen[j] = v
            n = assignment.node_before(v, k, n_v)
            e = estimates.leg(v, n, j)
            t_bound = bounds.get(v, n, j, e.t_min)
            if not (math.isfinite(e.t_min) and math.isfinite(t_bound)):
                return [], (
                    f"vehicle {instance.vehicles[v].id!r} cannot reach waypoint "
                    f"{instance.waypoints[j].id!r} (leg {k})"
                )
            hi = max(e.t_min, e.t_cheap) if math.isfinite(e.t_cheap) else e.t_min
            legs.append(
                TimetableLeg(
                    vehicle=v,
                    index=k,
                    node=n,
                    waypoint=j,
                    est=e,
                    t_bound=t_bound,
                    red_lo=min(t_bound, hi),
                    red_hi=hi,
                    free_lo=max(0.0, t_bound - hi),
                    kept=(v, n, j) in bounds.kept,
                )
            )
    return legs, ""


def time_scale(window_scale: float, legs: Sequence[TimetableLeg]) -> float:
    """The time scale that tolerances are relative to: the instance's, or the legs' total."""
    total = sum(leg.t_bound + (leg.red_hi - leg.red_lo) for leg in legs)
    return max(window_scale, total)


class LegArrays(NamedTuple):
    """The legs as arrays, a vehicle's legs consecutive and in route order (`leg_arrays` from
    `TimetableLeg`s, `route_legs` in compiled code from the estimates)."""

    veh: np.ndarray  # int64
    idx: np.ndarray  # int64, position in the vehicle's route
    wp: np.ndarray  # int64, waypoint index
    t_min: np.ndarray
    c_fast: np.ndarray
    t_cheap: np.ndarray
    c_cheap: np.ndarray
    slope: np.ndarray
    red_lo: np.ndarray
    red_hi: np.ndarray
    free_lo: np.ndarray
    t_bound: np.ndarray
    wait: np.ndarray  # what waiting costs on the leg, as a multiple of the free rate


def leg_arrays(legs: Sequence[TimetableLeg]) -> LegArrays:
    ints = np.array([(leg.vehicle, leg.index, leg.waypoint) for leg in legs], dtype=np.int64).reshape(-1, 3)
    floats = np.array(
        [(leg.est.t_min, leg.est.c_fast, leg.est.t_cheap, leg.est.c_cheap, leg.slope, leg.red_lo, leg.red_hi,
          leg.free_lo, leg.t_bound, leg.est.wait_factor) for leg in legs], dtype=float).reshape(-1, 10)  # fmt: skip
    return LegArrays(*(np.ascontiguousarray(ints[:, k]) for k in range(3)),
                     *(np.ascontiguousarray(floats[:, k]) for k in range(10)))  # fmt: skip


@kernel
def route_legs(flat, starts, V, fast_len, fast_int, cheap_len, cheap_int, speeds, t_bound, loiter):
    """`legs_of` and `leg_arrays` of the routes flat[starts[v]:starts[v + 1]], compiled: the
    thirteen arrays of a `LegArrays`, each value computed as `Estimates.leg` and `LegEstimate`
    compute it; all empty when some leg is unreachable."""
    n = flat.size
    veh, idx, wp = np.empty(n, np.int64), np.empty(n, np.int64), np.empty(n, np.int64)
    t_min, c_fast, t_cheap, c_cheap = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    slope, red_lo, red_hi, free_lo, tb = np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    wait = np.empty(n)
    for v in range(starts.size - 1):
        s = speeds[v]
        for i in range(starts[v], starts[v + 1]):
            j = flat[i]
            node = v if i == starts[v] else V + flat[i - 1]
            veh[i], idx[i], wp[i] = v, i - starts[v], j
            t_min[i] = fast_len[node, j] / s
            c_fast[i] = fast_int[node, j] / s
            t_cheap[i] = cheap_len[node, j] / s
            c_cheap[i] = cheap_int[node, j] / s
            span = t_cheap[i] - t_min[i]
            if span > 0.0 and math.isfinite(span):
                q = (c_fast[i] - c_cheap[i]) / span
                slope[i] = q if q > 0.0 else 0.0
            else:
                slope[i] = 0.0
            tb[i] = t_bound[v, node, j]
            wait[i] = min(loiter[node], loiter[V + j])
            if not (math.isfinite(t_min[i]) and math.isfinite(tb[i])):
                e = np.empty(0, np.int64)
                f = np.empty(0)
                return e, e, e, f, f, f, f, f, f, f, f, f, f
            hi = t_min[i]
            if math.isfinite(t_cheap[i]) and t_cheap[i] > hi:
                hi = t_cheap[i]
            red_lo[i] = tb[i] if tb[i] < hi else hi
            red_hi[i] = hi
            over = tb[i] - hi
            free_lo[i] = over if over > 0.0 else 0.0
    return veh, idx, wp, t_min, c_fast, t_cheap, c_cheap, slope, red_lo, red_hi, free_lo, tb, wait


def timetable_from(
    assignment: Assignment,
    legs: Sequence[TimetableLeg],
    durations: np.ndarray,
    rate: float,
    weight: float,
    message: str,
    arr: LegArrays | None = None,
) -> Timetable:
    """Times from durations, and the estimated objective from `LegEstimate.cost_at`."""
    arr = leg_arrays(legs) if arr is None else arr
    clock, objective = arrivals(arr.veh, arr.t_min, arr.c_fast, arr.t_cheap, arr.slope, arr.wait,
                                  np.asarray(durations, dtype=float), rate, weight)  # fmt: skip
    times: list[list[float]] = [[] for _ in assignment.routes]
    for leg, t in zip(legs, clock.tolist(), strict=True):
        times[leg.vehicle].append(t)
    return Timetable(TimetableStatus.OPTIMAL, tuple(tuple(t) for t in times), objective, message)


@kernel
def arrivals(veh, t_min, c_fast, t_cheap, slope, wait, durations, rate, weight):
    """Arrival times (the running sum of each vehicle's durations) and the estimated objective:
    the sum of `LegEstimate.cost_at(duration, rate)` (`wait` the legs' wait factors) in leg order plus weight times the latest
    arrival. Compiled: the `lp` surrogate asks for it for every candidate."""
    n = veh.size
    clock = np.empty(n)
    cost = 0.0
    makespan = -np.inf if n > 0 else 0.0
    for i in range(n):
        d = durations[i]
        clock[i] = (0.0 if i == 0 or veh[i] != veh[i - 1] else clock[i - 1]) + d
        if (i == n - 1 or veh[i + 1] != veh[i]) and clock[i] > makespan:  # a vehicle's last arrival
            makespan = clock[i]
        dd = t_min[i] if t_min[i] > d else d  # LegEstimate.cost_at
        reduced = (dd if dd < t_cheap[i] else t_cheap[i]) - t_min[i]
        over = dd - t_cheap[i]
        cost += c_fast[i] - slope[i] * reduced + rate * wait[i] * (over if over > 0.0 else 0.0)
    return clock, cost + weight * makespan


KERNELS = (route_legs, arrivals)


def warm() -> None:
    """Compile (or load) the kernels on tiny inputs of the types the solver passes."""
    tables = (np.ones((2, 1)),) * 4
    arr = LegArrays(*route_legs(np.zeros(1, np.int64), np.array([0, 1], np.int64), 1, *tables, np.ones(1),
                                np.ones((1, 2, 1)), np.ones(2)))  # fmt: skip
    arrivals(arr.veh, arr.t_min, arr.c_fast, arr.t_cheap, arr.slope, arr.wait, np.ones(1), 0.0, 1.0)
