"""Routes without windows improved as paths: 2-opt and Or-opt with neighbour lists, then an
iterated local search with local double-bridge kicks.

Where no waypoint has a time window, no relative constraint but a final `return` binds, and the
makespan has no weight, a route's cost is the sum of its legs' cheapest costs: each route is a
travelling-salesman path from the vehicle's start (fixed) through its waypoints, ending anywhere
or at its `return` (fixed). That is the part of a TSP the tabu search is slow at on hundreds of
waypoints (each of its iterations scores every move with the full surrogate) and PyVRP too
(docs/design.md, "Tours of hundreds of waypoints"), and where the field's classic local search
is fast: 2-opt (reverse a stretch) and Or-opt (move a stretch of up to three waypoints, either
way round), each tried only towards a waypoint's `NEIGHBOURS` nearest, with don't-look bits
(a waypoint is looked at again only when an edge at it changed). The iterated local search then
cuts three edges close together (a double bridge: A B C D becomes A C B D, its stretches at
most `KICK_SPAN` long), re-optimises around the cuts and keeps the result when it is shorter
(Johnson and McGeoch's "Iterated Lin-Kernighan" scheme with 2-opt and Or-opt in place of
Lin-Kernighan). The kicks are counted, and seeded: the same routes come out on any machine.

The legs between waypoints are taken as symmetric (the mean of both directions: cheapest costs
in a cost field are the same both ways up to the grid's rounding); the leg from the start is
the start's own row.
"""

from __future__ import annotations

import math
import time

import numpy as np

from ..compiled import kernel
from .problem import Problem
from .state import State

NEIGHBOURS = 10  # candidate waypoints per waypoint, nearest first
KICKS_PER_WAYPOINT = 10.0  # the default work of the iterated local search
KICK_SPAN = 30  # longest stretch a double bridge moves
MAX_OR = 3  # longest stretch Or-opt moves
EPS = 1e-9


@kernel
def _edge(p: np.ndarray, d: np.ndarray, k: int) -> float:
    """Cost of the edge from position k to k + 1 (0 past the end of an open path)."""
    if k + 1 >= p.shape[0]:
        return 0.0
    return d[p[k], p[k + 1]]


@kernel
def _reverse(p: np.ndarray, pos: np.ndarray, i: int, j: int) -> None:
    while i < j:
        a, b = p[i], p[j]
        p[i], p[j] = b, a
        pos[b], pos[a] = i, j
        i += 1
        j -= 1


@kernel
def _move(p: np.ndarray, pos: np.ndarray, i: int, length: int, q: int, flip: bool) -> None:
    """Move the stretch p[i : i + length] to between positions q and q + 1 (q outside it and
    not i - 1), reversed when `flip`."""
    seg = p[i : i + length].copy()
    if flip:
        seg = seg[::-1]
    if q > i:  # shift p[i + length .. q] left
        for k in range(i + length, q + 1):
            p[k - length] = p[k]
        start = q - length + 1
    else:  # shift p[q + 1 .. i - 1] right
        for k in range(i - 1, q, -1):
            p[k + length] = p[k]
        start = q + 1
    for k in range(length):
        p[start + k] = seg[k]
    lo, hi = min(i, start), max(i + length, q + 1)
    for k in range(lo, min(hi + 1, p.shape[0])):
        pos[p[k]] = k


@kernel
def _push(stack: np.ndarray, top: int, active: np.ndarray, node: int) -> int:
    if not active[node]:
        active[node] = True
        stack[top] = node
        top += 1
    return top


