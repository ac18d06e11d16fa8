"""Routes reordered by the turns they fly, where each route's cost is the sum of its legs.

The sequencer's leg costs run straight from circle to circle. Where waypoints are a few turn
radii apart, what an order costs depends mostly on its turns: a U-turn between two close
waypoints is a loop of the vehicle's turn radius that no straight-line estimate sees. The
timetable's turn allowances (`timetable.turns`) already chain each route as the router flies
it: from where and with the heading the vehicle arrived, the shortest Dubins curve into the next
circle. That chain is a close estimate of a route's flown length (docs/design.md, "Routes
reordered by their turns"), so here each route is improved under it, after the search:

    estimate = sum over legs of (cheapest cost + base rate x max(0, chained - shortest length) / speed)

by 2-opt (reverse a stretch) and Or-opt (move a stretch of up to three waypoints elsewhere in
the route, either way round), first improvement, to a local optimum; then, as the tours' local
search does (`tour`), a double bridge of the best order so far (seeded) and down again, keeping
the better, until the work budget of `MOVES_PER_WAYPOINT` candidate orders per waypoint of the
route is spent (counted, so the same routes come out on any machine, in chunks between which
the clock is read: the time limit can cut them, and then says so). A move is tried only
where it makes an edge to one of a waypoint's `NEIGHBOURS` nearest; a candidate is chained
again only from its first changed position, from the pose the current order reaches there.
The lowest other orders scored are kept: the planner flies them too (`polish_turns`).

Only where a route's cost is the sum of its legs whatever the times (`sequencer.is_tour`'s
instances: no window binds, no makespan weight, at most a final `return`, which stays last)
and where the turns are worth it: their share of the estimate is at least `MIN_TURN_SHARE`
(`turn_share`), and a route has at most `MAX_ROUTE` waypoints.
"""

from __future__ import annotations

import math
import time

import numpy as np

from ..compiled import kernel
from ..model import Instance
from ..timetable.turns import ARRIVAL_OFFSETS, Circles, chain_route
from .problem import Problem
from .state import State

MOVES_PER_WAYPOINT = 400  # candidate orders per route, times its length
NEIGHBOURS = 8  # a move must make an edge between waypoints this near (by rank)
MIN_TURN_SHARE = 0.01  # the turns' share of the estimate below which routes are left as they are
MAX_ROUTE = 60  # longest route improved (a candidate costs a chain of up to its length)
MAX_OR = 3  # longest stretch Or-opt moves
ALTERNATIVES = 3  # runners-up per route, which the planner flies too: the estimate misjudges some orders
ALTERNATIVE_ROUTE = 12  # longest route that has runners-up (beyond, flying them bought nothing)
CHUNK_PER_WAYPOINT = 100  # candidates per waypoint between two readings of the clock
EPS = 1e-9


def _route_args(instance: Instance, problem: Problem, wps: Circles, v: int) -> tuple:
    """The kernels' arguments for vehicle v's routes, from its start pose to `V`."""
    veh, V, W = instance.vehicles[v], problem.n_vehicles, problem.n_waypoints
    speed = float(veh.speed)
    # Node-indexed (starts, then waypoints) leg tables of this vehicle, over waypoint columns.
    cost = np.ascontiguousarray(problem.c_cheap[v][: V + W, V : V + W])
    shortest = np.ascontiguousarray(problem.t_min_est[v][: V + W, V : V + W] * speed)
    rate = float(instance.cost.base) / speed  # what a unit of extra length costs at the least
    return (float(veh.start[0]), float(veh.start[1]), math.radians(float(veh.heading)), wps.cx, wps.cy, wps.radius,
            wps.lo, wps.hi, wps.width, ARRIVAL_OFFSETS, float(veh.turn_radius), cost, shortest, rate, v, V)  # fmt: skip


def near_pairs(instance: Instance) -> np.ndarray:
    """(W, W): j is among i's NEIGHBOURS nearest waypoints (by centre), or i among j's."""
    xy = np.array([w.center for w in instance.waypoints], dtype=float).reshape(-1, 2)
    W = xy.shape[0]
    d = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1))
    np.fill_diagonal(d, np.inf)
    near = np.zeros((W, W), dtype=np.bool_)
    k = min(NEIGHBOURS, W - 1)
    if k > 0:
        rows = np.argsort(d, axis=1, kind="stable")[:, :k]
        near[np.repeat(np.arange(W), k), rows.ravel()] = True
    return near | near.T


