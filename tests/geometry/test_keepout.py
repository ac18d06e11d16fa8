"""Keep-out and map tests: hand-made cases and a dense-sampling oracle."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.geometry.keepout import (
    arc_hits_triangle,
    circle_meets_triangle,
    line_hits_triangle,
    point_in_triangle,
    segment_bbox,
    segment_hits_triangle,
    segment_in_map,
)
from wamp_cli.geometry.segments import Seg

TRI = [(0.0, 0.0), (10.0, 0.0), (5.0, 8.0)]
TRI_CW = [TRI[0], TRI[2], TRI[1]]
TOL = 1e-3


def _depth(tri, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Signed distance inside the triangle (positive inside): the smallest over its edges."""
    p = [np.asarray(v, dtype=float) for v in tri]
    area2 = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1])
    sign = 1.0 if area2 > 0 else -1.0
    out = np.full(np.shape(x), np.inf)
    for i in range(3):
        a, b = p[i], p[(i + 1) % 3]
        d = b - a
        cross = d[0] * (y - a[1]) - d[1] * (x - a[0])
        out = np.minimum(out, sign * cross / math.hypot(*d))
    return out


def _samples(seg: Seg, n: int) -> tuple[np.ndarray, np.ndarray]:
    x, y, _ = seg.at(np.linspace(0.0, seg.length, n))
    return x, y


def _left_arc_from(
    cx: float, cy: float, r: float, phi_from: float, phi_to: float, k: int = 1
) -> Seg:
    """The arc of the circle (cx, cy, r) from angle phi_from to phi_to, turning k."""
    x, y = cx + r * math.cos(phi_from), cy + r * math.sin(phi_from)
    theta = phi_from + k * math.pi / 2
    sweep = ((phi_to - phi_from) * k) % (2 * math.pi)
    seg = Seg(x, y, theta, r * sweep, k, r)
    assert seg.center() == pytest.approx((cx, cy))
    return seg


# ----------------------------------------------------------------------------- lines


@pytest.mark.parametrize("tri", [TRI, TRI_CW], ids=["ccw", "cw"])
def test_line_cases(tri) -> None:
    def hits(x0, y0, x1, y1):
        a = line_hits_triangle(x0, y0, x1, y1, tri, TOL)
        # Same answer through the Seg interface, and in the reverse direction.
        theta = math.atan2(y1 - y0, x1 - x0)
        b = segment_hits_triangle(Seg(x0, y0, theta, math.hypot(x1 - x0, y1 - y0)), tri, TOL)
        c = line_hits_triangle(x1, y1, x0, y0, tri, TOL)
        assert a == b == c
        return a

    assert hits(-5, 3, 15, 3)  # straight through
    assert hits(4, 2, 6, 2.5)  # entirely inside
    assert hits(5, -5, 5, 20)  # through, vertical
    assert hits(5, 4, 5, 4)  # a point inside (zero length)
    assert not hits(-5, 8, 15, 8)  # touches the apex only
    assert not hits(-5, 0, 15, 0)  # runs along the bottom edge
    assert not hits(-5, 0.0005, 15, 0.0005)  # inside by less than tol
    assert hits(-5, 0.002, 15, 0.002)  # inside by more than tol
    assert not hits(5, -5, 5, 0)  # ends on the edge
    assert not hits(5, -5, 5, 0.0009)  # ends just inside, less than tol deep
    assert hits(5, -5, 5, 0.01)  # ends inside, deeper than tol
    assert not hits(-5, 8 - 0.0005, 15, 8 - 0.0005)  # cuts the apex, shallow
    assert hits(-5, 7, 15, 7)  # cuts the apex, deep enough
    assert not hits(-3, -1, 13, -1)  # below
    assert not hits(11, 0, 11, 9)  # beside
    assert not hits(0, 0, 10, 0)  # exactly an edge


def test_line_along_slanted_edge() -> None:
    a, b = np.array(TRI[1]), np.array(TRI[2])
    d = (b - a) / np.linalg.norm(b - a)
    inward = np.array([-d[1], d[0]])
    for depth, want in ((0.0, False), (0.5 * TOL, False), (-TOL, False), (3 * TOL, True)):
        p0 = a - 2 * d + depth * inward
        p1 = b + 2 * d + depth * inward
        assert line_hits_triangle(*p0, *p1, TRI, TOL) == want, depth


