"""Test support for the router: estimates (the real `precompute` when it exists, else a small
stand-in with the same fields and grid rules), instance builders and a plan check."""

from __future__ import annotations

import math

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from wamp_cli import precompute as pre
from wamp_cli.assemble import FlownVehicle, assemble_plan
from wamp_cli.geometry.costfield import Field
from wamp_cli.model import Instance
from wamp_cli.stages import Estimates, Grid
from wamp_cli.validate import validate_plan

SQRT2 = math.sqrt(2.0)


def _tri_box_overlap(tri, x0, y0, x1, y1) -> bool:
    """Separating-axis test of a triangle against the closed box [x0,x1] x [y0,y1]."""
    p = np.asarray(tri, dtype=float)
    if p[:, 0].max() < x0 or p[:, 0].min() > x1 or p[:, 1].max() < y0 or p[:, 1].min() > y1:
        return False
    box = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])
    for i in range(3):
        d = p[(i + 1) % 3] - p[i]
        n = np.array([-d[1], d[0]])
        a = p @ n
        b = box @ n
        if a.max() < b.min() or b.max() < a.min():
            return False
    return True


def grid_edges(nx: int, ny: int, blocked: np.ndarray, rate: np.ndarray, cell: float,
               goal: set[int] | None = None) -> np.ndarray:
    """Directed edges rows (a, b, length, cost) of the 8-connected grid, no corner cutting;
    blocked cells are neither entered nor left, except goal cells."""
    bl = blocked.reshape(ny, nx)
    passable = ~bl
    if goal:
        flat = passable.ravel().copy()
        flat[list(goal)] = True
        passable = flat.reshape(ny, nx)
    rr = rate.reshape(ny, nx)
    iy, ix = np.mgrid[0:ny, 0:nx]
    rows = []
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            if not (dx or dy):
                continue
            jx, jy = ix + dx, iy + dy
            ok = (jx >= 0) & (jx < nx) & (jy >= 0) & (jy < ny)
            jxc, jyc = np.clip(jx, 0, nx - 1), np.clip(jy, 0, ny - 1)
            ok &= passable & passable[jyc, jxc]
            if dx and dy:
                ok &= ~bl[iy, jxc] & ~bl[jyc, ix]
            a = (iy * nx + ix)[ok]
            b = (jyc * nx + jxc)[ok]
            ln = cell * (SQRT2 if dx and dy else 1.0)
            cost = ln * 0.5 * (rr[iy, ix][ok] + rr[jyc, jxc][ok])
            rows.append(np.stack([a, b, np.full(a.shape, ln), cost], axis=1))
    return np.concatenate(rows)


def mini_grid(inst: Instance, cell: float | None = None, samples: int = 4) -> Grid:
    cell = cell or min(v.turn_radius for v in inst.vehicles)
    nx = max(1, math.ceil(inst.size[0] / cell))
    ny = max(1, math.ceil(inst.size[1] / cell))
    field = Field(inst.cost)
    off = (np.arange(samples) + 0.5) / samples
    xs = (np.arange(nx)[:, None] + off[None, :]).ravel() * cell
    ys = (np.arange(ny)[:, None] + off[None, :]).ravel() * cell
    X, Y = np.meshgrid(xs, ys)
    rate = field.rate(X, Y).reshape(ny, samples, nx, samples).mean(axis=(1, 3))
    blocked = np.zeros((ny, nx), dtype=bool)
    for tri in inst.keepouts:
        p = np.asarray(tri)
        ix0, ix1 = int(p[:, 0].min() // cell), int(p[:, 0].max() // cell)
        iy0, iy1 = int(p[:, 1].min() // cell), int(p[:, 1].max() // cell)
        for iy in range(max(iy0, 0), min(iy1, ny - 1) + 1):
            for ix in range(max(ix0, 0), min(ix1, nx - 1) + 1):
                if _tri_box_overlap(tri, ix * cell, iy * cell, (ix + 1) * cell, (iy + 1) * cell):
                    blocked[iy, ix] = True
    return Grid(cell=cell, nx=nx, ny=ny, cost=rate, blocked=blocked)


def mini_estimates(inst: Instance, cell: float | None = None) -> Estimates:
    """Estimates with the documented fields: Dijkstra from each waypoint's goal cells."""
    grid = mini_grid(inst, cell)
    nx, ny, n = grid.nx, grid.ny, grid.nx * grid.ny
    W = len(inst.waypoints)
    dist_to = np.full((W, n), np.inf)
    cost_to = np.full((W, n), np.inf)
    goals = []
    for j, w in enumerate(inst.waypoints):
        cxs, cys = grid.center(np.arange(n))
        inside = np.flatnonzero(np.hypot(cxs - w.center[0], cys - w.center[1]) <= w.radius)
        g = inside if inside.size else np.array([grid.cell_of(*w.center)])
        goals.append(g.astype(np.int64))
        e = grid_edges(nx, ny, grid.blocked, grid.cost, grid.cell, set(g.tolist()))
        # Reverse search from the goals: edges b -> a with the same weight (symmetric).
        for col, out in ((2, dist_to), (3, cost_to)):
            m = coo_matrix((e[:, col], (e[:, 1].astype(int), e[:, 0].astype(int))), shape=(n, n))
            out[j] = dijkstra(m.tocsr(), directed=True, indices=g, min_only=True)
    V = len(inst.vehicles)
    nodes = [grid.cell_of(*v.start) for v in inst.vehicles] + [
        grid.cell_of(*w.center) for w in inst.waypoints
    ]
    fast = np.array([[dist_to[j][c] for j in range(W)] for c in nodes]).reshape(V + W, W)
    cheap = np.array([[cost_to[j][c] for j in range(W)] for c in nodes]).reshape(V + W, W)
    return Estimates(
        grid=grid, speeds=np.array([v.speed for v in inst.vehicles], dtype=float),
        n_vehicles=V, n_waypoints=W, fast_len=fast, fast_int=fast, cheap_len=fast,
        cheap_int=cheap, dist_to=dist_to, cost_to=cost_to, goal_cells=tuple(goals),
    )


def estimates_for(inst: Instance) -> Estimates:
    """The real pre-computation when it exists, else the stand-in."""
    real = getattr(pre, "precompute", None)
    if real is not None:
        return real(inst)
    return mini_estimates(inst)


def plan_for(inst: Instance, flights: dict[int, tuple]) -> object:
    """A plan in which vehicle v flies flights[v] = (route, times, VehicleRoute); every other
    waypoint is unassigned."""
    from wamp_cli.model import Unassigned

    flown = []
    done: set[int] = set()
    for v in range(len(inst.vehicles)):
        if v in flights:
            route, times, vr = flights[v]
            visits = tuple((inst.waypoints[j].id, float(t)) for j, t in zip(route, times, strict=True))
            flown.append(FlownVehicle(tuple(vr.segs), visits))
            done |= set(int(j) for j in route)
        else:
            flown.append(FlownVehicle())
    un = [Unassigned(waypoint=w.id) for j, w in enumerate(inst.waypoints) if j not in done]
    return assemble_plan(inst, flown, un)


def violations(plan) -> list[str]:
    return [str(v) for v in validate_plan(plan)]


def planted_schedule(plan, inst: Instance, v: int) -> tuple[list[int], list[float]]:
    """Route order and visit times of vehicle v in a planted plan."""
    widx = inst.waypoint_index()
    vp = plan.vehicles[v]
    return [widx[x.waypoint] for x in vp.visits], [float(x.time) for x in vp.visits]
