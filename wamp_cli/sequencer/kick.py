"""Diversification: a random jump away from the incumbent when the tabu walk stagnates.

Not in the paper. With a tabu tenure of 7 waypoints the walk soon circles around a local
optimum (on a 100-city TSP it revisits the same few tours within tens of iterations), so after
`KICK_AFTER` iterations without a new incumbent the search restarts from the incumbent changed
by a move the neighbourhood cannot undo in one step: a double bridge (the route A B C D becomes
A C B D, the classic iterated-local-search kick of Martin, Otto and Felten), or, with several
vehicles, a waypoint moved to a random place on another vehicle. While waypoints wait in the
holding list, most kicks force one of them into a random place and eject the waypoints the
STN blames (an ejection chain), so that a search stuck one waypoint short of a full schedule
gets to rebuild the routes around it; half of them ruin and recreate instead (Schrimpf et
al. 2000): every waypoint the chosen vehicle (or, half the time, the fleet) visits within the
waiting one's window (widened by a random share of it) leaves, the waiting one takes its
cheapest consistent place there, and the others go back one at a time, the most constrained
first, each to its cheapest consistent place on any vehicle. That frees a whole stretch of a route at once, which the
ejection of the STN's culprits, three at most, rarely does when the waypoint is the only one
of its vehicle and a fleet's worth of others crowd its window. Kicks are seeded and counted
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
# Of the kicks that bring a waiting waypoint in, the share that ruins and recreates (`ruin_and_recreate`)
# rather than ejects a few culprits (`_eject`).
RUIN_SHARE = 0.5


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
            h = waiting[int(rng.integers(len(waiting)))]
            ruin = RUIN_SHARE > 0.0 and rng.random() < RUIN_SHARE  # 0: the ejections alone, as before
            out = ruin_and_recreate(problem, state, h, rng) if ruin else _eject(problem, state, h, rng)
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


def ruin_and_recreate(problem: Problem, state: State, h: int, rng: np.random.Generator) -> tuple[State, list[int]] | None:
    """Ruin and recreate around holding-list waypoint h (see the module doc): the waypoints that
    a vehicle allowed h (or, half the time, every vehicle) visits within h's window, widened by
    up to its width on either side (and h's relative partners, at random), go to the holding
    list; h takes its cheapest consistent place on that vehicle, then the others theirs
    anywhere, the most constrained first. What finds no place waits. None when h finds none."""
    V = problem.n_vehicles
    vehicles = np.flatnonzero(problem.allowed[:, h])
    if len(vehicles) == 0:
        return None
    v = int(vehicles[rng.integers(len(vehicles))])
    res = stn.check(problem, state)
    if not res.consistent:
        return None
    lo, hi = float(problem.window_start[V + h]), float(problem.window_end[V + h])
    width = (hi - lo) if np.isfinite(hi) else max(1.0, lo)
    pad = float(rng.random()) * width
    fleet = rng.random() < 0.5  # the window's stretch of every route, or of v's alone
    out = {j for u, route in enumerate(state.routes) if fleet or u == v
           for j, t in zip(route, res.times[u], strict=True) if lo - pad <= t <= hi + pad and not problem.pinned[j]}  # fmt: skip
    if rng.random() < 0.5:
        out |= {x for i in problem.rel_of[h] for x in (problem.relative[i].a, problem.relative[i].b)
                if x != h and x in state.where and not problem.pinned[x]}  # fmt: skip
    routes = {u: tuple(j for j in r if j not in out) for u, r in enumerate(state.routes)}
    cand = State(tuple(routes[u] for u in range(V)), tuple(sorted((*state.holding, *out))))
    cand = _cheapest_place(problem, cand, h, [v])
    if cand is None:
        return None
    # The most constrained first: fewest vehicles allowed, then the narrowest window.
    rest = sorted(out, key=lambda j: (int(problem.allowed[:, j].sum()),
                                      problem.window_end[V + j] - problem.window_start[V + j], float(rng.random())))  # fmt: skip
    for x in rest:
        cand = _cheapest_place(problem, cand, x, np.flatnonzero(problem.allowed[:, x]).tolist()) or cand
    # Only h is made tabu: the search's next steps should bring the others back in.
    return cand, [h]


def _cheapest_place(problem: Problem, state: State, x: int, vehicles: list[int]) -> State | None:
    """`state` with holding-list waypoint x at its cheapest STN-consistent place on one of
    `vehicles` (cheapest by the cheapest paths' costs of the legs it adds and removes), or None."""
    V, end = problem.n_vehicles, problem.end_node
    places = []
    for u in vehicles:
        u = int(u)
        r = state.routes[u]
        n = _movable(problem, r)
        nodes = [u, *(V + j for j in r), end]
        c = problem.c_cheap[u]
        for k in ([len(r)] if problem.pinned[x] else range(n + 1)):
            a, b = nodes[k], nodes[k + 1]
            delta = c[a, V + x] + c[V + x, b] - c[a, b]
            if np.isfinite(delta):
                places.append((float(delta), u, k))
    places.sort()
    for _delta, u, k in places:
        r = state.routes[u]
        cand = state.with_routes({u: r[:k] + (x,) + r[k:]}, state.holding_without(x))
        if stn.consistent(problem, cand):
            return cand
    return None