def test_tiny_triangle_never_hit() -> None:
    tiny = [(0, 0), (0.001, 0), (0, 0.001)]  # inradius below tol
    assert not line_hits_triangle(-1, 0.0002, 1, 0.0002, tiny, TOL)
    assert not point_in_triangle(0.0002, 0.0002, tiny, TOL)
    assert point_in_triangle(0.0002, 0.0002, tiny, 0.0)


# ----------------------------------------------------------------------------- arcs


@pytest.mark.parametrize("k", [1, -1], ids=["left", "right"])
def test_arc_dips_in_and_out_through_one_edge(k: int) -> None:
    """A big circle whose top pokes 1 above the bottom edge y = 0; both ends below it."""
    big = [(0.0, 0.0), (100.0, 0.0), (50.0, 80.0)]
    cx, cy, r = 50.0, -100.0, 101.0  # top at y = 1
    # Ends where the circle crosses y = -1: x = 50 +- 20.
    right_end = math.atan2(99.0, 20.0)
    left_end = math.pi - right_end
    seg = (
        _left_arc_from(cx, cy, r, right_end, left_end)
        if k == 1
        else _left_arc_from(cx, cy, r, left_end, right_end, k=-1)
    )
    e = seg.end()
    assert seg.y == pytest.approx(-1) and e.y == pytest.approx(-1)
    assert not line_hits_triangle(seg.x, seg.y, e.x, e.y, big, TOL)  # the chord misses
    assert arc_hits_triangle(seg, big, TOL)
    assert segment_hits_triangle(seg, big, TOL)
    # The same arc, but only 0.0005 above the edge: within tolerance, not a hit.
    r2 = 100.0005
    a = math.asin(99.0 / r2)
    shallow = (
        _left_arc_from(cx, cy, r2, a, math.pi - a)
        if k == 1
        else _left_arc_from(cx, cy, r2, math.pi - a, a, k=-1)
    )
    assert not arc_hits_triangle(shallow, big, TOL)
    # The long way round the same circle (below) misses as well.
    other = (
        _left_arc_from(cx, cy, r, left_end, right_end)
        if k == 1
        else _left_arc_from(cx, cy, r, right_end, left_end, k=-1)
    )
    assert not arc_hits_triangle(other, big, TOL)


def test_arc_near_but_outside() -> None:
    # Circle centred beside the triangle, clearing the right edge by 0.5.
    a, b = np.array(TRI[1]), np.array(TRI[2])
    d = (b - a) / np.linalg.norm(b - a)
    outward = np.array([d[1], -d[0]])
    mid = (a + b) / 2
    r = 3.0
    c = mid + outward * (r + 0.5)
    for k in (1, -1):
        full = Seg(*(c + np.array([r, 0.0])), math.pi / 2 * k, 2 * math.pi * r, k, r)
        assert full.center() == pytest.approx(tuple(c))
        assert not arc_hits_triangle(full, TRI, TOL)
    # The same circle moved in to overlap the edge by 0.5: the full circle hits.
    c2 = mid + outward * (r - 0.5)
    full = Seg(*(c2 + np.array([r, 0.0])), math.pi / 2, 2 * math.pi * r, 1, r)
    assert arc_hits_triangle(full, TRI, TOL)


def test_full_circles() -> None:
    # Small full circle entirely inside: hits (no edge crossing at all).
    inside = Seg(5.5, 3.0, math.pi / 2, 2 * math.pi * 0.5, 1, 0.5)
    assert inside.center() == pytest.approx((5.0, 3.0))
    assert arc_hits_triangle(inside, TRI, TOL)
    # Huge full circle around the triangle, touching nothing: misses.
    around = Seg(5 + 20, 3, math.pi / 2, 2 * math.pi * 20, 1, 20.0)
    assert not arc_hits_triangle(around, TRI, TOL)
    # More than one turn, starting outside, crossing: hits.
    crossing = Seg(5.0, -2.0, 0.0, 2.5 * 2 * math.pi * 3.0, 1, 3.0)
    assert arc_hits_triangle(crossing, TRI, TOL)
    # A short piece of that circle that stays outside: misses.
    short = Seg(5.0, -2.0, 0.0, 0.5, -1, 3.0)
    assert not arc_hits_triangle(short, TRI, TOL)


