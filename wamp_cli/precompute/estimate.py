"""The pre-computation: time/cost estimates between every node and every waypoint.

Paper, "Pre-computation". See docs/design.md for the indexing conventions, `grid` for the grid,
`searches` for the grid searches and `line_of_sight` for the correction of their estimates.
"""

from __future__ import annotations

import numpy as np

from ..model import Instance
from ..parallel.fork import can_fork, forked, shared_arrays
from ..stages import Estimates, Grid, Rows
from . import searches
from .grid import build_grid, choose_cell, goal_cells
from .kept import kept
from .line_of_sight import correct, geometric_paths
from .loiter import loiter_factors
from .params import PrecomputeParams
from .searches import grid_search

PARALLEL_MIN_WORK = 400_000  # cells x waypoints above which half the searches are forked


def precompute(instance: Instance, params: PrecomputeParams = PrecomputeParams()) -> Estimates:
    """Grid, Dijkstra maps and node-to-waypoint estimates (paper, "Pre-computation").

    1. An 8-connected grid with square cells (the smallest turn radius, or `params.cell_size`),
       coarsened with a warning when it would exceed `params.max_cells`. Each cell's cost is the
       mean of the true cost rate at `samples x samples` points; cells touched by a keep-out are
       blocked.
    2. Two multi-source Dijkstra searches per waypoint from its goal cells (one over length, one
       over the cost integral; `searches.grid_search`, compiled), each summing the other weight
       along its tree too; on big grids a forked child does about half the waypoints
       (`params.parallel`).
    3. For every node n and waypoint j: the grid's fastest path (length, and its cost integral)
       and cheapest path (cost integral, and its length), taken at the node's cell.
    4. The line-of-sight correction (see `correct`): the grid's octile paths are replaced by
       straight lines where the line is clear of keep-outs, and by the Euclidean shortest path
       around the keep-outs (a visibility graph) elsewhere, so that `fast_len` is close to what
       can be flown; the cheapest path is deflated by the same pair's grid overestimate; finally
       `cheap_len >= fast_len` and `cheap_int <= fast_int` are enforced. Without Gaussians
       (a uniform cost rate) the cheapest path is the fastest one.
    """
    map_key = _map_key(instance, params)
    store = kept()
    hit = store.grid_for(map_key)
    grid, notes = hit if hit is not None else build_grid(instance, params)
    store.keep_grid(map_key, grid, notes)
    n_v, n_w = len(instance.vehicles), len(instance.waypoints)
    speeds = np.array([v.speed for v in instance.vehicles], dtype=float)
    n = grid.n_cells
    goals = tuple(goal_cells(instance, grid))
    if n_w == 0:
        empty = np.zeros((n_v, 0))
        return Estimates(
            grid=grid, speeds=speeds, n_vehicles=n_v, n_waypoints=0,
            fast_len=empty, fast_int=empty.copy(), cheap_len=empty.copy(),
            cheap_int=empty.copy(), dist_to=np.zeros((0, n)), cost_to=np.zeros((0, n)),
            goal_cells=(), warnings=tuple(notes),
            fast_pred=np.zeros((0, n), dtype=np.int32), cheap_pred=np.zeros((0, n), np.int32),
        )  # fmt: skip

    px = np.array([v.start[0] for v in instance.vehicles] + [w.center[0] for w in instance.waypoints])
    py = np.array([v.start[1] for v in instance.vehicles] + [w.center[1] for w in instance.waypoints])
    cand, off = _node_candidates(grid, px, py)

    # The searches of waypoints whose goal cells the kept map has searched already are taken
    # from there (`kept`); the rest are searched, half in a forked child on big grids.
    goal_keys = [g.tobytes() for g in goals]
    todo = np.array([j for j in range(n_w) if goal_keys[j] not in store.rows], dtype=np.int64)
    # dist_to, fast_pred, fast_int, cost_to, cheap_pred, cheap_len of the waypoints searched
    # here: one block of memory that a forked child writes its rows of directly (no copies).
    specs = [((todo.size, n), np.float64), ((todo.size, n), np.int32), ((todo.size, n), np.float64)] * 2
    searches.warm()  # before the fork: the child inherits the compiled searches
    split = fork_split(todo.size, n, params.parallel)
    parts = shared_arrays(specs) if split else [np.empty(shape, dtype) for shape, dtype in specs]

    def block(rows: slice) -> None:
        _search(grid, goals, todo[rows], [a[rows] for a in parts])

    if split:
        ok, geo = forked(lambda: block(slice(0, split)),
                         lambda: (block(slice(split, todo.size)), geometric_paths(instance, px, py))[1])  # fmt: skip
        if not ok:  # pragma: no cover - the child died; do its share here
            block(slice(0, split))
    else:
        block(slice(0, todo.size))
        geo = geometric_paths(instance, px, py)
    # Rows are views: each keeps its block (shared memory, when a child wrote half) alive,
    # and copying them would move tens of megabytes for nothing. Nothing writes to them.
    searched = {goal_keys[j]: tuple(a[r] for a in parts) for r, j in enumerate(todo.tolist())}
    rows_of = [searched.get(key) or store.rows[key] for key in goal_keys]
    store.keep_rows({key: rows for key, rows in zip(goal_keys, rows_of, strict=True)})
    dist_to, fast_pred, fast_int_map, cost_to, cheap_pred, cheap_len_map = (
        Rows([r[i] for r in rows_of], n, rows_of[0][i].dtype) for i in range(6))  # fmt: skip
    grid_vals = tuple(np.ascontiguousarray(x.T) for x in _node_values(
        grid, (dist_to, fast_int_map, cost_to, cheap_len_map), cand, off))  # (K, W) each

    fast_len, fast_int, cheap_len, cheap_int = correct(grid, *geo, *grid_vals)
    if not instance.cost.gaussians:
        # A uniform cost rate: the cheapest path is the fastest, and its cost is the rate times
        # its length. The grid's cheapest path (deflated by its overestimate) only adds noise,
        # which `correct` passes on to the fast path where it looks no slower (docs/design.md,
        # "Uniform cost fields estimated exactly").
        fast_int = float(instance.cost.base) * fast_len
        cheap_len, cheap_int = fast_len.copy(), fast_int.copy()
    for j in range(n_w):  # a waypoint to itself costs nothing
        for a in (fast_len, fast_int, cheap_len, cheap_int):
            a[n_v + j, j] = 0.0
    return Estimates(
        grid=grid,
        speeds=speeds,
        n_vehicles=n_v,
        n_waypoints=n_w,
        fast_len=fast_len,
        fast_int=fast_int,
        cheap_len=cheap_len,
        cheap_int=cheap_int,
        dist_to=dist_to,
        cost_to=cost_to,
        goal_cells=goals,
        warnings=tuple(notes),
        loiter=loiter_factors(instance, grid),
        fast_pred=fast_pred,
        cheap_pred=cheap_pred,
    )


