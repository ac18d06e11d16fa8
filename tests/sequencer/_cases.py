"""Small hand-built instances and estimates for the sequencer tests (no precompute needed)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from wamp_cli.model import Instance
from wamp_cli.stages import Estimates, Grid


def make_estimates(
    V: int,
    W: int,
    fast_len: np.ndarray,
    *,
    fast_int: np.ndarray | None = None,
    cheap_len: np.ndarray | None = None,
    cheap_int: np.ndarray | None = None,
    speeds: Sequence[float] | None = None,
) -> Estimates:
    """Estimates from (V+W, W) tables; the grid is a single cell (the sequencer never uses it)."""
    fast_len = np.asarray(fast_len, dtype=float)
    fast_int = fast_len.copy() if fast_int is None else np.asarray(fast_int, dtype=float)
    cheap_len = fast_len.copy() if cheap_len is None else np.asarray(cheap_len, dtype=float)
    cheap_int = fast_int.copy() if cheap_int is None else np.asarray(cheap_int, dtype=float)
    grid = Grid(cell=1.0, nx=1, ny=1, cost=np.ones((1, 1)), blocked=np.zeros((1, 1), dtype=bool))
    return Estimates(
        grid=grid,
        speeds=np.asarray(speeds if speeds is not None else [1.0] * V, dtype=float),
        n_vehicles=V,
        n_waypoints=W,
        fast_len=fast_len,
        fast_int=fast_int,
        cheap_len=cheap_len,
        cheap_int=cheap_int,
        dist_to=np.zeros((W, 1)),
        cost_to=np.zeros((W, 1)),
        goal_cells=tuple(np.zeros(1, dtype=np.intp) for _ in range(W)),
    )


def euclid(
    starts: Sequence[tuple[float, float]],
    points: Sequence[tuple[float, float]],
    *,
    windows: dict[int, tuple[float, float | None]] | None = None,
    forbidden: dict[int, Sequence[int]] | None = None,
    relative: Sequence[tuple[int, int, float | None, float | None]] = (),
    speeds: Sequence[float] | None = None,
    makespan_weight: float = 0.0,
    size: float = 1000.0,
) -> tuple[Instance, Estimates]:
    """An instance with straight-line legs and uniform cost 1 (cost = distance / speed)."""
    V, W = len(starts), len(points)
    windows, forbidden = windows or {}, forbidden or {}
    speeds = list(speeds) if speeds is not None else [1.0] * V
    inst = Instance.model_validate(
        {
            "size": [size, size],
            "vehicles": [
                {"id": f"v{i}", "start": list(p), "heading": 0.0, "speed": speeds[i], "turn_radius": 1.0}
                for i, p in enumerate(starts)
            ],
            "waypoints": [
                {
                    "id": f"w{j}",
                    "center": list(p),
                    "radius": 0.0,
                    "window": list(windows.get(j, (0.0, None))),
                    "forbidden_vehicles": [f"v{i}" for i in forbidden.get(j, ())],
                }
                for j, p in enumerate(points)
            ],
            "relative": [
                {"from": f"w{a}", "to": f"w{b}", **({"min": lo} if lo is not None else {}), **({"max": hi} if hi is not None else {})}
                for a, b, lo, hi in relative
            ],
            "cost": {"base": 1.0},
            "objective": {"makespan_weight": makespan_weight},
        }
    )
    nodes = np.array([*starts, *points], dtype=float)
    pts = np.array(points, dtype=float).reshape(W, 2)
    d = np.hypot(nodes[:, None, 0] - pts[None, :, 0], nodes[:, None, 1] - pts[None, :, 1])
    return inst, make_estimates(V, W, d, speeds=speeds)


def turn_mission(n: int, seed: int, *, ret: bool = False, window: bool = False) -> Instance:
    """One vehicle, small circles 2-4 turn radii apart (scripts/turns_bench.py's missions)."""
    rng = np.random.default_rng(seed)
    pts = [np.zeros(2)]
    while len(pts) < n + 1:
        angle, dist = rng.uniform(0.0, 2.0 * math.pi), rng.uniform(2.0, 4.0)
        p = pts[int(rng.integers(len(pts)))] + dist * np.array([math.cos(angle), math.sin(angle)])
        if min(float(np.hypot(*(p - q))) for q in pts) >= 2.0:
            pts.append(p)
    xy = np.array(pts) - np.array(pts).min(axis=0) + 6.0
    size = float(np.ceil(xy.max() + 6.0))
    wps = [{"id": f"w{k}", "center": [float(x), float(y)], "radius": 0.25} for k, (x, y) in enumerate(xy[1:])]
    if window:
        wps[0]["window"] = [0.0, 1000.0]
    return Instance.model_validate({
        "size": [size, size],
        "vehicles": [{"id": "uav", "start": [float(xy[0, 0]), float(xy[0, 1])], "heading": float(rng.uniform(0, 360)),
                      "speed": 1.0, "turn_radius": 1.0}],
        "waypoints": wps,
        "relative": [{"from": f"w{k}", "to": f"w{n - 1}", "min": 0.0} for k in range(n - 1)] if ret else [],
        "cost": {"base": 1.0},
    })  # fmt: skip
