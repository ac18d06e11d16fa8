"""Pre-computation: the grid, and time/cost estimates between every node and every waypoint.

Paper, "Pre-computation". See docs/design.md for the indexing conventions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class LegEstimate:
    """Estimated time/cost trade-off of one leg for one vehicle (Figure 1b of the paper).

    Times are durations, costs are the contract's cost (integral divided by speed).
    """

    t_min: float  # duration of the fastest path
    c_fast: float  # its cost
    t_cheap: float  # duration of the cheapest path (>= t_min)
    c_cheap: float  # its cost (<= c_fast)

    @property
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

    def leg(self, v: int, n: int, j: int) -> LegEstimate:
        """Estimate for vehicle v flying from node n (see docs/design.md) to waypoint j."""
        s = float(self.speeds[v])
        return LegEstimate(
            t_min=float(self.fast_len[n, j]) / s,
            c_fast=float(self.fast_int[n, j]) / s,
            t_cheap=float(self.cheap_len[n, j]) / s,
            c_cheap=float(self.cheap_int[n, j]) / s,
        )
