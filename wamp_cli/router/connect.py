"""Dubins connections of a leg: start pose -> smoothed path -> waypoint (paper, "Smoothing").

A candidate leg is: the Dubins curve from the leg's start pose to the smoothed path at arc
length sigma_s, the smoothed path up to sigma_e, and the Dubins curve from there to a target
pose inside the waypoint (a point of the circle, a heading in the range). The connection
distances (sigma_s from the start, Lambda - sigma_e from the end, in turn radii) are tried from
`RouterParams.connect`; target points are the centre and points towards the approach; headings
are samples of the waypoint's range plus the natural ones (straight in from the connection
point, the smoothed path's own heading, towards the next leg), each clamped into the range.
Direct Dubins curves from the start pose to each target pose (no smoothed path) and, when the
start pose already achieves the waypoint, staying put (an empty leg) are candidates too.

Every Dubins word is scored (a shorter word may hit a keep-out that a longer one misses), all at
once with NumPy. The score is the estimated cost integral (Dubins pieces: length x mean rate at
their ends and chord midpoint; the smoothed part: its sampled cumulative cost), plus
time_weight x base x length, plus the estimated cost of the extension the leg will need (the
smoothed path's cheapest sampled rate x the missing length), plus next_weight x the estimated
egress: the cheapest Dubins connection from the target pose to a point of the next leg's grid
path plus the pre-computed cost-to-go from there (ingress and egress considered together).

Keep-out and map checks are exact, and run lazily, only on candidates taken in score order (or
length order, when looking for the fastest flyable leg).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from ..geometry.angles import heading_in_range_deg, range_width_deg
from ..geometry.dubins import WORD_TURNS, dubins_all_segments
from ..geometry.segments import Pose, Seg
from .pieces import Clearance, Piece, RateField, fractions, pieces_of, rechain
from .smoothing import Smoothed

LEN_RTOL = 1e-9  # a leg this much (relative) too long still lands within the position tolerance


@dataclass(frozen=True)
class LegGoal:
    """The waypoint a leg flies to."""

    j: int
    cx: float
    cy: float
    radius: float
    lo: float  # heading range, degrees
    hi: float

    @property
    def any_heading(self) -> bool:
        return range_width_deg(self.lo, self.hi) >= 360.0

    def achieved_by(self, p: Pose, slack: float) -> bool:
        inside = math.hypot(p.x - self.cx, p.y - self.cy) <= max(self.radius - slack, 0.0) + (
            slack * 0.1 if self.radius == 0.0 else 0.0
        )
        return inside and heading_in_range_deg(math.degrees(p.theta), self.lo, self.hi)


@dataclass(frozen=True)
class Egress:
    """Points on the next leg's grid path, with headings and the grid cost/length to go."""

    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray
    rem_cost: np.ndarray
    rem_len: np.ndarray
    # The next waypoint and the next leg's required length (for the feasibility penalty).
    next_cx: float = math.nan
    next_cy: float = math.nan
    next_radius: float = 0.0
    next_need: float = math.inf


@dataclass
class Built:
    """A candidate leg, flown from the start pose, checked clear."""

    pieces: list[Piece]
    segs: list[Seg]
    length: float
    score: float
    kind: str


def clamp_heading(theta: np.ndarray, goal: LegGoal) -> np.ndarray:
    """Headings (radians) moved to the nearer end of the waypoint's range when outside it."""
    theta = np.asarray(theta, dtype=float)
    if goal.any_heading:
        return theta
    width = range_width_deg(goal.lo, goal.hi)
    off = np.mod(np.degrees(theta) - goal.lo, 360.0)
    inside = off <= width
    to_hi = off - width
    to_lo = 360.0 - off
    lo_r, hi_r = math.radians(goal.lo), math.radians(goal.lo + width)
    return np.where(inside, theta, np.where(to_lo < to_hi, lo_r, hi_r))


def heading_samples(goal: LegGoal, n: int) -> np.ndarray:
    """n headings (radians) over the range: any -> evenly around; else both ends and between."""
    width = range_width_deg(goal.lo, goal.hi)
    if width >= 360.0:
        return np.radians(goal.lo + 360.0 * np.arange(n) / n)
    if n == 1 or width == 0.0:
        return np.radians(np.array([goal.lo + 0.5 * width]))
    return np.radians(goal.lo + width * np.arange(n) / (n - 1))


