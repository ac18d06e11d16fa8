"""Dubins curves: against OMPL, against a slow textbook oracle, and their geometry."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.geometry.dubins import (
    WORD_TURNS,
    WORDS,
    DubinsBatch,
    dubins_all_segments,
    dubins_all_words,
    dubins_path,
    dubins_path_word,
    dubins_shortest,
)
from wamp_cli.geometry.segments import Pose, Seg

TWO_PI = 2.0 * math.pi


def random_pairs(n: int, seed: int) -> tuple[np.ndarray, ...]:
    """Pose pairs and radii: radii 0.1..5, separations from 0.01 to ~300 radii (log-uniform),
    so near pairs (CCC words, overlapping circles) and far pairs both occur; headings are not
    normalised (they range over [-pi, 3pi))."""
    rng = np.random.default_rng(seed)
    r = rng.uniform(0.1, 5.0, n)
    dist = r * 10.0 ** rng.uniform(-2.0, 2.5, n)
    ang = rng.uniform(-math.pi, math.pi, n)
    x0 = rng.uniform(-100.0, 100.0, n)
    y0 = rng.uniform(-100.0, 100.0, n)
    x1 = x0 + dist * np.cos(ang)
    y1 = y0 + dist * np.sin(ang)
    t0 = rng.uniform(-math.pi, 3.0 * math.pi, n)
    t1 = rng.uniform(-math.pi, 3.0 * math.pi, n)
    return x0, y0, t0, x1, y1, t1, r


def structured_pairs(r: float = 1.5) -> tuple[np.ndarray, ...]:
    """Poses on a grid of multiples of r/2 with headings in multiples of pi/4: full of exactly
    tangent, coincident and collinear turning circles (the rounding-sensitive cases)."""
    xs = np.arange(-4, 5) * (r / 2.0)
    hs = np.arange(8) * (math.pi / 4.0)
    x1, y1, t0, t1 = (a.ravel() for a in np.meshgrid(xs, xs, hs, hs, indexing="ij"))
    zero = np.zeros_like(x1)
    return zero, zero, t0, x1, y1, t1, np.full_like(x1, r)


def wrap(a: float) -> float:
    """Angle difference folded into [-pi, pi)."""
    return (a + math.pi) % TWO_PI - math.pi


# --------------------------------------------------------------------------- slow oracle


def _m2p(a: float) -> float:
    return a % TWO_PI


def oracle_words(x0, y0, t0, x1, y1, t1, r) -> list[float]:
    """Scalar textbook formulas (LaValle 15.3.1 / Shkel & Lumelsky, normalised d, alpha, beta):
    the length of each word in WORDS order, inf where it does not exist."""
    dx, dy = x1 - x0, y1 - y0
    d = math.hypot(dx, dy) / r
    th = math.atan2(dy, dx)
    a, b = _m2p(t0 - th), _m2p(t1 - th)
    sa, ca, sb, cb = math.sin(a), math.cos(a), math.sin(b), math.cos(b)
    cab = math.cos(a - b)
    out = [math.inf] * 6
    # LSL
    p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb)
    if p2 >= 0.0:
        phi = math.atan2(cb - ca, d + sa - sb)
        out[0] = _m2p(phi - a) + math.sqrt(p2) + _m2p(b - phi)
    # RSR
    p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa)
    if p2 >= 0.0:
        phi = math.atan2(ca - cb, d - sa + sb)
        out[1] = _m2p(a - phi) + math.sqrt(p2) + _m2p(phi - b)
    # LSR
    p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb)
    if p2 >= 0.0:
        p = math.sqrt(p2)
        phi = math.atan2(-ca - cb, d + sa + sb) - math.atan2(-2.0, p)
        out[2] = _m2p(phi - a) + p + _m2p(phi - b)
    # RSL
    p2 = d * d - 2.0 + 2.0 * cab - 2.0 * d * (sa + sb)
    if p2 >= 0.0:
        p = math.sqrt(p2)
        phi = math.atan2(ca + cb, d - sa - sb) - math.atan2(2.0, p)
        out[3] = _m2p(a - phi) + p + _m2p(b - phi)
    # RLR
    c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0
    if abs(c) <= 1.0:
        p = TWO_PI - math.acos(c)
        t = _m2p(a - math.atan2(ca - cb, d - sa + sb) + p / 2.0)
        out[4] = t + p + _m2p(a - b - t + p)
    # LRL
    c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0
    if abs(c) <= 1.0:
        p = TWO_PI - math.acos(c)
        t = _m2p(-a + math.atan2(cb - ca, d + sa - sb) + p / 2.0)
        out[5] = t + p + _m2p(b - a - t + p)
    return [v * r for v in out]


def test_batch_matches_slow_oracle() -> None:
    args = random_pairs(3000, seed=11)
    got = dubins_all_words(*args)
    best = dubins_shortest(*args)
    for i in range(len(args[0])):
        ref = np.array(oracle_words(*(float(a[i]) for a in args)))
        assert np.array_equal(np.isfinite(got[i]), np.isfinite(ref)), i
        ok = np.isfinite(ref)
        np.testing.assert_allclose(got[i][ok], ref[ok], rtol=1e-9, atol=1e-9 * args[6][i])
        assert best.length[i] == pytest.approx(ref.min(), rel=1e-9)
        srt = np.sort(ref)
        if srt[1] - srt[0] > 1e-6 * srt[0]:  # no near-tie: the word must agree too
            assert best.word[i] == int(np.argmin(ref))


# --------------------------------------------------------------------------- OMPL


def ompl_lengths(args: tuple[np.ndarray, ...]) -> np.ndarray:
    ob = pytest.importorskip("ompl.base")
    x0, y0, t0, x1, y1, t1, r = args
    out = np.empty(len(x0))
    space = None
    radius = None
    for i in range(len(x0)):
        if r[i] != radius:  # one state space (and two states) per radius, states reused
            radius = r[i]
            space = ob.DubinsStateSpace(float(radius))
            a, b = space.allocState(), space.allocState()
        a.setX(float(x0[i]))
        a.setY(float(y0[i]))
        a.setYaw(float(t0[i]))
        b.setX(float(x1[i]))
        b.setY(float(y1[i]))
        b.setYaw(float(t1[i]))
        out[i] = space.distance(a, b)
    return out


def test_ompl_reports_distance_units() -> None:
    ob = pytest.importorskip("ompl.base")
    space = ob.DubinsStateSpace(2.0)
    a, b = space.allocState(), space.allocState()
    a.setX(0.0)
    a.setY(0.0)
    a.setYaw(0.0)
    b.setX(0.0)
    b.setY(4.0)
    b.setYaw(math.pi)  # a left half-turn on a circle of radius 2
    assert space.distance(a, b) == pytest.approx(2.0 * math.pi)
    assert float(dubins_shortest(0, 0, 0, 0, 4, math.pi, 2.0).length) == pytest.approx(2 * math.pi)


def test_shortest_matches_ompl_on_random_pairs() -> None:
    n = 12_000
    args = random_pairs(n, seed=7)
    ours = dubins_shortest(*args)
    ref = ompl_lengths(args)
    rel = np.abs(ours.length - ref) / np.maximum(ref, 1e-12 * args[6])
    assert rel.max() < 1e-9, (rel.max(), int(rel.argmax()))
    # The sample exercises every word, CCC included.
    assert np.all(np.bincount(ours.word, minlength=6) > 100)


def test_never_longer_than_ompl_on_structured_pairs() -> None:
    """On exact tangencies our tolerances may admit a word OMPL's strict tests reject, so we
    may be shorter there, never longer; elsewhere the two agree."""
    args = structured_pairs()
    ours = dubins_shortest(*args).length
    ref = ompl_lengths(args)
    assert np.all(ours <= ref + 1e-9 * args[6])
    assert np.mean(np.abs(ours - ref) <= 1e-9 * args[6]) > 0.99


# --------------------------------------------------------------------------- geometry


def check_reaches(segs: list[Seg], start: Pose, end: Pose, radius: float) -> None:
    scale = max(radius, abs(end.x), abs(end.y), abs(start.x), abs(start.y))
    p = start
    for s in segs:
        assert s.length > 0.0
        assert (s.x, s.y, s.theta) == (p.x, p.y, p.theta)
        assert s.radius == (radius if s.k else 0.0)
        p = s.end()
    assert math.hypot(p.x - end.x, p.y - end.y) <= 1e-9 * scale
    assert abs(wrap(p.theta - end.theta)) <= 1e-9


def test_chained_segments_reach_the_end_pose() -> None:
    args = random_pairs(2000, seed=3)
    best = dubins_shortest(*args)
    allw = dubins_all_words(*args)
    for i in range(len(args[0])):
        x0, y0, t0, x1, y1, t1, r = (float(a[i]) for a in args)
        start, end = Pose(x0, y0, t0), Pose(x1, y1, t1)
        segs = dubins_path(start, end, r)
        check_reaches(segs, start, end, r)
        assert sum(s.length for s in segs) == pytest.approx(best.length[i], rel=1e-12)
        for w in range(6):
            if not np.isfinite(allw[i, w]):
                with pytest.raises(ValueError):
                    dubins_path_word(start, end, r, w)
                continue
            segs = dubins_path_word(start, end, r, WORDS[w])
            check_reaches(segs, start, end, r)
            it = iter(WORD_TURNS[w])  # the pieces kept are a subsequence of the word's turns
            assert all(any(k == kw for kw in it) for k in (s.k for s in segs))


def test_structured_pairs_are_finite_and_reach_the_end() -> None:
    args = structured_pairs()
    segs_all = dubins_all_segments(*args)
    assert not np.any(np.isnan(segs_all))
    assert np.all(segs_all >= 0.0)
    best = dubins_shortest(*args)
    assert np.all(np.isfinite(best.length))
    for i in range(0, len(args[0]), 7):
        x0, y0, t0, x1, y1, t1, r = (float(a[i]) for a in args)
        start, end = Pose(x0, y0, t0), Pose(x1, y1, t1)
        check_reaches(dubins_path(start, end, r), start, end, r)
        for w in np.flatnonzero(np.isfinite(segs_all[i, :, 0])):
            check_reaches(dubins_path_word(start, end, r, int(w)), start, end, r)


@pytest.mark.parametrize("radius", [0.1, 1.0, 4.5])
@pytest.mark.parametrize("theta", [0.0, 1.0, -2.5, 7.0])
def test_start_equals_end(radius: float, theta: float) -> None:
    p = Pose(3.0, -4.0, theta)
    b = dubins_shortest(p.x, p.y, p.theta, p.x, p.y, p.theta, radius)
    assert float(b.length) == 0.0
    assert dubins_path(p, p, radius) == []
    # The same heading written a turn apart is still the same pose.
    q = Pose(p.x, p.y, theta + TWO_PI)
    assert float(dubins_shortest(p.x, p.y, p.theta, q.x, q.y, q.theta, radius).length) < 1e-12


@pytest.mark.parametrize("theta", [0.0, 0.3, 2.0, -1.2])
def test_straight_line(theta: float) -> None:
    start = Pose(1.0, 2.0, theta)
    end = Pose(1.0 + 7.5 * math.cos(theta), 2.0 + 7.5 * math.sin(theta), theta)
    segs = dubins_path(start, end, 2.0)
    assert len(segs) == 1 and segs[0].k == 0
    assert segs[0].length == pytest.approx(7.5, rel=1e-12)
    check_reaches(segs, start, end, 2.0)


@pytest.mark.parametrize("k", [1, -1])
@pytest.mark.parametrize("turn", [math.pi / 2, math.pi, 1.3])
def test_pure_circle_turn(k: int, turn: float) -> None:
    r = 2.5
    start = Pose(1.0, -1.0, 0.4)
    end = Seg(start.x, start.y, start.theta, r * turn, k, r).end()
    segs = dubins_path(start, end, r)
    assert len(segs) == 1 and segs[0].k == k
    assert segs[0].length == pytest.approx(r * turn, rel=1e-12)
    check_reaches(segs, start, end, r)


def test_tangent_circles_are_handled() -> None:
    r = 1.0
    # Start-left and end-right circles touch (LSR's straight piece has zero length); the
    # right circles are 4r apart (RLR's middle arc is exactly pi).
    lengths = dubins_all_words(0.0, 0.0, 0.0, 0.0, 2.0, math.pi, r)
    assert np.isfinite(lengths[WORDS.index("LSR")])
    assert np.isfinite(lengths[WORDS.index("RLR")])
    assert float(dubins_shortest(0.0, 0.0, 0.0, 0.0, 2.0, math.pi, r).length) == pytest.approx(
        math.pi
    )


# --------------------------------------------------------------------------- API


def test_broadcasting_and_shapes() -> None:
    b = dubins_shortest(0.0, 0.0, 0.0, 5.0, 1.0, 1.0, 1.0)
    assert isinstance(b, DubinsBatch)
    assert b.length.shape == () and b.word.shape == () and b.seg_lengths.shape == (3,)
    xs = np.linspace(-3.0, 3.0, 5)
    g = dubins_shortest(
        0.0, 0.0, 0.0, xs[:, None], xs[None, :], 0.5, np.array([1.0, 2.0, 1.0, 2.0, 1.0])
    )
    assert g.length.shape == (5, 5) and g.seg_lengths.shape == (5, 5, 3)
    assert np.issubdtype(g.word.dtype, np.integer)
    np.testing.assert_allclose(g.seg_lengths.sum(axis=-1), g.length, rtol=1e-14)
    allw = dubins_all_words(0.0, 0.0, 0.0, xs[:, None], xs[None, :], 0.5, 1.0)
    assert allw.shape == (5, 5, 6)
    assert dubins_all_segments(0.0, 0.0, 0.0, xs, 1.0, 0.5, 1.0).shape == (5, 6, 3)


def test_all_words_and_shortest_agree() -> None:
    args = random_pairs(5000, seed=5)
    allw = dubins_all_words(*args)
    best = dubins_shortest(*args)
    assert np.all(np.isfinite(allw[:, :2]))  # LSL and RSR always exist
    assert np.any(np.isinf(allw[:, 2:]))  # the others sometimes do not
    np.testing.assert_array_equal(allw.min(axis=1), best.length)
    np.testing.assert_array_equal(np.argmin(allw, axis=1), best.word)
    # Never shorter than the straight-line distance.
    dist = np.hypot(args[3] - args[0], args[4] - args[1])
    assert np.all(best.length >= dist * (1.0 - 1e-12))


def test_scale_invariance() -> None:
    x0, y0, t0, x1, y1, t1, _ = random_pairs(1000, seed=9)
    unit = dubins_shortest(x0, y0, t0, x1, y1, t1, 1.0)
    big = dubins_shortest(3.0 * x0, 3.0 * y0, t0, 3.0 * x1, 3.0 * y1, t1, 3.0)
    np.testing.assert_allclose(big.length, 3.0 * unit.length, rtol=1e-9)


def test_invalid_input() -> None:
    with pytest.raises(ValueError):
        dubins_shortest(0, 0, 0, 1, 1, 0, 0.0)
    with pytest.raises(ValueError):
        dubins_shortest(0, 0, 0, 1, 1, 0, np.array([1.0, -1.0]))
    with pytest.raises(ValueError):
        dubins_shortest(0, 0, math.nan, 1, 1, 0, 1.0)
    with pytest.raises(ValueError):
        dubins_path_word(Pose(0, 0, 0), Pose(5, 0, 0), 1.0, "LSX")
    with pytest.raises(ValueError):
        dubins_path_word(Pose(0, 0, 0), Pose(5, 0, 0), 1.0, 6)
    # RSL where the start's right circle and the end's left circle overlap: no such word.
    start, end = Pose(0.0, 0.0, 0.0), Pose(0.5, -1.5, 0.0)
    assert math.isinf(dubins_all_words(0.0, 0.0, 0.0, 0.5, -1.5, 0.0, 1.0)[WORDS.index("RSL")])
    with pytest.raises(ValueError):
        dubins_path_word(start, end, 1.0, "RSL")
