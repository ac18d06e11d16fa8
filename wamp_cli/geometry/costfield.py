"""The cost field (base rate plus correlated Gaussians) over arrays of points, and along lines.

A Gaussian along a line is a one-dimensional Gaussian in the arc length, so lines integrate in
closed form (error functions): `line_gaussian`, and `Field.line_integrals` for many lines at
once. Arcs are in `arc_integral`, whole paths in `path_cost`. The tests check all of this
against brute-force sums.

Every valid instance is safe here, including sigmas down to the smallest positive float and
correlations next to +-1: nothing overflows into NaN, nothing warns, and the work per segment
is bounded (no piece count grows with length / sigma).
"""

from __future__ import annotations

import math

import numpy as np

from ..model import CostField
from .segments import Seg

GL_NODES, GL_WEIGHTS = np.polynomial.legendre.leggauss(8)

# Beyond this exponent q a Gaussian is below e^-745 of its height: exactly zero in doubles.
Q_ZERO = 1490.0
# Along an arc, q rises by at most this much over one Gauss-Legendre piece (a factor e^-4).
RISE_MAX = 8.0
# A Gaussian's rate below this fraction of the base rate is left out of path integrals.
NEGLIGIBLE = 1e-15
# Whitened coordinates are clipped here: q >= U_MAX**2 / 2 already makes exp(-q / 2) zero.
U_MAX = 1e100
# A Gaussian narrower than this (smallest sigma) gets the overflow-proof rate formula (in its
# principal axes) and the careful arc integral.
SIG_SAFE = 1e-100
# One with 1 - rho^2 below this gets that rate formula too: there the quadratic form's three
# terms cancel down to 1 - rho^2 of their size along the ridge (at 1e-3: still good to 1e-12).
ONE_SAFE = 1e-3
# The largest coefficient written to `qa`, `qb`, `qc` (finite even for the tiniest sigma).
Q_COEF_MAX = 1e300
_SQRT2 = math.sqrt(2.0)
_SQRT_HALF_PI = math.sqrt(math.pi / 2.0)
_TWO_PI = 2.0 * math.pi


