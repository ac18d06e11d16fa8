"""Diversification: a random jump away from the incumbent when the tabu walk stagnates.

Not in the paper. With a tabu tenure of 7 waypoints the walk soon circles around a local
optimum (on a 100-city TSP it revisits the same few tours within tens of iterations), so after
`KICK_AFTER` iterations without a new incumbent the search restarts from the incumbent changed
by a move the neighbourhood cannot undo in one step: a double bridge (the route A B C D becomes
A C B D, the classic iterated-local-search kick of Martin, Otto and Felten), or, with several
vehicles, a waypoint moved to a random place on another vehicle. Kicks are seeded and counted
in iterations, so a run with `max_iterations` stays deterministic. Every kick is checked with
the STN; when none passes the walk simply goes on.
"""

from __future__ import annotations

import numpy as np

from . import stn
from .problem import Problem
from .state import State

ATTEMPTS = 20


def kick(problem: Problem, state: State, rng: np.random.Generator) -> State | None:
    """A random STN-consistent perturbation of `state`, or None."""
    for _ in range(ATTEMPTS):
        cand = _double_bridge(problem, state, rng) if rng.random() < 0.7 else _transfer(problem, state, rng)
        if cand is None:
            cand = _transfer(problem, state, rng) or _double_bridge(problem, state, rng)
        if cand is not None and stn.consistent(problem, cand):
            return cand
    return None


def _movable(problem: Problem, route: tuple[int, ...]) -> int:
    return len(route) - 1 if route and problem.pinned[route[-1]] else len(route)


def _double_bridge(problem: Problem, state: State, rng: np.random.Generator) -> State | None:
    sizes = [_movable(problem, r) for r in state.routes]
    choices = [v for v, n in enumerate(sizes) if n >= 4]
    if not choices:
        return None
    v = choices[int(rng.integers(len(choices)))]
    r, n = state.routes[v], sizes[v]
    i, j, k = sorted(rng.choice(n + 1, size=3, replace=False).tolist())
    if j - i < 1 or k - j < 1:
        return None
    new = r[:i] + r[j:k] + r[i:j] + r[k:]
    return state.with_routes({v: new})


def _transfer(problem: Problem, state: State, rng: np.random.Generator) -> State | None:
    V = problem.n_vehicles
    if V < 2:
        return None
    sources = [v for v, r in enumerate(state.routes) if _movable(problem, r) > 0]
    if not sources:
        return None
    v = sources[int(rng.integers(len(sources)))]
    rv = state.routes[v]
    k = int(rng.integers(_movable(problem, rv)))
    j = rv[k]
    targets = [u for u in range(V) if u != v and problem.allowed[u, j]]
    if not targets:
        return None
    u = targets[int(rng.integers(len(targets)))]
    ru = state.routes[u]
    q = int(rng.integers(_movable(problem, ru) + 1))
    if problem.pinned[j]:
        if ru and problem.pinned[ru[-1]]:
            return None
        q = len(ru)
    return state.with_routes({v: rv[:k] + rv[k + 1 :], u: ru[:q] + (j,) + ru[q:]})
