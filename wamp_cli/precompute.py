"""Pre-computation: the grid, and time/cost estimates between every node and every waypoint.

Paper, "Pre-computation". See docs/design.md for the indexing conventions.

`precompute(instance, params)` builds the 8-connected grid (cell = smallest turn radius, cell
cost = mean true rate over samples x samples points, keep-out-touched cells blocked), runs a
multi-source Dijkstra from every waypoint's goal cells over length and over cost, and reads
off the fastest and cheapest grid paths from every node. The grid overestimates straight
lines by up to 8% (octile metric), so the fastest path is then replaced by geometry: the
straight segment when it is clear of keep-outs, else the Euclidean shortest path around them
(visibility graph), each with its exact cost integral (see `_correct` for every rule).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np

from . import compiled
from .dijkstra import graph_search, grid_search
from .geometry.costfield import Field
from .model import Instance
from .parallel import can_fork, forked, shared_arrays


@dataclass(frozen=True)
class LegEstimate:
    """Estimated time/cost trade-off of one leg for one vehicle (Figure 1b of the paper).

    Times are durations, costs are the contract's cost (integral divided by speed).
    """

    t_min: float  # duration of the fastest path
    c_fast: float  # its cost
    t_cheap: float  # duration of the cheapest path (>= t_min)
    c_cheap: float  # its cost (<= c_fast)

    @functools.cached_property
    def slope(self) -> float:
        """Improvement slope: cost saved per unit of extra time, between fastest and cheapest."""
        span = self.t_cheap - self.t_min
        if not (span > 0.0) or not math.isfinite(span):
            return 0.0
        return max(0.0, (self.c_fast - self.c_cheap) / span)

    def cost_at(self, duration: float, free_rate: float = 0.0) -> float:
        """Estimated cost when the leg is given `duration` (>= t_min)."""
        d = max(duration, self.t_min)
        reduced = min(d, self.t_cheap) - self.t_min
        return self.c_fast - self.slope * reduced + free_rate * max(0.0, d - self.t_cheap)

    @property
    def reachable(self) -> bool:
        return math.isfinite(self.t_min)


@dataclass(frozen=True)
class PrecomputeParams:
    cell_size: float | None = None  # default: the smallest turn radius
    max_cells: int = 160_000
    samples: int = 4  # cost samples per cell along each axis
    parallel: bool = True  # fork a second process for half the Dijkstra searches on big grids

    def __post_init__(self) -> None:
        if self.cell_size is not None and not (self.cell_size > 0 and math.isfinite(self.cell_size)):
            raise ValueError("cell_size must be a positive number.")
        if self.max_cells < 4:
            raise ValueError("max_cells must be at least 4.")
        if self.samples < 1:
            raise ValueError("samples must be positive.")


@dataclass(frozen=True)
class Grid:
    """An 8-connected grid of square cells over [0, nx*cell] x [0, ny*cell] covering the map."""

    cell: float
    nx: int
    ny: int
    cost: np.ndarray  # (ny, nx) mean cost rate of each cell
    blocked: np.ndarray  # (ny, nx) True where a keep-out touches the cell

    @property
    def n_cells(self) -> int:
        return self.nx * self.ny

    def cell_of(self, x: float, y: float) -> int:
        """Flat index (row-major, iy * nx + ix) of the cell holding (x, y), clamped to the grid."""
        ix = min(max(int(x // self.cell), 0), self.nx - 1)
        iy = min(max(int(y // self.cell), 0), self.ny - 1)
        return iy * self.nx + ix

    def center(self, flat: int | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        iy, ix = np.divmod(flat, self.nx)
        return (ix + 0.5) * self.cell, (iy + 0.5) * self.cell


@dataclass(frozen=True)
class Estimates:
    """What the sequencer, timetable and router know before any path is flown."""

    grid: Grid
    speeds: np.ndarray  # (V,)
    n_vehicles: int
    n_waypoints: int
    fast_len: np.ndarray  # (V+W, W) length of the fastest path, node -> waypoint
    fast_int: np.ndarray  # (V+W, W) its cost integral
    cheap_len: np.ndarray  # (V+W, W) length of the cheapest path
    cheap_int: np.ndarray  # (V+W, W) its cost integral
    dist_to: np.ndarray  # (W, n_cells) grid distance from each cell to waypoint j's goal cells
    cost_to: np.ndarray  # (W, n_cells) cheapest grid cost integral from each cell to waypoint j
    goal_cells: tuple[np.ndarray, ...]  # per waypoint, flat cell indices counted as its goal
    warnings: tuple[str, ...] = field(default=())
    # Optional extras filled by `precompute` (None when an Estimates is built by hand): for each
    # waypoint j and cell c, the next cell on the shortest (fast_pred) / cheapest (cheap_pred)
    # grid path from c to j's goal cells; -1 at goal cells and where j is unreachable.
    fast_pred: np.ndarray | None = field(default=None, repr=False)  # (W, n_cells) int32
    cheap_pred: np.ndarray | None = field(default=None, repr=False)  # (W, n_cells) int32

    def leg(self, v: int, n: int, j: int) -> LegEstimate:
        """Estimate for vehicle v flying from node n (see docs/design.md) to waypoint j
        (made once per leg: the timetable LP of every candidate asks for its legs again)."""
        key = (v, n, j)
        got = self._legs.get(key)
        if got is None:
            if len(self._legs) >= _LEG_MEMO:
                self._legs.clear()
            s = float(self.speeds[v])
            got = self._legs[key] = LegEstimate(
                t_min=float(self.fast_len[n, j]) / s,
                c_fast=float(self.fast_int[n, j]) / s,
                t_cheap=float(self.cheap_len[n, j]) / s,
                c_cheap=float(self.cheap_int[n, j]) / s,
            )
        return got

    @functools.cached_property
    def _legs(self) -> dict[tuple[int, int, int], LegEstimate]:
        return {}

    def grid_path(self, j: int, cell: int, cheapest: bool = True) -> np.ndarray:
        """Flat cells of the cheapest (or shortest) grid path from `cell` to waypoint j's goal.

        Follows the Dijkstra predecessors of "Pre-computation"; empty when j is unreachable from
        `cell`, just `[cell]` when `cell` is a goal cell. Needs an Estimates from `precompute`.
        """
        pred = self.cheap_pred if cheapest else self.fast_pred
        if pred is None:
            raise ValueError("this Estimates carries no predecessor maps")
        dist = self.cost_to if cheapest else self.dist_to
        if not math.isfinite(float(dist[j, cell])):
            return np.empty(0, dtype=np.int64)
        out = [int(cell)]
        row = pred[j]
        for _ in range(row.size):
            nxt = int(row[out[-1]])
            if nxt < 0:
                break
            out.append(nxt)
        return np.asarray(out, dtype=np.int64)

    def cheap_len_map(self, j: int) -> np.ndarray:
        """Per-cell length of the cheapest grid path to waypoint j (inf where unreachable)."""
        return _tree_sums(self.grid, self._pred(True)[j], self.cost_to[j], "length")

    def fast_int_map(self, j: int) -> np.ndarray:
        """Per-cell cost integral of the shortest grid path to waypoint j (inf where unreachable)."""
        return _tree_sums(self.grid, self._pred(False)[j], self.dist_to[j], "cost")

    def _pred(self, cheapest: bool) -> np.ndarray:
        pred = self.cheap_pred if cheapest else self.fast_pred
        if pred is None:
            raise ValueError("this Estimates carries no predecessor maps")
        return pred


# =============================================================================================
# The computation (paper, "Pre-computation"; the line-of-sight correction answers the issue
# "the 8-way grid overestimates straight distances by up to 8%").
# =============================================================================================

SQRT2 = math.sqrt(2.0)
# Worst ratio of an 8-way grid path to the straight line it stands for (direction 22.5 deg).
OCTILE_MAX = math.sqrt(4.0 - 2.0 * SQRT2)
_LEG_MEMO = 100_000  # LegEstimates kept by `Estimates.leg` (~350 bytes each)
_PARALLEL_MIN_WORK = 400_000  # cells x waypoints above which half the searches are forked
_MAX_POINTS = 2_000_000  # points evaluated at once by the vectorised integrals and cell costs


def precompute(instance: Instance, params: PrecomputeParams = PrecomputeParams()) -> Estimates:
    """Grid, Dijkstra maps and node-to-waypoint estimates (paper, "Pre-computation").

    1. An 8-connected grid with square cells (the smallest turn radius, or `params.cell_size`),
       coarsened with a warning when it would exceed `params.max_cells`. Each cell's cost is the
       mean of the true cost rate at `samples x samples` points; cells touched by a keep-out are
       blocked.
    2. Two multi-source Dijkstra searches per waypoint from its goal cells (one over length, one
       over the cost integral; `dijkstra.grid_search`, compiled), each summing the other weight
       along its tree too; on big grids a forked child does about half the waypoints
       (`params.parallel`).
    3. For every node n and waypoint j: the grid's fastest path (length, and its cost integral)
       and cheapest path (cost integral, and its length), taken at the node's cell.
    4. The line-of-sight correction (see `_correct`): the grid's octile paths are replaced by
       straight lines where the line is clear of keep-outs, and by the Euclidean shortest path
       around the keep-outs (a visibility graph) elsewhere, so that `fast_len` is close to what
       can be flown; the cheapest path is deflated by the same pair's grid overestimate; finally
       `cheap_len >= fast_len` and `cheap_int <= fast_int` are enforced.
    """
    grid, notes = build_grid(instance, params)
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

    k = px.size
    # dist_to, fast_pred, cost_to, cheap_pred, then (W, K) grid values of the node pairs: one
    # block of memory that a forked child writes its rows of directly (shared, no copies).
    specs = [((n_w, n), np.float64), ((n_w, n), np.int32)] * 2 + [((n_w, k), np.float64)] * 4
    compiled.load()  # before the fork: the child inherits the compiled kernels
    split = _fork_split(n_w, n, params.parallel)
    parts = shared_arrays(specs) if split else [np.empty(shape, dtype) for shape, dtype in specs]

    def block(rows: slice) -> None:
        _block(grid, goals, np.arange(n_w)[rows], cand, off, [a[rows] for a in parts])

    if split:
        ok, geo = forked(lambda: block(slice(0, split)), lambda: (block(slice(split, n_w)), _geometry(instance, px, py))[1])
        if not ok:  # pragma: no cover - the child died; do its share here
            block(slice(0, split))
    else:
        block(slice(0, n_w))
        geo = _geometry(instance, px, py)
    dist_to, fast_pred, cost_to, cheap_pred = parts[:4]
    grid_vals = tuple(np.ascontiguousarray(x.T) for x in parts[4:])  # (K, W) each

    fast_len, fast_int, cheap_len, cheap_int = _correct(grid, *geo, *grid_vals)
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
        fast_pred=fast_pred,
        cheap_pred=cheap_pred,
    )


# ----------------------------------------------------------------------------- the grid


def _n_cells(size: tuple[float, float], cell: float) -> tuple[int, int]:
    nx = max(1, math.ceil(size[0] / cell - 1e-9))
    ny = max(1, math.ceil(size[1] / cell - 1e-9))
    return nx, ny


def choose_cell(instance: Instance, params: PrecomputeParams) -> tuple[float, list[str]]:
    """The cell size: the smallest turn radius (or `params.cell_size`), coarsened to fit."""
    cell = params.cell_size or min(v.turn_radius for v in instance.vehicles)
    size = (float(instance.size[0]), float(instance.size[1]))
    nx, ny = _n_cells(size, cell)
    if nx * ny <= params.max_cells:
        return float(cell), []
    # Smallest square cell that fits (cell count is non-increasing in the cell size).
    lo, hi = float(cell), max(size) * (1.0 + 1e-9)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        mx, my = _n_cells(size, mid)
        if mx * my <= params.max_cells:
            hi = mid
        else:
            lo = mid
        if hi - lo <= 1e-12 * hi:
            break
    # Four significant digits, so that the warning states the exact size used: the nearest
    # such number when it fits, else the next one up (a larger cell never adds cells).
    e = 10.0 ** (math.floor(math.log10(hi)) - 3)
    new = hi
    for cand in (round(hi / e) * e, math.ceil(hi / e) * e):
        cand = float(f"{cand:.4g}")
        mx, my = _n_cells(size, cand)
        if cand >= cell and mx * my <= params.max_cells:
            new = cand
            break
    return new, [f"grid coarsened: cell {cell:g} -> {new:g} to stay under {params.max_cells} cells"]


def check_cell_size(instance: Instance, cell_size: float | None) -> None:
    """A cell may be at most as large as the map (one cell covers it all)."""
    side = max(float(instance.size[0]), float(instance.size[1]))
    if cell_size is not None and cell_size > side:
        raise ValueError(f"cell_size: {cell_size!r} is larger than the map ({instance.size[0]:g} x {instance.size[1]:g})")


def build_grid(instance: Instance, params: PrecomputeParams = PrecomputeParams()) -> tuple[Grid, list[str]]:
    """The 8-connected grid of "Pre-computation" with cell costs and blocked cells."""
    check_cell_size(instance, params.cell_size)
    cell, notes = choose_cell(instance, params)
    nx, ny = _n_cells((float(instance.size[0]), float(instance.size[1])), cell)
    field_ = Field(instance.cost)
    cost = cell_costs(field_, cell, nx, ny, params.samples)
    blocked = blocked_cells(instance.keepouts, cell, nx, ny)
    return Grid(cell=cell, nx=nx, ny=ny, cost=cost, blocked=blocked), notes


def cell_costs(field_: Field, cell: float, nx: int, ny: int, samples: int) -> np.ndarray:
    """(ny, nx) mean cost rate over samples x samples uniformly spread points per cell
    (`Field.rate_on_grid`, in blocks of rows of at most _MAX_POINTS points)."""
    if field_.uniform:
        return np.full((ny, nx), field_.base)
    off = (np.arange(samples) + 0.5) / samples * cell
    xs = (np.arange(nx)[:, None] * cell + off[None, :]).ravel()  # (nx * s,)
    out = np.empty((ny, nx))
    rows = max(1, _MAX_POINTS // (nx * samples * samples))
    for r0 in range(0, ny, rows):
        r1 = min(ny, r0 + rows)
        ys = (np.arange(r0, r1)[:, None] * cell + off[None, :]).ravel()
        vals = field_.rate_on_grid(xs, ys)  # (rows * s, nx * s)
        out[r0:r1] = vals.reshape(r1 - r0, samples, nx, samples).mean(axis=(1, 3))
    return out


def blocked_cells(keepouts, cell: float, nx: int, ny: int) -> np.ndarray:
    """(ny, nx) True where a keep-out triangle touches the (closed) cell square.

    Exact separating-axis test, vectorised over the cells of each triangle's bounding box: the
    candidate axes are x, y and the three edge normals; the sets overlap (touching counts) when
    no axis separates them strictly.
    """
    blocked = np.zeros((ny, nx), dtype=bool)
    half = 0.5 * cell
    for tri in keepouts:
        p = np.asarray(tri, dtype=float)
        ix0 = max(0, math.ceil(p[:, 0].min() / cell) - 1)
        ix1 = min(nx - 1, math.floor(p[:, 0].max() / cell))
        iy0 = max(0, math.ceil(p[:, 1].min() / cell) - 1)
        iy1 = min(ny - 1, math.floor(p[:, 1].max() / cell))
        if ix0 > ix1 or iy0 > iy1:
            continue
        cx = (np.arange(ix0, ix1 + 1) + 0.5)[None, :] * cell
        cy = (np.arange(iy0, iy1 + 1) + 0.5)[:, None] * cell
        # x and y axes (the bounding box above already holds up to rounding; recheck exactly).
        hit = (cx - half <= p[:, 0].max()) & (cx + half >= p[:, 0].min())
        hit = hit & (cy - half <= p[:, 1].max()) & (cy + half >= p[:, 1].min())
        for i in range(3):
            d = p[(i + 1) % 3] - p[i]
            nrm = np.array([-d[1], d[0]])
            proj = p @ nrm
            eps = 1e-12 * float(np.abs(nrm).sum()) * max(1.0, float(np.abs(p).max()))
            c = nrm[0] * cx + nrm[1] * cy
            r = (abs(nrm[0]) + abs(nrm[1])) * half
            hit = hit & (c - r <= proj.max() + eps) & (c + r >= proj.min() - eps)
        blocked[iy0 : iy1 + 1, ix0 : ix1 + 1] |= hit
    return blocked


def goal_cells(instance: Instance, grid: Grid) -> list[np.ndarray]:
    """Goal cells of each waypoint (paper, "Finding a Path").

    Free cells whose centres lie inside the waypoint's circle; if there are none, the cell
    holding its centre; if that one is blocked, its free 8-neighbours (so a waypoint beside a
    keep-out stays reachable); if those are blocked too, the centre's cell (unreachable).
    """
    out = []
    c = grid.cell
    for w in instance.waypoints:
        x, y, r = float(w.center[0]), float(w.center[1]), float(w.radius)
        ix0 = max(0, math.floor((x - r) / c - 0.5))
        ix1 = min(grid.nx - 1, math.ceil((x + r) / c - 0.5))
        iy0 = max(0, math.floor((y - r) / c - 0.5))
        iy1 = min(grid.ny - 1, math.ceil((y + r) / c - 0.5))
        cells = np.empty(0, dtype=np.int64)
        if ix0 <= ix1 and iy0 <= iy1:
            ix = np.arange(ix0, ix1 + 1)[None, :]
            iy = np.arange(iy0, iy1 + 1)[:, None]
            inside = ((ix + 0.5) * c - x) ** 2 + ((iy + 0.5) * c - y) ** 2 <= r * r * (1 + 1e-12)
            inside &= ~grid.blocked[iy0 : iy1 + 1, ix0 : ix1 + 1]
            yy, xx = np.nonzero(inside)
            cells = ((yy + iy0) * grid.nx + (xx + ix0)).astype(np.int64)
        if cells.size == 0:
            home = grid.cell_of(x, y)
            cells = np.array([home], dtype=np.int64)
            if grid.blocked.ravel()[home]:
                hy, hx = divmod(home, grid.nx)
                ring = [
                    (hy + dy) * grid.nx + hx + dx
                    for dy in (-1, 0, 1)
                    for dx in (-1, 0, 1)
                    if (dx or dy) and 0 <= hx + dx < grid.nx and 0 <= hy + dy < grid.ny
                    and not grid.blocked[hy + dy, hx + dx]
                ]  # fmt: skip
                if ring:
                    cells = np.array(ring, dtype=np.int64)
        out.append(np.sort(cells))
    return out


def _block(
    grid: Grid,
    goals: tuple[np.ndarray, ...],
    ks: np.ndarray,
    cand: np.ndarray,
    off: np.ndarray,
    out: list[np.ndarray],
) -> None:
    """Both searches for waypoints `ks` and the grid's values at every node, into `out`.

    `out` holds rows ks of dist_to, fast_pred, cost_to, cheap_pred and, as (len(ks), K)
    arrays, the fastest path's length and cost integral and the cheapest path's length and
    cost integral.
    """
    free = ~grid.blocked
    fast_int = np.empty_like(out[0])  # the cost integral along each fastest path
    cheap_len = np.empty_like(out[2])  # the length of each cheapest path
    grid_search(free, grid.cost, grid.cell, goals, ks, False, (out[0], out[1], fast_int))
    grid_search(free, grid.cost, grid.cell, goals, ks, True, (out[2], out[3], cheap_len))
    costflat = grid.cost.ravel()
    cand_cost = np.where(cand >= 0, costflat[np.maximum(cand, 0)], 0.0)
    rows = np.arange(ks.size)[:, None]
    # Fastest grid path: its length from dist_to, its cost integral summed along the search.
    out[4][...], f_start, f_pick = _pick(out[0], cand, off)
    out[5][...] = np.where(f_start >= 0, fast_int[rows, np.maximum(f_start, 0)], 0.0) + (off * cand_cost)[f_pick]
    # Cheapest grid path: its cost integral from cost_to, its length summed along the search.
    out[7][...], c_start, c_pick = _pick(out[2], cand, off * cand_cost)
    out[6][...] = np.where(c_start >= 0, cheap_len[rows, np.maximum(c_start, 0)], 0.0) + off[c_pick]


def _fork_split(n_w: int, n_cells: int, parallel: bool) -> int:
    """How many waypoints a forked child should search (0: do everything here).

    The child takes half of the waypoints, rounded down (the parent also does the
    line-of-sight geometry); why a fork and not threads: `parallel`'s module doc.
    """
    if not parallel or n_w < 4 or n_cells * n_w < _PARALLEL_MIN_WORK or not can_fork():
        return 0
    return n_w // 2


# ----------------------------------------------------------------------------- node values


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


def _tree_sums(grid: Grid, pred: np.ndarray, dist: np.ndarray, kind: str) -> np.ndarray:
    """Per-cell sums along one waypoint's predecessor tree, by pointer doubling."""
    n, nx = grid.n_cells, grid.nx
    cells = np.arange(n, dtype=np.int64)
    ptr = np.where(pred >= 0, pred, cells).astype(np.int64)
    diag = (cells % nx != ptr % nx) & (cells // nx != ptr // nx)
    acc = np.where(diag, SQRT2 * grid.cell, grid.cell)
    if kind == "cost":
        c = grid.cost.ravel()
        acc = acc * 0.5 * (c + c[ptr])
    acc = np.where(pred >= 0, acc, 0.0)
    for _ in range(64):
        nxt = ptr[ptr]
        if np.array_equal(nxt, ptr):
            break
        acc = acc + acc[ptr]
        ptr = nxt
    return np.where(np.isfinite(dist), acc, np.inf)


# ----------------------------------------------------------------------------- line of sight


def _halfplanes(keepouts, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Inward unit normals (T, 3, 2) and offsets (T, 3): inside <=> n . p > c for all three.

    `tol` moves every edge inward (tol > 0, as geometry.keepout) or outward (tol < 0).
    """
    p = np.asarray(keepouts, dtype=float).reshape(-1, 3, 2)
    a, b = p, np.roll(p, -1, axis=1)
    d = b - a
    area2 = (p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1]) - (p[:, 2, 0] - p[:, 0, 0]) * (
        p[:, 1, 1] - p[:, 0, 1]
    )
    sign = np.where(area2 > 0, 1.0, -1.0)[:, None, None]
    nrm = sign * np.stack([-d[..., 1], d[..., 0]], axis=-1) / np.hypot(d[..., 0], d[..., 1])[..., None]
    c = (nrm * a).sum(-1) + tol
    return nrm, c


def _segments_hit(x0, y0, x1, y1, nrm: np.ndarray, off: np.ndarray) -> np.ndarray:
    """Vectorised Cyrus-Beck: does each segment meet the interior of any (moved) triangle?"""
    x0, y0, x1, y1 = (np.asarray(v, dtype=float).ravel() for v in (x0, y0, x1, y1))
    s = x0.size
    hit = np.zeros(s, dtype=bool)
    if s == 0 or nrm.shape[0] == 0:
        return hit
    dx, dy = x1 - x0, y1 - y0
    bx0, bx1 = np.minimum(x0, x1), np.maximum(x0, x1)
    by0, by1 = np.minimum(y0, y1), np.maximum(y0, y1)
    with np.errstate(divide="ignore", invalid="ignore"):
        for t in range(nrm.shape[0]):
            # Vertices of the moved triangle bound it; skip segments whose boxes miss it.
            verts = _moved_vertices(nrm[t], off[t])
            m = ~((bx1 < verts[:, 0].min()) | (bx0 > verts[:, 0].max())
                  | (by1 < verts[:, 1].min()) | (by0 > verts[:, 1].max()))  # fmt: skip
            m &= ~hit
            if not m.any():
                continue
            sel = np.flatnonzero(m)
            n_ = nrm[t]  # (3, 2)
            num = off[t][None, :] - (x0[sel, None] * n_[None, :, 0] + y0[sel, None] * n_[None, :, 1])
            den = dx[sel, None] * n_[None, :, 0] + dy[sel, None] * n_[None, :, 1]
            ratio = num / den
            lo = np.max(np.where(den > 0, ratio, -np.inf), axis=1, initial=0.0)
            hi = np.min(np.where(den < 0, ratio, np.inf), axis=1, initial=1.0)
            parallel_out = np.any((den == 0) & (num >= 0), axis=1)
            hit[sel] = (lo < hi) & ~parallel_out
    return hit


def _moved_vertices(nrm: np.ndarray, off: np.ndarray) -> np.ndarray:
    out = np.empty((3, 2))
    for i in range(3):
        a1, b1 = nrm[i]
        a2, b2 = nrm[(i + 1) % 3]
        c1, c2 = off[i], off[(i + 1) % 3]
        det = a1 * b2 - a2 * b1
        out[i] = ((c1 * b2 - c2 * b1) / det, (a1 * c2 - a2 * c1) / det)
    return out


def line_integrals(field_: Field, x0, y0, x1, y1) -> np.ndarray:
    """Cost integrals along many straight segments at once.

    The field's exact closed form (`Field.line_integrals`): bounded work per segment whatever
    the sigmas. Gauss-Legendre on sigma-long pieces, used before, needed length / sigma pieces,
    so a valid sigma of 1e-6 ran out of memory; on the large instance the closed form is also
    six times faster (0.11 s against 0.63 s for every start/waypoint pair) and agrees to 2e-6.
    """
    return field_.line_integrals(x0, y0, x1, y1)


def _visibility(instance: Instance, px: np.ndarray, py: np.ndarray, eps: float):
    """Euclidean shortest paths around the keep-outs (visibility graph).

    Vertices: the nodes and every keep-out corner pushed out along its bisector so that it is
    2*eps from both of its edges (dropped when outside the map). Two vertices see each other
    when the segment between them misses every triangle grown by eps; growing catches a path
    along the shared edge of two triangles that compose one region. Returns distances
    (W, M) from each waypoint centre, predecessors (W, M) and the vertex coordinates.
    """
    tris = np.asarray(instance.keepouts, dtype=float).reshape(-1, 3, 2)
    corners = []
    for tri in tris:
        for i in range(3):
            a, b, c = tri[i], tri[(i + 1) % 3], tri[(i + 2) % 3]
            u = (b - a) / np.hypot(*(b - a)) + (c - a) / np.hypot(*(c - a))
            nu = np.hypot(*u)
            if nu < 1e-12:
                continue
            u = -u / nu  # outward bisector
            e1 = (b - a) / np.hypot(*(b - a))
            sin_half = abs(float(e1[0] * u[1] - e1[1] * u[0]))
            if sin_half < 1e-9:
                continue
            q = a + u * (2.0 * eps / sin_half)
            if 0.0 <= q[0] <= instance.size[0] and 0.0 <= q[1] <= instance.size[1]:
                corners.append(q)
    cx = np.array([q[0] for q in corners])
    cy = np.array([q[1] for q in corners])
    vx, vy = np.concatenate([px, cx]), np.concatenate([py, cy])
    m = vx.size
    nrm, off = _halfplanes(instance.keepouts, -eps)
    ii, jj = np.triu_indices(m, k=1)
    hit = _segments_hit(vx[ii], vy[ii], vx[jj], vy[jj], nrm, off)
    d = np.hypot(vx[ii] - vx[jj], vy[ii] - vy[jj])
    ok = ~hit & (d > 0)
    g = np.full((m, m), np.inf)
    g[ii[ok], jj[ok]] = d[ok]
    g[jj[ok], ii[ok]] = d[ok]
    n_v = len(instance.vehicles)
    dist, pred = graph_search(g, np.arange(n_v, n_v + len(instance.waypoints)))
    return dist, pred, vx, vy


def _geometry(instance: Instance, px: np.ndarray, py: np.ndarray) -> tuple[np.ndarray, ...]:
    """Geometric fastest path from every node to every waypoint, ignoring the grid.

    Where the straight segment from the node towards the centre, up to the circle, misses
    every keep-out: that segment; elsewhere the Euclidean shortest path around the keep-outs
    (`_visibility`), shortened by the radius. Returns (K, W) lengths and exact cost integrals
    (nan where there is no such path) and the (K, W) euclid / octile ratio of the straight move.
    """
    n_v, n_w = len(instance.vehicles), len(instance.waypoints)
    k = px.size
    field_ = Field(instance.cost)
    wx, wy = px[n_v:], py[n_v:]
    rad = np.array([w.radius for w in instance.waypoints], dtype=float)

    ex = wx[None, :] - px[:, None]  # (K, W)
    ey = wy[None, :] - py[:, None]
    euclid = np.hypot(ex, ey)
    geo_len = np.maximum(0.0, euclid - rad[None, :])
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = np.where(euclid > 0, geo_len / euclid, 0.0)
    tx, ty = px[:, None] + ex * frac, py[:, None] + ey * frac  # where the circle is met
    pxk = np.broadcast_to(px[:, None], (k, n_w))
    pyk = np.broadcast_to(py[:, None], (k, n_w))
    eps = 1e-7 * max(instance.size)
    if instance.keepouts:
        nrm, off = _halfplanes(instance.keepouts, -eps)
        clear = ~_segments_hit(pxk, pyk, tx, ty, nrm, off).reshape(k, n_w)
    else:
        clear = np.ones((k, n_w), dtype=bool)
    clear |= geo_len <= 0.0
    geo_int = np.full((k, n_w), np.nan)
    sel = clear
    geo_int[sel] = line_integrals(field_, pxk[sel], pyk[sel], tx[sel], ty[sel])
    geo_len = np.where(clear, geo_len, np.nan)

    todo = np.argwhere(~clear)
    if todo.size:
        dist, pred, vx, vy = _visibility(instance, px, py, eps)
        segs: list[tuple[float, float, float, float, int]] = []
        for pair, (kn, j) in enumerate(todo):
            total = dist[j, kn]
            if not np.isfinite(total):
                continue
            left = max(0.0, float(total) - rad[j])
            geo_len[kn, j] = left
            cur = int(kn)
            while left > 0.0 and cur != n_v + j:
                nxt = int(pred[j, cur])
                seg_len = math.hypot(vx[nxt] - vx[cur], vy[nxt] - vy[cur])
                use = min(seg_len, left) / seg_len
                segs.append((vx[cur], vy[cur], vx[cur] + (vx[nxt] - vx[cur]) * use,
                             vy[cur] + (vy[nxt] - vy[cur]) * use, pair))  # fmt: skip
                left -= seg_len
                cur = nxt
            geo_int[kn, j] = 0.0
        if segs:
            a = np.array(segs)
            vals = line_integrals(field_, a[:, 0], a[:, 1], a[:, 2], a[:, 3])
            per_pair = np.bincount(a[:, 4].astype(np.int64), weights=vals, minlength=len(todo))
            geo_int[todo[:, 0], todo[:, 1]] += per_pair

    with np.errstate(divide="ignore", invalid="ignore"):
        octile = np.maximum(np.abs(ex), np.abs(ey)) + (SQRT2 - 1.0) * np.minimum(np.abs(ex), np.abs(ey))
        ratio = np.where(octile > 0, euclid / octile, 1.0)
    return geo_len, geo_int, ratio


def _correct(
    grid: Grid,
    geo_len: np.ndarray,
    geo_int: np.ndarray,
    ratio: np.ndarray,
    g_flen: np.ndarray,
    g_fint: np.ndarray,
    g_clen: np.ndarray,
    g_cint: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Line-of-sight correction of the grid estimates (arrays (K, W), K = V + W nodes).

    - Where the straight segment from the node to the waypoint's centre, shortened by the
      radius, misses every keep-out: fast_len = max(0, euclid - radius) and fast_int = the
      exact line integral along that segment.
    - Elsewhere: the Euclidean shortest path around the keep-outs (visibility graph, see
      `_visibility`), shortened by the radius, with the exact integral along its polyline.
    - Gaps the grid does not let through: the router flies the grid, so where the grid's best
      (its length divided by the worst octile factor 1.0824, less two cells for the endpoints)
      exceeds the geometric length by more than 25% plus four cells, that grid bound is used
      instead, with the grid fastest path's integral scaled alike. Smaller differences are the
      grid's margins around keep-outs (it blocks every touched cell), which are not flown.
    - No geometric path (a node inside a grown keep-out): the grid path scaled by the
      euclid / octile ratio of the straight move.
    - The cheapest path keeps the grid's cost/length shape but is divided by the same pair's
      grid overestimate kappa = grid_fast_len / fast_len, clipped to [1/1.0824, 1.0824].
    - Consistency: where the corrected fast path is at least as cheap as the cheapest, the
      cheapest becomes the fast path; where the cheapest is cheaper but no slower (within
      0.1%), the fast path takes its cost and both become one point (slope 0).
    Pairs the grid cannot reach at all stay inf.
    """
    reach = np.isfinite(g_flen) & np.isfinite(g_cint)
    # What the grid lets through at best: its length deflated by the worst octile factor,
    # less two cells for the endpoints.
    floor = np.maximum(0.0, g_flen - 2.0 * grid.cell) / OCTILE_MAX
    have_geo = np.isfinite(geo_len)
    # A gap the grid does not let through: the grid's best is far (25% + 4 cells) longer than
    # the geometric path. Smaller differences are the grid's margins around keep-outs (it
    # blocks every touched cell), which a smoothed route does not need, so geometry stands.
    gap = have_geo & (floor > 1.25 * geo_len + 4.0 * grid.cell)
    use_geo = have_geo & ~gap
    with np.errstate(divide="ignore", invalid="ignore"):
        # Without a geometric path: the grid path scaled by euclid/octile of the straight move.
        scaled = np.where(have_geo, floor, g_flen * ratio)
        fast_len = np.where(use_geo, geo_len, scaled)
        grid_scale = np.where(g_flen > 0, fast_len / g_flen, 0.0)
        fast_int = np.where(use_geo, geo_int, g_fint * grid_scale)
        kappa = np.clip(np.where(fast_len > 0, g_flen / fast_len, 1.0), 1.0 / OCTILE_MAX, OCTILE_MAX)
    cheap_len = g_clen / kappa
    cheap_int = g_cint / kappa

    fast_is_cheaper = ~(cheap_int < fast_int)
    cheap_len = np.where(fast_is_cheaper, fast_len, cheap_len)
    cheap_int = np.where(fast_is_cheaper, fast_int, cheap_int)
    # A cheaper path that is no slower (within 0.1%) is the fast path: one point, no slope
    # (a near-zero span would make an absurd improvement slope).
    same_time = cheap_len <= fast_len * (1.0 + 1e-3) + 1e-6 * grid.cell
    fast_int = np.where(same_time, np.minimum(fast_int, cheap_int), fast_int)
    cheap_len = np.where(same_time, fast_len, cheap_len)
    cheap_int = np.where(same_time, fast_int, cheap_int)
    out = []
    for a in (fast_len, fast_int, cheap_len, cheap_int):
        out.append(np.where(reach, a, np.inf).astype(float))
    return out[0], out[1], out[2], out[3]
