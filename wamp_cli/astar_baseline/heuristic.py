"""The paper's heuristic: a minimum spanning tree of grid path costs between waypoints."""

from __future__ import annotations

import math

import numpy as np

from ..model import Instance


def spanning_tree_weight(weights: np.ndarray) -> float:
    """Weight of a minimum spanning tree of a complete graph (Prim; zeros and inf allowed)."""
    n = weights.shape[0]
    if n <= 1:
        return 0.0
    in_tree = np.zeros(n, dtype=bool)
    in_tree[0] = True
    best = weights[0].astype(float).copy()
    total = 0.0
    for _ in range(n - 1):
        cand = np.where(in_tree, np.inf, best)
        j = int(np.argmin(cand))
        if not math.isfinite(float(cand[j])):
            return math.inf
        total += float(cand[j])
        in_tree[j] = True
        best = np.minimum(best, weights[j])
    return total


def pair_costs(instance: Instance, heuristic: str) -> np.ndarray:
    """(W, W) lower-bound-like cost integrals between waypoints for the heuristic's MST."""
    n_w = len(instance.waypoints)
    if n_w == 0:
        return np.zeros((0, 0))
    base = float(instance.cost.base)
    cx = np.array([w.center[0] for w in instance.waypoints])
    cy = np.array([w.center[1] for w in instance.waypoints])
    r = np.array([w.radius for w in instance.waypoints])
    d = np.hypot(cx[:, None] - cx[None, :], cy[:, None] - cy[None, :])
    euclid = base * np.maximum(0.0, d - r[:, None] - r[None, :])
    if heuristic == "euclid":
        return euclid
    from ..precompute import precompute

    est = precompute(instance)
    n_v = len(instance.vehicles)
    g = np.asarray(est.cheap_int[n_v:, :], dtype=float)
    g = np.minimum(g, g.T) - base * (r[:, None] + r[None, :])
    g = np.where(np.isfinite(g), g, -np.inf)  # unreachable on the grid: fall back to the line
    out = np.maximum(euclid, g)
    np.fill_diagonal(out, 0.0)
    return out


# ----------------------------------------------------------------------------- one vehicle