# ----------------------------------------------------------------------------- map, points


def test_segment_in_map_lines() -> None:
    size = (100.0, 50.0)
    tol = 1e-4
    assert segment_in_map(Seg(1, 1, 0.3, 20), size, tol)
    assert segment_in_map(Seg(0, 0, 0.0, 100), size, tol)  # along the boundary
    assert not segment_in_map(Seg(90, 1, 0.0, 20), size, tol)
    assert not segment_in_map(Seg(10, 45, math.pi / 2, 5.001), size, tol)
    assert segment_in_map(Seg(10, 45, math.pi / 2, 5.00005), size, tol)


def test_segment_in_map_arc_bulge() -> None:
    size = (100.0, 100.0)
    tol = 1e-4
    cx, cy, r = 50.0, 90.0, 15.0  # top of the circle at y = 105
    top = _left_arc_from(cx, cy, r, math.radians(30), math.radians(150))
    e = top.end()
    for px, py in ((top.x, top.y), (e.x, e.y)):
        assert 0 <= px <= 100 and 0 <= py <= 100  # both ends inside...
    assert not segment_in_map(top, size, tol)  # ...but the bulge leaves the map
    right = _left_arc_from(cx, cy, r, math.radians(150), math.radians(30), k=-1)
    assert not segment_in_map(right, size, tol)
    bottom = _left_arc_from(cx, cy, r, math.radians(150), math.radians(30))
    assert segment_in_map(bottom, size, tol)
    # Bulges on the other three sides.
    for c, a0, a1 in (((5.0, 50.0), 120, 240), ((95.0, 50.0), -60, 60), ((50.0, 8.0), 210, 330)):
        seg = _left_arc_from(*c, 10.0, math.radians(a0), math.radians(a1))
        assert not segment_in_map(seg, size, tol)
    # Just grazing the top edge within tolerance is fine.
    graze = _left_arc_from(50.0, 100.0 - 15.0 + tol / 2, 15.0, math.radians(30), math.radians(150))
    assert segment_in_map(graze, size, tol)


def test_segment_bbox_contains_samples() -> None:
    rng = np.random.default_rng(11)
    for _ in range(200):
        k = int(rng.integers(-1, 2))
        seg = Seg(
            float(rng.uniform(-5, 5)),
            float(rng.uniform(-5, 5)),
            float(rng.uniform(-7, 7)),
            float(rng.uniform(0, 30)),
            k,
            float(rng.uniform(0.2, 6)) if k else 0.0,
        )
        x, y = _samples(seg, 4001)
        x0, y0, x1, y1 = segment_bbox(seg)
        assert x0 <= x.min() + 1e-9 and x.max() <= x1 + 1e-9
        assert y0 <= y.min() + 1e-9 and y.max() <= y1 + 1e-9
        step = seg.length / 4000
        slack = step * step / max(seg.radius, 1e-9) + 1e-9 if k else 1e-9
        assert x.min() - x0 <= slack and x1 - x.max() <= slack
        assert y.min() - y0 <= slack and y1 - y.max() <= slack


@pytest.mark.parametrize("tri", [TRI, TRI_CW], ids=["ccw", "cw"])
def test_point_in_triangle(tri) -> None:
    assert point_in_triangle(5, 3, tri)
    assert point_in_triangle(5, 3, tri, TOL)
    for v in tri:
        assert not point_in_triangle(*v, tri, TOL)
    assert not point_in_triangle(5, 0, tri, TOL)  # on an edge
    assert not point_in_triangle(5, 0.5 * TOL, tri, TOL)
    assert point_in_triangle(5, 2 * TOL, tri, TOL)
    assert not point_in_triangle(5, -0.1, tri)
    assert not point_in_triangle(20, 3, tri)
    # A negative tolerance grows the triangle.
    assert point_in_triangle(5, -0.05, tri, -0.1)
    assert not point_in_triangle(5, -0.2, tri, -0.1)