def target_points(goal: LegGoal, ax: float, ay: float, n: int,
                  towards: tuple[float, float] | None = None) -> np.ndarray:
    """Points inside the waypoint circle to aim at.

    The centre, then points towards the approach point (ax, ay) (0.5 and 0.9 of the radius, then
    rotated ones), and, when the next waypoint's centre `towards` is known, points of the chord
    that the line from the approach point to it cuts through the circle (shrunk to 0.9 r): the
    arrival points that are on the way.
    """
    pts = [(goal.cx, goal.cy)]
    R = goal.radius
    if R > 0.0 and n > 1:
        spec = [(0.5, 0.0), (0.9, 0.0), (0.9, 0.5), (0.9, -0.5), (0.6, 0.9), (0.6, -0.9)]
        ux, uy = ax - goal.cx, ay - goal.cy
        base = math.atan2(uy, ux) if (ux or uy) else 0.0
        for rho, rot in spec[: n - 1]:
            a = base + rot
            pts.append((goal.cx + rho * R * math.cos(a), goal.cy + rho * R * math.sin(a)))
        if towards is not None:
            dx, dy = towards[0] - ax, towards[1] - ay
            ll = math.hypot(dx, dy)
            if ll > 0.0:
                dx, dy = dx / ll, dy / ll
                # Closest point of the line to the centre, and the chord's half length.
                u = (goal.cx - ax) * dx + (goal.cy - ay) * dy
                px, py = ax + u * dx, ay + u * dy
                off = math.hypot(px - goal.cx, py - goal.cy)
                rr = 0.9 * R
                if off < rr:
                    half = math.sqrt(rr * rr - off * off)
                    for f in (0.0, -0.6, 0.6)[: max(1, n - 1)]:
                        pts.append((px + f * half * dx, py + f * half * dy))
                else:
                    pts.append((goal.cx + rr * (px - goal.cx) / off,
                                goal.cy + rr * (py - goal.cy) / off))
    return np.array(pts, dtype=float)


CHORD_SAMPLES_MAX = 64


def _approx_cost(fld: RateField, length: np.ndarray, x0, y0, x1, y1) -> np.ndarray:
    """Length x mean rate at points along the chord, about one per grid cell (3 to 64).

    Three points (ends and midpoint) were once enough on smooth fields, but on a maze they can
    all fall between the walls, scoring a straight line through every wall as cheap.
    """
    x0, y0, x1, y1 = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (x0, y0, x1, y1)))
    cell = getattr(fld, "cell", None)
    chord = float(np.max(np.hypot(x1 - x0, y1 - y0), initial=0.0))
    m = 3 if not cell else int(min(CHORD_SAMPLES_MAX, max(3, math.ceil(chord / cell) + 1)))
    t = fractions(m).reshape((m,) + (1,) * x0.ndim)
    xs = x0[None] + (x1 - x0)[None] * t
    ys = y0[None] + (y1 - y0)[None] * t
    return length * fld.rate(xs, ys).mean(axis=0)


def _finite_score(score: np.ndarray, length: np.ndarray) -> np.ndarray:
    """Scores with inf wherever the word does not exist (length inf) or the score is NaN."""
    with np.errstate(invalid="ignore"):
        return np.where(np.isfinite(length) & ~np.isnan(score), score, np.inf)


def _word_pieces(word: int, lengths: Sequence[float], radius: float) -> list[Piece]:
    return [(k, radius, float(ln)) for k, ln in zip(WORD_TURNS[word], lengths, strict=True)
            if ln > 1e-12 * radius]


