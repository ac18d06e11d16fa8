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
`return` after everything, min 0) is skipped. The check runs compiled with Numba (`_check`):
the tabu search calls it for every candidate it takes (docs/design.md).

The search scores the window feasibility of every candidate with array operations
(segments.py) and calls this only for the few candidates it takes, and only when a changed
route holds a waypoint of some relative constraint (tabu.py).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from ..compiled import kernel
from .problem import TIME_TOL, Problem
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
    t, p = np.empty(len(route)), np.empty(len(route))
    failed = _forward(np.array(route, dtype=np.int64) + problem.n_vehicles, v, problem.t_min, problem.window_start,
                      problem.window_end, TIME_TOL, t, p)
    n = len(route) if failed < 0 else failed
    return t[:n].tolist(), p[:n].tolist(), failed


def _run(problem: Problem, state: State) -> tuple[bool, int, np.ndarray, np.ndarray]:
    """The compiled check of `state`: (consistent, culprit or -1, earliest times of the
    flattened routes, where each route starts in them)."""
    lengths = [len(r) for r in state.routes]
    flat = np.fromiter(itertools.chain.from_iterable(state.routes), dtype=np.int64, count=sum(lengths))
    starts = np.zeros(len(lengths) + 1, dtype=np.int64)
    starts[1:] = np.cumsum(lengths)
    ra, rb, lo, hi = problem.rel_arrays
    times = np.empty(flat.size)
    ok, culprit = _check(flat, starts, problem.n_vehicles, problem.n_waypoints, problem.t_min, problem.window_start,
                         problem.window_end, ra, rb, lo, hi, TIME_TOL, times)
    return bool(ok), int(culprit), times, starts


def check(problem: Problem, state: State) -> StnResult:
    """Full STN consistency of `state` (see the module doc)."""
    ok, culprit, times, starts = _run(problem, state)
    if not ok:
        return StnResult(False, culprit)
    out = times.tolist()
    return StnResult(True, None, tuple(tuple(out[starts[v] : starts[v + 1]]) for v in range(len(state.routes))))


def consistent(problem: Problem, state: State) -> bool:
    """Whether `state` is consistent (`check` without its earliest times)."""
    return _run(problem, state)[0]


@kernel
def _forward(nodes, v, tmin, s, e, tol, t_out, p_out) -> int:
    """Forward pass t_k = max(t_{k-1} + d_k, s_k) of one route (nodes: node indices), written
    as prefix_k + max(0, max_{i<=k}(s_i - prefix_i)); the index of the first missed window, or
    -1. Writes times and prefix sums up to and including that index."""
    prefix = 0.0
    lead = -np.inf
    prev = v
    for k in range(nodes.size):
        n = nodes[k]
        prefix = prefix + tmin[v, prev, n]
        late = s[n] - prefix
        lead = lead if lead >= late else late
        t = prefix + (lead if lead > 0.0 else 0.0)
        t_out[k] = t
        p_out[k] = prefix
        if not (t <= e[n] + tol) or not math.isfinite(t):  # unreachable: inf
            return k
        prev = n
    return -1


