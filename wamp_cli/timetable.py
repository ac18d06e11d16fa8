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
  variable ``M >= t_last(v)`` carries the objective's makespan weight.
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
import math
import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import highspy
import numpy as np

from .geometry.angles import range_width_deg
from .geometry.dubins import dubins_shortest
from .model import Instance
from .precompute import Estimates, LegEstimate
from .stages import Assignment, Bounds, LPStatus, Timetable

__all__ = ["solve_timetable"]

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

    legs, problem = _legs(instance, estimates, assignment, bounds)
    if problem:
        return Timetable(LPStatus.INFEASIBLE, message=problem)
    if not legs:
        return Timetable(LPStatus.OPTIMAL, tuple(() for _ in assignment.routes), 0.0, "no legs")
    if method == "lp":
        return _solve_lp(instance, assignment, legs, rate, weight, allowance, presolve)
    return _solve_greedy(instance, assignment, legs, rate, weight)


# ----------------------------------------------------------------------------- legs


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
    scale = 1.0
    for w in instance.waypoints:
        for t in (w.t_start, w.t_end):
            if math.isfinite(t):
                scale = max(scale, abs(t))
    total = sum(leg.t_bound + (leg.red_hi - leg.red_lo) for leg in legs)
    return max(scale, total)


def _report(
    instance: Instance,
    assignment: Assignment,
    legs: Sequence[_Leg],
    durations: np.ndarray,
    rate: float,
    weight: float,
    message: str,
) -> Timetable:
    """Times from durations, and the estimated objective from `LegEstimate.cost_at`."""
    times: list[list[float]] = [[] for _ in assignment.routes]
    clock = [0.0] * len(assignment.routes)
    cost = 0.0
    for leg, d in zip(legs, durations, strict=True):
        clock[leg.vehicle] += float(d)
        times[leg.vehicle].append(clock[leg.vehicle])
        cost += leg.est.cost_at(float(d), rate)
    makespan = max((t[-1] for t in times if t), default=0.0)
    return Timetable(
        LPStatus.OPTIMAL,
        tuple(tuple(t) for t in times),
        cost + weight * makespan,
        message,
    )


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
    n_legs = len(legs)
    use_m = weight > 0.0
    want = [0.0] * n_legs
    if allowance is not None:
        # The allowance is time beyond the estimate t_min; a router bound is an honest minimum
        # that already includes the turning, so only what the estimate wants beyond it counts.
        want = [max(0.0, leg.est.t_min + float(allowance[leg.vehicle][leg.index]) - leg.t_bound) for leg in legs]
    soft = [i for i in range(n_legs) if want[i] > 0.0]
    n_base = 2 * n_legs + len(soft)  # [red_0, free_0, ..., short_s...]
    n_var = n_base + (1 if use_m else 0)  # then M
    slopes = [leg.slope for leg in legs if leg.slope > 0.0]
    tie = _TIE_BREAK * min([max(1.0, rate, weight)] + slopes)  # never outweighs a real slope
    # A unit of unmet allowance costs more than any slope, rate or makespan weight can save.
    penalty = 2.0 * (max([rate, weight] + slopes) + 1.0)

    c = np.zeros(n_var)
    lb = np.zeros(n_var)
    ub = np.full(n_var, np.inf)
    for s_i, i in enumerate(soft):
        c[2 * n_legs + s_i] = penalty
        ub[2 * n_legs + s_i] = want[i]
    route_len = {leg.vehicle: leg.index + 1 for leg in legs}
    for i, leg in enumerate(legs):
        c[2 * i] = -leg.slope + tie
        # Waiting costs the same on every leg before a window, so the LP's choice among them is
        # arbitrary and moves between re-solves, and every leg whose duration moves is routed
        # again. The tie-break puts it as early as it can go. (Application set x seeds 0-3,
        # 300 iterations: 82 replans and mean objective 39.65, against 112 and 41.42 without
        # the tie-break and 77 and 42.63 with waiting as late as it can go.)
        c[2 * i + 1] = rate + tie * (1.0 + leg.index / route_len[leg.vehicle])
        lb[2 * i], ub[2 * i] = leg.red_lo, leg.red_hi
        lb[2 * i + 1] = leg.free_lo
    if use_m:
        c[-1] = weight
        lb[-1] = 0.0

    # Arrival time of waypoint j: the sum of both durations of every leg of its vehicle up to j.
    # A vehicle's legs are consecutive in `legs`, so each prefix is a range of leg indices.
    row_of: dict[int, range] = {}
    by_vehicle: dict[int, range] = {}
    for i, leg in enumerate(legs):
        first = by_vehicle[leg.vehicle].start if leg.vehicle in by_vehicle else i
        by_vehicle[leg.vehicle] = row_of[leg.waypoint] = range(first, i + 1)

    rows: list[int] = []
    cols: list[int] = []
    vals: list[float] = []
    b: list[float] = []

    def add(terms: list[tuple[range, float]], rhs: float, extra: tuple[int, float] | None = None) -> None:
        r = len(b)
        for leg_ids, sign in terms:  # both durations of legs first..last
            k = 2 * len(leg_ids)
            rows.extend([r] * k)
            cols.extend(range(2 * leg_ids.start, 2 * leg_ids.stop))
            vals.extend([sign] * k)
        if extra is not None:
            rows.append(r)
            cols.append(extra[0])
            vals.append(extra[1])
        b.append(rhs)

    for leg in legs:  # windows: -t_j <= -t_start, t_j <= t_end
        w = instance.waypoints[leg.waypoint]
        ids = row_of[leg.waypoint]
        if w.t_start > 0.0:  # t_j >= 0 holds anyway
            add([(ids, -1.0)], -w.t_start)
        if math.isfinite(w.t_end):
            add([(ids, 1.0)], w.t_end)
    for a, bb, lo, hi in _relative_pairs(instance, assignment):  # lo <= t_b - t_a <= hi
        ta, tb = row_of[a], row_of[bb]
        if math.isfinite(hi):
            add([(tb, 1.0), (ta, -1.0)], hi)
        if math.isfinite(lo):
            add([(tb, -1.0), (ta, 1.0)], -lo)
    if use_m:  # t_last(v) - M <= 0
        for ids in by_vehicle.values():
            add([(ids, 1.0)], 0.0, (n_var - 1, -1.0))
    for s_i, i in enumerate(soft):  # red_i + free_i + short_i >= t_bound_i + want_i
        add([(range(i, i + 1), -1.0)], -(legs[i].t_bound + want[i]), (2 * n_legs + s_i, -1.0))

    tol = _REL_TOL * _time_scale(instance, legs)
    status, x, message = _run_highs(c, rows, cols, vals, b, lb, ub, max(1e-10, min(1e-7, tol)), presolve)
    if status is LPStatus.INFEASIBLE:
        return Timetable(LPStatus.INFEASIBLE, message=f"timetable LP infeasible: {message}")
    if status is not LPStatus.OPTIMAL:
        return Timetable(LPStatus.ERROR, message=f"timetable LP: {message}")
    red = np.clip(x[0 : 2 * n_legs : 2], [leg.red_lo for leg in legs], [leg.red_hi for leg in legs])
    free = np.maximum(x[1 : 2 * n_legs : 2], [leg.free_lo for leg in legs])
    return _report(instance, assignment, legs, red + free, rate, weight, "lp")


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
        with _stdout_to_devnull():
            h = highspy.Highs()
            h.setOptionValue("output_flag", False)
        h.setOptionValue("threads", 1)
        h.setOptionValue("dual_feasibility_tolerance", 1e-9)
        _SOLVER[os.getpid()] = h
    return h


