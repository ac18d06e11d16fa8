"""Peer solvers on WAMP's m-VRPTW reduction: OR-Tools' routing solver and PyVRP.

Both are optional benchmark dependencies (`pip install -e '.[bench]'`), never runtime ones; this
module imports them only inside the functions that use them.

The problem is read from the WAMP instance itself (`from_instance`), so the peers get exactly
what `wamp solve` gets (paper, "Relations to Other Problems"; `wamp_cli/generate/vrptw.py`):

- M vehicles start at the depot at time 0, speed 1; routes are **open** (they end at their last
  customer, nothing is charged for a return); capacities and service times are absent.
- A customer's window [ready, due] bounds the **arrival** (the visit time); arriving early is
  allowed by waiting, but a fixed-wing aircraft cannot stop: it loiters, and every minute of
  loitering is flown distance.
- The objective is the instance's: cost + makespan_weight x makespan with a uniform cost rate 1.
  Since speed and rate are 1 and each vehicle's cost is its path integral up to its last visit,
  a vehicle's cost is the *time of its last visit* (travel plus waiting), and the objective is
  the sum of those over the vehicles (makespan_weight is 0 in these instances, and
  `from_instance` refuses any other). It is not the travelled distance of the classic VRPTW.

So the peers minimise the sum of route end times with vehicles forced to leave at 0 and
waiting counted: OR-Tools through the span cost of a time dimension whose start is fixed at 0
(open ends: a dummy end node reached at no time), PyVRP with unit duration cost 1, unit
distance cost 0, start window [0, 0] and free edges back to the depot. Both work in integers:
times are scaled by `SCALE` and travel times rounded *up*, so that a solution feasible for the
peer is feasible with the true Euclidean times.

Each peer's routes are then scored under WAMP's definition in two ways: `evaluate` (point to
point: straight lines, instant turns; what the peer itself optimises, a lower bound on what can
be flown) and `fly` (WAMP's own timetable LP and router fly the given routes with the
instance's turn radius, the result checked by the validator: the objective of a real plan).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

SCALE = 1000  # integer time units per instance time unit


@dataclass(frozen=True)
class VRPTW:
    """The m-VRPTW behind a WAMP instance (customer k is waypoint k)."""

    name: str
    depot: tuple[float, float]
    ids: tuple[str, ...]
    xy: np.ndarray  # (N, 2)
    ready: np.ndarray  # (N,)
    due: np.ndarray  # (N,), inf when open
    vehicles: int

    @property
    def n(self) -> int:
        return len(self.ids)

    def matrix(self) -> np.ndarray:
        """Euclidean times between depot (row/column 0) and customers (1..N)."""
        pts = np.vstack([np.array(self.depot)[None, :], self.xy])
        return np.hypot(pts[:, None, 0] - pts[None, :, 0], pts[:, None, 1] - pts[None, :, 1])


def from_instance(inst: Any) -> VRPTW:
    """The m-VRPTW of a WAMP instance, or ValueError saying why the instance is not one."""
    vs = inst.vehicles
    why = []
    if len({tuple(v.start) for v in vs}) != 1:
        why.append("vehicles start at different places")
    if any(v.speed != 1.0 for v in vs):
        why.append("a speed is not 1")
    if inst.cost.gaussians or inst.keepouts:
        why.append("the cost field is not uniform or there are keep-outs")
    if inst.cost.base != 1.0:
        why.append("the cost rate is not 1")
    if inst.relative:
        why.append("there are relative constraints")
    if inst.objective.makespan_weight != 0.0:
        why.append("the objective has a makespan weight")
    for w in inst.waypoints:
        if w.radius != 0.0 or w.forbidden_vehicles or tuple(w.heading) not in ((0.0, 360.0),):
            why.append(f"waypoint {w.id} is not a point without heading or vehicle rules")
            break
    if why:
        raise ValueError("not an m-VRPTW reduction: " + "; ".join(why))
    ready = np.array([max(0.0, float(w.window[0])) for w in inst.waypoints])
    due = np.array([math.inf if w.window[1] is None else float(w.window[1]) for w in inst.waypoints])
    return VRPTW(
        name=(inst.name or "").split(" ")[0],
        depot=(float(vs[0].start[0]), float(vs[0].start[1])),
        ids=tuple(w.id for w in inst.waypoints),
        xy=np.array([w.center for w in inst.waypoints], dtype=float),
        ready=ready,
        due=due,
        vehicles=len(vs),
    )


@dataclass(frozen=True)
class Evaluation:
    """Routes scored point to point under WAMP's objective (sum of last-visit times)."""

    objective: float
    distance: float  # straight-line distance travelled (waiting excluded)
    served: int
    used_vehicles: int
    late: tuple[str, ...]  # customers reached after their due date
    missing: tuple[str, ...]  # customers on no route
    repeated: tuple[str, ...]

    @property
    def feasible(self) -> bool:
        return not (self.late or self.missing or self.repeated)


