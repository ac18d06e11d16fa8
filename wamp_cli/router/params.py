"""Router tuning knobs (paper, "Routing": connection distances, headings, cost/time weight)."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class RouterParams:
    """Parameters of the router; every field is checked on construction.

    connect: distances along the smoothed path (in turn radii) at which the Dubins connections
        from the leg's start pose and to the waypoint join it (paper, "Smoothing").
    headings: headings sampled inside a waypoint's heading range (natural headings, such as
        flying straight in, are always added).
    targets: points inside the waypoint circle aimed at (the centre first, then points towards
        the approach).
    time_weight: score = cost integral + time_weight x base rate x length (+ the estimated cost of
        the extension and of the next leg's egress); 0 scores by cost alone.
    next_weight: weight of the next leg's egress estimate in the heading choice (0: ignore it).
    margin: clearance kept from keep-outs and the map edge, as a fraction of max(size).
    max_checks: candidates checked exactly (keep-outs, extension) per smoothed path.
    max_expansions: A* label cap, as a multiple of the number of grid cells (then the fastest
        grid path is used).
    label_gap: with a deadline, A* keeps a new label at a cell only when it is shorter than
        every label already expanded there by this many cells (0: exact Pareto labels; 1 is
        several times faster for a fraction of a percent of grid cost: docs/design.md).
    tighten: extra A* runs with a tighter budget when smoothing made the leg late.
    lookahead: after a failing leg, fly it at its minimum duration and go on with the rest of
        the route (later by that much), reporting up to this many further failing legs with
        the first, so that one timetable round learns several bounds (0: stop at the first).
    verify: on a failure, re-route the leg with the reported minimum duration to make sure it
        is honest (the timetable loop converges only if it is).
    """

    connect: tuple[float, ...] = (1.5, 3.0, 5.0, 8.0, 12.0)
    headings: int = 8
    targets: int = 3
    time_weight: float = 0.05
    next_weight: float = 1.0
    margin: float = 1e-5
    max_checks: int = 24
    max_expansions: float = 1.0
    label_gap: float = 1.0
    tighten: int = 1
    repairs: int = 3
    lookahead: int = 16
    verify: bool = True

    def __post_init__(self) -> None:
        if not self.connect or not all(
            isinstance(c, (int, float)) and math.isfinite(c) and c > 0 for c in self.connect
        ):
            raise ValueError("connect must be a non-empty tuple of positive distances (turn radii).")
        if self.headings < 1:
            raise ValueError("headings must be at least 1.")
        if self.targets < 1:
            raise ValueError("targets must be at least 1.")
        for name in ("time_weight", "next_weight"):
            val = getattr(self, name)
            if not (math.isfinite(val) and val >= 0):
                raise ValueError(f"{name} must be a finite number >= 0.")
        if not (math.isfinite(self.margin) and 0 <= self.margin < 1e-2):
            raise ValueError("margin must be in [0, 0.01) (a fraction of max(size)).")
        if self.max_checks < 1:
            raise ValueError("max_checks must be at least 1.")
        if not (math.isfinite(self.max_expansions) and self.max_expansions > 0):
            raise ValueError("max_expansions must be a positive multiple of the cell count.")
        if not (math.isfinite(self.label_gap) and self.label_gap >= 0):
            raise ValueError("label_gap must be a finite number >= 0 (cells).")
        if self.tighten < 0:
            raise ValueError("tighten must be >= 0.")
        if self.repairs < 0:
            raise ValueError("repairs must be >= 0.")
        if self.lookahead < 0:
            raise ValueError("lookahead must be >= 0.")