def _run_highs(
    c: np.ndarray, rows: list[int], cols: list[int], vals: list[float], b: list[float],
    lb: np.ndarray, ub: np.ndarray, primal_tol: float, presolve: bool = True,
) -> tuple[LPStatus, np.ndarray, str]:
    """min c.x subject to A x <= b (A from triplets) and lb <= x <= ub."""
    n, m = len(c), len(b)
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = n, m
    lp.col_cost_ = np.asarray(c, dtype=float)
    lp.col_lower_ = np.asarray(lb, dtype=float)
    lp.col_upper_ = np.asarray(ub, dtype=float)
    lp.row_lower_ = np.full(m, -highspy.kHighsInf)
    lp.row_upper_ = np.asarray(b, dtype=float)
    # Column-wise, duplicate entries summed and zeros dropped (a relative constraint between
    # two waypoints of one route has both prefixes: the shared legs cancel). By hand: the same
    # through scipy.sparse's csc_matrix, sum_duplicates and eliminate_zeros took three times
    # as long (0.43 against 0.14 ms, about half an LP solve).
    stride = max(m, 1)
    key, slot = np.unique(np.asarray(cols, dtype=np.int64) * stride + np.asarray(rows, dtype=np.int64),
                          return_inverse=True)  # sorted column-major, one slot per entry
    value = np.bincount(slot, weights=np.asarray(vals, dtype=float), minlength=key.size)
    keep = value != 0.0
    key, value = key[keep], value[keep]
    col = key // stride
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.num_col_, lp.a_matrix_.num_row_ = n, m
    lp.a_matrix_.start_ = np.searchsorted(col, np.arange(n + 1)).astype(np.int32)
    lp.a_matrix_.index_ = (key % stride).astype(np.int32)
    lp.a_matrix_.value_ = value
    h = _highs()
    h.clearModel()
    h.setOptionValue("primal_feasibility_tolerance", primal_tol)
    h.setOptionValue("presolve", "choose" if presolve else "off")  # "choose": HiGHS's default
    if h.passModel(lp) == highspy.HighsStatus.kError:  # pragma: no cover - a malformed model
        return LPStatus.ERROR, np.zeros(0), "HiGHS rejected the model"
    h.run()
    status = h.getModelStatus()
    message = h.modelStatusToString(status)
    if status == highspy.HighsModelStatus.kOptimal:
        return LPStatus.OPTIMAL, np.asarray(h.getSolution().col_value, dtype=float), message
    if status in (highspy.HighsModelStatus.kInfeasible, highspy.HighsModelStatus.kUnboundedOrInfeasible):
        # Every variable with a negative price is bounded, so the LP is never unbounded.
        return LPStatus.INFEASIBLE, np.zeros(0), message
    return LPStatus.ERROR, np.zeros(0), message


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
