"""The instance as arrays: what the numeric stages read, converted once.

The pydantic `Instance` names things by id; the sequencer, the timetable, the diagnosis and the
A* baseline index vehicles and waypoints by position (docs/design.md). `InstanceArrays` holds
the windows, the forbidden vehicles and the relative constraints in that form, with the ids
already turned into indices, so that no stage converts them itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .model import Instance


@dataclass(frozen=True, eq=False)
class InstanceArrays:
    """Windows, allowed vehicles and relative constraints of one instance, by index.

    The arrays are shared by every stage that asks for them: treat them as read-only.
    """

    n_vehicles: int
    n_waypoints: int
    window_start: np.ndarray  # (W,) float
    window_end: np.ndarray  # (W,) float, inf where the window is open
    allowed: np.ndarray  # (V, W) bool: vehicle v is not among waypoint j's forbidden vehicles
    # Relative constraints in instance order: lo <= t(rel_to) - t(rel_from) <= hi.
    rel_from: np.ndarray  # (R,) int64 waypoint index
    rel_to: np.ndarray  # (R,) int64 waypoint index
    rel_lo: np.ndarray  # (R,) float, -inf when there is no minimum
    rel_hi: np.ndarray  # (R,) float, inf when there is no maximum
    window_scale: float  # the largest finite window bound, at least 1: the instance's time scale

    @classmethod
    def of(cls, instance: Instance) -> InstanceArrays:
        """The arrays of `instance` (made once, then kept with the latest instance asked for)."""
        if _LATEST and _LATEST[0] is instance:
            return _LATEST[1]
        arrays = cls._make(instance)
        _LATEST[:] = [instance, arrays]
        return arrays

    @classmethod
    def _make(cls, instance: Instance) -> InstanceArrays:
        wps, rels = instance.waypoints, instance.relative
        index = instance.waypoint_index()
        vindex = instance.vehicle_index()
        allowed = np.ones((len(instance.vehicles), len(wps)), dtype=bool)
        for j, w in enumerate(wps):
            for vid in w.forbidden_vehicles:
                allowed[vindex[vid], j] = False
            if w.vehicle is not None:  # pinned: no other vehicle
                allowed[:, j] = False
                allowed[vindex[w.vehicle], j] = True
        scale = 1.0
        for w in wps:
            for t in (w.t_start, w.t_end):
                if math.isfinite(t):
                    scale = max(scale, abs(t))
        return cls(
            n_vehicles=len(instance.vehicles),
            n_waypoints=len(wps),
            window_start=np.array([w.t_start for w in wps], dtype=float),
            window_end=np.array([w.t_end for w in wps], dtype=float),
            allowed=allowed,
            rel_from=np.array([index[r.from_] for r in rels], dtype=np.int64),
            rel_to=np.array([index[r.to] for r in rels], dtype=np.int64),
            rel_lo=np.array([r.lo for r in rels], dtype=float),
            rel_hi=np.array([r.hi for r in rels], dtype=float),
            window_scale=scale,
        )

    @property
    def n_relative(self) -> int:
        return int(self.rel_from.size)

    def relative(self) -> list[tuple[int, int, float, float]]:
        """The relative constraints as (from, to, lo, hi) tuples of Python numbers."""
        return list(zip(self.rel_from.tolist(), self.rel_to.tolist(), self.rel_lo.tolist(), self.rel_hi.tolist(),
                        strict=True))  # fmt: skip


# The instance last asked for and its arrays: a solve asks many times for the same instance.
_LATEST: list = []
