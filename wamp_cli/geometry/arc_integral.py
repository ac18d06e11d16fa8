"""Gaussians integrated along circular arcs.

Along an arc the exponent of a Gaussian is a trigonometric polynomial of the angle with at most
four critical points, found as the roots of a quartic; between two of them the integrand is
monotone, and Gauss-Legendre on pieces that double in length away from the peak end integrates
it however narrow the Gaussian is. Arcs longer than a full turn integrate one turn and
multiply.
"""

from __future__ import annotations

import math

import numpy as np

from .costfield import GL_NODES, GL_WEIGHTS, Q_ZERO, RISE_MAX, Field
from .segments import Seg

TWO_PI = 2.0 * math.pi




class ArcGaussian:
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
            out.append((self.k * (chi - self.chi0)) % TWO_PI)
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
                out.append((self.k * (c - self.chi0)) % TWO_PI)
        return out


def graded_integral(g: ArcGaussian, peak: float, other: float) -> float:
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


def turn_integral(g: ArcGaussian, sweep: float) -> float:
    """Integral over phi in [0, sweep] (sweep <= 2 pi) of h exp(-q / 2) dphi."""
    crit = sorted(p for p in g.critical_angles() if 0.0 < p < sweep)
    cuts = [0.0, *crit, sweep]
    total = 0.0
    for a, b in zip(cuts[:-1], cuts[1:], strict=True):
        if b - a <= 0.0:
            continue
        if g.q(a) <= g.q(b):
            total += graded_integral(g, a, b)
        else:
            total += graded_integral(g, b, a)
    return total


# The smooth path: at most this many Gauss-Legendre pieces per turn-part of an arc.
SMOOTH_PIECES_MAX = 64


def arc_smooth_integral(field: Field, seg: Seg, sweep: float) -> tuple[float, np.ndarray]:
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


def arc_integral(field: Field, seg: Seg, length: float) -> float:
    """Integral of every Gaussian along the arc `seg` from 0 to `length` (any number of turns)."""
    r = seg.radius
    sweep = length / r
    if not math.isfinite(sweep):
        return 0.0
    turns = math.floor(sweep / TWO_PI)
    rest = sweep - turns * TWO_PI
    total = 0.0
    for part, times in ((TWO_PI, turns), (min(rest, TWO_PI), 1)):
        if times <= 0 or not part > 0.0:
            continue
        smooth, careful = arc_smooth_integral(field, seg, part)
        for i in careful:
            smooth += arc_gaussian_integral(field, int(i), seg, part * r) / r
        total += times * smooth
    return total * r


def arc_gaussian_integral(field: Field, i: int, seg: Seg, length: float) -> float:
    """Integral of Gaussian i along the arc `seg` from 0 to `length` (any number of turns)."""
    g = ArcGaussian(field, i, seg)
    r = seg.radius
    sweep = length / r
    if not math.isfinite(sweep):
        return 0.0
    # Nothing to add when the arc stays beyond the reach of the Gaussian: where its rate is
    # below NEGLIGIBLE x the base rate (every valid field has base > 0), so that what is left
    # out is at most that fraction of the path's base cost, far below the contract's 1e-3.
    # (The exact-zero reach, Q_ZERO, is about 38 sigmas: on real maps nearly every arc is
    # within it of every Gaussian.)
    reach = float(field.reach[i]) * g.s1
    d_circle = abs(math.hypot(g.e1, g.e2) - r)
    if d_circle > reach:
        return 0.0
    if sweep < TWO_PI:
        towards = (g.k * (math.atan2(-g.e2, -g.e1) - g.chi0)) % TWO_PI  # phi nearest the centre
        if towards > sweep:
            if min(g.dist(0.0), g.dist(sweep)) > reach:  # the nearest point is an end
                return 0.0
    turns = math.floor(sweep / TWO_PI)
    rest = sweep - turns * TWO_PI
    total = 0.0
    if turns > 0:
        total += turns * turn_integral(g, TWO_PI)
    if rest > 0.0:
        total += turn_integral(g, min(rest, TWO_PI))
    return total * r