@kernel
def _check(flat, starts, V, W, tmin, s, e, ra, rb, lo, hi, tol, times):
    """The check of `check`, compiled: (consistent, culprit waypoint or -1); `times` (aligned
    with the flattened routes `flat`, route v at starts[v]:starts[v+1]) gets the earliest times.

    1. A forward pass per route; the first missed window is the culprit.
    2. Relative constraints between waypoints of one route, against the prefix sums (on one
       route |t(b) - t(a)| >= |gap| by the chain); the first broken one names its later end.
       Those the route order implies (a final `return`, min 0) are skipped.
    3. The rest: label-correcting propagation in FIFO order, over each active constraint's
       edges (t(b) >= t(a) + lo, t(a) >= t(b) - hi) and each waypoint's route successor.
    """
    n_assigned = flat.size
    prefix = np.empty(n_assigned)
    vehicle_of = np.full(W, -1, dtype=np.int64)
    pos_of = np.full(W, -1, dtype=np.int64)  # position in `flat`
    for v in range(starts.size - 1):
        a, b = starts[v], starts[v + 1]
        if a == b:
            continue
        nodes = flat[a:b] + V
        failed = _forward(nodes, v, tmin, s, e, tol, times[a:b], prefix[a:b])
        if failed >= 0:
            return False, flat[a + failed]
        for k in range(a, b):
            vehicle_of[flat[k]] = v
            pos_of[flat[k]] = k
    n_rel = ra.size
    active = np.zeros(n_rel, dtype=np.bool_)
    n_active = 0
    for i in range(n_rel):
        x, y = ra[i], rb[i]
        if vehicle_of[x] < 0 or vehicle_of[y] < 0:
            continue
        if vehicle_of[x] == vehicle_of[y]:
            gap = prefix[pos_of[y]] - prefix[pos_of[x]]
            ahead = pos_of[x] < pos_of[y]
            if (ahead and hi[i] < gap - tol) or (not ahead and lo[i] > gap + tol):
                return False, (y if ahead else x)
            if ahead and hi[i] == np.inf and lo[i] <= gap + tol:
                continue  # implied by the route order
        active[i] = True
        n_active += 1
    if n_active == 0:
        return True, -1
    # Out-edges beyond the route successor, grouped by source in the order they were added;
    # sources queue in the order of their first edge.
    src = np.empty(2 * n_active, dtype=np.int64)
    dst = np.empty(2 * n_active, dtype=np.int64)
    wgt = np.empty(2 * n_active)
    m = 0
    for i in range(n_rel):
        if not active[i]:
            continue
        if lo[i] > -np.inf:
            src[m], dst[m], wgt[m] = ra[i], rb[i], lo[i]
            m += 1
        if hi[i] < np.inf:
            src[m], dst[m], wgt[m] = rb[i], ra[i], -hi[i]
            m += 1
    first = np.full(W, -1, dtype=np.int64)
    count_out = np.zeros(W + 1, dtype=np.int64)
    queue = np.empty(W, dtype=np.int64)
    queued = np.zeros(W, dtype=np.bool_)
    head = size = 0
    for q in range(m):
        count_out[src[q] + 1] += 1
        if first[src[q]] < 0:
            first[src[q]] = q
            queue[size] = src[q]
            queued[src[q]] = True
            size += 1
    ptr = np.cumsum(count_out)
    fill = ptr[:-1].copy()
    order = np.empty(m, dtype=np.int64)
    for q in range(m):
        order[fill[src[q]]] = q
        fill[src[q]] += 1
    rises = np.zeros(W, dtype=np.int64)
    n_points = n_assigned + 1
    while size > 0:
        x = queue[head]
        head = (head + 1) % W
        size -= 1
        queued[x] = False
        px = pos_of[x]
        tx = times[px]
        vx = vehicle_of[x]
        n_edges = ptr[x + 1] - ptr[x]
        has_next = px + 1 < starts[vx + 1]
        for q in range(n_edges + (1 if has_next else 0)):
            if q < n_edges:
                edge = order[ptr[x] + q]
                y, w = dst[edge], wgt[edge]
            else:
                y = flat[px + 1]
                w = tmin[vx, V + x, V + y]
            ty = tx + w
            py = pos_of[y]
            if ty > times[py] + tol:
                if ty > e[V + y] + tol:
                    return False, y
                rises[y] += 1
                if rises[y] > n_points:
                    return False, y  # keeps rising: a positive cycle
                times[py] = ty
                if not queued[y]:
                    queued[y] = True
                    queue[(head + size) % W] = y
                    size += 1
    return True, -1


KERNELS = (_forward, _check)


def warm() -> None:
    """Compile (or load) the check on tiny inputs of the types the sequencer passes: (V, N, N)
    float64 legs, (N,) windows, waypoint and node indices."""
    i8 = np.int64
    legs = np.ones((1, 3, 3))
    win = np.array([0.0, 0.0, 10.0])
    _forward(np.array([1], i8), 0, legs, win * 0, win, 1e-9, np.empty(1), np.empty(1))
    rel_i, rel_f = np.zeros(1, np.intp), np.zeros(1)
    _check(np.zeros(1, i8), np.array([0, 1], i8), 1, 1, legs, win * 0, win, rel_i, rel_i, rel_f, rel_f, 1e-9,
           np.empty(1))  # fmt: skip
