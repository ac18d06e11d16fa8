"""Dijkstra's searches of the pre-computation, compiled with Numba.

Two searches, both exact (same distances as scipy.sparse.csgraph.dijkstra on the same graph,
bit for bit; only the choice among equally short predecessors may differ):

- `grid_search`: the 8-connected grid of the pre-computation, from each waypoint's goal cells,
  over length or over cost. The graph is implicit (no sparse matrix): an edge joins two free
  neighbours, a diagonal needs both orthogonal neighbours free (no corner cutting), and weighs
  cell * (1 or sqrt 2) for length and that times the mean of the two cell costs for cost. Each
  search also sums the other weight along its tree (the fastest path's cost integral, the
  cheapest path's length), so nobody has to walk the predecessor trees afterwards.
- `graph_search`: a small dense graph (the visibility graph around the keep-outs).

Why not scipy's Dijkstra: it was most of the pre-computation's time (docs/design.md, measured
by scripts/bench_dijkstra.py). Edge weights here are bounded below (a cell's cost is at least
the field's base rate), so the grid search settles nodes bucket by bucket (Dinitz's algorithm,
buckets as wide as the lightest edge: a bucket's nodes cannot improve each other) with no
priority queue at all. When the heaviest edge outweighs the lightest by more than
`MAX_BUCKETS` (a field of tall Gaussians on a tiny base rate) a binary heap is used instead.

The kernels are compiled once per machine (`wamp_cli.compiled`); `warm()` runs each on tiny
inputs of the solver's types (`wamp_cli.compiled.load()` calls it before a solve).
"""

from __future__ import annotations

import math

import numpy as np

from ..compiled import kernel

SQRT2 = math.sqrt(2.0)
# Ring of buckets at most this long, else the heap: a search scans max distance / bucket width
# buckets, and that grows with the ratio of the heaviest edge to the lightest.
MAX_BUCKETS = 1024


def grid_search(
    free: np.ndarray,
    cost: np.ndarray,
    cell: float,
    goals: tuple[np.ndarray, ...],
    ks: np.ndarray,
    by_cost: bool,
    out: tuple[np.ndarray, np.ndarray, np.ndarray],
    queue: str = "auto",
) -> None:
    """Searches from the goal cells of waypoints `ks` over length (or cost, `by_cost`).

    `free` and `cost` are (ny, nx). Writes, per row r (waypoint ks[r]) and flat cell c:
    out[0] the distance to the goal set (inf where unreachable), out[1] the next cell on that
    path (int32, -1 at goal cells and unreachable cells) and out[2] the other weight summed along
    it (cost integral of the shortest path, or length of the cheapest; among equally short paths
    it follows the one this search picked). Goal cells that are blocked get distance 0 and lead
    nowhere. `queue`: "auto" (buckets unless the weights spread too far) or "heap".
    """
    if ks.size == 0:
        return
    ny, nx = free.shape
    if cost.shape != free.shape or not (math.isfinite(cell) and cell > 0.0):
        raise ValueError("grid_search: cost must have the grid's shape and the cell a positive size")
    if ks.min() < 0 or ks.max() >= len(goals):
        raise ValueError("grid_search: a waypoint index is out of range")
    for g in goals:
        if g.size and (g.min() < 0 or g.max() >= free.size or np.unique(g).size != g.size):
            raise ValueError("grid_search: goal cells must be distinct cells of the grid")
    c = cost[free]  # the free cells' costs: checked, and they bound the edge weights
    if not (np.isfinite(c).all() and (c > 0.0).all()):
        raise ValueError("grid_search: cell costs must be finite and positive")
    ptr = np.zeros(len(goals) + 1, dtype=np.int64)
    ptr[1:] = np.cumsum([g.size for g in goals])
    idx = np.concatenate(goals).astype(np.int64) if goals else np.zeros(0, np.int64)
    for a, dtype in zip(out, (np.float64, np.int32, np.float64), strict=True):
        if a.dtype != dtype or not a.flags.c_contiguous or a.shape != (ks.size, free.size):
            raise ValueError("grid_search: output arrays must be C-contiguous (len(ks), cells)")
    pad_free = np.zeros((ny + 2, nx + 2), dtype=np.bool_)
    pad_free[1:-1, 1:-1] = free
    pad_cost = np.zeros((ny + 2, nx + 2))
    pad_cost[1:-1, 1:-1] = cost
    lo, hi = (float(c.min()), float(c.max())) if c.size else (1.0, 1.0)
    lightest = cell * lo if by_cost else cell
    heaviest = cell * SQRT2 * hi if by_cost else cell * SQRT2
    width = lightest * (1.0 - 1e-9)  # a relaxed node lands at least one bucket further on
    ratio = heaviest / width if width > 0 else math.inf
    ring = math.floor(ratio) + 2 if ratio <= MAX_BUCKETS else MAX_BUCKETS + 1
    args = (pad_free.ravel(), pad_cost.ravel(), nx, ny, float(cell), ptr, idx,
            np.ascontiguousarray(ks, dtype=np.int64), bool(by_cost), out[0], out[1], out[2])  # fmt: skip
    if queue == "auto" and ring <= MAX_BUCKETS and math.isfinite(1.0 / width):
        _buckets(*args, 1.0 / width, ring)
    else:
        _heap(*args)


