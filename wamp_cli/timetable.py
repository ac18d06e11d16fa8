"""Timetables: when each assigned waypoint should be achieved (paper, "Generating a Timetable").

Two methods over the same model of a leg (a `LegEstimate`, Figure 1b of the paper):

- ``"lp"``: the paper's linear program, solved with HiGHS (`highspy`, its own Python
  interface: `scipy.optimize.linprog` spent four fifths of each solve checking and converting
  its arguments, 3.4 ms against 0.7 ms on application timetables). Each
  leg i has a *reduction duration* ``dur_red_i`` between its fastest and its cheapest path's
  durations, priced at minus its improvement slope, and a *free duration* ``dur_free_i >= 0``
  beyond the cheapest path, priced at ``free_rate`` (0 in the paper: "additional time can be
  added for free"; the planner may pass the base cost rate instead). Arrival times are the
  running sums of the durations; windows and relative constraints bound them; a makespan
  variable ``M >= t_last(v)`` carries the objective's makespan weight. The LP is built by a
  compiled kernel (`_lp_model`) straight into HiGHS's column-wise arrays: the `lp` surrogate
  (`RouteLP`) builds one per candidate the sequencer scores, and building it in Python took
  three times as long as HiGHS's solve (1.25 ms per LP on the application set, 0.42 now, of
  which HiGHS takes 0.24).
- ``"greedy"``: the paper's greedy technique (optimal without relative constraints, Theorem 2,
  but not in general, Theorem 3). Every leg starts at its minimum duration; in decreasing
  order of improvement slope each leg is lengthened towards its cheapest duration as far as a
  simple temporal network (STN) of all the constraints still allows; the earliest consistent
  times are returned.

Bounds fed back by the router ("When Routing Fails") raise a leg's minimum duration. When a
bound exceeds the leg's cheapest duration, the excess is free time (the estimate's cost never
falls below its cheapest path's), so the reported objective always equals
``sum(LegEstimate.cost_at(duration, free_rate)) + makespan_weight * makespan``.
"""

from __future__ import annotations

import contextlib
import itertools
import math
import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import NamedTuple

import highspy
import numpy as np
from numba import njit

from .geometry.angles import range_width_deg
from .geometry.dubins import dubins_shortest
from .model import Instance
from .precompute import Estimates, LegEstimate
from .stages import Assignment, Bounds, LPStatus, Timetable

__all__ = ["RouteLP", "solve_timetable"]

# Tie-break towards earlier arrivals among equally cheap timetables: every unit of duration
# costs this fraction of the smallest positive slope (or of max(1, free rate, makespan weight)). Far below any real price difference; the
# reported objective is computed exactly from the durations, without it.
_TIE_BREAK = 1e-7
# Feasibility tolerance relative to the time scale (HiGHS and the STN).
_REL_TOL = 1e-9


@dataclass(frozen=True)
class _Leg:
    vehicle: int
    index: int  # position in the vehicle's route
    node: int  # from-node (docs/design.md)
    waypoint: int
    est: LegEstimate
    t_bound: float  # minimum duration: max(estimate, router bound)
    red_lo: float  # dur_red bounds
    red_hi: float
    free_lo: float  # dur_free lower bound (> 0 only when a bound passes the cheapest duration)

    @property
    def slope(self) -> float:
        return self.est.slope


