"""Simple temporal network (STN) feasibility of a state.

Paper, "Sequencer": "constraints imposed by the ordering of each schedule are tested for
feasibility using a simple temporal network (STN, Cervoni, Cesta, and Oddi 1994). In order to
account for the distance between waypoints, we use the pre-computed shortest path distances to
constrain each pair of waypoints to be separated by at least the time required to traverse the
shortest path between them."

Time points are the common start (every vehicle leaves at t = 0) and each assigned waypoint.
Constraints: consecutive legs take at least their minimum duration (router bounds included),
windows `[t_start, t_end]`, and every relative constraint whose two waypoints are assigned, on
the same vehicle or not. The network is inconsistent exactly when its distance graph has a
negative cycle. Rather than a general shortest-path run, this computes the earliest consistent
times directly: a forward pass per route (the whole check when no relative constraint is
active), then label-correcting propagation over the active relative constraints, which stops
at the first window overrun or when a time keeps rising (a positive cycle). A relative
constraint between two waypoints of one route that the route order already implies (a final
`return` after everything, min 0) is skipped.

The search scores the window feasibility of every candidate with array operations
(segments.py) and calls this only for the few candidates it takes, and only when a changed
route holds a waypoint of some relative constraint (tabu.py).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from .problem import TIME_TOL, Problem, Rel
from .state import State


@dataclass(frozen=True)
class StnResult:
    """Consistency, a waypoint involved in the first violation found, and earliest times."""

    consistent: bool
    culprit: int | None = None
    times: tuple[tuple[float, ...], ...] = ()


def route_earliest(problem: Problem, v: int, route: tuple[int, ...]) -> tuple[list[float], list[float], int]:
    """Earliest arrival times and prefix sums of minimum durations along one route.

    Returns `(times, prefix, failed)`: `failed` is the index of the first waypoint whose window
    is missed (or that cannot be reached), -1 when the route is window-feasible; `times` and
    `prefix` then cover the waypoints before it.
    """
    if not route:
        return [], [], -1
    t, p, failed = _route_arrays(problem, v, np.asarray(route, dtype=np.intp))
    n = len(route) if failed < 0 else failed
    return t[:n].tolist(), p[:n].tolist(), failed


def _route_arrays(problem: Problem, v: int, route: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
    """Vectorised forward pass: t_k = max(t_{k-1} + d_k, s_k), checked against e_k."""
    V = problem.n_vehicles
    nodes = V + route
    legs = problem.tmin[v][np.concatenate([[v], nodes[:-1]]), nodes]
    prefix = np.cumsum(legs)
    with np.errstate(invalid="ignore"):
        times = prefix + np.maximum(0.0, np.maximum.accumulate(problem.s[nodes] - prefix))
        bad = ~(times <= problem.e[nodes] + TIME_TOL) | ~np.isfinite(times)  # unreachable: inf
    failed = int(np.argmax(bad)) if bad.any() else -1
    return times, prefix, failed


class RouteCache:
    """Forward passes of recently seen routes (the search checks many states sharing routes)."""

    def __init__(self, size: int = 4096):
        self.size = size
        self._d: dict[tuple[int, tuple[int, ...]], tuple[np.ndarray, np.ndarray, np.ndarray, int]] = {}

    def get(self, problem: Problem, v: int, route: tuple[int, ...]) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
        key = (v, route)
        hit = self._d.get(key)
        if hit is None:
            if len(self._d) >= self.size:
                self._d.clear()
            r = np.asarray(route, dtype=np.intp)
            hit = self._d[key] = (r, *_route_arrays(problem, v, r))
        return hit


def check(problem: Problem, state: State, cache: RouteCache | None = None) -> StnResult:
    """Full STN consistency of `state` (see the module doc)."""
    W = problem.n_waypoints
    time_of = np.zeros(W)
    prefix_of = np.zeros(W)
    vehicle_of = np.full(W, -1, dtype=np.intp)
    index_of = np.full(W, -1, dtype=np.intp)
    for v, route in enumerate(state.routes):
        if not route:
            continue
        if cache is not None:
            r, t, p, failed = cache.get(problem, v, route)
        else:
            r = np.asarray(route, dtype=np.intp)
            t, p, failed = _route_arrays(problem, v, r)
        if failed >= 0:
            return StnResult(False, route[failed])
        time_of[r], prefix_of[r], vehicle_of[r], index_of[r] = t, p, v, np.arange(len(r))
    if problem.relative:
        ra, rb, lo, hi = problem.rel_arrays
        both = (vehicle_of[ra] >= 0) & (vehicle_of[rb] >= 0)
        same = both & (vehicle_of[ra] == vehicle_of[rb])
        gap = prefix_of[rb] - prefix_of[ra]  # on one route, |t(b) - t(a)| >= |gap| by the chain
        ahead = index_of[ra] < index_of[rb]
        with np.errstate(invalid="ignore"):
            bad = same & ((ahead & (hi < gap - TIME_TOL)) | (~ahead & (lo > gap + TIME_TOL)))
            implied = same & ahead & (hi == np.inf) & (lo <= gap + TIME_TOL)
        if bad.any():
            i = int(np.argmax(bad))
            return StnResult(False, int(rb[i]) if ahead[i] else int(ra[i]))
        active = np.flatnonzero(both & ~implied)
        if len(active):
            times = [list(time_of[list(r)]) for r in state.routes]
            return _propagate(problem, state, times, [problem.relative[i] for i in active])
    return StnResult(True, None, tuple(tuple(time_of[list(r)].tolist()) for r in state.routes))


def consistent(problem: Problem, state: State, cache: RouteCache | None = None) -> bool:
    return check(problem, state, cache).consistent


def _propagate(problem: Problem, state: State, times: list[list[float]], active: list[Rel]) -> StnResult:
    """Raise earliest times until every lower bound holds; fail on an overrun or a cycle."""
    V = problem.n_vehicles
    where = state.where
    # Out-edges of each waypoint beyond its route successor: (target, weight), t(target) >= t + w.
    out: dict[int, list[tuple[int, float]]] = {}
    for r in active:
        if r.lo > -math.inf:
            out.setdefault(r.a, []).append((r.b, r.lo))
        if r.hi < math.inf:
            out.setdefault(r.b, []).append((r.a, -r.hi))
    n_points = state.n_assigned + 1
    count: dict[int, int] = {}
    queue = deque(out)
    queued = set(out)
    while queue:
        x = queue.popleft()
        queued.discard(x)
        vx, kx = where[x]
        tx = times[vx][kx]
        targets = list(out.get(x, ()))
        route = state.routes[vx]
        if kx + 1 < len(route):
            nxt = route[kx + 1]
            targets.append((nxt, problem.tmin[vx, V + x, V + nxt]))
        for y, w in targets:
            vy, ky = where[y]
            ty = tx + w
            if ty > times[vy][ky] + TIME_TOL:
                if ty > problem.e[V + y] + TIME_TOL:
                    return StnResult(False, y)
                c = count.get(y, 0) + 1
                if c > n_points:
                    return StnResult(False, y)  # keeps rising: a positive cycle
                count[y] = c
                times[vy][ky] = ty
                if y not in queued:
                    queued.add(y)
                    queue.append(y)
    return StnResult(True, None, tuple(tuple(t) for t in times))
