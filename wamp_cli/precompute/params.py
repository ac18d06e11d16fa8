"""Tunables of the pre-computation."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import ParamError


@dataclass(frozen=True)
class PrecomputeParams:
    cell_size: float | None = None  # default: the smallest turn radius
    max_cells: int = 160_000
    samples: int = 4  # cost samples per cell along each axis
    parallel: bool = True  # fork a second process for half the grid searches on big grids

    def __post_init__(self) -> None:
        if self.cell_size is not None and not (self.cell_size > 0 and math.isfinite(self.cell_size)):
            raise ParamError("cell_size", self.cell_size, "must be a positive, finite length")
        if self.max_cells < 4:
            raise ParamError("max_cells", self.max_cells, "must be at least 4")
        if self.samples < 1:
            raise ParamError("samples", self.samples, "must be at least 1")