def solve_timetable(
    instance: Instance,
    estimates: Estimates,
    assignment: Assignment,
    bounds: Bounds = Bounds(),
    *,
    method: str = "lp",
    free_rate: float | None = None,
    makespan_weight: float | None = None,
    allowance: Sequence[Sequence[float]] | None = None,
    presolve: bool = True,
) -> Timetable:
    """Arrival times for `assignment` (paper, "Generating a Timetable").

    `allowance` (LP only), aligned with the routes, is extra time each leg would like beyond its
    minimum (the planner's estimate of turning); it is soft: the LP grants it wherever the
    constraints allow, at a price per unit of shortfall above any slope or rate, so it never makes
    a feasible timetable infeasible.

    `method` is ``"lp"`` (the paper's LP, HiGHS) or ``"greedy"`` (the greedy technique of
    Theorem 2). `free_rate` prices time beyond a leg's cheapest duration (default 0, as in the
    paper); `makespan_weight` defaults to the instance's. The result's `times` follow
    `assignment.routes`; its `objective` is the estimated cost plus makespan_weight times the
    makespan. Infeasibility is a status (`LPStatus.INFEASIBLE`), never an exception.

    `presolve=False` skips HiGHS's presolve: the same optimal objective sooner on these small
    LPs, but where several timetables are optimal it may return another one. The `lp`
    surrogate, which uses only the objective, turns it off (its 150-iteration search on
    application s1/s3/s7: 2.40-2.50 s of CPU -> 1.80-1.94 s, the same incumbents); the final
    timetable keeps it (without it the routers' failures on application x seeds 0-1 rose from
    71 to 84, and replans from 40 to 51).
    """
    if method not in ("lp", "greedy"):
        raise ValueError(f"unknown timetable method {method!r}; use 'lp' or 'greedy'")
    rate = 0.0 if free_rate is None else float(free_rate)
    weight = float(instance.objective.makespan_weight if makespan_weight is None else makespan_weight)
    if not (rate >= 0.0 and math.isfinite(rate)):
        raise ValueError(f"free_rate must be a finite number >= 0, not {free_rate!r}")
    if not (weight >= 0.0 and math.isfinite(weight)):
        raise ValueError(f"makespan_weight must be a finite number >= 0, not {makespan_weight!r}")

    _check_sizes(instance, estimates)
    legs, problem = _legs(instance, estimates, assignment, bounds)
    if problem:
        return Timetable(LPStatus.INFEASIBLE, message=problem)
    if not legs:
        return Timetable(LPStatus.OPTIMAL, tuple(() for _ in assignment.routes), 0.0, "no legs")
    if method == "lp":
        return _solve_lp(instance, assignment, legs, rate, weight, allowance, presolve)
    return _solve_greedy(instance, assignment, legs, rate, weight)


# ----------------------------------------------------------------------------- legs


def _check_sizes(instance: Instance, estimates: Estimates) -> None:
    """The compiled kernels index the instance's waypoints by the estimates' indices."""
    if (estimates.n_vehicles, estimates.n_waypoints) != (len(instance.vehicles), len(instance.waypoints)):
        raise ValueError(
            f"estimates are for {estimates.n_vehicles} vehicles and {estimates.n_waypoints} waypoints, "
            f"the instance has {len(instance.vehicles)} and {len(instance.waypoints)}"
        )


def _legs(
    instance: Instance, estimates: Estimates, assignment: Assignment, bounds: Bounds
) -> tuple[list[_Leg], str]:
    n_v = estimates.n_vehicles
    seen: dict[int, int] = {}
    legs: list[_Leg] = []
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
                _Leg(
                    vehicle=v,
                    index=k,
                    node=n,
                    waypoint=j,
                    est=e,
                    t_bound=t_bound,
                    red_lo=min(t_bound, hi),
                    red_hi=hi,
                    free_lo=max(0.0, t_bound - hi),
                )
            )
    return legs, ""


def _relative_pairs(instance: Instance, assignment: Assignment) -> list[tuple[int, int, float, float]]:
    """Relative constraints whose both waypoints are assigned: (from, to, lo, hi)."""
    assigned = {j for route in assignment.routes for j in route}
    index = instance.waypoint_index()
    out = []
    for r in instance.relative:
        a, b = index[r.from_], index[r.to]
        if a in assigned and b in assigned:
            out.append((a, b, r.lo, r.hi))
    return out


def _time_scale(instance: Instance, legs: Sequence[_Leg]) -> float:
    total = sum(leg.t_bound + (leg.red_hi - leg.red_lo) for leg in legs)
    return max(_window_scale(instance), total)


def _window_scale(instance: Instance) -> float:
    """The largest finite window bound, at least 1: the time scale of the instance alone."""
    scale = 1.0
    for w in instance.waypoints:
        for t in (w.t_start, w.t_end):
            if math.isfinite(t):
                scale = max(scale, abs(t))
    return scale


def _report(
    instance: Instance,
    assignment: Assignment,
    legs: Sequence[_Leg],
    durations: np.ndarray,
    rate: float,
    weight: float,
    message: str,
    arr: _LegArrays | None = None,
) -> Timetable:
    """Times from durations, and the estimated objective from `LegEstimate.cost_at`."""
    arr = _leg_arrays(legs) if arr is None else arr
    clock, objective = _objective(arr.veh, arr.t_min, arr.c_fast, arr.t_cheap, arr.slope,
                                  np.asarray(durations, dtype=float), rate, weight)  # fmt: skip
    times: list[list[float]] = [[] for _ in assignment.routes]
    for leg, t in zip(legs, clock.tolist(), strict=True):
        times[leg.vehicle].append(t)
    return Timetable(LPStatus.OPTIMAL, tuple(tuple(t) for t in times), objective, message)


