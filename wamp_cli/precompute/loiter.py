"""What waiting costs near each node: the cheapest cost rate a loop there can fly at.

A leg given more time than its cheapest path takes is lengthened by loops and bumps placed on
its path (router/extension.py), where the cost rate is; so waiting on a leg costs about the
cheapest rate near its ends, not the field's base rate (the lowest anywhere). Per node (a
vehicle's start, or a waypoint's centre), `loiter_factors` takes the lowest mean cell rate of
the cells within the waypoint's radius plus two of the smallest turn radii (room for a loop
tangent to a path through the circle), keep-outs left out, divided by the base rate.
"""

from __future__ import annotations

import math

import numpy as np

from ..model import Instance
from ..stages import Grid


def loiter_factors(instance: Instance, grid: Grid) -> np.ndarray | None:
    """(V + W,) the cheapest loop rate near each node over the base rate (see the module doc);
    None for a uniform cost field, where every leg waits at the base rate."""
    if not instance.cost.gaussians:
        return None
    base = float(instance.cost.base)
    turn = min(float(v.turn_radius) for v in instance.vehicles)
    rate = np.where(grid.blocked, np.inf, grid.cost)
    nodes = [(v.start[0], v.start[1], 0.0) for v in instance.vehicles]
    nodes += [(w.center[0], w.center[1], float(w.radius)) for w in instance.waypoints]
    out = np.empty(len(nodes))
    for k, (x, y, r) in enumerate(nodes):
        reach = r + 2.0 * turn
        ix0, ix1 = _span(x, reach, grid.cell, grid.nx)
        iy0, iy1 = _span(y, reach, grid.cell, grid.ny)
        cx = (np.arange(ix0, ix1) + 0.5) * grid.cell
        cy = (np.arange(iy0, iy1) + 0.5) * grid.cell
        near = np.hypot(cx[None, :] - x, cy[:, None] - y) <= reach
        window = rate[iy0:iy1, ix0:ix1]
        low = float(window[near].min()) if near.any() else math.inf
        if not math.isfinite(low):  # no free cell that near: the cell holding the node
            low = float(grid.cost.flat[grid.cell_of(x, y)])
        out[k] = max(low, base) / base
    return out


def _span(centre: float, reach: float, cell: float, n: int) -> tuple[int, int]:
    lo = max(0, int(math.floor((centre - reach) / cell)))
    hi = min(n, int(math.floor((centre + reach) / cell)) + 1)
    return lo, max(lo, hi)