class CandidateSet:
    """All candidates of one leg, scored; built and checked lazily."""

    def __init__(
        self,
        *,
        fld: RateField,
        clearance: Clearance,
        start: Pose,
        goal: LegGoal,
        radius: float,
        smoothed: Sequence[Smoothed],
        egress: Egress | None,
        connect: Sequence[float],
        n_headings: int,
        n_targets: int,
        time_weight: float,
        next_weight: float,
        pos_tol: float,
        max_checks: int,
    ):
        self.fld, self.clr, self.start, self.goal, self.r = fld, clearance, start, goal, radius
        self.smoothed = list(smoothed)
        self.egress = egress
        self.connect = np.asarray(sorted(set(connect)), dtype=float) * radius
        self.nh, self.nt = n_headings, n_targets
        self.tw, self.nw = time_weight, next_weight
        self.pos_tol = pos_tol
        self.max_checks = max_checks
        rates = [s.min_rate for s in self.smoothed if math.isfinite(s.min_rate)]
        rates.append(float(fld.rate(np.array([start.x]), np.array([start.y]))[0]))
        self.loop_rate = min(rates)
        self.coef_len = self.tw - self.loop_rate  # per-length score weight (extension included)
        # Score per unit of length by which the next leg would be late (ranks such poses last).
        self.late_penalty = 100.0 * fld.max_rate()
        self._score: list[np.ndarray] = []
        self._length: list[np.ndarray] = []
        self._build: list = []  # per block: function(index) -> list[Piece] | None
        self._memo: dict[tuple[int, int], Built | None] = {}
        with np.errstate(invalid="ignore"):  # inf lengths of absent words give inf - inf
            self._direct()
            for s in self.smoothed:
                if s.length > 0.0:
                    self._via(s)
            self._stay()
        if self._score:
            self.score = np.concatenate(self._score)
            self.length = np.concatenate(self._length)
            sizes = [len(a) for a in self._score]
            self.block_start = np.concatenate([[0], np.cumsum(sizes)])
        else:
            self.score = self.length = np.zeros(0)
            self.block_start = np.zeros(1, dtype=np.int64)
        self.checked = 0

    # ------------------------------------------------------------------ scoring blocks

    def _egress_cost(self, px: np.ndarray, py: np.ndarray, at: np.ndarray, th: np.ndarray) -> np.ndarray:
        """Estimated cost of leaving each pose (px[at], py[at], th) for the next leg.

        `px`, `py` are the distinct arrival points and `at` (the shape of `th`) indexes them:
        many headings share a point, and the chords' rates depend only on the point.
        The cheapest of: Dubins curve to a point of the next leg's grid path (length x rate)
        plus the grid cost to go from there; plus a steep penalty per unit of length by which
        the next leg would be late (straight-in Dubins curve to the next waypoint's centre
        less its radius, against the next leg's required length). One Dubins batch for all.
        """
        shape = np.shape(th)
        if self.egress is None:
            return np.zeros(shape)
        e = self.egress
        at = np.asarray(at).reshape(-1)
        x, y, th = px[at], py[at], np.asarray(th, dtype=float).reshape(-1)
        q = e.x.size
        check_late = math.isfinite(e.next_need) and math.isfinite(e.next_cx)
        xe = np.concatenate([e.x, [e.next_cx if check_late else e.x[0]]])
        ye = np.concatenate([e.y, [e.next_cy if check_late else e.y[0]]])
        te = np.broadcast_to(np.concatenate([e.theta, [0.0]]), (x.size, q + 1)).copy()
        if check_late:
            te[:, q] = np.arctan2(e.next_cy - y, e.next_cx - x)
        ln = dubins_all_segments(x[:, None], y[:, None], th[:, None], xe[None, :], ye[None, :], te,
                                 self.r).sum(axis=-1).min(axis=-1)
        out = np.zeros(x.size)
        if self.nw > 0.0:
            rate = _approx_cost(self.fld, 1.0, px[:, None], py[:, None], e.x[None, :], e.y[None, :])
            tot = ln[:, :q] * rate[at] + e.rem_cost[None, :] + self.tw * (ln[:, :q] + e.rem_len[None, :])
            out += self.nw * tot.min(axis=1)
        if check_late:
            late = np.maximum(ln[:, q] - e.next_radius - e.next_need, 0.0)
            out += self.late_penalty * late
        return out.reshape(shape)

    def _towards(self) -> tuple[float, float] | None:
        e = self.egress
        if e is None or not math.isfinite(e.next_cx):
            return None
        return (e.next_cx, e.next_cy)

    def _headings_for(self, fx: np.ndarray, fy: np.ndarray, fth: np.ndarray,
                      tx: np.ndarray, ty: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Arrival headings per (from-point, target), and their egress estimates.

        Headings are the range samples plus "towards the next leg" (the same for every
        from-point), then "straight in from the from-point", "along the way from the
        from-point to the next waypoint" and the two turn-then-straight arrival headings (per
        from-point); the egress estimate depends only on
        the arrival pose, so it is evaluated once for the shared headings. Shapes: both
        fx.shape + (targets, nh + 5).
        """
        base = heading_samples(self.goal, self.nh)
        nt = tx.size
        shared = [np.broadcast_to(base, (nt, base.size))]
        if self.egress is not None and len(self.egress.x):
            nxt = np.arctan2(self.egress.y[0] - ty, self.egress.x[0] - tx)
        else:
            nxt = np.arctan2(ty - float(np.mean(fy)), tx - float(np.mean(fx)))
        shared.append(clamp_heading(nxt, self.goal)[:, None])
        hs = np.concatenate(shared, axis=1)  # (t, ns)
        fx, fy, fth = fx[..., None], fy[..., None], fth[..., None]
        straight = np.arctan2(ty - fy, tx - fx)
        tow = self._towards()
        if tow is not None:
            way = np.broadcast_to(np.arctan2(tow[1] - fy, tow[0] - fx), straight.shape)
        else:
            way = np.broadcast_to(fth, straight.shape)
        # Turn then fly straight (the fastest way to a point when the arrival heading is free):
        # arrive along the tangent from the left / right turning circle of the from-pose.
        cs = []
        for k in (1, -1):
            cx = fx - k * self.r * np.sin(fth)
            cy = fy + k * self.r * np.cos(fth)
            d = np.hypot(tx - cx, ty - cy)
            ratio = np.clip(self.r / np.maximum(d, 1e-300), 0.0, 1.0)
            cs.append(np.where(d > self.r, np.arctan2(ty - cy, tx - cx) + k * np.arcsin(ratio),
                               straight))
        he = clamp_heading(np.stack([straight, way, *cs], axis=-1), self.goal)  # (..., t, 4)
        point = np.arange(nt)[:, None]  # each heading's arrival point
        eg = self._egress_cost(tx, ty, np.concatenate([np.broadcast_to(point, hs.shape).ravel(),
                                                       np.broadcast_to(point, he.shape).ravel()]),
                               np.concatenate([hs.ravel(), he.ravel()]))
        eg_s = eg[: hs.size].reshape(hs.shape)
        eg_e = eg[hs.size :].reshape(he.shape)
        lead = straight.shape[:-1]
        H = np.concatenate([np.broadcast_to(hs, lead + hs.shape), he], axis=-1)
        EG = np.concatenate([np.broadcast_to(eg_s, lead + eg_s.shape), eg_e], axis=-1)
        return H, EG

    def _add(self, score: np.ndarray, length: np.ndarray, build) -> None:
        ok = np.isfinite(score) & np.isfinite(length)
        idx = np.flatnonzero(ok)
        self._score.append(score.ravel()[idx])
        self._length.append(length.ravel()[idx])
        self._build.append(lambda i, idx=idx: build(int(idx[i])))

    def _direct(self) -> None:
        p, g = self.start, self.goal
        T = target_points(g, p.x, p.y, self.nt, self._towards())
        tx, ty = T[:, 0], T[:, 1]
        H, eg = self._headings_for(np.array(p.x), np.array(p.y), np.array(p.theta), tx, ty)
        X, Y = tx[:, None], ty[:, None]
        segs = dubins_all_segments(p.x, p.y, p.theta, X, Y, H, self.r)  # (t, h, 6, 3)
        ln = segs.sum(axis=-1)
        cost = _approx_cost(self.fld, 1.0, p.x, p.y, X, Y)[..., None] * ln
        score = _finite_score(cost + self.coef_len * ln + eg[..., None], ln)
        shape = ln.shape

        def build(flat: int) -> list[Piece]:
            t, h, w = np.unravel_index(flat, shape)
            return _word_pieces(int(w), segs[t, h, w], self.r)

        self._add(score, ln, build)

    def _stay(self) -> None:
        if not self.goal.achieved_by(self.start, 2.0 * self.pos_tol):
            return
        eg = self._egress_cost(np.array([self.start.x]), np.array([self.start.y]), np.zeros(1, int),
                               np.array([self.start.theta]))
        self._add(eg.astype(float), np.zeros(1), lambda _i: [])

    def _via(self, s: Smoothed) -> None:
        lam = s.length
        r, g = self.r, self.goal
        sig_s = self.connect[self.connect < lam]
        sig_e = lam - self.connect[self.connect < lam]
        if sig_s.size == 0:
            return
        # Start: P -> S(sigma_s), every word.
        xs, ys, ts = s.geom.at(sig_s)
        p = self.start
        seg_a = dubins_all_segments(p.x, p.y, p.theta, xs, ys, ts, r)
        len_a = seg_a.sum(axis=-1)  # (ns, 6)
        cost_a = _approx_cost(self.fld, 1.0, p.x, p.y, xs, ys)[:, None] * len_a
        score_a = _finite_score(cost_a + self.coef_len * len_a, len_a)
        ka = min(2, 6)
        word_a = np.argsort(score_a, axis=1)[:, :ka]  # (ns, ka)
        sa = np.take_along_axis(score_a, word_a, axis=1)
        la = np.take_along_axis(len_a, word_a, axis=1)
        # End: S(sigma_e) -> target poses, every word.
        xe, ye, te = s.geom.at(sig_e)
        d = np.hypot(s.sample_xy[:, 0] - g.cx, s.sample_xy[:, 1] - g.cy)
        outside = np.flatnonzero(d >= max(g.radius, 1e-12))
        ax, ay = (s.sample_xy[outside[-1]] if outside.size else (p.x, p.y))
        T = target_points(g, float(ax), float(ay), self.nt, self._towards())
        tx, ty = T[:, 0], T[:, 1]
        H, eg = self._headings_for(xe, ye, te, tx, ty)  # (ne, t, h)
        X = np.broadcast_to(tx[None, :, None], H.shape)
        Y = np.broadcast_to(ty[None, :, None], H.shape)
        seg_b = dubins_all_segments(xe[:, None, None], ye[:, None, None], te[:, None, None],
                                    X, Y, H, r)  # (ne, t, h, 6, 3)
        len_b = seg_b.sum(axis=-1)
        rate_b = _approx_cost(self.fld, 1.0, xe[:, None], ye[:, None], tx[None, :], ty[None, :])
        cost_b = rate_b[:, :, None, None] * len_b
        score_b = _finite_score(cost_b + self.coef_len * len_b + eg[..., None], len_b)
        ne = len(sig_e)
        flat_sb = score_b.reshape(ne, -1)
        flat_lb = len_b.reshape(ne, -1)
        kb = min(6, flat_sb.shape[1])
        pick = np.concatenate([np.argsort(flat_sb, axis=1)[:, :kb],
                               np.argsort(flat_lb, axis=1)[:, :kb]], axis=1)  # (ne, 2kb)
        sb = np.take_along_axis(flat_sb, pick, axis=1)
        lb = np.take_along_axis(flat_lb, pick, axis=1)
        # Combine: (ns, ka) x (ne, 2kb) with the smoothed middle.
        S_s = sig_s[:, None, None, None]
        S_e = sig_e[None, None, :, None]
        mid_cost = s.cost_between(S_s, S_e)
        mid_len = S_e - S_s
        valid = (mid_len > 0) & s.clear_between(S_s, S_e)
        score = sa[:, :, None, None] + sb[None, None] + mid_cost + self.coef_len * mid_len
        length = la[:, :, None, None] + lb[None, None] + mid_len
        score = np.where(valid, score, np.inf)
        shape = score.shape
        b_shape = len_b.shape[1:]

        def build(flat: int) -> list[Piece]:
            i, wa_i, e, q = np.unravel_index(flat, shape)
            wa = int(word_a[i, wa_i])
            t, h, wb = np.unravel_index(int(pick[e, q]), b_shape)
            out = _word_pieces(wa, seg_a[i, wa], r)
            out += pieces_of(s.geom.slice(float(sig_s[i]), float(sig_e[e])))
            out += _word_pieces(int(wb), seg_b[e, t, h, wb], r)
            return out

        self._add(score, length, build)

    # ------------------------------------------------------------------ taking candidates

    def _get(self, flat: int) -> Built | None:
        """Build candidate `flat` of the concatenated arrays and check it (memoised)."""
        blk = int(np.searchsorted(self.block_start, flat, side="right") - 1)
        key = (blk, flat)
        if key in self._memo:
            return self._memo[key]
        self.checked += 1
        pieces = self._build[blk](flat - int(self.block_start[blk]))
        segs = rechain(self.start, pieces)
        built = None
        if self.clr.segs_ok(segs):
            built = Built(pieces, segs, float(sum(sg.length for sg in segs)),
                          float(self.score[flat]), "candidate")
        self._memo[key] = built
        return built

    def by_score(self, length_req: float, limit: int | None = None) -> Iterator[Built]:
        """Clear candidates no longer than length_req, best score first."""
        lim = self.max_checks if limit is None else limit
        ok = np.flatnonzero(self.length <= length_req * (1.0 + LEN_RTOL) + 1e-12)
        order = ok[np.argsort(self.score[ok], kind="stable")]
        for flat in order[:lim]:
            b = self._get(int(flat))
            if b is not None:
                yield b

    def by_length(self, limit: int = 200) -> Iterator[Built]:
        """Clear candidates, shortest first."""
        order = np.argsort(self.length, kind="stable")
        for flat in order[:limit]:
            b = self._get(int(flat))
            if b is not None:
                yield b

    def shortest_clear(self, limit: int = 200) -> Built | None:
        return next(self.by_length(limit), None)
