"""Diversification: a random jump away from the incumbent when the tabu walk stagnates.

Not in the paper. With a tabu tenure of 7 waypoints the walk soon circles around a local
optimum (on a 100-city TSP it revisits the same few tours within tens of iterations), so after
`KICK_AFTER` iterations without a new incumbent the search restarts from the incumbent changed
by a move the neighbourhood cannot undo in one step: a double bridge (the route A B C D becomes
A C B D, the classic iterated-local-search kick of Martin, Otto and Felten), or, with several
vehicles, a waypoint moved to a random place on another vehicle. While waypoints wait in the
holding list, most kicks force one of them into a random place and eject the waypoints the
STN blames (an ejection chain), so that a search stuck one waypoint short of a full schedule
gets to rebuild the routes around it. Kicks are seeded and counted
in iterations, so a run with `max_iterations` stays deterministic. Every kick is checked with
the STN; when none passes the walk simply goes on.
"""

from __future__ import annotations

import numpy as np

from . import stn
from .problem import Problem
from .state import State

ATTEMPTS = 20
PLACES = 8  # insertion places an ejection kick tries for its waypoint


def kick(problem: Problem, state: State, rng: np.random.Generator) -> tuple[State, list[int]] | None:
    """A random STN-consistent perturbation of `state` and the waypoints it moved, or None.

    The search makes the moved waypoints tabu, so that its next step does not simply undo it.
    """
    waiting = [h for h in state.holding if problem.possible[h]]
    if waiting and not problem.priorities.uniform:  # the highest priority waiting goes in first
        levels = problem.priorities.levels
        top = max(levels[h] for h in waiting)
        waiting = [h for h in waiting if levels[h] == top]
    for _ in range(ATTEMPTS):
        if waiting and rng.random() < 0.7:
            out = _eject(problem, state, waiting[int(rng.integers(len(waiting)))], rng)
            if out is not None:
                return out
            continue
        out = _double_bridge(problem, state, rng) if rng.random() < 0.7 else _transfer(problem, state, rng)
        if out is None:
            out = _transfer(problem, state, rng) or _double_bridge(problem, state, rng)
        if out is not None and stn.consistent(problem, out[0]):
            return out
    return None


def _eject(problem: Problem, state: State, h: int, rng: np.random.Generator, limit: int = 3) -> tuple[State, list[int]] | None:
    """Force holding-list waypoint h into a random place; eject what the STN then blames.

    An ejection chain in one step: the search may then fit the ejected waypoints elsewhere.
    """
    vehicles = np.flatnonzero(problem.allowed[:, h])
    if len(vehicles) == 0:
        return None
    v = int(vehicles[rng.integers(len(vehicles))])
    r = state.routes[v]
    n = _movable(problem, r)
    places = [len(r)] if problem.pinned[h] else [int(k) for k in rng.permutation(n + 1)]
    for k in places[:PLACES]:
        out = _eject_at(problem, state, h, v, k, rng, limit)
        if out is not None:
            return out
    return None


def _eject_at(problem: Problem, state: State, h: int, v: int, k: int, rng: np.random.Generator,
              limit: int) -> tuple[State, list[int]] | None:
    r = state.routes[v]
    cand = state.with_routes({v: r[:k] + (h,) + r[k:]}, state.holding_without(h))
    moved = [h]
    partners = {r.a if r.b == h else r.b for r in (problem.relative[i] for i in problem.rel_of[h])}
    for _ in range(limit + 1):
        res = stn.check(problem, cand)
        if res.consistent:
            # The ejected waypoints go straight to a consistent place elsewhere when there is
            # one: a count-neutral chain of moves the step-by-step search rarely walks.
            for x in moved[1:]:
                cand = _reinsert(problem, cand, x, rng) or cand
            return cand, moved
        out = res.culprit
        if out == h:  # h itself is late: drop what comes before it on its vehicle
            route = cand.routes[v]
            at = route.index(h)
            out = route[at - 1] if at > 0 else None
        # A relative partner of h may be what has to go (it pins h's time).
        options = [x for x in partners if x in cand.where] + ([out] if out is not None else [])
        if not options:
            return None
        out = options[int(rng.integers(len(options)))]
        ov, ok = cand.where[out]
        ro = cand.routes[ov]
        cand = cand.with_routes({ov: ro[:ok] + ro[ok + 1 :]}, cand.holding_with(out))
        moved.append(out)
    return None


def _reinsert(problem: Problem, state: State, x: int, rng: np.random.Generator) -> State | None:
    """`state` with holding-list waypoint x in a random STN-consistent place, or None."""
    vehicles = np.flatnonzero(problem.allowed[:, x])
    for v in rng.permutation(vehicles):
        r = state.routes[int(v)]
        n = _movable(problem, r)
        places = [len(r)] if problem.pinned[x] else list(rng.permutation(n + 1))
        for k in places:
            k = int(k)
            cand = state.with_routes({int(v): r[:k] + (x,) + r[k:]}, state.holding_without(x))
            if stn.consistent(problem, cand):
                return cand
    return None


def _movable(problem: Problem, route: tuple[int, ...]) -> int:
    return len(route) - 1 if route and problem.pinned[route[-1]] else len(route)


def _double_bridge(problem: Problem, state: State, rng: np.random.Generator) -> tuple[State, list[int]] | None:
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
    return state.with_routes({v: new}), [r[i], r[j - 1], r[j], r[k - 1]]


def _transfer(problem: Problem, state: State, rng: np.random.Generator) -> tuple[State, list[int]] | None:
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
    return state.with_routes({v: rv[:k] + rv[k + 1 :], u: ru[:q] + (j,) + ru[q:]}), [j]
