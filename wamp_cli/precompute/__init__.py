"""Pre-computation: the grid, and time/cost estimates between every node and every waypoint.

Paper, "Pre-computation". `precompute(instance, params)` builds the 8-connected grid (`grid`:
cell = smallest turn radius, cell cost = mean true rate over samples x samples points,
keep-out-touched cells blocked), runs a multi-source search from every waypoint's goal cells
over length and over cost (`searches`, compiled), and reads off the fastest and cheapest grid
paths from every node; the grid's octile paths are then corrected by geometry
(`line_of_sight`). The result is an `Estimates` (`wamp_cli.stages`).
"""

from .estimate import precompute
from .grid import build_grid, check_cell_size, choose_cell, goal_cells
from .params import PrecomputeParams

__all__ = ["PrecomputeParams", "build_grid", "check_cell_size", "choose_cell", "goal_cells", "precompute"]
