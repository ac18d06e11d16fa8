"""Application-like instances (the paper's "Application" set).

200 x 200 miles, 3 vehicles, 41 waypoints, speeds 100-150 mph, turn radius 1-1.5 miles, about
ten Gaussians, two to four keep-outs, windows over a few hours, some heading ranges, a few
forbidden vehicles and relative constraints. Built on `planted` with generous windows (no tight
ones, no exact relative constraints), so a feasible plan is known and a solver has room.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..model import Instance, Plan
from .planted import planted


def application_with_plan(
    seed: int,
    *,
    size: Sequence[float] = (200.0, 200.0),
    vehicles: int = 3,
    waypoints: int = 41,
) -> tuple[Instance, Plan]:
    """An application-like instance and a planted plan that proves it feasible."""
    rng = np.random.default_rng([seed, 0xA9])
    keepouts = int(rng.integers(2, 5))
    gaussians = int(rng.integers(8, 13))
    relative = int(rng.integers(3, 7))
    inner = int(rng.integers(0, 2**31 - 1))
    return planted(
        vehicles,
        waypoints,
        inner,
        size=size,
        slack=0.6,
        exact_fraction=0.0,
        keepouts=keepouts,
        gaussians=gaussians,
        relative=relative,
        tight_fraction=0.0,
        heading_fraction=0.3,
        heading_width=(90.0, 240.0),
        forbidden_fraction=0.1,
        name=f"application-s{seed}",
    )


def application(
    seed: int,
    *,
    size: Sequence[float] = (200.0, 200.0),
    vehicles: int = 3,
    waypoints: int = 41,
) -> Instance:
    """An application-like instance (see the module doc); deterministic by seed."""
    return application_with_plan(seed, size=size, vehicles=vehicles, waypoints=waypoints)[0]