def _map_key(instance: Instance, params: PrecomputeParams) -> tuple:
    """What the grid depends on: equal keys, equal grids."""
    cell, _notes = choose_cell(instance, params)
    return (instance.size, instance.cost, instance.keepouts, cell, params.samples)


def _search(grid: Grid, goals: tuple[np.ndarray, ...], ks: np.ndarray, out: list[np.ndarray]) -> None:
    """Both searches for waypoints `ks`, into `out`: rows of dist_to, fast_pred, the cost
    integral along each fastest path, cost_to, cheap_pred, the length of each cheapest path."""
    free = ~grid.blocked
    grid_search(free, grid.cost, grid.cell, goals, ks, False, (out[0], out[1], out[2]))
    grid_search(free, grid.cost, grid.cell, goals, ks, True, (out[3], out[4], out[5]))


def _node_values(grid: Grid, maps: tuple[Rows, ...], cand: np.ndarray, off: np.ndarray) -> tuple[np.ndarray, ...]:
    """The grid's values at every node, (W, K) each: the fastest path's length and cost
    integral, the cheapest path's length and cost integral."""
    dist_to, fast_int, cost_to, cheap_len = maps
    costflat = grid.cost.ravel()
    cand_cost = np.where(cand >= 0, costflat[np.maximum(cand, 0)], 0.0)

    def at(rows: Rows, cells: np.ndarray) -> np.ndarray:  # rows[w][cells[w]] for every w
        return np.stack([rows[w][cells[w]] for w in range(len(rows))])

    # Fastest grid path: its length from dist_to, its cost integral summed along the search.
    fast_len_v, f_start, f_pick = _pick(dist_to, cand, off)
    fast_int_v = np.where(f_start >= 0, at(fast_int, np.maximum(f_start, 0)), 0.0) + (off * cand_cost)[f_pick]
    # Cheapest grid path: its cost integral from cost_to, its length summed along the search.
    cheap_int_v, c_start, c_pick = _pick(cost_to, cand, off * cand_cost)
    cheap_len_v = np.where(c_start >= 0, at(cheap_len, np.maximum(c_start, 0)), 0.0) + off[c_pick]
    return fast_len_v, fast_int_v, cheap_len_v, cheap_int_v