@njit(cache=True)
def _objective(veh, t_min, c_fast, t_cheap, slope, durations, rate, weight):
    """Arrival times (the running sum of each vehicle's durations) and the estimated objective:
    the sum of `LegEstimate.cost_at(duration, rate)` in leg order plus weight times the latest
    arrival. Compiled for the `lp` surrogate."""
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
        cost += c_fast[i] - slope[i] * reduced + rate * (over if over > 0.0 else 0.0)
    return clock, cost + weight * makespan


# ----------------------------------------------------------------------------- LP


def _solve_lp(
    instance: Instance,
    assignment: Assignment,
    legs: Sequence[_Leg],
    rate: float,
    weight: float,
    allowance: Sequence[Sequence[float]] | None = None,
    presolve: bool = True,
) -> Timetable:
    """The paper's LP: min sum(-slope*dur_red + free_rate*dur_free) + w*M, HiGHS."""
    want = np.zeros(len(legs))
    if allowance is not None:
        # The allowance is time beyond the estimate t_min; a router bound is an honest minimum
        # that already includes the turning, so only what the estimate wants beyond it counts.
        want = np.array([max(0.0, leg.est.t_min + float(allowance[leg.vehicle][leg.index]) - leg.t_bound)
                         for leg in legs])  # fmt: skip
    arr = _leg_arrays(legs)
    status, x, message = _run_highs(*_build_lp(arr, want, _InstanceArrays.of(instance), rate, weight), presolve)
    if status is LPStatus.INFEASIBLE:
        return Timetable(LPStatus.INFEASIBLE, message=f"timetable LP infeasible: {message}")
    if status is not LPStatus.OPTIMAL:
        return Timetable(LPStatus.ERROR, message=f"timetable LP: {message}")
    return _report(instance, assignment, legs, _durations(x, arr), rate, weight, "lp", arr)


class _LegArrays(NamedTuple):
    """The legs as arrays, a vehicle's legs consecutive and in route order (`_leg_arrays` from
    `_Leg`s, `_route_legs` in compiled code from the estimates)."""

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


def _leg_arrays(legs: Sequence[_Leg]) -> _LegArrays:
    ints = np.array([(leg.vehicle, leg.index, leg.waypoint) for leg in legs], dtype=np.int64).reshape(-1, 3)
    floats = np.array(
        [(leg.est.t_min, leg.est.c_fast, leg.est.t_cheap, leg.est.c_cheap, leg.slope, leg.red_lo, leg.red_hi,
          leg.free_lo, leg.t_bound) for leg in legs], dtype=float).reshape(-1, 9)  # fmt: skip
    return _LegArrays(*(np.ascontiguousarray(ints[:, k]) for k in range(3)),
                      *(np.ascontiguousarray(floats[:, k]) for k in range(9)))  # fmt: skip


class _InstanceArrays(NamedTuple):
    """What the LP needs of the instance, as arrays: the windows of every waypoint, every
    relative constraint in the instance's order (waypoint indices a, b and lo, hi), and the
    window time scale (`_window_scale`)."""

    w_start: np.ndarray
    w_end: np.ndarray
    rel_a: np.ndarray
    rel_b: np.ndarray
    rel_lo: np.ndarray
    rel_hi: np.ndarray
    scale: float

    @classmethod
    def of(cls, instance: Instance) -> _InstanceArrays:
        index = instance.waypoint_index()
        r = instance.relative
        return cls(
            np.array([w.t_start for w in instance.waypoints], dtype=float),
            np.array([w.t_end for w in instance.waypoints], dtype=float),
            np.array([index[x.from_] for x in r], dtype=np.int64),
            np.array([index[x.to] for x in r], dtype=np.int64),
            np.array([x.lo for x in r], dtype=float),
            np.array([x.hi for x in r], dtype=float),
            _window_scale(instance),
        )


def _build_lp(arr: _LegArrays, want: np.ndarray, inst: _InstanceArrays, rate: float, weight: float) -> tuple:
    """`_lp_model` of these legs: the arguments of `_run_highs` (less presolve)."""
    return _lp_model(arr.veh, arr.idx, arr.wp, arr.slope, arr.red_lo, arr.red_hi, arr.free_lo, arr.t_bound, want,
                     *inst, rate, weight)  # fmt: skip


def _durations(x: np.ndarray, arr: _LegArrays) -> np.ndarray:
    """Each leg's duration from the LP's solution: its reduction and free time, within bounds."""
    n = arr.veh.size
    return np.clip(x[0 : 2 * n : 2], arr.red_lo, arr.red_hi) + np.maximum(x[1 : 2 * n : 2], arr.free_lo)