@kernel
def _local_search(p: np.ndarray, pos: np.ndarray, d: np.ndarray, nbr: np.ndarray, hi: int,
                  stack: np.ndarray, top: int, active: np.ndarray) -> float:
    """2-opt and Or-opt from the active nodes until none improves; returns the cost change.
    Positions 1..hi move (0 is the start; past hi, a fixed end)."""
    n = p.shape[0]
    change = 0.0
    while top > 0:
        top -= 1
        a = stack[top]
        active[a] = False
        i = pos[a]
        improved = False
        # 2-opt, a keeps its predecessor side: reverse p[i+1 .. j], a -> c.
        if i + 1 <= hi:
            for c in nbr[a]:
                j = pos[c]
                if j <= i + 1 or j > hi:
                    continue
                gain = d[a, p[i + 1]] + _edge(p, d, j) - d[a, c]
                if j + 1 < n:
                    gain -= d[p[i + 1], p[j + 1]]
                if gain > EPS:
                    b, e = p[i + 1], p[j + 1] if j + 1 < n else -1
                    _reverse(p, pos, i + 1, j)
                    change -= gain
                    top = _push(stack, top, active, a)
                    top = _push(stack, top, active, b)
                    top = _push(stack, top, active, c)
                    if e >= 0:
                        top = _push(stack, top, active, e)
                    improved = True
                    break
        if improved:
            continue
        # 2-opt, a keeps its successor side: reverse p[j .. i-1], c -> a.
        if 2 <= i <= hi + 1:
            for c in nbr[a]:
                j = pos[c]
                if j < 1 or j >= i - 1:
                    continue
                gain = d[p[j - 1], c] + d[p[i - 1], a] - d[p[j - 1], p[i - 1]] - d[c, a]
                if gain > EPS:
                    b, e = p[i - 1], p[j - 1]
                    _reverse(p, pos, j, i - 1)
                    change -= gain
                    top = _push(stack, top, active, a)
                    top = _push(stack, top, active, b)
                    top = _push(stack, top, active, c)
                    top = _push(stack, top, active, e)
                    improved = True
                    break
        if improved:
            continue
        # Or-opt: the stretch p[i .. i+L-1] (a first) moves next to a neighbour of an end.
        if i < 1:
            continue
        for length in range(1, MAX_OR + 1):
            last = i + length - 1
            if last > hi:
                break
            s0, s1 = p[i], p[last]
            removed = d[p[i - 1], s0] + _edge(p, d, last)
            if last + 1 < n:
                removed -= d[p[i - 1], p[last + 1]]
            best_gain, best_q, best_flip = EPS, -1, False
            for end in range(2):
                for c in nbr[s0 if end == 0 else s1]:
                    jc = pos[c]
                    for q in (jc - 1, jc):  # between q and q + 1
                        if q < 0 or (i - 1 <= q <= last) or q > hi:
                            continue
                        nxt = p[q + 1] if q + 1 < n else -1
                        old = d[p[q], nxt] if nxt >= 0 else 0.0
                        fwd = d[p[q], s0] + (d[s1, nxt] if nxt >= 0 else 0.0) - old
                        rev = d[p[q], s1] + (d[s0, nxt] if nxt >= 0 else 0.0) - old
                        if removed - fwd > best_gain:
                            best_gain, best_q, best_flip = removed - fwd, q, False
                        if removed - rev > best_gain:
                            best_gain, best_q, best_flip = removed - rev, q, True
            if best_q >= 0:
                ends = (p[i - 1], p[last + 1] if last + 1 < n else -1, p[best_q],
                        p[best_q + 1] if best_q + 1 < n else -1)
                _move(p, pos, i, length, best_q, best_flip)
                change -= best_gain
                top = _push(stack, top, active, s0)
                top = _push(stack, top, active, s1)
                for e in ends:
                    if e >= 0:
                        top = _push(stack, top, active, e)
                improved = True
                break
    return change


@kernel
def _path_cost(p: np.ndarray, d: np.ndarray) -> float:
    total = 0.0
    for k in range(p.shape[0] - 1):
        total += d[p[k], p[k + 1]]
    return total