def fork_split(n_w: int, n_cells: int, parallel: bool) -> int:
    """How many waypoints a forked child should search (0: do everything here).

    The child takes half of the waypoints, rounded down (the parent also does the
    line-of-sight geometry); why a fork and not threads: `parallel.fork`'s module doc.
    """
    if not parallel or n_w < 4 or n_cells * n_w < PARALLEL_MIN_WORK or not can_fork():
        return 0
    return n_w // 2




def _node_candidates(grid: Grid, px: np.ndarray, py: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cells a node's grid value may be read from, and the distance from the node to each.

    The node's own cell when it is free (distance 0, as in the paper); when a keep-out touches
    it, the free 8-neighbours, each with the distance from the node to the neighbour's centre.
    Returns (K, 9) cells (-1 where none) and (K, 9) distances.
    """
    c = grid.cell
    ix = np.clip(np.floor(px / c).astype(np.int64), 0, grid.nx - 1)
    iy = np.clip(np.floor(py / c).astype(np.int64), 0, grid.ny - 1)
    dx = np.array([0, -1, 0, 1, -1, 1, -1, 0, 1])
    dy = np.array([0, -1, -1, -1, 0, 0, 1, 1, 1])
    cx, cy = ix[:, None] + dx[None, :], iy[:, None] + dy[None, :]
    inside = (cx >= 0) & (cx < grid.nx) & (cy >= 0) & (cy < grid.ny)
    cells = np.where(inside, cy * grid.nx + cx, -1)
    free = inside & ~grid.blocked.ravel()[np.maximum(cells, 0)]
    own_free = free[:, 0]
    use = np.where(own_free[:, None], np.arange(9)[None, :] == 0, free)
    use[:, 0] &= own_free
    cells = np.where(use, cells, -1)
    dist = np.hypot((cx + 0.5) * c - px[:, None], (cy + 0.5) * c - py[:, None])
    dist[:, 0] = 0.0
    dist = np.where(own_free[:, None], 0.0, dist)
    return cells, dist


def _pick(maps: np.ndarray, cand: np.ndarray, extra: np.ndarray):
    """Best candidate cell per (waypoint, node): value (W, K), cell (W, K), (K-row, col) picks."""
    vals = np.where(cand[None, :, :] >= 0, maps[:, np.maximum(cand, 0)], np.inf) + extra[None]
    best = np.argmin(vals, axis=2)  # (W, K)
    kk = np.broadcast_to(np.arange(cand.shape[0])[None, :], best.shape)
    value = np.take_along_axis(vals, best[:, :, None], axis=2)[:, :, 0]
    cells = np.where(np.isfinite(value), cand[kk, best], -1)
    return value, cells, (kk, best)