@njit(cache=True)
def _lp_model(veh, idx, wp, slope, red_lo, red_hi, free_lo, t_bound, want, w_start, w_end, rel_a, rel_b,
              rel_lo, rel_hi, scale, rate, weight):  # fmt: skip
    """The timetable LP of legs given as arrays (a vehicle's legs consecutive, in route order),
    as HiGHS takes it: column costs and bounds, row upper bounds (every row is `A x <= b`), the
    column-wise matrix and the primal feasibility tolerance (`scale` is `_window_scale`).
    Compiled: the `lp` surrogate builds one for every candidate the sequencer scores.

    Columns: red_0, free_0, red_1, free_1, ..., then a shortfall per leg that wants more time
    (`want` > 0, the soft allowance), then the makespan M when `weight` > 0.
    """
    n_legs = veh.size
    n_soft = 0
    for i in range(n_legs):
        if want[i] > 0.0:
            n_soft += 1
    use_m = weight > 0.0
    n_base = 2 * n_legs + n_soft
    n_var = n_base + (1 if use_m else 0)
    top = weight if weight > rate else rate
    tie = top if top > 1.0 else 1.0
    for i in range(n_legs):
        if 0.0 < slope[i] < tie:
            tie = slope[i]
        if slope[i] > top:
            top = slope[i]
    tie = 1e-7 * tie  # _TIE_BREAK times the smallest positive slope: never outweighs a real one
    # A unit of unmet allowance costs more than any slope, rate or makespan weight can save.
    penalty = 2.0 * (top + 1.0)

    # Each vehicle's legs form a range; the arrival time at leg i is the sum of both durations
    # of the legs first[i]..i of its vehicle.
    first = np.empty(n_legs, np.int64)
    route_len = np.zeros(n_legs, np.int64)
    pos_of = np.full(w_start.size, -1, np.int64)  # waypoint -> its leg
    for i in range(n_legs):
        first[i] = i if i == 0 or veh[i] != veh[i - 1] else first[i - 1]
        pos_of[wp[i]] = i
    for i in range(n_legs - 1, -1, -1):
        route_len[i] = idx[i] + 1 if i == n_legs - 1 or veh[i + 1] != veh[i] else route_len[i + 1]

    c = np.zeros(n_var)
    lb = np.zeros(n_var)
    ub = np.full(n_var, np.inf)
    s_i = 0
    for i in range(n_legs):
        if want[i] > 0.0:
            c[2 * n_legs + s_i] = penalty
            ub[2 * n_legs + s_i] = want[i]
            s_i += 1
    for i in range(n_legs):
        c[2 * i] = -slope[i] + tie
        # Waiting costs the same on every leg before a window, so the LP's choice among them is
        # arbitrary and moves between re-solves, and every leg whose duration moves is routed
        # again. The tie-break puts it as early as it can go. (Application set x seeds 0-3,
        # 300 iterations: 82 replans and mean objective 39.65, against 112 and 41.42 without
        # the tie-break and 77 and 42.63 with waiting as late as it can go.)
        c[2 * i + 1] = rate + tie * (1.0 + idx[i] / route_len[i])
        lb[2 * i], ub[2 * i] = red_lo[i], red_hi[i]
        lb[2 * i + 1] = free_lo[i]
    if use_m:
        c[n_var - 1] = weight
        lb[n_var - 1] = 0.0

    # Rows, each `sign1 * T(leg1) + sign2 * T(leg2) + extra <= rhs`, where T(i) sums both
    # durations of legs first[i]..i; leg -1 is no term, extra_col -1 no extra entry.
    n_rel = rel_a.size
    max_rows = 2 * n_legs + 2 * n_rel + n_legs + n_soft
    leg1, sign1 = np.full(max_rows, -1, np.int64), np.zeros(max_rows)
    leg2, sign2 = np.full(max_rows, -1, np.int64), np.zeros(max_rows)
    xcol, xval, rhs = np.full(max_rows, -1, np.int64), np.zeros(max_rows), np.zeros(max_rows)
    m = 0
    for i in range(n_legs):  # windows: -t_j <= -t_start, t_j <= t_end
        ws, we = w_start[wp[i]], w_end[wp[i]]
        if ws > 0.0:  # t_j >= 0 holds anyway
            leg1[m], sign1[m], rhs[m] = i, -1.0, -ws
            m += 1
        if math.isfinite(we):
            leg1[m], sign1[m], rhs[m] = i, 1.0, we
            m += 1
    for r in range(n_rel):  # lo <= t_b - t_a <= hi, when both are assigned
        ia, ib = pos_of[rel_a[r]], pos_of[rel_b[r]]
        if ia < 0 or ib < 0:
            continue
        if math.isfinite(rel_hi[r]):
            leg1[m], sign1[m], leg2[m], sign2[m], rhs[m] = ib, 1.0, ia, -1.0, rel_hi[r]
            m += 1
        if math.isfinite(rel_lo[r]):
            leg1[m], sign1[m], leg2[m], sign2[m], rhs[m] = ib, -1.0, ia, 1.0, -rel_lo[r]
            m += 1
    if use_m:  # t_last(v) - M <= 0
        for i in range(n_legs):
            if i == n_legs - 1 or veh[i + 1] != veh[i]:
                leg1[m], sign1[m], xcol[m], xval[m], rhs[m] = i, 1.0, n_var - 1, -1.0, 0.0
                m += 1
    s_i = 0
    for i in range(n_legs):  # red_i + free_i + short_i >= t_bound_i + want_i
        if want[i] > 0.0:
            # Only leg i's own durations: a range of one leg, given as its own first.
            leg1[m], sign1[m], xcol[m], xval[m], rhs[m] = i, -1.0, 2 * n_legs + s_i, -1.0, -(t_bound[i] + want[i])
            leg2[m] = -2  # marks "leg1 alone, not its prefix"
            m += 1
            s_i += 1

    # Column-wise, rows ascending, zeros dropped: a relative constraint between two waypoints
    # of one route has both prefixes, and the shared legs cancel. Both columns of a leg have
    # the same entries: the rows whose prefix (or own leg) covers it.
    lo1 = np.empty(m, np.int64)
    lo2 = np.empty(m, np.int64)
    for r in range(m):
        lo1[r] = leg1[r] if leg2[r] == -2 else first[leg1[r]]
        lo2[r] = first[leg2[r]] if leg2[r] >= 0 else 0
    cap = 2 * n_legs * m + m  # room for every entry: each leg's two columns in every row, the extras
    a_start = np.zeros(n_var + 1, np.int32)
    a_index = np.empty(cap, np.int32)
    a_value = np.empty(cap)
    k = 0
    for i in range(n_legs):
        k0 = k
        for r in range(m):
            a = sign1[r] if lo1[r] <= i <= leg1[r] else 0.0
            if leg2[r] >= 0 and lo2[r] <= i <= leg2[r]:
                a += sign2[r]
            if a != 0.0:
                a_index[k], a_value[k] = r, a
                k += 1
        n_col = k - k0
        a_index[k : k + n_col], a_value[k : k + n_col] = a_index[k0:k], a_value[k0:k]  # free_i as red_i
        k += n_col
        a_start[2 * i + 1], a_start[2 * i + 2] = k0 + n_col, k
    for col in range(2 * n_legs, n_var):  # the shortfalls and M: their rows' extra entries
        for r in range(m):
            if xcol[r] == col:
                a_index[k], a_value[k] = r, xval[r]
                k += 1
        a_start[col + 1] = k

    # Feasibility tolerance relative to the time scale (`_time_scale`).
    total = 0.0
    for i in range(n_legs):
        total += t_bound[i] + (red_hi[i] - red_lo[i])
    tol = 1e-9 * (total if total > scale else scale)  # _REL_TOL times the time scale
    tol = 1e-10 if tol < 1e-10 else (1e-7 if tol > 1e-7 else tol)
    return c, lb, ub, rhs[:m].copy(), a_start, a_index[:k].copy(), a_value[:k].copy(), tol