def turn_share(instance: Instance, problem: Problem, state: State) -> float:
    """The chained turns' share of the routes' estimate (see the module doc); 0 without routes."""
    wps = Circles(instance)
    total = turns = 0.0
    for v, route in enumerate(state.routes):
        if not route:
            continue
        args = _route_args(instance, problem, wps, v)
        order, m = np.array(route, np.int64), len(route)
        part = np.empty(m + 1)
        _chain_all(*args, order, np.empty(m), np.empty((m, 3)), part)
        cost, node, V = args[11], args[14], args[15]
        legs = 0.0
        for prev, j in zip((node, *(V + k for k in route[:-1])), route, strict=True):
            legs += float(cost[prev, j])
        total += float(part[m])
        turns += float(part[m]) - legs
    return turns / total if total > 0.0 else 0.0


def polish_turns(instance: Instance, problem: Problem, state: State, effort: float = 1.0, seed: int = 0,
                 end_time: float = math.inf) -> tuple[State, tuple[State, ...], int, bool]:  # fmt: skip
    """`state` with each route improved under the chained estimate (see the module doc); the
    runners-up, each `state` with one route of at most ALTERNATIVE_ROUTE waypoints replaced by
    another of the ALTERNATIVES lowest orders the search scored for it (by vehicle, then
    estimate); the candidate orders scored; and whether the clock (`end_time`, a
    `time.perf_counter()` value, read between chunks of CHUNK_PER_WAYPOINT candidates per
    waypoint) cut the work short. Call only on `sequencer.is_tour` instances."""
    routes = list(state.routes)
    others: list[tuple[int, tuple[int, ...]]] = []
    scored, cut = 0, False
    near, wps = near_pairs(instance), Circles(instance)
    for v, route in enumerate(routes):
        if len(route) < 2 or len(route) > MAX_ROUTE:
            continue
        fixed_end = bool(problem.pinned[route[-1]])
        budget = max(1, round(effort * MOVES_PER_WAYPOINT * len(route)))
        order = np.array(route, np.int64)
        kept, values = np.zeros((ALTERNATIVES + 1, len(route)), np.int64), np.full(ALTERNATIVES + 1, np.inf)
        args = _route_args(instance, problem, wps, v)
        chunk, used = CHUNK_PER_WAYPOINT * len(route), 0
        for c in range(math.ceil(budget / chunk)):
            if time.perf_counter() >= end_time:
                cut = True
                break
            used += _improve(order, fixed_end, min(chunk, budget - used), seed * 7919 + 101 * v + c, kept, values,
                             near, *args)  # fmt: skip
        scored += used
        routes[v] = tuple(int(j) for j in order)
        if len(route) <= ALTERNATIVE_ROUTE:
            others += [(v, tuple(int(j) for j in row)) for row, value in zip(kept, values, strict=True)
                       if math.isfinite(value) and tuple(int(j) for j in row) != routes[v]]  # fmt: skip
        if cut:
            break
    best = State(tuple(routes), state.holding)
    runners_up = tuple(best.with_routes({v: r}) for v, r in others)
    return best, runners_up, scored, cut


@kernel
def _suffix(x, y, heading, cx, cy, radius, lo, hi, width, offsets, turn_radius, cost, shortest, rate, prev, V, order,
            begin, flown, poses):  # fmt: skip
    """The estimate of positions begin.. of `order`, chained from pose (x, y, heading) after
    node `prev`; fills flown[begin:] and poses[begin:]."""
    sub = order[begin:]
    f, p = flown[begin:], poses[begin:]
    chain_route(x, y, heading, cx[sub], cy[sub], radius[sub], lo[sub], hi[sub], width[sub], offsets, turn_radius, f, p)
    total = 0.0
    for k in range(sub.size):
        j = sub[k]
        total += cost[prev, j] + rate * max(0.0, f[k] - shortest[prev, j])
        prev = V + j
    return total


