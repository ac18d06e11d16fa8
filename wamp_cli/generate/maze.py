"""Router stress instances: a maze of high-cost walls (the paper's Figure 1d).

`walls` vertical walls, evenly spaced across the map, each a row of elongated Gaussians of
height 50 x the base rate, with one cheap gap per wall. Gaps alternate between the upper and the
lower part of the map, so the cheap route zig-zags. One vehicle starts on the left side heading
+x; one or two waypoints wait on the right side with wide windows. Flying straight through a
wall is possible (walls are costly, not keep-outs), so every maze is feasible; a good router
finds the gaps.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..model import CostField, Gaussian, Instance, Vehicle, Waypoint
from .common import check, check_size, round_to

WALL_HEIGHT = 50.0  # x base rate


def maze(
    seed: int,
    *,
    size: Sequence[float] = (100.0, 100.0),
    walls: int = 4,
    waypoints: int | None = None,
    speed: float = 1.0,
    turn_radius: float = 1.0,
) -> Instance:
    """A maze instance (see the module doc); `waypoints` None draws 1 or 2."""
    sx, sy = check_size(size)
    check(isinstance(walls, int) and 1 <= walls <= 50, f"walls: {walls} must be in 1..50")
    check(waypoints is None or waypoints in (1, 2), f"waypoints: {waypoints} must be 1 or 2")
    check(speed > 0 and turn_radius > 0, "speed and turn_radius must be above 0")
    spacing = sx / (walls + 1)
    check(spacing > 8 * turn_radius,
          f"walls: {walls} walls leave {spacing:g} between walls; need more than 8 x turn radius")
    rng = np.random.default_rng([seed, 0x3A2E])
    base = 1.0
    sig_x = min(0.075 * spacing, 0.015 * sx) if walls > 0 else 1.0
    sig_y = 0.025 * sy
    step = 1.5 * sig_y
    half_gap = 0.08 * sy
    ys = np.arange(0.0, sy + 0.5 * step, step)
    gs: list[Gaussian] = []
    upper = bool(rng.integers(0, 2))
    gaps = []
    for i in range(walls):
        x = spacing * (i + 1)
        lo, hi = (0.6, 0.85) if upper else (0.15, 0.4)
        gy = float(rng.uniform(lo, hi)) * sy
        gaps.append(gy)
        upper = not upper
        for y in ys:
            if abs(y - gy) < half_gap:
                continue
            gs.append(Gaussian(center=(round_to(x, 0.01), round_to(float(y), 0.01)),
                               height=WALL_HEIGHT * base, sigma=(round(sig_x, 3), round(sig_y, 3))))
    q = 0.01
    start = (round_to(0.4 * spacing, q), round_to(float(rng.uniform(0.2, 0.8)) * sy, q))
    n_wp = int(rng.integers(1, 3)) if waypoints is None else waypoints
    far = sx - 0.4 * spacing
    horizon = 3.0 * (sx + walls * sy) / speed
    wps = []
    for j in range(n_wp):
        lo, hi = (0.15, 0.45) if j == 0 else (0.55, 0.85)
        if n_wp == 1:
            lo, hi = 0.2, 0.8
        c = (round_to(far, q), round_to(float(rng.uniform(lo, hi)) * sy, q))
        wps.append(Waypoint(id=f"w{j + 1}", center=c, radius=round(0.02 * min(sx, sy), 2),
                            window=(0.0, round(horizon, 2))))
    gap_text = ", ".join(f"{g:.1f}" for g in gaps)
    return Instance(
        name=f"maze-w{walls}-s{seed} (gaps at y = {gap_text})",
        size=(sx, sy),
        vehicles=(Vehicle(id="v1", start=start, heading=0.0, speed=float(speed),
                          turn_radius=float(turn_radius)),),
        waypoints=tuple(wps),
        cost=CostField(base=base, gaussians=tuple(gs)),
    )