class RouteLP:
    """The timetable LP's objective for many assignments of one instance: the `lp` surrogate.

    `objective(routes)` equals `solve_timetable(instance, estimates, Assignment(routes), bounds,
    method="lp", free_rate=..., makespan_weight=..., presolve=False).objective` (inf when that
    is not optimal; a test compares them on random states) without making a `_Leg` per leg: the
    legs come from the estimates' arrays in compiled code, and the same `_lp_model` and
    `_objective` turn them into the LP and its value. Routes (one per vehicle) are checked,
    since the kernels index by them: a waypoint index out of range is a ValueError, a waypoint
    assigned twice gives inf (`solve_timetable`: infeasible).
    """

    def __init__(self, instance: Instance, estimates: Estimates, bounds: Bounds = Bounds(), *,
                 free_rate: float = 0.0, makespan_weight: float | None = None):  # fmt: skip
        _check_sizes(instance, estimates)
        V, W = estimates.n_vehicles, estimates.n_waypoints
        self.rate = float(free_rate)
        self.weight = float(instance.objective.makespan_weight if makespan_weight is None else makespan_weight)
        self.speeds = np.ascontiguousarray(estimates.speeds, dtype=float)
        self.tables = tuple(np.ascontiguousarray(a, dtype=float)
                            for a in (estimates.fast_len, estimates.fast_int, estimates.cheap_len, estimates.cheap_int))  # fmt: skip
        # Each leg's minimum duration: t_min, or a router bound above it (`Bounds.get`).
        t_bound = self.tables[0][None, :, :] / self.speeds[:, None, None]
        for (v, n, j), d in bounds.min_duration.items():
            if 0 <= v < V and 0 <= n < V + W and 0 <= j < W:
                t_bound[v, n, j] = max(float(t_bound[v, n, j]), float(d))
        self.t_bound = np.ascontiguousarray(t_bound)
        self.inst = _InstanceArrays.of(instance)
        self.n_vehicles, self.n_waypoints = V, W

    def objective(self, routes: Sequence[Sequence[int]]) -> float:
        if len(routes) != self.n_vehicles:
            raise ValueError(f"{len(routes)} routes for {self.n_vehicles} vehicles")
        lengths = [len(r) for r in routes]
        flat = np.fromiter(itertools.chain.from_iterable(routes), dtype=np.int64, count=sum(lengths))
        if flat.size == 0:
            return 0.0
        if flat.min() < 0 or flat.max() >= self.n_waypoints:
            raise ValueError(f"a waypoint index outside 0..{self.n_waypoints - 1} in {routes!r}")
        if np.bincount(flat).max() > 1:  # a waypoint assigned twice
            return math.inf
        starts = np.zeros(len(lengths) + 1, dtype=np.int64)
        starts[1:] = np.cumsum(lengths)
        arr = _LegArrays(*_route_legs(flat, starts, self.n_vehicles, *self.tables, self.speeds, self.t_bound))
        if arr.veh.size == 0:  # a leg no vehicle can fly
            return math.inf
        model = _build_lp(arr, np.zeros(flat.size), self.inst, self.rate, self.weight)
        status, x, _ = _run_highs(*model, presolve=False)
        if status is not LPStatus.OPTIMAL:
            return math.inf
        return float(_objective(arr.veh, arr.t_min, arr.c_fast, arr.t_cheap, arr.slope, _durations(x, arr),
                                self.rate, self.weight)[1])  # fmt: skip