@kernel
def _chain_all(x0, y0, h0, cx, cy, radius, lo, hi, width, offsets, turn_radius, cost, shortest, rate, node, V, order,
               flown, poses, part):  # fmt: skip
    """The whole route chained: flown, poses, and part[k], the estimate of positions < k."""
    chain_route(x0, y0, h0, cx[order], cy[order], radius[order], lo[order], hi[order], width[order], offsets,
                turn_radius, flown, poses)  # fmt: skip
    part[0] = 0.0
    prev = node
    for k in range(order.size):
        j = order[k]
        part[k + 1] = part[k] + cost[prev, j] + rate * max(0.0, flown[k] - shortest[prev, j])
        prev = V + j


@kernel
def _keep(order, value, kept, values):
    """Put an order among the lowest distinct ones scored (`kept` rows, `values` ascending, inf
    where empty). An order already kept stays as it is: the same order summed from another
    position differs in the last bits."""
    K, m = kept.shape
    if not value < values[K - 1]:
        return
    for r in range(K):
        if values[r] == np.inf:
            break
        same = True
        for k in range(m):
            if kept[r, k] != order[k]:
                same = False
                break
        if same:
            return
    r = K - 1
    while r > 0 and values[r - 1] > value:
        values[r] = values[r - 1]
        for k in range(m):
            kept[r, k] = kept[r - 1, k]
        r -= 1
    values[r] = value
    for k in range(m):
        kept[r, k] = order[k]


@kernel
def _improve(order, fixed_end, budget, seed, kept, values, near, x0, y0, h0, cx, cy, radius, lo, hi, width, offsets,
             turn_radius, cost, shortest, rate, node, V):  # fmt: skip
    """An iterated local search on `order` (in place; see the module doc): `_descend` to a
    local optimum, then a double bridge of the best order so far (seeded) and down again,
    keeping the best, until `budget` candidates are scored; returns that count. The lowest
    distinct orders scored go into `kept` / `values` (`_keep`)."""
    np.random.seed(seed)
    m = order.size
    last = m - 1 if fixed_end else m
    part = np.empty(m + 1)
    flown, poses = np.empty(m), np.empty((m, 3))
    scored = _descend(order, fixed_end, budget, kept, values, near, x0, y0, h0, cx, cy, radius, lo, hi, width, offsets, turn_radius, cost,
                      shortest, rate, node, V)  # fmt: skip
    _chain_all(x0, y0, h0, cx, cy, radius, lo, hi, width, offsets, turn_radius, cost, shortest, rate, node, V, order,
               flown, poses, part)  # fmt: skip
    best, best_value = order.copy(), part[m]
    _keep(order, part[m], kept, values)
    while scored < budget and last >= 4:
        # A B C D -> A C B D, the cuts at 0 < a < b < c <= last (D may be empty).
        a = 1 + np.random.randint(last - 2)
        b = a + 1 + np.random.randint(last - a - 1)
        c = b + 1 + np.random.randint(last - b)
        w = a
        for k in range(b, c):
            order[w] = best[k]
            w += 1
        for k in range(a, b):
            order[w] = best[k]
            w += 1
        scored += 1 + _descend(order, fixed_end, budget - scored - 1, kept, values, near, x0, y0, h0, cx, cy, radius, lo, hi, width, offsets,
                               turn_radius, cost, shortest, rate, node, V)  # fmt: skip
        _chain_all(x0, y0, h0, cx, cy, radius, lo, hi, width, offsets, turn_radius, cost, shortest, rate, node, V, order,
                   flown, poses, part)  # fmt: skip
        _keep(order, part[m], kept, values)
        if part[m] < best_value - EPS * (1.0 + abs(best_value)):
            best_value = part[m]
            for k in range(m):
                best[k] = order[k]
        else:
            for k in range(m):
                order[k] = best[k]
    for k in range(m):
        order[k] = best[k]
    return scored


