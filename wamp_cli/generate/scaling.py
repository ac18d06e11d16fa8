"""The paper's scaling sets ("Scaling Behavior"), planted-feasible.

Waypoint scaling: 10, 20, 30, 40 waypoints with 4 vehicles (`wp10-v4-s0`, ...).
Vehicle scaling: 1, 2, 4, 8, 16 vehicles with 20 waypoints (`v16-wp20-s3`, ...).
`count` instances per point; instance i of a point uses the seed derived from
(seed, group, vehicles, waypoints, i), so adding points or instances never changes the others.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

import numpy as np

from ..model import Instance, Plan
from .common import check
from .planted import planted

WAYPOINT_COUNTS = (10, 20, 30, 40)
WAYPOINT_SCALING_VEHICLES = 4
VEHICLE_COUNTS = (1, 2, 4, 8, 16)
VEHICLE_SCALING_WAYPOINTS = 20


def _inner_seed(seed: int, group: int, vehicles: int, waypoints: int, i: int) -> int:
    ss = np.random.SeedSequence([seed, group, vehicles, waypoints, i])
    return int(ss.generate_state(1)[0])


def scaling_instance(group: str, vehicles: int, waypoints: int, seed: int, i: int,
                     **kwargs) -> tuple[str, Instance, Plan]:
    """Instance i of one point: group 'wp' (waypoint scaling) or 'v' (vehicle scaling)."""
    check(group in ("wp", "v"), f"group: {group!r} is not 'wp' or 'v'")
    if group == "wp":
        name = f"wp{waypoints}-v{vehicles}-s{i}"
    else:
        name = f"v{vehicles}-wp{waypoints}-s{i}"
    inner = _inner_seed(seed, 0 if group == "wp" else 1, vehicles, waypoints, i)
    return (name, *planted(vehicles, waypoints, inner, name=name, **kwargs))


def scaling(
    seed: int = 0,
    *,
    count: int = 5,
    waypoint_counts: Sequence[int] = WAYPOINT_COUNTS,
    vehicle_counts: Sequence[int] = VEHICLE_COUNTS,
    **kwargs,
) -> Iterator[tuple[str, Instance, Plan]]:
    """Yield (name, instance, planted plan) for both scaling sets; kwargs go to `planted`."""
    check(count >= 1, f"count: {count} must be at least 1")
    check(all(n >= 1 for n in waypoint_counts), "waypoint_counts: every count must be >= 1")
    check(all(n >= 1 for n in vehicle_counts), "vehicle_counts: every count must be >= 1")
    for n in waypoint_counts:
        for i in range(count):
            yield scaling_instance("wp", WAYPOINT_SCALING_VEHICLES, n, seed, i, **kwargs)
    for v in vehicle_counts:
        for i in range(count):
            yield scaling_instance("v", v, VEHICLE_SCALING_WAYPOINTS, seed, i, **kwargs)