@njit(cache=True)
def _route_legs(flat, starts, V, fast_len, fast_int, cheap_len, cheap_int, speeds, t_bound):
    """`_legs` and `_leg_arrays` of the routes flat[starts[v]:starts[v + 1]], compiled: the
    twelve arrays of a `_LegArrays`, each value computed as `Estimates.leg` and `LegEstimate` compute it;
    all empty when some leg is unreachable."""
    n = flat.size
    veh, idx, wp = np.empty(n, np.int64), np.empty(n, np.int64), np.empty(n, np.int64)
    t_min, c_fast, t_cheap, c_cheap = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    slope, red_lo, red_hi, free_lo, tb = np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n)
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
            if not (math.isfinite(t_min[i]) and math.isfinite(tb[i])):
                e = np.empty(0, np.int64)
                f = np.empty(0)
                return e, e, e, f, f, f, f, f, f, f, f, f
            hi = t_min[i]
            if math.isfinite(t_cheap[i]) and t_cheap[i] > hi:
                hi = t_cheap[i]
            red_lo[i] = tb[i] if tb[i] < hi else hi
            red_hi[i] = hi
            over = tb[i] - hi
            free_lo[i] = over if over > 0.0 else 0.0
    return veh, idx, wp, t_min, c_fast, t_cheap, c_cheap, slope, red_lo, red_hi, free_lo, tb


