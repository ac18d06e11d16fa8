"""The latest map's grid and grid searches, kept for the next solve in the same process.

A re-plan (`solve(edited, previous=old)`) usually keeps the map, the cost field and the
keep-outs, and most waypoints: their grid searches are the same arrays again (a search depends
only on the grid and the waypoint's goal cells), so the pre-computation takes them from here
and searches only for waypoints it has not seen. One map is kept at a time, and only the
waypoints of its latest solve (the rows of one instance's `Estimates`); `forget()` frees them.
A search taken from here is the array the search would have computed, so plans do not change.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..stages import Grid

SearchRows = tuple[np.ndarray, ...]  # dist_to, fast_pred, fast_int, cost_to, cheap_pred, cheap_len rows


@dataclass
class Kept:
    map_key: Any = None
    grid: Grid | None = None
    notes: tuple[str, ...] = ()
    rows: dict[bytes, SearchRows] = field(default_factory=dict)

    def grid_for(self, map_key: Any) -> tuple[Grid, list[str]] | None:
        if self.grid is not None and self.map_key == map_key:
            return self.grid, list(self.notes)
        return None

    def keep_grid(self, map_key: Any, grid: Grid, notes: list[str]) -> None:
        if self.map_key != map_key:
            self.rows = {}
        self.map_key, self.grid, self.notes = map_key, grid, tuple(notes)

    def keep_rows(self, rows: dict[bytes, SearchRows]) -> None:
        """Keep exactly these waypoints' searches (the latest solve's)."""
        self.rows = rows


KEPT = Kept()


def forget() -> None:
    """Free the kept grid and searches."""
    global KEPT
    KEPT = Kept()


def kept() -> Kept:
    return KEPT
