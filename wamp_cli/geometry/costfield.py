"""The cost field (base rate plus correlated Gaussians) over arrays of points, and path cost.

`path_cost` integrates the rate along segments with Gauss-Legendre quadrature on pieces short
against the field's smallest length scale, which the tests check against a brute-force sum.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ..model import CostField
from .segments import Seg

GL_NODES, GL_WEIGHTS = np.polynomial.legendre.leggauss(8)


class Field:
    """Vectorised evaluation of c(p) = base + sum_g h_g exp(-q_g / 2)."""

    def __init__(self, cost: CostField):
        self.base = float(cost.base)
        g = cost.gaussians
        self.cx = np.array([x.center[0] for x in g], dtype=float)
        self.cy = np.array([x.center[1] for x in g], dtype=float)
        self.h = np.array([x.height for x in g], dtype=float)
        sx = np.array([x.sigma[0] for x in g], dtype=float)
        sy = np.array([x.sigma[1] for x in g], dtype=float)
        rho = np.array([x.correlation for x in g], dtype=float)
        one = 1.0 - rho**2
        # q = qa dx^2 + qb dx dy + qc dy^2
        self.qa = 1.0 / (sx**2 * one)
        self.qb = -2.0 * rho / (sx * sy * one)
        self.qc = 1.0 / (sy**2 * one)
        keep = self.h > 0
        for name in ("cx", "cy", "h", "qa", "qb", "qc"):
            setattr(self, name, getattr(self, name)[keep])
        # Smallest principal standard deviation: the length scale quadrature must resolve.
        # Eigenvalues of [[sx^2, r sx sy], [r sx sy, sy^2]].
        sx, sy, rho = sx[keep], sy[keep], rho[keep]
        mean = 0.5 * (sx**2 + sy**2)
        half = np.sqrt(0.25 * (sx**2 - sy**2) ** 2 + (rho * sx * sy) ** 2)
        var_min = np.maximum(mean - half, 1e-300)
        self.scale = float(np.sqrt(var_min.min())) if var_min.size else math.inf

    @property
    def uniform(self) -> bool:
        return self.h.size == 0

    def rate(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Cost rate at points (x, y), any matching shapes."""
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        out = np.full(np.broadcast(x, y).shape, self.base)
        for i in range(self.h.size):
            dx = x - self.cx[i]
            dy = y - self.cy[i]
            q = self.qa[i] * dx * dx + self.qb[i] * dx * dy + self.qc[i] * dy * dy
            out += self.h[i] * np.exp(-0.5 * q)
        return out

    def max_rate(self) -> float:
        return self.base + float(self.h.sum())


def segment_integral(field: Field, seg: Seg, upto: float | None = None) -> float:
    """Line integral of the cost rate along `seg` from its start to arc length `upto`."""
    length = seg.length if upto is None else min(max(upto, 0.0), seg.length)
    if length <= 0.0:
        return 0.0
    if field.uniform:
        return field.base * length
    piece = field.scale / 4.0
    if seg.k:
        piece = min(piece, seg.radius * math.pi / 8.0)
    n = max(1, math.ceil(length / piece))
    h = length / n
    mids = (np.arange(n) + 0.5) * h
    s = (mids[:, None] + 0.5 * h * GL_NODES[None, :]).ravel()
    x, y, _ = seg.at(s)
    vals = field.rate(x, y).reshape(n, -1)
    return float(0.5 * h * (vals @ GL_WEIGHTS).sum())


def path_integral(field: Field, segs: Sequence[Seg], upto: float | None = None) -> float:
    """Line integral of the cost rate along consecutive segments, up to arc length `upto`."""
    total = 0.0
    left = math.inf if upto is None else upto
    for seg in segs:
        if left <= 0.0:
            break
        total += segment_integral(field, seg, min(seg.length, left))
        left -= seg.length
    return total


def path_cost(field: Field, segs: Sequence[Seg], speed: float, upto: float | None = None) -> float:
    """The contract's vehicle cost: the line integral up to `upto`, divided once by the speed."""
    return path_integral(field, segs, upto) / speed
