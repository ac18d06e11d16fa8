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
        self.sig_min = np.sqrt(var_min)  # per Gaussian, smallest principal standard deviation
        self.sig_max = np.sqrt(mean + half)  # and largest
        self.scale = float(self.sig_min.min()) if var_min.size else math.inf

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


# Beyond this squared Mahalanobis distance a Gaussian is below e^-50 of its height: ignored.
Q_CUT = 100.0


def _gauss_line_interval(field: Field, i: int, seg: Seg, length: float) -> tuple[float, float] | None:
    """The arc-length interval of a line where Gaussian i is above its cut-off (q is quadratic in s)."""
    ux, uy = math.cos(seg.theta), math.sin(seg.theta)
    dx0, dy0 = seg.x - field.cx[i], seg.y - field.cy[i]
    a, b, c = field.qa[i], field.qb[i], field.qc[i]
    qa = a * ux * ux + b * ux * uy + c * uy * uy
    qb = 2 * a * dx0 * ux + b * (dx0 * uy + dy0 * ux) + 2 * c * dy0 * uy
    qc = a * dx0 * dx0 + b * dx0 * dy0 + c * dy0 * dy0 - Q_CUT
    disc = qb * qb - 4 * qa * qc
    if disc <= 0.0:
        return None
    sq = math.sqrt(disc)
    lo, hi = max(0.0, (-qb - sq) / (2 * qa)), min(length, (-qb + sq) / (2 * qa))
    return (lo, hi) if hi > lo else None


def _gauss_arc_intervals(field: Field, i: int, seg: Seg, length: float) -> list[tuple[float, float]]:
    """Arc-length intervals of an arc within the Euclidean reach of Gaussian i's cut-off."""
    reach = math.sqrt(Q_CUT) * float(field.sig_max[i])
    cx, cy = seg.center()
    r = seg.radius
    d = math.hypot(field.cx[i] - cx, field.cy[i] - cy)
    if d < 1e-300:
        return [(0.0, length)] if r <= reach else []
    cosw = (r * r + d * d - reach * reach) / (2 * r * d)
    if cosw >= 1.0:
        return []
    sweep = length / r
    if cosw <= -1.0:
        return [(0.0, length)]
    w = math.acos(cosw)
    phi0 = seg.theta - seg.k * math.pi / 2.0
    psi_g = (seg.k * (math.atan2(field.cy[i] - cy, field.cx[i] - cx) - phi0)) % (2 * math.pi)
    out = []
    m = math.floor((-psi_g - w) / (2 * math.pi))
    while psi_g - w + 2 * math.pi * m <= sweep:
        lo = max(0.0, psi_g - w + 2 * math.pi * m)
        hi = min(sweep, psi_g + w + 2 * math.pi * m)
        if hi > lo:
            if out and lo <= out[-1][1]:
                out[-1] = (out[-1][0], hi)
            else:
                out.append((lo, hi))
        m += 1
    return [(lo * r, hi * r) for lo, hi in out]


def _gl(fn, lo: float, hi: float, piece: float) -> float:
    n = max(1, math.ceil((hi - lo) / piece))
    h = (hi - lo) / n
    mids = lo + (np.arange(n) + 0.5) * h
    s = (mids[:, None] + 0.5 * h * GL_NODES[None, :]).ravel()
    return float(0.5 * h * (fn(s).reshape(n, -1) @ GL_WEIGHTS).sum())


def _one_gaussian(field: Field, i: int, seg: Seg, s: np.ndarray) -> np.ndarray:
    x, y, _ = seg.at(s)
    dx, dy = x - field.cx[i], y - field.cy[i]
    q = field.qa[i] * dx * dx + field.qb[i] * dx * dy + field.qc[i] * dy * dy
    return field.h[i] * np.exp(-0.5 * q)


def segment_integral(field: Field, seg: Seg, upto: float | None = None) -> float:
    """Line integral of the cost rate along `seg` from its start to arc length `upto`.

    The base rate integrates exactly; each Gaussian by Gauss-Legendre on pieces a quarter of
    its smallest standard deviation long, only where the segment comes within its cut-off, so
    long segments and narrow Gaussians stay cheap and accurate.
    """
    length = seg.length if upto is None else min(max(upto, 0.0), seg.length)
    if length <= 0.0:
        return 0.0
    total = field.base * length
    for i in range(field.h.size):
        if seg.k == 0:
            iv = _gauss_line_interval(field, i, seg, length)
            intervals = [iv] if iv else []
        else:
            intervals = _gauss_arc_intervals(field, i, seg, length)
        if not intervals:
            continue
        piece = float(field.sig_min[i]) / 4.0
        if seg.k:
            piece = min(piece, seg.radius * math.pi / 8.0)
        for lo, hi in intervals:
            total += _gl(lambda s, i=i: _one_gaussian(field, i, seg, s), lo, hi, piece)
    return total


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