@contextlib.contextmanager
def _stdout_to_devnull() -> Iterator[None]:
    """File descriptor 1 points at /dev/null meanwhile (C code's prints go nowhere).

    Python's own buffered output is not flushed here: nothing in Python writes meanwhile, and
    in a forked child a flush would print the parent's pending output a second time."""
    try:
        saved = os.dup(1)
    except OSError:  # pragma: no cover - no descriptor 1 at all
        yield
        return
    try:
        with open(os.devnull, "wb") as null:
            os.dup2(null.fileno(), 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


_SOLVER: dict[int, highspy.Highs] = {}  # one HiGHS instance per process (forked children too)


def _highs() -> highspy.Highs:
    """This process's HiGHS: silent, on one thread (no worker threads to lose in a fork).

    HiGHS prints its banner when a `Highs` is made, before any option can be set, and `wamp
    solve -o -` writes the plan to standard output: so it is made with descriptor 1 on
    /dev/null.
    """
    h = _SOLVER.get(os.getpid())
    if h is None:
        _SOLVER.clear()
        _OPTIONS.clear()
        with _stdout_to_devnull():
            h = highspy.Highs()
            h.setOptionValue("output_flag", False)
        h.setOptionValue("threads", 1)
        h.setOptionValue("dual_feasibility_tolerance", 1e-9)
        _SOLVER[os.getpid()] = h
    return h


def _run_highs(
    c: np.ndarray, lb: np.ndarray, ub: np.ndarray, row_upper: np.ndarray, a_start: np.ndarray,
    a_index: np.ndarray, a_value: np.ndarray, primal_tol: float, presolve: bool = True,
) -> tuple[LPStatus, np.ndarray, str]:
    """min c.x subject to A x <= row_upper and lb <= x <= ub, A column-wise (a_start has one
    entry per column and a last one, int32 like a_index)."""
    n, m = len(c), len(row_upper)
    h = _highs()
    h.clearModel()  # no basis carried over from the last LP: a solve depends on its LP alone
    _option(h, "primal_feasibility_tolerance", primal_tol)
    _option(h, "presolve", "choose" if presolve else "off")  # "choose": HiGHS's default
    status = h.passModel(n, m, len(a_value), _COLWISE, _MINIMIZE, 0.0, c, lb, ub, np.full(m, -highspy.kHighsInf),
                         row_upper, a_start, a_index, a_value, np.zeros(n, np.int32))  # fmt: skip; all continuous
    if status == highspy.HighsStatus.kError:  # pragma: no cover - a malformed model
        return LPStatus.ERROR, np.zeros(0), "HiGHS rejected the model"
    h.run()
    status = h.getModelStatus()
    if status == highspy.HighsModelStatus.kOptimal:
        return LPStatus.OPTIMAL, np.asarray(h.getSolution().col_value, dtype=float), "Optimal"
    message = h.modelStatusToString(status)
    if status in (highspy.HighsModelStatus.kInfeasible, highspy.HighsModelStatus.kUnboundedOrInfeasible):
        # Every variable with a negative price is bounded, so the LP is never unbounded.
        return LPStatus.INFEASIBLE, np.zeros(0), message
    return LPStatus.ERROR, np.zeros(0), message


_COLWISE = int(highspy.MatrixFormat.kColwise)
_MINIMIZE = int(highspy.ObjSense.kMinimize)
_OPTIONS: dict[str, object] = {}  # the options last set on this process's HiGHS (`_highs`)


def _option(h: highspy.Highs, name: str, value: object) -> None:
    """Set an option of this process's HiGHS unless it already has that value."""
    if _OPTIONS.get(name) != value:
        h.setOptionValue(name, value)
        _OPTIONS[name] = value


# ----------------------------------------------------------------------------- greedy


class _STN:
    """A simple temporal network (Cervoni, Cesta and Oddi 1994), private to the timetable.

    Time points 0..n-1, point 0 the origin (t = 0). A constraint t_b - t_a <= w is an edge
    a -> b of weight w; `dist[a, b]` is the tightest implied bound on t_b - t_a (all-pairs
    shortest paths, Floyd-Warshall); a negative cycle means the constraints are inconsistent.
    """

    def __init__(self, n: int, tol: float):
        self.n = n
        self.tol = tol
        self.dist = np.full((n, n), np.inf)
        np.fill_diagonal(self.dist, 0.0)

    def add(self, a: int, b: int, w: float) -> None:
        """Require t_b - t_a <= w (before `close`)."""
        if w < self.dist[a, b]:
            self.dist[a, b] = w

    def close(self) -> bool:
        """Floyd-Warshall; False when the network is inconsistent."""
        d = self.dist
        for k in range(self.n):
            np.minimum(d, d[:, k, None] + d[None, k, :], out=d)
        return self.consistent()

    def consistent(self) -> bool:
        return bool(np.all(np.diag(self.dist) >= -self.tol))

    def tighten(self, a: int, b: int, w: float) -> bool:
        """Add t_b - t_a <= w to a closed network in O(n^2).

        Refused (False, network unchanged) when it would close a negative cycle, which for a
        closed network happens exactly when dist[b, a] + w < 0.
        """
        if self.dist[b, a] + w < -self.tol:
            return False
        d = self.dist
        np.minimum(d, d[:, a, None] + w + d[None, b, :], out=d)
        return True

    def earliest(self) -> np.ndarray:
        """The earliest consistent time of every point: -dist[x, 0]."""
        return -self.dist[:, 0]


def _solve_greedy(
    instance: Instance, assignment: Assignment, legs: Sequence[_Leg], rate: float, weight: float
) -> Timetable:
    """The paper's greedy technique over an STN of all the constraints (Theorem 2)."""
    point = {leg.waypoint: i + 1 for i, leg in enumerate(legs)}  # waypoint -> STN time point
    prev = [0 if leg.index == 0 else point[assignment.routes[leg.vehicle][leg.index - 1]] for leg in legs]
    stn = _STN(len(legs) + 1, _REL_TOL * _time_scale(instance, legs))
    dur = np.array([leg.red_lo + leg.free_lo for leg in legs])  # = the minimum duration
    for i, leg in enumerate(legs):
        p, q = prev[i], point[leg.waypoint]
        stn.add(q, p, -dur[i])  # t_q - t_p >= dur_i
        w = instance.waypoints[leg.waypoint]
        stn.add(q, 0, -w.t_start)  # t_q >= t_start
        if math.isfinite(w.t_end):
            stn.add(0, q, w.t_end)  # t_q <= t_end
    for a, b, lo, hi in _relative_pairs(instance, assignment):
        if math.isfinite(hi):
            stn.add(point[a], point[b], hi)
        if math.isfinite(lo):
            stn.add(point[b], point[a], -lo)
    if not stn.close():
        return Timetable(LPStatus.INFEASIBLE, message="timetable STN inconsistent")

    order = sorted(range(len(legs)), key=lambda i: -legs[i].slope)
    for i in order:
        leg = legs[i]
        if not leg.slope > 0.0:
            break
        p, q = prev[i], point[leg.waypoint]
        # Lengthen towards the cheapest duration, as far as every other constraint allows:
        # dist[p, q] is the largest t_q - t_p the network still admits.
        room = min(leg.red_hi, float(stn.dist[p, q])) - dur[i]
        if room > 0.0 and stn.tighten(q, p, -(dur[i] + room)):
            dur[i] += room
    times = stn.earliest()
    durations = np.array([times[point[leg.waypoint]] - times[prev[i]] for i, leg in enumerate(legs)])
    return _report(instance, assignment, legs, np.maximum(durations, dur), rate, weight, "greedy")


# ----------------------------------------------------------------------------- turning


def _clip_heading(h: float, lo_deg: float, hi_deg: float) -> float:
    """The heading (radians) inside the range [lo, hi] (degrees, CCW) nearest to h."""
    width = range_width_deg(lo_deg, hi_deg)
    if width >= 360.0:
        return h
    off = math.degrees(h) - lo_deg
    off = off % 360.0
    if off <= width:
        return h
    to_hi, to_lo = off - width, 360.0 - off
    return math.radians(hi_deg if to_hi <= to_lo else lo_deg)


def _turn(a: float, b: float) -> float:
    return abs((b - a + math.pi) % (2 * math.pi) - math.pi)


_ARRIVAL_OFFSETS = np.radians([0.0, -30.0, 30.0, -60.0, 60.0, -90.0, 90.0, 180.0])


def turn_allowances(
    instance: Instance, estimates: Estimates, assignment: Assignment
) -> tuple[tuple[float, ...], ...]:
    """Extra time each leg likely needs to turn, beyond the straight-line estimate `t_min`.

    Legs are chained as the router flies them: from where and with the heading it arrived, a
    Dubins curve of the vehicle's turn radius to the next waypoint's centre, arriving at the
    best of a few headings around the direct one (clipped into the waypoint's heading range);
    the allowance is how much longer that is, less the circle's radius it may cut, than the
    estimate. The leg is taken to arrive half a radius inside the circle (back along the
    arrival heading from the centre), and the next leg starts there: the estimates run from
    centre to circle, so a route passing straight through a circle is credited its radius
    twice, once on arriving and once on leaving. Half a radius, not the whole: where the
    schedule allows, the router arrives at points on the way to the next waypoint. (On the
    application set at 300 iterations: 52 router failures against 62 from the centre, the same
    mean objective; from the circle's edge, 38 failures but 1% more cost.)
    """
    n_v = estimates.n_vehicles
    out = []
    for v, route in enumerate(assignment.routes):
        veh = instance.vehicles[v]
        x, y = veh.start
        heading = math.radians(veh.heading)
        row = []
        for k, j in enumerate(route):
            w = instance.waypoints[j]
            direct = math.atan2(w.center[1] - y, w.center[0] - x)
            finals = np.array([_clip_heading(direct + o, *w.heading) for o in _ARRIVAL_OFFSETS])
            lengths = dubins_shortest(x, y, heading, w.center[0], w.center[1], finals, veh.turn_radius).length
            best = int(np.argmin(lengths))
            flown = float(lengths[best]) - w.radius
            t_min = estimates.leg(v, assignment.node_before(v, k, n_v), j).t_min
            row.append(max(0.0, flown / veh.speed - t_min) if math.isfinite(t_min) else 0.0)
            heading = float(finals[best])
            back = min(0.5 * float(w.radius), float(lengths[best]))
            x, y = w.center[0] - back * math.cos(heading), w.center[1] - back * math.sin(heading)
        out.append(tuple(row))
    return tuple(out)