def evaluate(p: VRPTW, routes: list[list[int]], tol: float = 1e-6) -> Evaluation:
    """Each vehicle leaves the depot at 0, flies straight to each customer in turn, waits for
    an early window; its cost is the time of its last visit."""
    d = p.matrix()
    total = dist = 0.0
    late, seen, repeated = [], set(), []
    used = 0
    for r in routes:
        if not r:
            continue
        used += 1
        t, prev = 0.0, 0
        for c in r:
            if c in seen:
                repeated.append(p.ids[c])
            seen.add(c)
            t += d[prev, 1 + c]
            dist += d[prev, 1 + c]
            if t > p.due[c] + tol:
                late.append(p.ids[c])
            t = max(t, p.ready[c])
            prev = 1 + c
        total += t
    missing = tuple(p.ids[c] for c in range(p.n) if c not in seen)
    return Evaluation(total, dist, len(seen), used, tuple(late), missing, tuple(repeated))


def _int_times(p: VRPTW) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    d = np.ceil(p.matrix() * SCALE - 1e-9).astype(np.int64)
    ready = np.ceil(p.ready * SCALE - 1e-9).astype(np.int64)
    finite_due = np.where(np.isfinite(p.due), p.due, 0.0)
    horizon = int(max(float(np.max(finite_due, initial=0.0)), float(np.max(p.ready, initial=0.0))) * SCALE
                  + d.max() * (p.n + 1) + 1)
    due = np.where(np.isfinite(p.due), np.floor(finite_due * SCALE + 1e-9), horizon).astype(np.int64)
    return d, ready, due, horizon


@dataclass
class PeerResult:
    solver: str
    version: str
    status: str  # "solved", "no solution", "not installed", "error"
    routes: list[list[int]] = field(default_factory=list)
    seconds: float = math.nan
    message: str = ""


def ortools_version() -> str | None:
    try:
        import ortools
    except ImportError:
        return None
    return ortools.__version__


def pyvrp_version() -> str | None:
    try:
        from importlib.metadata import version

        import pyvrp  # noqa: F401
    except ImportError:
        return None
    return version("pyvrp")


def solve_ortools(p: VRPTW, time_limit: float, seed: int = 0) -> PeerResult:
    """OR-Tools routing: guided local search from parallel cheapest insertion, for
    `time_limit` seconds.

    Objective: the span cost of the time dimension (coefficient 1, start cumul fixed at 0), so
    it minimises the sum of route end times, waiting included; arc costs are zero, so nothing
    else is counted. (Path-cheapest-arc, the usual first-solution strategy, finds no first
    solution in 10 s on C101 with this objective; parallel cheapest insertion does.) The solver
    is deterministic; `seed` is unused."""
    ver = ortools_version()
    if ver is None:
        return PeerResult("OR-Tools", "-", "not installed", message="ortools is not installed")
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    d, ready, due, horizon = _int_times(p)
    n, m = p.n, p.vehicles
    end = n + 1
    T = np.zeros((n + 2, n + 2), dtype=np.int64)
    T[: n + 1, : n + 1] = d
    T[:, end] = 0  # open routes: the dummy end is reached at no time
    T[end, :] = 0
    manager = pywrapcp.RoutingIndexManager(n + 2, m, [0] * m, [end] * m)
    routing = pywrapcp.RoutingModel(manager)
    transit = routing.RegisterTransitMatrix(T.tolist())
    routing.AddDimension(transit, horizon, horizon, True, "time")
    tdim = routing.GetDimensionOrDie("time")
    for c in range(n):
        tdim.CumulVar(manager.NodeToIndex(1 + c)).SetRange(int(ready[c]), int(due[c]))
    tdim.SetSpanCostCoefficientForAllVehicles(1)
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PARALLEL_CHEAPEST_INSERTION
    params.local_search_metaheuristic = routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    params.time_limit.FromMilliseconds(int(1000 * time_limit))
    t0 = time.perf_counter()
    sol = routing.SolveWithParameters(params)
    secs = time.perf_counter() - t0
    if sol is None:
        return PeerResult("OR-Tools", ver, "no solution", seconds=secs,
                          message=f"routing status {routing.status()}")
    routes = []
    for v in range(m):
        idx, r = routing.Start(v), []
        idx = sol.Value(routing.NextVar(idx))
        while not routing.IsEnd(idx):
            r.append(manager.IndexToNode(idx) - 1)
            idx = sol.Value(routing.NextVar(idx))
        routes.append(r)
    return PeerResult("OR-Tools", ver, "solved", routes, secs)


