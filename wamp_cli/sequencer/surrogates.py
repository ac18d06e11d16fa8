"""The sequencer's three surrogate objectives: estimates of cost + makespan_weight * makespan.

Paper, "Sequencer": "Since the sequencer finds an ordering over the waypoints and not a fully
instantiated timetable, there is some question as to how time may be allocated among the
different legs of each route ... we can use one of three techniques."

- `min`: "optimistic and assumes that each leg will always use a path with the cost and duration
  of the minimum cost grid path"; a vehicle that arrives before a window opens waits (at
  `Problem.min_wait_rate` per unit of time: the free rate at the cheapest waypoint's loiter
  factor).
- `greedy`: "assigns time to each leg greedily ... allocates more time to legs for which
  additional navigation time is likely to reduce cost the most". Per vehicle, legs start at
  their minimum durations and, in order of decreasing improvement slope, each leg gets as much
  extra time as the windows allow, up to its cheapest path's duration. The makespan term is a
  pseudo-leg with slope `makespan_weight` after the vehicle's last visit: legs with a steeper
  slope may push the end later, the others only use slack before it. Optimal for a vehicle
  without relative constraints (Theorem 2); with several vehicles each vehicle's own end is
  charged, an estimate of the shared makespan. Waiting on a leg costs the free rate times the
  leg's wait factor (`LegEstimate.wait_factor`), as in the timetable.
- `lp`: the timetable LP itself (`timetable.RouteLP`, equal to
  `solve_timetable(..., method="lp").objective`), the most accurate and by far the slowest.

All return inf for a state whose STN is inconsistent. A state's value is the sum of its routes'
costs plus `makespan_weight` times the latest route end; `min` and `greedy` are computed per
route and cached.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..compiled import kernel
from ..errors import ParamError
from ..model import Instance
from ..options import Surrogate, one_of
from ..stages import Assignment, Bounds, Estimates
from ..timetable import RouteLP
from . import stn
from .problem import TIME_TOL, Problem, build_problem
from .state import State
from .turns import ChainedTurns

RouteValue = tuple[float, float]  # (cost, end time); cost inf when infeasible


def min_route(problem: Problem, v: int, route: tuple[int, ...]) -> RouteValue:
    """`min` estimate of one route: cheapest paths, waiting for windows when early."""
    if not stn.route_earliest(problem, v, route)[2] < 0:
        return math.inf, math.inf
    V = problem.n_vehicles
    tc, cc, s = problem.t_cheap[v], problem.c_cheap[v], problem.window_start
    t = cost = 0.0
    prev = v
    for j in route:
        n = V + j
        t += tc[prev, n]
        cost += cc[prev, n]
        if t < s[n]:
            cost += problem.min_wait_rate * (s[n] - t)  # one rate on every leg (segments.finish)
            t = s[n]
        prev = n
    return cost, t


def greedy_route(problem: Problem, v: int, route: tuple[int, ...]) -> RouteValue:
    """`greedy` estimate of one route (see the module doc)."""
    if not route:
        return 0.0, 0.0
    p = problem
    return _greedy(np.array(route, dtype=np.int64) + p.n_vehicles, v, p.window_start, p.window_end, p.t_min, p.t_cheap, p.slope,
                   p.t_min_est, p.t_cheap_est, p.c_fast, p.makespan_weight, p.free_rate, p.loiter, TIME_TOL)


@kernel
def _max(a: float, b: float) -> float:
    return b if b > a else a  # as Python's max(a, b)


@kernel
def _min(a: float, b: float) -> float:
    return b if b < a else a  # as Python's min(a, b)


@kernel
def _greedy(nodes, v, s_all, e_all, tmin, tcheap, slope, tmin_est, tcheap_est, cfast, mw, rate, loiter, tol):
    """The greedy allocation of one route (nodes: its waypoints' node indices), compiled: a loop
    over legs that the sequencer runs for thousands of candidate routes. Position 0 is the
    vehicle's start; leg k (1..m) ends at position k. Waiting on a leg costs `rate` times the
    lower of its ends' `loiter` factors."""
    m = nodes.size
    inf = np.inf
    s, e, d, cap, sl = np.zeros(m + 1), np.zeros(m + 1), np.zeros(m + 1), np.zeros(m + 1), np.zeros(m + 1)
    prev = v
    for k in range(1, m + 1):
        b = nodes[k - 1]
        s[k], e[k] = s_all[b], e_all[b]
        d[k] = tmin[v, prev, b]  # lower bound on each leg's duration
        if not math.isfinite(d[k]):
            return inf, inf
        cap[k] = _max(d[k], tcheap[v, prev, b])
        sl[k] = slope[v, prev, b]
        prev = b
    # Earliest and latest times at each position given the current lower bounds.
    E = np.zeros(m + 1)
    for k in range(1, m + 1):
        E[k] = _max(E[k - 1] + d[k], s[k])
        if E[k] > e[k] + tol:
            return inf, inf
    Lt = np.zeros(m + 2)
    Lt[m] = e[m]
    for k in range(m - 1, 0, -1):
        Lt[k] = _min(e[k], Lt[k + 1] - d[k + 1])
    Lt[0] = 0.0
    # Legs in order of decreasing slope (ties: earlier first); the makespan pseudo-leg goes
    # after every leg steeper than the makespan weight.
    order = np.argsort(-sl[1:], kind="mergesort") + 1
    split = m
    if mw > 0.0:
        split = 0
        for k in range(1, m + 1):
            if sl[k] > mw:
                split += 1
    for i in range(m):
        if i == split and E[m] < Lt[m]:  # the vehicle's end stays where it is now
            Lt[m] = E[m]
            _pull_latest(m - 1, e, d, Lt)
        k = order[i]
        room = _min(cap[k], Lt[k] - E[k - 1])
        if room > d[k]:
            d[k] = room
            _push_earliest(k, m, s, d, E)
            _pull_latest(k - 1, e, d, Lt)
    cost = 0.0
    prev = v
    for k in range(1, m + 1):  # each leg's cost at its duration, as `LegEstimate.cost_at`
        b = nodes[k - 1]
        t0, t1 = tmin_est[v, prev, b], tcheap_est[v, prev, b]
        dur = _max(E[k] - E[k - 1], t0)
        cost += cfast[v, prev, b] - sl[k] * (_min(dur, t1) - t0) + rate * _min(loiter[prev], loiter[b]) * _max(0.0, dur - t1)
        prev = b
    return cost, E[m]


@kernel
def _push_earliest(k, m, s, d, E):
    while k <= m:
        t = _max(E[k - 1] + d[k], s[k])
        if t <= E[k]:
            return
        E[k] = t
        k += 1


@kernel
def _pull_latest(k, e, d, Lt):
    while k >= 1:
        t = _min(e[k], Lt[k + 1] - d[k + 1])
        if t >= Lt[k]:
            return
        Lt[k] = t
        k -= 1


ROUTE_SURROGATES: dict[Surrogate, Callable[[Problem, int, tuple[int, ...]], RouteValue]] = {
    Surrogate.MIN: min_route,
    Surrogate.GREEDY: greedy_route,
}


def combine(problem: Problem, parts: list[RouteValue]) -> float:
    """Sum of route costs plus makespan_weight times the latest route end."""
    cost = sum(c for c, _ in parts)
    if not math.isfinite(cost):
        return math.inf
    if problem.makespan_weight > 0.0 and parts:
        cost += problem.makespan_weight * max(t for _, t in parts)
    return cost


class SurrogateObjective:
    """A surrogate objective with per-route (min, greedy) or per-state (lp) caching.

    `value(state)` assumes the state is STN-consistent (the search checks first); calling the
    object checks too and returns inf when it is not.
    """

    def __init__(
        self,
        kind: Surrogate | str,
        problem: Problem,
        *,
        instance: Instance | None = None,
        estimates: Estimates | None = None,
        bounds: Bounds = Bounds(),
        cache_size: int = 200_000,
        turns: bool = False,
    ):
        if kind not in tuple(Surrogate):
            raise ParamError("surrogate", kind, f"is not one of {one_of(Surrogate)}")
        kind = Surrogate(kind)
        if kind is Surrogate.LP and (instance is None or estimates is None):
            raise ValueError("the lp surrogate needs the instance and its estimates.")
        self.kind, self.problem = kind, problem
        # Without binding windows or a makespan weight every leg can take its cheapest path, so
        # `greedy` is `min` (and as exact as the search's score).
        plain = not problem.has_windows and problem.makespan_weight == 0.0
        greedy_is_min = kind is Surrogate.GREEDY and plain
        self.route_kind = Surrogate.MIN if kind is Surrogate.LP or greedy_is_min else kind
        self.exact_score = kind is Surrogate.MIN or greedy_is_min
        self.instance, self.estimates, self.bounds = instance, estimates, bounds
        self.cache_size = cache_size
        self._routes: dict[tuple[int, tuple[int, ...]], RouteValue] = {}
        self._states: dict[tuple[tuple[int, ...], ...], float] = {}
        self._route_lp: RouteLP | None = None  # made on the first `lp` value
        self.calls = 0
        # With `turns`, what the routes' chained turns add to their cost (`turns.ChainedTurns`);
        # not where the search's score must be the surrogate itself (`exact_score`).
        use_turns = turns and instance is not None and estimates is not None and not self.exact_score
        self._turns = ChainedTurns(instance, estimates) if use_turns else None
        self._turn_costs: dict[tuple[int, tuple[int, ...]], float] = {}

    def route(self, v: int, route: tuple[int, ...]) -> RouteValue:
        key = (v, route)
        hit = self._routes.get(key)
        if hit is None:
            if len(self._routes) >= self.cache_size:
                self._routes.clear()
            hit = ROUTE_SURROGATES[self.route_kind](self.problem, v, route)
            self._routes[key] = hit
        return hit

    def value(self, state: State) -> float:
        base = self._lp(state) if self.kind is Surrogate.LP else combine(self.problem, [self.route(v, r) for v, r in enumerate(state.routes)])
        if self._turns is None or not math.isfinite(base):
            return base
        return base + sum(self.turn_cost(v, r) for v, r in enumerate(state.routes))

    def turn_cost(self, v: int, route: tuple[int, ...]) -> float:
        """What vehicle v's route's chained turns add to its cost (0 without `turns`)."""
        if self._turns is None:
            return 0.0
        key = (v, route)
        hit = self._turn_costs.get(key)
        if hit is None:
            if len(self._turn_costs) >= self.cache_size:
                self._turn_costs.clear()
            hit = self._turn_costs[key] = self._turns.cost(v, route)
        return hit

    def __call__(self, state: State) -> float:
        if not stn.consistent(self.problem, state):
            return math.inf
        return self.value(state)

    def _lp(self, state: State) -> float:
        hit = self._states.get(state.routes)
        if hit is not None:
            return hit
        if self._route_lp is None:
            self._route_lp = RouteLP(self.instance, self.estimates, self.bounds, free_rate=self.problem.free_rate,
                                     makespan_weight=self.problem.makespan_weight)  # fmt: skip
        self.calls += 1
        val = self._route_lp.objective(state.routes)
        if len(self._states) >= self.cache_size:
            self._states.clear()
        self._states[state.routes] = val
        return val


def evaluate(
    kind: str,
    instance: Instance,
    estimates: Estimates,
    assignment: Assignment,
    bounds: Bounds = Bounds(),
    *,
    free_rate: float = 0.0,
    makespan_weight: float | None = None,
) -> float:
    """Surrogate value of an assignment (inf when its STN is inconsistent)."""
    problem = build_problem(instance, estimates, bounds, free_rate=free_rate, makespan_weight=makespan_weight)
    state = State.from_assignment(assignment, problem.n_waypoints)
    return SurrogateObjective(kind, problem, instance=instance, estimates=estimates, bounds=bounds)(state)


KERNELS = (_greedy, _max, _min, _push_earliest, _pull_latest)


def warm() -> None:
    """Compile (or load) the `greedy` surrogate on tiny inputs of the sequencer's types."""
    legs = np.ones((1, 3, 3))
    win = np.array([0.0, 0.0, 10.0])
    _greedy(np.array([1], np.int64), 0, win * 0, win, legs, legs, legs * 0, legs, legs, legs, 0.0, 0.0, win + 1.0, 1e-9)
