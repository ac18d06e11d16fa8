"""The cost field (base rate plus correlated Gaussians) over arrays of points, and path cost.

`path_cost` integrates the rate along segments. A Gaussian along a line is a one-dimensional
Gaussian in the arc length, so lines integrate in closed form (error functions). Along an arc
the exponent is a trigonometric polynomial of the angle with at most four critical points,
found as the roots of a quartic; between two of them the integrand is monotone, and
Gauss-Legendre on pieces that double in length away from the peak end integrates it however
narrow the Gaussian is. Arcs longer than a full turn integrate one turn and multiply. The
tests check all of this against brute-force sums.

Every valid instance is safe here, including sigmas down to the smallest positive float and
correlations next to +-1: nothing overflows into NaN, nothing warns, and the work per segment
is bounded (no piece count grows with length / sigma).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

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
        # Imported here: scipy.special costs ~0.1 s, and every command line start loads this module.
        from scipy.special import erf, erfc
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
                mass = np.where(z0 >= 0.0, erfc(z0) - erfc(z1),
                                np.where(z1 <= 0.0, erfc(-z1) - erfc(-z0), erf(z1) - erf(z0)))
                add = self.h[i] * np.exp(-0.5 * q_min) * _SQRT_HALF_PI * sig_line * np.maximum(mass, 0.0)
                ok = (length > 0) & (sig_line > 0) & np.isfinite(s_star) & (q_min < Q_ZERO) & np.isfinite(add)
                out = out + np.where(ok, add, 0.0)
        return out


# ----------------------------------------------------------------------------- lines


def _line_gaussian(field: Field, i: int, seg: Seg, length: float) -> float:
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


# ----------------------------------------------------------------------------- arcs


class _ArcGauss:
    """Gaussian i seen along the circle of an arc: q as a function of the turned angle phi.

    With the circle's centre at offset (e1, e2) from the Gaussian (principal axes) and the
    position angle chi = chi0 + k phi: q = ((e1 + r cos chi) / S1)^2 + ((e2 + r sin chi) / S2)^2,
    evaluated as Qt / S2^2 with Qt = K (e1 + r cos chi)^2 + (e2 + r sin chi)^2, K = (S2 / S1)^2.
    """

    def __init__(self, field: Field, i: int, seg: Seg):
        ct, st = float(field.ct[i]), float(field.st[i])
        acx, acy = seg.center()
        ex, ey = acx - float(field.cx[i]), acy - float(field.cy[i])
        self.e1, self.e2 = ex * ct + ey * st, -ex * st + ey * ct
        self.r = seg.radius
        self.k = seg.k
        self.chi0 = (seg.theta - seg.k * math.pi / 2.0) - math.atan2(st, ct)
        self.s1, self.s2 = float(field.sig_max[i]), float(field.sig_min[i])
        ratio = self.s2 / self.s1
        self.kk = ratio * ratio
        self.s2sq = self.s2 * self.s2  # 0 only below ~1e-162
        self.h = float(field.h[i])

    def qt(self, phi: np.ndarray | float) -> np.ndarray:
        chi = self.chi0 + self.k * np.asarray(phi, dtype=float)
        a = self.e1 + self.r * np.cos(chi)
        b = self.e2 + self.r * np.sin(chi)
        return self.kk * a * a + b * b

    def dist(self, phi: float) -> float:
        """Distance from the Gaussian's centre to the circle's point at angle phi."""
        chi = self.chi0 + self.k * phi
        return math.hypot(self.e1 + self.r * math.cos(chi), self.e2 + self.r * math.sin(chi))

    def _f(self, chi: float) -> tuple[float, float]:
        """dQt/dchi / (2 r) and its derivative in chi."""
        c, s = math.cos(chi), math.sin(chi)
        f = self.e2 * c - self.kk * self.e1 * s + self.r * (1.0 - self.kk) * s * c
        df = -self.e2 * s - self.kk * self.e1 * c + self.r * (1.0 - self.kk) * (c * c - s * s)
        return f, df

    def value(self, phi: np.ndarray) -> np.ndarray:
        """h exp(-q / 2) at angles phi."""
        qt = self.qt(phi)
        with np.errstate(over="ignore", under="ignore"):
            q = qt / self.s2sq if self.s2sq > 0.0 else np.where(qt == 0.0, 0.0, np.inf)
            return self.h * np.exp(-0.5 * q)

    def q(self, phi: float) -> float:
        chi = self.chi0 + self.k * phi
        a = self.e1 + self.r * math.cos(chi)
        b = self.e2 + self.r * math.sin(chi)
        qt = self.kk * a * a + b * b
        if self.s2sq == 0.0:
            return 0.0 if qt == 0.0 else math.inf
        return qt / self.s2sq

    def critical_angles(self) -> list[float]:
        """Angles phi in [0, 2 pi) where dQt/dphi = 0 (the roots of a quartic in e^{i chi})."""
        # The equation is homogeneous in (e1, e2, r): scale them to at most 1 first.
        unit = max(abs(self.e1), abs(self.e2), self.r)
        if not (unit > 0.0 and math.isfinite(unit)):
            return []
        e1, e2, r = self.e1 / unit, self.e2 / unit, self.r / unit
        lead = r * (1.0 - self.kk)
        coef = np.array([lead, 2j * e2 - 2 * self.kk * e1, 0.0, 2j * e2 + 2 * self.kk * e1, -lead])
        top = float(np.max(np.abs(coef)))
        if not top > 0.0:
            return []  # concentric and isotropic: q is constant
        coef = coef / top
        nz = np.nonzero(np.abs(coef) > 1e-14)[0]
        if nz.size < 2:
            return []
        coef = coef[nz[0] : nz[-1] + 1]
        try:
            roots = np.roots(coef)
        except np.linalg.LinAlgError:
            return []
        out = []
        for z in roots:
            mod = abs(z)
            if not (math.isfinite(mod) and abs(mod - 1.0) < 0.05):
                continue
            chi = math.atan2(z.imag, z.real)
            out.append((self.k * (chi - self.chi0)) % _TWO_PI)
            # Newton polish in chi (roots near a tangency are inaccurate); keep both.
            c = chi
            for _ in range(4):
                f, df = self._f(c)
                if df == 0.0 or not math.isfinite(df):
                    break
                nxt = c - f / df
                if not math.isfinite(nxt) or abs(nxt - chi) > 0.1:
                    break
                c = nxt
            if c != chi:
                out.append((self.k * (c - self.chi0)) % _TWO_PI)
        return out


def _graded(g: _ArcGauss, peak: float, other: float) -> float:
    """Integral over phi between `peak` (the lower-q end) and `other` of h exp(-q / 2) dphi.

    q is monotone between them. The first piece is the width over which q rises by 1 (found by
    bisection on its binary exponent, so a spike of any width is resolved); each next piece
    doubles, halved until q rises by at most RISE_MAX over it, and is at most pi / 8. Pieces
    stop once q has risen so far that the rest cannot matter against the first piece.
    """
    span = abs(other - peak)
    if not span > 0.0:
        return 0.0
    direction = 1.0 if other > peak else -1.0
    q0 = g.q(peak)
    if not q0 < Q_ZERO:
        return 0.0

    def rise(d: float) -> float:
        return g.q(peak + direction * d) - q0

    if rise(span) < 1.0:
        first = span
    else:
        lo, hi = -1100, 0  # binary exponents: rise(span 2^lo) < 1 <= rise(span 2^hi)
        if rise(math.ldexp(span, lo)) >= 1.0:
            hi = lo
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if rise(math.ldexp(span, mid)) >= 1.0:
                hi = mid
            else:
                lo = mid
        first = math.ldexp(span, hi)
    # Beyond this rise the remaining span holds less than e^-30 of the first piece's share.
    stop = 2.0 * math.log(span / first) + 60.0
    edges = [0.0]
    step = first
    pos = 0.0
    q_pos = 0.0
    while pos < span and q_pos < stop:
        step = min(step, math.pi / 8.0, span - pos)
        while step > first and rise(pos + step) - q_pos > RISE_MAX:
            step *= 0.5
        pos = pos + step if pos + step < span else span
        edges.append(pos)
        q_pos = rise(pos)
        step *= 2.0
    e = np.array(edges)
    a, b = e[:-1], e[1:]
    mid, half = 0.5 * (a + b), 0.5 * (b - a)
    nodes = (mid[:, None] + half[:, None] * GL_NODES[None, :]).ravel()
    vals = g.value(peak + direction * nodes).reshape(a.size, -1)
    return float((vals @ GL_WEIGHTS) @ half)


def _arc_turn_integral(g: _ArcGauss, sweep: float) -> float:
    """Integral over phi in [0, sweep] (sweep <= 2 pi) of h exp(-q / 2) dphi."""
    crit = sorted(p for p in g.critical_angles() if 0.0 < p < sweep)
    cuts = [0.0, *crit, sweep]
    total = 0.0
    for a, b in zip(cuts[:-1], cuts[1:], strict=True):
        if b - a <= 0.0:
            continue
        if g.q(a) <= g.q(b):
            total += _graded(g, a, b)
        else:
            total += _graded(g, b, a)
    return total


# The smooth path: at most this many Gauss-Legendre pieces per turn-part of an arc.
SMOOTH_PIECES_MAX = 64


def _arc_smooth(field: Field, seg: Seg, sweep: float) -> tuple[float, np.ndarray]:
    """The Gaussians' integral over phi in [0, sweep] (sweep <= 2 pi) along the arc's circle,
    by Gauss-Legendre on equal pieces, for every Gaussian smooth enough there; and the indices
    of the Gaussians left for `_arc_gaussian` (too narrow for SMOOTH_PIECES_MAX pieces).

    A piece of arc length L lies within L / 2 of its midpoint, so its Mahalanobis distances
    to Gaussian g lie within rho = L / (2 sig_min) of the midpoint's, m, and q = m^2 varies
    over it by at most 4 rho max(m, rho). The pieces are short enough that this is <= RISE_MAX
    (the graded quadrature's own rule) wherever the Gaussian is within its reach (`Field.reach`,
    plus one radius); a piece wholly beyond the reach holds less than NEGLIGIBLE of the base.
    Gaussians whose whole circle is beyond the reach add nothing, as in `_arc_gaussian`.
    """
    r = seg.radius
    acx, acy = seg.center()
    dx, dy = acx - field.cx, acy - field.cy
    smin = field.sig_min
    with np.errstate(all="ignore"):
        w1 = (dx * field.ct + dy * field.st) / field.sig_max
        w2 = (-dx * field.st + dy * field.ct) / smin
        m_c = np.hypot(w1, w2)
        rho_c = r / smin
        reach = field.reach
        ok_num = np.isfinite(m_c) & np.isfinite(rho_c) & ~field.narrow
        near = ok_num & ~(m_c - rho_c > reach)
    # Gaussians with a non-finite geometry go to the careful path, which is proof against it.
    careful = np.flatnonzero(~ok_num)
    idx = np.flatnonzero(near)
    if idx.size == 0:
        return 0.0, careful
    big_m = np.minimum(m_c[idx], reach[idx]) + rho_c[idx]
    rho_max = np.minimum(2.0 / np.maximum(big_m, 1e-300), math.sqrt(RISE_MAX / 4.0))
    need = np.ceil(sweep * r / (2.0 * smin[idx] * rho_max))
    n_min = max(1, math.ceil(sweep / (math.pi / 8.0)))
    fits = need <= SMOOTH_PIECES_MAX
    careful = np.concatenate([careful, idx[~fits]])
    idx = idx[fits]
    if idx.size == 0:
        return 0.0, careful
    n = int(max(n_min, need[fits].max()))
    half = 0.5 * sweep / n
    mids = (np.arange(n) + 0.5) * (sweep / n)
    phi = (mids[:, None] + half * GL_NODES[None, :]).ravel()
    ang = (seg.theta - seg.k * math.pi / 2.0) + seg.k * phi
    px, py = acx + r * np.cos(ang), acy + r * np.sin(ang)
    ex = px[None, :] - field.cx[idx, None]
    ey = py[None, :] - field.cy[idx, None]
    ct, st = field.ct[idx, None], field.st[idx, None]
    with np.errstate(all="ignore"):
        u1 = (ex * ct + ey * st) / field.sig_max[idx, None]
        u2 = (-ex * st + ey * ct) / smin[idx, None]
        vals = field.h[idx, None] * np.exp(-0.5 * (u1 * u1 + u2 * u2))
    w = np.tile(GL_WEIGHTS, n) * half
    return float(vals.sum(axis=0) @ w), careful


def _arc_gaussians(field: Field, seg: Seg, length: float) -> float:
    """Integral of every Gaussian along the arc `seg` from 0 to `length` (any number of turns)."""
    r = seg.radius
    sweep = length / r
    if not math.isfinite(sweep):
        return 0.0
    turns = math.floor(sweep / _TWO_PI)
    rest = sweep - turns * _TWO_PI
    total = 0.0
    for part, times in ((_TWO_PI, turns), (min(rest, _TWO_PI), 1)):
        if times <= 0 or not part > 0.0:
            continue
        smooth, careful = _arc_smooth(field, seg, part)
        for i in careful:
            smooth += _arc_gaussian(field, int(i), seg, part * r) / r
        total += times * smooth
    return total * r


def _arc_gaussian(field: Field, i: int, seg: Seg, length: float) -> float:
    """Integral of Gaussian i along the arc `seg` from 0 to `length` (any number of turns)."""
    g = _ArcGauss(field, i, seg)
    r = seg.radius
    sweep = length / r
    if not math.isfinite(sweep):
        return 0.0
    # Nothing to add when the arc stays beyond the reach of the Gaussian: where its rate is
    # below NEGLIGIBLE x the base rate (every valid field has base > 0), so that what is left
    # out is at most that fraction of the path's base cost, far below the contract's 1e-3.
    # (The exact-zero reach, Q_ZERO, is ~38 sigmas: on application maps nearly every arc is
    # within it of every Gaussian, which made validation three times slower.)
    reach = float(field.reach[i]) * g.s1
    d_circle = abs(math.hypot(g.e1, g.e2) - r)
    if d_circle > reach:
        return 0.0
    if sweep < _TWO_PI:
        towards = (g.k * (math.atan2(-g.e2, -g.e1) - g.chi0)) % _TWO_PI  # phi nearest the centre
        if towards > sweep:
            if min(g.dist(0.0), g.dist(sweep)) > reach:  # the nearest point is an end
                return 0.0
    turns = math.floor(sweep / _TWO_PI)
    rest = sweep - turns * _TWO_PI
    total = 0.0
    if turns > 0:
        total += turns * _arc_turn_integral(g, _TWO_PI)
    if rest > 0.0:
        total += _arc_turn_integral(g, min(rest, _TWO_PI))
    return total * r


# ----------------------------------------------------------------------------- paths


def segment_integral(field: Field, seg: Seg, upto: float | None = None) -> float:
    """Line integral of the cost rate along `seg` from its start to arc length `upto`.

    The base rate integrates exactly, each Gaussian exactly along a line and by graded
    Gauss-Legendre between the critical points along an arc.
    """
    length = seg.length if upto is None else min(max(upto, 0.0), seg.length)
    if not length > 0.0:
        return 0.0
    total = field.base * length
    if field.uniform:
        return total
    if seg.k == 0:
        for i in range(field.h.size):
            total += _line_gaussian(field, i, seg, length)
        return total
    return total + _arc_gaussians(field, seg, length)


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
