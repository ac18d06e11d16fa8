"""Instances for the pre-computation tests."""

from __future__ import annotations

import numpy as np

from wamp_cli.geometry import point_in_triangle
from wamp_cli.model import Instance


def inst(
    size=(20, 20),
    vehicles=((2, 2),),
    waypoints=((15, 15, 0.0),),
    keepouts=(),
    gaussians=(),
    turn_radius=1.0,
    base=1.0,
) -> Instance:
    return Instance.model_validate(
        {
            "size": list(size),
            "vehicles": [
                {"id": f"v{i}", "start": list(p), "heading": 0, "speed": 2.0, "turn_radius": turn_radius}
                for i, p in enumerate(vehicles)
            ],
            "waypoints": [
                {"id": f"w{j}", "center": [x, y], "radius": r} for j, (x, y, r) in enumerate(waypoints)
            ],
            "cost": {"base": base, "gaussians": list(gaussians)},
            "keepouts": [list(map(list, t)) for t in keepouts],
        }
    )


def random_instance(seed: int, size=60.0, n_w=8, n_v=2, n_k=3, n_g=4) -> Instance:
    rng = np.random.default_rng(seed)
    kos = []
    for _ in range(n_k):
        c = rng.uniform(10, size - 10, 2)
        ang = rng.uniform(0, 2 * np.pi) + np.array([0.0, 2.1, 4.2])
        rr = rng.uniform(3, 8, 3)
        kos.append(tuple((float(c[0] + r * np.cos(a)), float(c[1] + r * np.sin(a))) for r, a in zip(rr, ang, strict=True)))

    def free_point():
        while True:
            p = rng.uniform(1, size - 1, 2)
            if not any(point_in_triangle(p[0], p[1], t, -2.0) for t in kos):
                return float(p[0]), float(p[1])

    gs = [
        {"center": [float(x) for x in rng.uniform(0, size, 2)], "height": float(rng.uniform(2, 20)),
         "sigma": [float(x) for x in rng.uniform(3, 12, 2)], "correlation": float(rng.uniform(-0.6, 0.6))}
        for _ in range(n_g)
    ]  # fmt: skip
    return inst(
        size=(size, size),
        vehicles=[free_point() for _ in range(n_v)],
        waypoints=[(*free_point(), float(rng.uniform(0, 3))) for _ in range(n_w)],
        keepouts=kos,
        gaussians=gs,
    )


# ----------------------------------------------------------------------------- grid
