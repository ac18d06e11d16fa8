"""The grid of the pre-computation (paper, "Pre-computation"): its cell size, each cell's mean
cost rate, the cells a keep-out touches, and each waypoint's goal cells."""

from __future__ import annotations

import math

import numpy as np

from ..geometry.costfield import Field
from ..model import Instance
from ..params import check_cell_size
from ..stages import Grid
from .params import PrecomputeParams

MAX_POINTS = 2_000_000  # points at which the field is evaluated at once for the cell costs


def grid_shape(size: tuple[float, float], cell: float) -> tuple[int, int]:
    nx = max(1, math.ceil(size[0] / cell - 1e-9))
    ny = max(1, math.ceil(size[1] / cell - 1e-9))
    return nx, ny


def choose_cell(instance: Instance, params: PrecomputeParams) -> tuple[float, list[str]]:
    """The cell size: the smallest turn radius (or `params.cell_size`), coarsened to fit."""
    cell = params.cell_size or min(v.turn_radius for v in instance.vehicles)
    size = (float(instance.size[0]), float(instance.size[1]))
    nx, ny = grid_shape(size, cell)
    if nx * ny <= params.max_cells:
        return float(cell), []
    # Smallest square cell that fits (cell count is non-increasing in the cell size).
    lo, hi = float(cell), max(size) * (1.0 + 1e-9)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        mx, my = grid_shape(size, mid)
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
        mx, my = grid_shape(size, cand)
        if cand >= cell and mx * my <= params.max_cells:
            new = cand
            break
    return new, [f"grid coarsened: cell {cell:g} -> {new:g} to stay under {params.max_cells} cells"]


def build_grid(instance: Instance, params: PrecomputeParams = PrecomputeParams()) -> tuple[Grid, list[str]]:
    """The 8-connected grid of "Pre-computation" with cell costs and blocked cells."""
    check_cell_size(instance, params.cell_size)
    cell, notes = choose_cell(instance, params)
    nx, ny = grid_shape((float(instance.size[0]), float(instance.size[1])), cell)
    field_ = Field(instance.cost)
    cost = cell_costs(field_, cell, nx, ny, params.samples)
    blocked = blocked_cells(instance.keepouts, cell, nx, ny)
    return Grid(cell=cell, nx=nx, ny=ny, cost=cost, blocked=blocked), notes


def cell_costs(field_: Field, cell: float, nx: int, ny: int, samples: int) -> np.ndarray:
    """(ny, nx) mean cost rate over samples x samples uniformly spread points per cell
    (`Field.rate_on_grid`, in blocks of rows of at most MAX_POINTS points)."""
    if field_.uniform:
        return np.full((ny, nx), field_.base)
    off = (np.arange(samples) + 0.5) / samples * cell
    xs = (np.arange(nx)[:, None] * cell + off[None, :]).ravel()  # (nx * s,)
    out = np.empty((ny, nx))
    rows = max(1, MAX_POINTS // (nx * samples * samples))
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