@kernel
def _offsets(nx: int):
    """Flat steps of the 8 moves on the padded grid, the two orthogonal cells a diagonal needs
    free (0: none), and the move lengths per unit cell."""
    w = nx + 2
    step = np.array([-w - 1, -w, -w + 1, -1, 1, w - 1, w, w + 1])
    side_a = np.array([-w, 0, -w, 0, 0, w, 0, w])
    side_b = np.array([-1, 0, 1, 0, 0, -1, 0, 1])
    unit = np.array([SQRT2, 1.0, SQRT2, 1.0, 1.0, SQRT2, 1.0, SQRT2])
    return step, side_a, side_b, unit


@kernel
def _unpad(nx, ny, dist, pred, other, d_out, p_out, o_out):
    w = nx + 2
    for y in range(ny):
        for x in range(nx):
            p = (y + 1) * w + x + 1
            f = y * nx + x
            d_out[f] = dist[p]
            o_out[f] = other[p]
            q = pred[p]
            p_out[f] = -1 if q < 0 else (q // w - 1) * nx + (q % w - 1)


@kernel
def _buckets(free, cost, nx, ny, cell, ptr, idx, ks, by_cost, d_out, p_out, o_out, inv_width, ring):
    """Dinitz's bucket Dijkstra: nodes in the lowest non-empty bucket are final, in any order."""
    w = nx + 2
    n_pad = free.size
    step, side_a, side_b, unit = _offsets(nx)
    dist = np.empty(n_pad)
    other = np.empty(n_pad)
    pred = np.empty(n_pad, dtype=np.int64)
    done = np.empty(n_pad, dtype=np.bool_)
    key = np.empty(n_pad, dtype=np.int64)  # the bucket of each node's latest entry
    cap = 9 * n_pad + 16  # entries: each node is added once per improvement, at most 8 + its goal
    e_node = np.empty(cap, dtype=np.int64)
    e_next = np.empty(cap, dtype=np.int64)
    head = np.empty(ring, dtype=np.int64)
    for r in range(ks.size):
        k = ks[r]
        dist[:] = np.inf
        other[:] = np.inf
        pred[:] = -1
        done[:] = False
        head[:] = -1
        n_entries = 0
        pending = 0
        for q in range(ptr[k], ptr[k + 1]):
            g = (idx[q] // nx + 1) * w + idx[q] % nx + 1
            dist[g] = 0.0
            other[g] = 0.0
            key[g] = 0
            e_node[n_entries] = g
            e_next[n_entries] = head[0]
            head[0] = n_entries
            n_entries += 1
            pending += 1
        bucket = 0
        while pending > 0:
            slot = bucket % ring
            e = head[slot]
            head[slot] = -1
            while e >= 0:
                u = e_node[e]
                e = e_next[e]
                pending -= 1
                if done[u] or key[u] != bucket:
                    continue  # settled already, or a stale entry of an improved node
                done[u] = True
                if not free[u]:
                    continue  # a blocked goal cell leads nowhere
                du, cu, ou = dist[u], cost[u], other[u]
                for m in range(8):
                    v = u + step[m]
                    if not free[v] or done[v]:
                        continue
                    if side_a[m] != 0 and not (free[u + side_a[m]] and free[u + side_b[m]]):
                        continue
                    length = cell * unit[m]
                    integral = length * 0.5 * (cu + cost[v])
                    if by_cost:
                        nd, no = du + integral, ou + length
                    else:
                        nd, no = du + length, ou + integral
                    if nd < dist[v]:
                        dist[v] = nd
                        other[v] = no
                        pred[v] = u
                        # At least the next bucket: far out (millions of bucket widths) the
                        # rounding of nd can exceed the width's margin below the lightest edge.
                        k = max(int(nd * inv_width), bucket + 1)
                        key[v] = k
                        s = k % ring
                        e_node[n_entries] = v
                        e_next[n_entries] = head[s]
                        head[s] = n_entries
                        n_entries += 1
                        pending += 1
            bucket += 1
        _unpad(nx, ny, dist, pred, other, d_out[r], p_out[r], o_out[r])


@kernel
def _heap(free, cost, nx, ny, cell, ptr, idx, ks, by_cost, d_out, p_out, o_out):
    """The same search with a binary heap (decrease-key through each node's heap position).

    The relaxation is written out here and in `_buckets` alike: as a shared helper function it
    made both searches ten times slower (a call per edge, with reference counts on its arrays)."""
    w = nx + 2
    n_pad = free.size
    step, side_a, side_b, unit = _offsets(nx)
    dist = np.empty(n_pad)
    other = np.empty(n_pad)
    pred = np.empty(n_pad, dtype=np.int64)
    pos = np.empty(n_pad, dtype=np.int64)  # heap index; -1 never queued, -2 settled
    heap_d = np.empty(n_pad)
    heap_v = np.empty(n_pad, dtype=np.int64)
    for r in range(ks.size):
        k = ks[r]
        dist[:] = np.inf
        other[:] = np.inf
        pred[:] = -1
        pos[:] = -1
        size = 0
        for q in range(ptr[k], ptr[k + 1]):
            g = (idx[q] // nx + 1) * w + idx[q] % nx + 1
            if pos[g] == -1:
                dist[g] = 0.0
                other[g] = 0.0
                heap_d[size] = 0.0
                heap_v[size] = g
                pos[g] = size
                size += 1
        while size > 0:
            du = heap_d[0]
            u = heap_v[0]
            pos[u] = -2
            size -= 1
            if size > 0:  # sift the last entry down from the root
                ld, lv = heap_d[size], heap_v[size]
                i = 0
                while True:
                    c = 2 * i + 1
                    if c >= size:
                        break
                    if c + 1 < size and heap_d[c + 1] < heap_d[c]:
                        c += 1
                    if heap_d[c] >= ld:
                        break
                    heap_d[i] = heap_d[c]
                    heap_v[i] = heap_v[c]
                    pos[heap_v[i]] = i
                    i = c
                heap_d[i] = ld
                heap_v[i] = lv
                pos[lv] = i
            if not free[u]:
                continue
            cu, ou = cost[u], other[u]
            for m in range(8):
                v = u + step[m]
                if not free[v] or pos[v] == -2:
                    continue
                if side_a[m] != 0 and not (free[u + side_a[m]] and free[u + side_b[m]]):
                    continue
                length = cell * unit[m]
                integral = length * 0.5 * (cu + cost[v])
                if by_cost:
                    nd, no = du + integral, ou + length
                else:
                    nd, no = du + length, ou + integral
                if nd < dist[v]:
                    dist[v] = nd
                    other[v] = no
                    pred[v] = u
                    i = size if pos[v] == -1 else pos[v]
                    if pos[v] == -1:
                        size += 1
                    while i > 0:  # sift up
                        p = (i - 1) >> 1
                        if heap_d[p] <= nd:
                            break
                        heap_d[i] = heap_d[p]
                        heap_v[i] = heap_v[p]
                        pos[heap_v[i]] = i
                        i = p
                    heap_d[i] = nd
                    heap_v[i] = v
                    pos[v] = i
        _unpad(nx, ny, dist, pred, other, d_out[r], p_out[r], o_out[r])


def graph_search(weights: np.ndarray, sources: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Dijkstra on a dense (M, M) graph (inf: no edge) from each source: distances (S, M) and
    predecessors (S, M), -9999 at the source and where unreachable, as scipy's."""
    w = np.ascontiguousarray(weights, dtype=np.float64)
    src = np.ascontiguousarray(sources, dtype=np.int64)
    return _dense(w, src)


@kernel
def _dense(weights, sources):
    m = weights.shape[0]
    dist = np.full((sources.size, m), np.inf)
    pred = np.full((sources.size, m), -9999, dtype=np.int32)
    done = np.empty(m, dtype=np.bool_)
    for r in range(sources.size):
        d = dist[r]
        done[:] = False
        d[sources[r]] = 0.0
        for _ in range(m):
            u, best = -1, np.inf
            for i in range(m):  # O(M) selection: M is a few hundred vertices at most
                if not done[i] and d[i] < best:
                    u, best = i, d[i]
            if u < 0:
                break
            done[u] = True
            for v in range(m):
                nd = best + weights[u, v]
                if not done[v] and nd < d[v]:
                    d[v] = nd
                    pred[r, v] = u
    return dist, pred


KERNELS = (_buckets, _heap, _unpad, _offsets, _dense)


def warm() -> None:
    """Run every search on tiny inputs of the solver's types (the types the kernels are built for)."""
    i8 = np.int64
    out = (np.empty((1, 2)), np.empty((1, 2), np.int32), np.empty((1, 2)))
    for queue in ("auto", "heap"):  # the bucket queue, and the heap one for extreme cost fields
        grid_search(np.ones((1, 2), bool), np.ones((1, 2)), 1.0, (np.zeros(1, i8),), np.zeros(1, i8), True, out, queue)
    graph_search(np.full((1, 1), np.inf), np.zeros(1, i8))