def solve_pyvrp(p: VRPTW, time_limit: float, seed: int = 0) -> PeerResult:
    """PyVRP's iterated local search for `time_limit` seconds (MaxRuntime), seed `seed`.

    One vehicle type with M vehicles, start window [0, 0] (so waiting counts), unit duration
    cost 1 and unit distance cost 0: the objective is the sum of route durations = end times.
    Edges back to the depot cost nothing (open routes)."""
    ver = pyvrp_version()
    if ver is None:
        return PeerResult("PyVRP", "-", "not installed", message="pyvrp is not installed")
    from pyvrp import Model
    from pyvrp.stop import MaxRuntime

    d, ready, due, horizon = _int_times(p)
    m = Model()
    m.add_vehicle_type(num_available=p.vehicles, tw_early=0, start_late=0, tw_late=horizon,
                       unit_distance_cost=0, unit_duration_cost=1)
    dloc = m.add_location(x=p.depot[0], y=p.depot[1])
    m.add_depot(dloc, tw_early=0, tw_late=horizon)
    locs = [dloc]
    for c in range(p.n):
        loc = m.add_location(x=float(p.xy[c, 0]), y=float(p.xy[c, 1]))
        m.add_client(loc, tw_early=int(ready[c]), tw_late=int(due[c]), name=p.ids[c])
        locs.append(loc)
    for i, a in enumerate(locs):
        for j, b in enumerate(locs):
            if i == j:
                continue
            t = 0 if j == 0 else int(d[i, j])
            m.add_edge(a, b, distance=t, duration=t)
    t0 = time.perf_counter()
    res = m.solve(stop=MaxRuntime(time_limit), seed=seed, display=False, collect_stats=False)
    secs = time.perf_counter() - t0
    best = res.best
    routes = [[a.idx for a in r if a.is_client()] for r in best.routes()]
    routes += [[] for _ in range(p.vehicles - len(routes))]
    if not best.is_feasible():
        return PeerResult("PyVRP", ver, "no solution", routes, secs,
                          message="best solution found is infeasible")
    return PeerResult("PyVRP", ver, "solved", routes, secs)


def fly(instance: Any, routes: list[list[int]], time_limit: float, estimates: Any = None) -> tuple[Any | None, str]:
    """Fly the given routes (waypoint indices per vehicle) with WAMP's own stages: the same
    pre-computation as `wamp solve --time-limit time_limit` (or `estimates`, made so once for
    many orders of one instance), then rounds of `wamp_cli.fly.fly`
    (the timetable LP and the router) with the planner's feedback rule (`feedback.BoundRule`:
    true minimum leg durations, padded for a leg that fails again) until every leg flies, then
    the validator. Returns (plan, "") or (None, why). The order is never changed (no sequencer)."""
    from wamp_cli.assemble import assemble_plan
    from wamp_cli.feedback import BoundRule, twins_of
    from wamp_cli.fly import fly as fly_round
    from wamp_cli.planner import SolveParams, estimates_for
    from wamp_cli.router import LegCache
    from wamp_cli.stages import Assignment, Bounds, TimetableStatus
    from wamp_cli.validate import validate_plan

    if len(routes) != len(instance.vehicles) or sum(map(len, routes)) != len(instance.waypoints):
        return None, "no complete set of routes to fly"
    params = SolveParams(time_limit=time_limit)
    est = estimates_for(instance, params) if estimates is None else estimates  # the same grid as `wamp solve`
    asg = Assignment(tuple(tuple(r) for r in routes), ())
    cache, rule, bounds = LegCache(), BoundRule(twins_of(instance)), Bounds()
    for _ in range(params.max_replans + 1):
        flight = fly_round(instance, est, asg, bounds, cache)  # no clock here: every leg is flown
        if flight.timetable.status is not TimetableStatus.OPTIMAL:
            return None, "WAMP's timetable is infeasible for this order with flyable leg durations"
        if flight.flown:
            plan = assemble_plan(instance, flight.vehicles(instance))
            bad = validate_plan(plan)
            if plan.status != "complete" or bad:
                return None, f"the flown plan is {plan.status}, {len(bad)} violations"
            return plan, ""
        if not flight.failures:
            return None, "the router did not route every vehicle"
        bounds = rule.learn(bounds, flight.failures)
    return None, "the router still fails after the feedback budget"
