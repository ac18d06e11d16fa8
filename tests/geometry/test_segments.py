"""Poses and segments: the contract's arc convention, end poses, chains, vectorised look-up."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.geometry.segments import PathGeom, Pose, Seg, arc, chain, from_model, line, to_model
from wamp_cli.model import ArcSegment, LineSegment


def _random_pieces(rng: np.random.Generator, n: int) -> list[tuple[int, float, float]]:
    out = []
    for _ in range(n):
        k = int(rng.integers(-1, 2))
        out.append((k, float(rng.uniform(0.5, 5.0)), float(rng.uniform(0.0, 12.0))))
    return out


@pytest.mark.parametrize("theta", [0.0, 0.7, math.pi / 2, 2.5, -1.2, 4.0])
def test_arc_centre_convention(theta: float) -> None:
    x, y, r = 3.0, -4.0, 2.5
    left = Seg(x, y, theta, 1.0, 1, r)
    right = Seg(x, y, theta, 1.0, -1, r)
    # FORMATS.md: left centre (x - r sin t, y + r cos t), right (x + r sin t, y - r cos t).
    assert left.center() == pytest.approx((x - r * math.sin(theta), y + r * math.cos(theta)))
    assert right.center() == pytest.approx((x + r * math.sin(theta), y - r * math.cos(theta)))
    # The left centre lies to the left of the heading: cross(heading, centre - start) > 0.
    cx, cy = left.center()
    assert math.cos(theta) * (cy - y) - math.sin(theta) * (cx - x) > 0
    # Every point of the arc is on the circle.
    for seg in (left, right):
        px, py, _ = seg.at(np.linspace(0, 3 * r, 50))
        cx, cy = seg.center()
        assert np.allclose(np.hypot(px - cx, py - cy), r)


def test_end_poses() -> None:
    o = Pose(0.0, 0.0, 0.0)
    e = line(o, 5).end()
    assert (e.x, e.y, e.theta) == pytest.approx((5, 0, 0))
    e = line(Pose(1, 2, math.pi / 3), 2).end()
    assert (e.x, e.y, e.theta) == pytest.approx((2, 2 + math.sqrt(3), math.pi / 3))
    # Quarter circles of radius 2: left ends up-left, right ends down-right.
    e = arc(o, 1, 2.0, math.pi).end()
    assert (e.x, e.y, e.theta) == pytest.approx((2, 2, math.pi / 2))
    e = arc(o, -1, 2.0, math.pi).end()
    assert (e.x, e.y, e.theta) == pytest.approx((2, -2, -math.pi / 2))
    # Half circle left from heading north: ends 2r to the west, heading south.
    e = arc(Pose(10, 10, math.pi / 2), 1, 3.0, 3 * math.pi).end()
    assert (e.x, e.y) == pytest.approx((4, 10))
    assert math.cos(e.theta) == pytest.approx(0, abs=1e-12) and math.sin(e.theta) == pytest.approx(
        -1
    )
    # A full circle returns to the start.
    e = arc(Pose(1, 1, 0.3), -1, 1.5, 2 * math.pi * 1.5).end()
    assert (e.x, e.y) == pytest.approx((1, 1))
    # Zero length stays put.
    e = arc(Pose(1, 1, 0.3), 1, 1.5, 0.0).end()
    assert (e.x, e.y, e.theta) == pytest.approx((1, 1, 0.3), abs=1e-12)


def test_heading_change_and_tangent() -> None:
    rng = np.random.default_rng(0)
    for _ in range(50):
        k = int(rng.choice([-1, 1]))
        r = float(rng.uniform(0.3, 10))
        length = float(rng.uniform(0, 40))
        seg = Seg(
            float(rng.uniform(-5, 5)),
            float(rng.uniform(-5, 5)),
            float(rng.uniform(-7, 7)),
            length,
            k,
            r,
        )
        assert seg.end().theta == pytest.approx(seg.theta + k * length / r)
        # The heading is the direction of motion: finite differences of the position.
        s = np.linspace(0, length, 11)
        h = 1e-6
        x0, y0, t0 = seg.at(s)
        x1, y1, _ = seg.at(s + h)
        assert np.allclose((x1 - x0) / h, np.cos(t0), atol=1e-5)
        assert np.allclose((y1 - y0) / h, np.sin(t0), atol=1e-5)
        # Speed one: the distance between close points is the arc length between them.
        assert np.allclose(np.hypot(x1 - x0, y1 - y0), h, rtol=1e-4)


def test_chain_continuity() -> None:
    rng = np.random.default_rng(1)
    start = Pose(5.0, 6.0, 1.0)
    pieces = _random_pieces(rng, 30)
    segs = chain(start, pieces)
    assert len(segs) == len(pieces)
    assert (segs[0].x, segs[0].y, segs[0].theta) == (5.0, 6.0, 1.0)
    for (k, r, length), seg in zip(pieces, segs, strict=True):
        assert seg.k == k and seg.length == length
        assert seg.radius == (r if k else 0.0)
        assert seg.is_arc == (k != 0)
    for a, b in zip(segs, segs[1:], strict=False):
        e = a.end()
        assert (b.x, b.y) == pytest.approx((e.x, e.y), abs=1e-12)
        assert b.theta == pytest.approx(e.theta, abs=1e-12)


def test_pathgeom_at_across_boundaries() -> None:
    rng = np.random.default_rng(2)
    pieces = _random_pieces(rng, 12)
    pieces.insert(4, (1, 2.0, 0.0))  # a zero-length segment in the middle
    segs = chain(Pose(0, 0, 0.2), pieces)
    path = PathGeom(segs)
    lengths = [s.length for s in segs]
    assert path.length == pytest.approx(sum(lengths))
    bounds = np.cumsum([0.0] + lengths)
    s = np.concatenate(
        [rng.uniform(-1, path.length + 1, 500), bounds, bounds + 1e-9, bounds - 1e-9]
    )
    x, y, t = path.at(s)
    assert x.shape == y.shape == t.shape == s.shape
    assert np.all((t >= 0) & (t < 2 * math.pi))
    for si, xi, yi, ti in zip(s, x, y, t, strict=True):
        sc = min(max(si, 0.0), path.length)
        # The oracle: walk the segments one by one.
        for j, seg in enumerate(segs):
            if sc <= bounds[j + 1] or j == len(segs) - 1:
                ex, ey, et = seg.at(np.array([sc - bounds[j]]))
                break
        assert (xi, yi) == pytest.approx((ex[0], ey[0]), abs=1e-9)
        assert math.cos(ti - et[0]) == pytest.approx(1.0, abs=1e-12)
    # Scalars work, and the path ends where the last segment ends.
    e = segs[-1].end()
    x, y, _ = path.at(path.length)
    assert (x[0], y[0]) == pytest.approx((e.x, e.y))
    x, y, t = path.at(-5.0)
    assert (x[0], y[0], t[0]) == pytest.approx((0, 0, 0.2))


def test_pathgeom_empty() -> None:
    path = PathGeom([])
    assert path.length == 0.0
    with pytest.raises(ValueError):
        path.at(0.0)


def test_model_round_trip() -> None:
    rng = np.random.default_rng(4)
    for _ in range(200):
        k = int(rng.integers(-1, 2))
        seg = Seg(
            float(rng.uniform(0, 100)),
            float(rng.uniform(0, 100)),
            float(rng.uniform(-20, 20)),
            float(rng.uniform(0, 30)),
            k,
            float(rng.uniform(0.5, 5)) if k else 0.0,
        )
        m = to_model(seg)
        assert isinstance(m, ArcSegment if k else LineSegment)
        h = m.start[2]
        assert 0.0 <= h < 360.0
        assert math.cos(math.radians(h) - seg.theta) == pytest.approx(1.0, abs=1e-12)
        if k:
            assert m.turn == ("left" if k > 0 else "right")
            assert m.radius == seg.radius
        back = from_model(m)
        assert (back.x, back.y, back.length, back.k, back.radius) == (
            seg.x,
            seg.y,
            seg.length,
            seg.k,
            seg.radius,
        )
        assert 0.0 <= back.theta < 2 * math.pi + 1e-12
        e1, e2 = seg.end(), back.end()
        assert (e2.x, e2.y) == pytest.approx((e1.x, e1.y), abs=1e-9)
        again = to_model(back)
        assert again.type == m.type and again.length == m.length
        assert again.start == pytest.approx(m.start, abs=1e-9)


def test_model_heading_360_reads_as_0() -> None:
    a = from_model(LineSegment(type="line", start=(1, 2, 360), length=3))
    b = from_model(LineSegment(type="line", start=(1, 2, 0), length=3))
    ea, eb = a.end(), b.end()
    assert (ea.x, ea.y) == pytest.approx((eb.x, eb.y))
    assert to_model(a).start[2] == 0.0
    left = from_model(ArcSegment(type="arc", start=(0, 0, 90), turn="left", radius=2, length=1))
    assert left.k == 1 and left.center() == pytest.approx((-2, 0))
    right = from_model(ArcSegment(type="arc", start=(0, 0, 90), turn="right", radius=2, length=1))
    assert right.k == -1 and right.center() == pytest.approx((2, 0))
    # Headings just below 0 must not come out as 360.
    m = to_model(Seg(0, 0, -1e-17, 1.0))
    assert m.start[2] == 0.0