@kernel
def _descend(order, fixed_end, budget, kept, values, near, x0, y0, h0, cx, cy, radius, lo, hi, width, offsets, turn_radius,
             cost, shortest, rate, node, V):  # fmt: skip
    """First-improvement 2-opt and Or-opt on `order` (in place) under the chained estimate,
    at most `budget` candidates; returns the candidates scored. A move is tried only where one
    of the edges it makes joins `near` waypoints (or the start, or the open end). Every
    candidate scored is offered to `kept` / `values` (`_keep`)."""
    m = order.size
    if budget <= 0:
        return 0
    last = m - 1 if fixed_end else m  # the positions < last may move
    flown, poses, part = np.empty(m), np.empty((m, 3)), np.empty(m + 1)
    cand, rest = np.empty(m, np.int64), np.empty(m, np.int64)
    cf, cp = np.empty(m), np.empty((m, 3))
    _chain_all(x0, y0, h0, cx, cy, radius, lo, hi, width, offsets, turn_radius, cost, shortest, rate, node, V, order,
               flown, poses, part)  # fmt: skip
    scored = 0
    improved = True
    while improved:
        improved = False
        for kind in range(2):  # 0: reverse positions i..i+span; 1: move i..i+span-1 elsewhere
            for i in range(last):
                top = last - i if kind == 0 else min(MAX_OR, last - i) + 1
                for span in range(1, top):
                    n_rest = m - span
                    if kind == 1:
                        w = 0
                        for k in range(m):
                            if k < i or k >= i + span:
                                rest[w] = order[k]
                                w += 1
                    n_targets = 1 if kind == 0 else 2 * (n_rest - (1 if fixed_end else 0) + 1)
                    for t in range(n_targets):
                        if kind == 0:
                            j = i + span
                            if not (i == 0 or j == m - 1 or near[order[i - 1], order[j]] or near[order[i], order[j + 1]]):
                                continue
                            for k in range(m):
                                cand[k] = order[k]
                            for k in range(span + 1):
                                cand[i + k] = order[i + span - k]
                            first = i
                        else:
                            at, backwards = t // 2, t % 2 == 1
                            if (at == i and not backwards) or (span == 1 and backwards):
                                continue  # the order itself, or the same move again
                            head = order[i + span - 1] if backwards else order[i]
                            tail = order[i] if backwards else order[i + span - 1]
                            if not (at == 0 or at == n_rest or near[rest[at - 1], head] or near[tail, rest[at]]):
                                continue
                            for k in range(at):
                                cand[k] = rest[k]
                            for s in range(span):
                                cand[at + s] = order[i + span - 1 - s] if backwards else order[i + s]
                            for k in range(at, n_rest):
                                cand[k + span] = rest[k]
                            first = min(i, at)
                        scored += 1
                        if first == 0:
                            x, y, h, prev = x0, y0, h0, node
                        else:
                            x, y, h, prev = poses[first - 1, 0], poses[first - 1, 1], poses[first - 1, 2], V + order[first - 1]
                        value = part[first] + _suffix(x, y, h, cx, cy, radius, lo, hi, width, offsets, turn_radius, cost,
                                                      shortest, rate, prev, V, cand, first, cf, cp)  # fmt: skip
                        _keep(cand, value, kept, values)
                        if value < part[m] - EPS * (1.0 + abs(part[m])):
                            for k in range(m):
                                order[k] = cand[k]
                            _chain_all(x0, y0, h0, cx, cy, radius, lo, hi, width, offsets, turn_radius, cost, shortest,
                                       rate, node, V, order, flown, poses, part)  # fmt: skip
                            improved = True
                            if scored >= budget:
                                return scored
                            if kind == 1:  # the stretch's neighbours changed: its remainder too
                                break
                        if scored >= budget:
                            return scored
    return scored


KERNELS = (_suffix, _chain_all, _descend, _keep, _improve)


def warm() -> None:
    """Compile (or load) the kernels on a two-waypoint route."""
    two = np.array([0.0, 3.0])
    legs = np.ones((3, 2))
    _improve(np.array([0, 1], np.int64), False, 10, 0, np.zeros((2, 2), np.int64), np.full(2, np.inf),
             np.ones((2, 2), np.bool_), 0.0, 0.0, 0.0, two, two, two * 0.1, two * 0.0, two * 0.0,
             two * 0.0 + 360.0, ARRIVAL_OFFSETS, 1.0, legs, legs, 1.0, 0, 1)  # fmt: skip
    # `turn_share` chains a whole route from Python.
    _chain_all(0.0, 0.0, 0.0, two, two, two * 0.1, two * 0.0, two * 0.0, two * 0.0 + 360.0, ARRIVAL_OFFSETS, 1.0, legs,
               legs, 1.0, 0, 1, np.array([0, 1], np.int64), np.empty(2), np.empty((2, 3)), np.empty(3))  # fmt: skip