@pytest.mark.parametrize("tri", [TRI, TRI_CW], ids=["ccw", "cw"])
def test_circle_meets_triangle(tri) -> None:
    assert circle_meets_triangle(5, 3, 0, tri)  # a point inside
    assert circle_meets_triangle(5, 3, 20, tri)  # around it all
    assert circle_meets_triangle(5, -1, 1.5, tri)  # over the bottom edge
    assert not circle_meets_triangle(5, -1, 1, tri)  # touching it from outside
    assert circle_meets_triangle(5, -1, 1 + 2 * TOL, tri, TOL)
    assert not circle_meets_triangle(5, -1, 1 + 0.5 * TOL, tri, TOL)
    assert circle_meets_triangle(-1, -1, 1.5, tri)  # the corner is sqrt(2) away
    assert not circle_meets_triangle(-1, -1, 1.4, tri)
    assert not circle_meets_triangle(20, 3, 5, tri)


def test_circle_meets_triangle_against_dense_sampling() -> None:
    """Random circles: a hit has a sampled disc point inside the shrunk triangle, a miss none."""
    rng = np.random.default_rng(17)
    counts = {True: 0, False: 0}
    for _ in range(300):
        tri = _random_triangle(rng)
        x, y, r = (float(v) for v in (rng.uniform(-5, 15), rng.uniform(-5, 15), rng.uniform(0, 4)))
        rho, phi = np.sqrt(rng.uniform(0, 1, 3000)) * r, rng.uniform(0, 2 * math.pi, 3000)
        depth = _depth(tri, x + rho * np.cos(phi), y + rho * np.sin(phi)).max()
        hit = circle_meets_triangle(x, y, r, tri, TOL)
        counts[hit] += 1
        if depth > TOL + 0.05:
            assert hit, (x, y, r, tri)
        if not hit:
            assert depth <= TOL + 1e-9, (x, y, r, tri)
    assert min(counts.values()) > 30, counts


# ----------------------------------------------------------------------------- oracle


def _random_triangle(rng: np.random.Generator) -> list[tuple[float, float]]:
    c = rng.uniform(3, 7, 2)
    angles = (
        rng.uniform(0, 2 * math.pi) + np.array([0, 2, 4]) * math.pi / 3 + rng.uniform(-0.6, 0.6, 3)
    )
    radii = rng.uniform(1.5, 5, 3)
    return [
        (float(c[0] + r * math.cos(a)), float(c[1] + r * math.sin(a)))
        for a, r in zip(angles, radii, strict=True)
    ]


def test_against_dense_sampling() -> None:
    """Random segments and triangles: exact answers agree with dense samples of the depth.

    Half the cases take a tolerance near the deepest sampled point, to probe the boundary.
    """
    rng = np.random.default_rng(2024)
    n = 4000
    counts = {"hit": 0, "miss": 0}
    for case in range(1000):
        tri = _random_triangle(rng)
        cx, cy = np.mean(tri, axis=0)
        k = int(rng.integers(-1, 2))
        seg = Seg(
            float(cx + rng.uniform(-5, 5)),
            float(cy + rng.uniform(-5, 5)),
            float(rng.uniform(0, 2 * math.pi)),
            float(rng.uniform(0, 15)),
            k,
            float(rng.uniform(0.5, 8)) if k else 0.0,
        )
        x, y = _samples(seg, n)
        depth = _depth(tri, x, y)
        deepest = float(depth.max())
        step = seg.length / (n - 1)
        tol = 0.2 if case % 2 or deepest <= 0 else deepest * float(rng.uniform(0.5, 1.5))
        hit = segment_hits_triangle(seg, tri, tol)
        counts["hit" if hit else "miss"] += 1
        if deepest > 2 * tol:
            assert hit, (case, seg, tri, tol, deepest)
        if not hit:  # no sample deeper than tol
            assert deepest <= tol + 1e-9, (case, seg, tri, tol, deepest)
        else:  # some point deeper than tol; samples are `step` apart and depth is 1-Lipschitz
            assert deepest > tol - step - 1e-9, (case, seg, tri, tol, deepest)
        for i in range(0, n, 400):
            if abs(depth[i] - tol) > 1e-9:
                assert point_in_triangle(float(x[i]), float(y[i]), tri, tol) == (depth[i] > tol)
    assert counts["hit"] > 150 and counts["miss"] > 150, counts