class Field:
    """Vectorised evaluation of c(p) = base + sum_g h_g exp(-q_g / 2).

    Per kept Gaussian (height > 0): centre `cx`, `cy`, height `h`, the quadratic form
    q = qa dx^2 + qb dx dy + qc dy^2 (coefficients capped at 1e300), and its principal axes:
    unit major axis (`ct`, `st`), standard deviations `sig_max` along it and `sig_min` across.
    """

    def __init__(self, cost: CostField):
        self.spec = cost
        self.base = float(cost.base)
        g = [x for x in cost.gaussians if x.height > 0]
        self.cx = np.array([x.center[0] for x in g], dtype=float)
        self.cy = np.array([x.center[1] for x in g], dtype=float)
        self.h = np.array([x.height for x in g], dtype=float)
        sx = np.array([x.sigma[0] for x in g], dtype=float)
        sy = np.array([x.sigma[1] for x in g], dtype=float)
        rho = np.array([x.correlation for x in g], dtype=float)
        self.sx, self.sy, self.rho = sx, sy, rho
        self.one = (1.0 - rho) * (1.0 + rho)  # 1 - rho^2 > 0 (|rho| < 1), exact near |rho| = 1
        with np.errstate(over="ignore", under="ignore", divide="ignore", invalid="ignore"):
            qa = 1.0 / (sx**2 * self.one)
            qb = np.where(rho == 0.0, 0.0, -2.0 * rho / (sx * sy * self.one))
            qc = 1.0 / (sy**2 * self.one)
        self.qa = np.minimum(qa, Q_COEF_MAX)
        self.qb = np.clip(qb, -Q_COEF_MAX, Q_COEF_MAX)
        self.qc = np.minimum(qc, Q_COEF_MAX)
        # Principal axes from sigmas scaled by the larger one (nothing under- or overflows).
        m = np.maximum(sx, sy)
        a, b = sx / m, sy / m
        with np.errstate(under="ignore"):
            ab = a * b
        mean = 0.5 * (a * a + b * b)
        half = np.hypot(0.5 * (a * a - b * b), rho * ab)
        vmax = mean + half  # in [0.5, 2)
        self.sig_max = m * np.sqrt(vmax)
        with np.errstate(under="ignore"):
            self.sig_min = m * ab * np.sqrt(self.one) / np.sqrt(vmax)  # det / sig_max, no cancellation
        angle = 0.5 * np.arctan2(2.0 * rho * ab, a * a - b * b)
        # Axis-aligned Gaussians get exact axes, so a path along a razor-thin ridge sees it.
        self.ct = np.where(rho == 0.0, np.where(sx >= sy, 1.0, 0.0), np.cos(angle))
        self.st = np.where(rho == 0.0, np.where(sx >= sy, 0.0, 1.0), np.sin(angle))
        self.narrow = np.minimum(sx, sy) < SIG_SAFE
        # Gaussians whose rate is computed in their principal axes (`_q`), not as a quadratic form.
        self.axes_formula = self.narrow | (self.one < ONE_SAFE)
        # Per Gaussian, the Mahalanobis distance sqrt(q) beyond which its rate is below
        # NEGLIGIBLE x the base rate (every valid field has base > 0; at most sqrt(Q_ZERO)).
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            ratio = self.h / self.base / NEGLIGIBLE
            q = np.where(ratio <= 1.0, 0.0, Q_ZERO)
            ok = (ratio > 1.0) & np.isfinite(ratio)
            q[ok] = np.minimum(Q_ZERO, 2.0 * np.log(ratio[ok]))
        self.reach = np.sqrt(q)
        # Smallest principal standard deviation over the Gaussians: the field's length scale.
        self.scale = float(self.sig_min.min()) if self.h.size else math.inf

    @property
    def uniform(self) -> bool:
        return self.h.size == 0

    def rate(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Cost rate at points (x, y), any matching shapes."""
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        out = np.full(np.broadcast(x, y).shape, self.base)
        for i in range(self.h.size):
            out += self.h[i] * np.exp(-0.5 * self._q(i, x - self.cx[i], y - self.cy[i]))
        return out

    def rate_on_grid(self, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
        """`rate` at every point (xs[c], ys[r]) of a grid, shape (len(ys), len(xs)); xs and ys
        ascending.

        Each Gaussian is summed where it is not negligible (the box around its centre that
        holds the ellipse q <= reach^2, `reach`: outside, its rate is below 1e-15 of the base),
        its exponent built from per-row and per-column parts and one outer product, in place:
        twice as fast as `rate` on the broadcast grid, and equal to it within about 1e-15.
        """
        xs = np.asarray(xs, dtype=float)
        ys = np.asarray(ys, dtype=float)
        out = np.full((ys.size, xs.size), self.base)
        for i in range(self.h.size):
            cx, cy = float(self.cx[i]), float(self.cy[i])
            if self.axes_formula[i]:
                out += self.h[i] * np.exp(-0.5 * self._q(i, xs[None, :] - cx, ys[:, None] - cy))
                continue
            # The ellipse q <= reach^2 lies within reach x the marginal sigmas of the centre.
            bx, by = float(self.reach[i] * self.sx[i]), float(self.reach[i] * self.sy[i])
            c0, c1 = np.searchsorted(xs, cx - bx), np.searchsorted(xs, cx + bx, side="right")
            r0, r1 = np.searchsorted(ys, cy - by), np.searchsorted(ys, cy + by, side="right")
            if c0 >= c1 or r0 >= r1:
                continue
            dx, dy = xs[c0:c1] - cx, ys[r0:r1] - cy
            with np.errstate(over="ignore", under="ignore"):  # the quadratic form of `_q`
                e = np.multiply.outer((-0.5 * self.qb[i]) * dy, dx)
                e += ((-0.5 * self.qa[i]) * dx * dx)[None, :]
                e += ((-0.5 * self.qc[i]) * dy * dy)[:, None]
                np.exp(e, out=e)
            e *= self.h[i]
            out[r0:r1, c0:c1] += e
        return out

    def _q(self, i: int, dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
        """The exponent q of Gaussian i at offsets (dx, dy) from its centre; never NaN."""
        if not self.axes_formula[i]:
            # |q| stays far below the float range: coefficients <= 1e216, offsets <= ~1e10.
            with np.errstate(over="ignore"):
                return self.qa[i] * dx * dx + self.qb[i] * dx * dy + self.qc[i] * dy * dy
        ct, st = self.ct[i], self.st[i]
        with np.errstate(over="ignore", invalid="ignore"):
            w1 = np.clip((dx * ct + dy * st) / self.sig_max[i], -U_MAX, U_MAX)
            w2 = (-dx * st + dy * ct) / self.sig_min[i] if self.sig_min[i] > 0 else np.where(
                -dx * st + dy * ct == 0.0, 0.0, np.inf)
            w2 = np.clip(w2, -U_MAX, U_MAX)
        return w1 * w1 + w2 * w2

    def max_rate(self) -> float:
        return self.base + float(self.h.sum())

    def line_integrals(self, x0, y0, x1, y1) -> np.ndarray:
        """Exact cost integrals along many straight segments (x0, y0) -> (x1, y1) at once.

        The closed form of `segment_integral` for lines, vectorised: bounded work per segment
        however narrow the Gaussians (a quadrature on pieces of the field's scale is not).
        """
        x0, y0, x1, y1 = (np.asarray(v, dtype=float).ravel() for v in (x0, y0, x1, y1))
        length = np.hypot(x1 - x0, y1 - y0)
        out = self.base * length
        if self.uniform or length.size == 0:
            return out
        # Imported here: it starts Numba, which the commands that never integrate lines do not need.
        from .normal import erf_difference
        with np.errstate(all="ignore"):
            c = np.where(length > 0, (x1 - x0) / length, 1.0)
            s = np.where(length > 0, (y1 - y0) / length, 0.0)
            for i in range(self.h.size):
                s1, s2 = float(self.sig_max[i]), float(self.sig_min[i])
                if not s2 > 0.0:
                    continue
                ct, st = float(self.ct[i]), float(self.st[i])
                dx0, dy0 = x0 - self.cx[i], y0 - self.cy[i]
                u1, u2 = c * ct + s * st, -c * st + s * ct
                p1, p2 = dx0 * ct + dy0 * st, -dx0 * st + dy0 * ct
                k = (s2 / s1) ** 2
                d = u1 * u1 * k + u2 * u2
                on_axis = d <= 0.0  # along the major axis of a ridge thinner than 1e-154 of it
                safe_d = np.where(on_axis, 1.0, d)
                s_star = np.where(on_axis, -p1 / np.where(u1 == 0.0, 1.0, u1), -(p1 * u1 * k + p2 * u2) / safe_d)
                sig_line = np.where(on_axis, s1 / np.abs(np.where(u1 == 0.0, 1.0, u1)), s2 / np.sqrt(safe_d))
                w1 = (p1 + s_star * u1) / s1
                w2 = (p2 + s_star * u2) / s2
                q_min = w1 * w1 + w2 * w2
                z0 = -s_star / (_SQRT2 * sig_line)
                z1 = (length - s_star) / (_SQRT2 * sig_line)
                mass = erf_difference(z0, z1)
                add = self.h[i] * np.exp(-0.5 * q_min) * _SQRT_HALF_PI * sig_line * np.maximum(mass, 0.0)
                ok = (length > 0) & (sig_line > 0) & np.isfinite(s_star) & (q_min < Q_ZERO) & np.isfinite(add)
                out = out + np.where(ok, add, 0.0)
        return out


# ----------------------------------------------------------------------------- lines


def line_gaussian(field: Field, i: int, seg: Seg, length: float) -> float:
    """Exact integral of Gaussian i along the line `seg` from 0 to `length`.

    In the Gaussian's principal axes the offset is (p1 + s u1, p2 + s u2) and
    q(s) = ((p1 + s u1) / S1)^2 + ((p2 + s u2) / S2)^2 = q_min + ((s - s*) / sig_line)^2.
    Everything is written with the ratio S2 / S1 <= 1, so no intermediate overflows.
    """
    s1, s2 = float(field.sig_max[i]), float(field.sig_min[i])
    if s2 <= 0.0:
        return 0.0  # a ridge of zero width (sigma ratio beyond the float range) has no mass
    ct, st = float(field.ct[i]), float(field.st[i])
    c, s = math.cos(seg.theta), math.sin(seg.theta)
    dx0, dy0 = seg.x - float(field.cx[i]), seg.y - float(field.cy[i])
    u1, u2 = c * ct + s * st, -c * st + s * ct
    p1, p2 = dx0 * ct + dy0 * st, -dx0 * st + dy0 * ct
    ratio = s2 / s1
    k = ratio * ratio  # underflows to 0 only for a direction within 1e-154 rad of the axis
    d = u1 * u1 * k + u2 * u2
    if d > 0.0:
        s_star = -(p1 * u1 * k + p2 * u2) / d
        sig_line = s2 / math.sqrt(d)
    elif u1 != 0.0:  # exactly along the major axis of an extremely thin ridge
        s_star = -p1 / u1
        sig_line = s1 / abs(u1)
    else:
        return 0.0
    if not (sig_line > 0.0 and math.isfinite(s_star)):
        return 0.0
    w1 = (p1 + s_star * u1) / s1
    w2 = (p2 + s_star * u2) / s2
    q_min = w1 * w1 + w2 * w2
    if not q_min < Q_ZERO:
        return 0.0
    z0 = (0.0 - s_star) / (_SQRT2 * sig_line)
    z1 = (length - s_star) / (_SQRT2 * sig_line)
    if z0 >= 0.0:
        mass = math.erfc(z0) - math.erfc(z1)
    elif z1 <= 0.0:
        mass = math.erfc(-z1) - math.erfc(-z0)
    else:
        mass = math.erf(z1) - math.erf(z0)
    return float(field.h[i]) * math.exp(-0.5 * q_min) * _SQRT_HALF_PI * sig_line * max(mass, 0.0)