@kernel
def _improve(path: np.ndarray, d: np.ndarray, nbr: np.ndarray, fixed_end: bool, kicks: int, seed: int) -> np.ndarray:
    """`path` (nodes; path[0] the start) improved: local search, then `kicks` kicks."""
    np.random.seed(seed)
    n = path.shape[0]
    hi = n - 2 if fixed_end else n - 1
    m = d.shape[0]
    p = path.copy()
    pos = np.full(m, -1, np.int64)
    for k in range(n):
        pos[p[k]] = k
    stack = np.empty(m, np.int64)
    active = np.zeros(m, np.bool_)
    top = 0
    for k in range(n - 1, -1, -1):
        top = _push(stack, top, active, p[k])
    cost = _path_cost(p, d) + _local_search(p, pos, d, nbr, hi, stack, top, active)
    if hi - 1 < 4:
        return p
    best, best_pos, best_cost = p.copy(), pos.copy(), cost
    for _ in range(kicks):
        # A double bridge inside positions 1..hi: p[i:j] and p[j:k] trade places.
        span = min(KICK_SPAN, (hi - 1) // 2)
        i = 1 + np.random.randint(0, hi - 2 * span + 1) if hi - 2 * span >= 1 else 1
        j = i + 1 + np.random.randint(0, span)
        k = j + 1 + np.random.randint(0, span)
        k = min(k, hi + 1)
        if not i < j < k:
            continue
        ends = (p[i - 1], p[i], p[j - 1], p[j], p[k - 1], p[k] if k < n else -1)
        before = d[p[i - 1], p[i]] + d[p[j - 1], p[j]] + _edge(p, d, k - 1)
        after = d[p[i - 1], p[j]] + d[p[k - 1], p[i]] + (d[p[j - 1], p[k]] if k < n else 0.0)
        first = p[i:j].copy()
        second = p[j:k].copy()
        p[i : i + second.shape[0]] = second
        p[i + second.shape[0] : k] = first
        for q in range(i, k):
            pos[p[q]] = q
        top = 0
        for e in ends:
            if e >= 0:
                top = _push(stack, top, active, e)
        cost_now = best_cost + after - before + _local_search(p, pos, d, nbr, hi, stack, top, active)
        if cost_now < best_cost - EPS:
            best[:], best_pos[:], best_cost = p, pos, cost_now
        else:
            p[:], pos[:] = best, best_pos
    return best


KERNELS = (_edge, _reverse, _move, _push, _local_search, _path_cost, _improve)


def neighbours(d: np.ndarray, nodes: np.ndarray, count: int = NEIGHBOURS) -> np.ndarray:
    """(M, count) each node's `count` nearest among `nodes` by `d` (itself excluded; -1 pads),
    over M = d's size, rows only filled for `nodes`."""
    m = d.shape[0]
    out = np.full((m, count), -1, np.int64)
    k = min(count, len(nodes) - 1)
    if k <= 0:
        return out[:, :0].copy()
    sub = d[np.ix_(nodes, nodes)].copy()
    np.fill_diagonal(sub, np.inf)
    near = np.argpartition(sub, k - 1, axis=1)[:, :k]
    order = np.take_along_axis(sub, near, axis=1).argsort(axis=1, kind="stable")
    out[nodes, :k] = nodes[np.take_along_axis(near, order, axis=1)]
    return out[:, :k].copy()


def _prepared(d: np.ndarray, start: int, route: list[int] | tuple[int, ...]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The kernel's inputs: the path, the legs made symmetric between the route's nodes, and
    the neighbour lists (the start's own for the first leg)."""
    path = np.array([start, *route], dtype=np.int64)
    sym = d.astype(np.float64, copy=True)
    inner = path[1:]
    block = sym[np.ix_(inner, inner)]
    sym[np.ix_(inner, inner)] = 0.5 * (block + block.T)
    nbr = neighbours(sym, inner)
    if nbr.shape[1]:
        row = sym[start, inner]
        nbr[start] = inner[np.argsort(row, kind="stable")[: nbr.shape[1]]]  # candidates for the first leg
        nbr[nbr < 0] = start  # (rows of nodes off the route, never read)
    return path, sym, nbr


def improve_path(d: np.ndarray, start: int, route: list[int] | tuple[int, ...], fixed_end: bool,
                 kicks: int, seed: int) -> tuple[int, ...]:
    """The route (nodes after `start`) reordered to a shorter path under leg costs `d` (finite
    and symmetric between the route's nodes), keeping `start` first and, when `fixed_end`, the
    route's last node last."""
    if len(route) < 3:
        return tuple(route)
    path, sym, nbr = _prepared(d, start, route)
    if nbr.shape[1] == 0:
        return tuple(route)
    out = _improve(path, sym, nbr, fixed_end, int(kicks), int(seed))
    return tuple(int(x) for x in out[1:])


def warm() -> None:
    """Compile (or load) the kernels on a tiny path of the types `improve_path` passes."""
    d = np.abs(np.subtract.outer(np.arange(7.0), np.arange(7.0)))
    improve_path(d, 0, [3, 1, 5, 2, 6, 4], False, 2, 0)


# Kicks per chunk of the iterated local search: the clock (a ceiling) is read between chunks.
CHUNK = 1000


def improve_tours(problem: Problem, state: State, kicks_per_waypoint: float, seed: int,
                  end_time: float = math.inf) -> tuple[State, bool]:
    """Each route of `state` improved as a path (see the module doc) under the cheapest leg
    costs, with `kicks_per_waypoint` x its length kicks, and whether the clock (`end_time`, a
    `time.perf_counter()` value) cut them short."""
    V = problem.n_vehicles
    routes = list(state.routes)
    cut = False
    for v, route in enumerate(routes):
        if len(route) < 3:
            continue
        fixed_end = bool(problem.pinned[route[-1]])
        path, sym, nbr = _prepared(problem.c_cheap[v], v, [V + j for j in route])  # once per route
        kicks = max(0, round(kicks_per_waypoint * len(route)))
        chunk_seed = seed * 7919 + v
        path = _improve(path, sym, nbr, fixed_end, 0, chunk_seed)
        while kicks > 0:
            if time.perf_counter() >= end_time:
                cut = True
                break
            n_kicks = min(CHUNK, kicks)
            chunk_seed += 1
            path = _improve(path, sym, nbr, fixed_end, n_kicks, chunk_seed)
            kicks -= n_kicks
        routes[v] = tuple(int(n) - V for n in path[1:])
    return State(tuple(routes), state.holding), cut
