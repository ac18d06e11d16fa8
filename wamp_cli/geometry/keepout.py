"""Exact tests of segments against keep-out triangles and the map rectangle.

A point violates a keep-out when it lies strictly inside the triangle, deeper than a tolerance
`tol`: the set of such points is the triangle shrunk inward by `tol` (the intersection of the
three edge half-planes each moved in by `tol`). A line hits it when the clipped parameter
interval is non-empty (Cyrus-Beck); an arc hits it when an end lies inside or the circle
crosses one of the shrunk edges within both the edge and the arc's angle span. Both are exact,
so an arc that dips into a triangle and leaves through the same edge is caught.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence

import numpy as np

from .segments import Seg

Tri = Sequence[Sequence[float]]


def _halfplanes(tri: Tri, tol: float) -> tuple[tuple[float, float, float], ...] | None:
    """Inward half-planes n . p >= c (unit n) of the triangle shrunk by `tol`; None when empty.

    Memoised by the corners' values: the validator and the router test many segments against
    the same few triangles."""
    return _halfplanes_of(tuple((float(v[0]), float(v[1])) for v in tri), float(tol))


@functools.lru_cache(maxsize=4096)
def _halfplanes_of(tri: tuple[tuple[float, float], ...], tol: float) -> tuple[tuple[float, float, float], ...] | None:
    p = [np.asarray(v, dtype=float) for v in tri]
    area2 = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1])
    sign = 1.0 if area2 > 0 else -1.0
    perim = sum(float(np.hypot(*(p[(i + 1) % 3] - p[i]))) for i in range(3))
    inradius = abs(area2) / perim
    if inradius <= tol:
        return None
    out = []
    for i in range(3):
        a, b = p[i], p[(i + 1) % 3]
        d = b - a
        n = sign * np.array([-d[1], d[0]]) / float(np.hypot(*d))  # inward normal
        out.append((float(n[0]), float(n[1]), float(n @ a) + tol))
    return tuple(out)


@functools.lru_cache(maxsize=4096)
def _shrunk_vertices(hps: tuple[tuple[float, float, float], ...]) -> tuple[np.ndarray, ...]:
    """Corners of the shrunk triangle (memoised, so read-only)."""
    verts = []
    for i in range(3):
        a1, b1, c1 = hps[i]
        a2, b2, c2 = hps[(i + 1) % 3]
        det = a1 * b2 - a2 * b1
        v = np.array([(c1 * b2 - c2 * b1) / det, (a1 * c2 - a2 * c1) / det])
        v.flags.writeable = False
        verts.append(v)
    return tuple(verts)


def _inside(hps, x: float, y: float) -> bool:
    return all(a * x + b * y >= c for a, b, c in hps)


def line_hits_triangle(x0: float, y0: float, x1: float, y1: float, tri: Tri, tol: float) -> bool:
    """Does the segment (x0,y0)-(x1,y1) pass deeper than `tol` inside the triangle?"""
    hps = _halfplanes(tri, tol)
    if hps is None:
        return False
    lo, hi = 0.0, 1.0
    dx, dy = x1 - x0, y1 - y0
    for a, b, c in hps:
        num = c - (a * x0 + b * y0)  # need a.(p0 + t d) >= c  <=>  t * den >= num
        den = a * dx + b * dy
        if den == 0.0:
            if num > 0.0:
                return False
        elif den > 0:
            lo = max(lo, num / den)
        else:
            hi = min(hi, num / den)
        if lo > hi:
            return False
    return True


def _angle_in_span(phi: float, phi0: float, sweep: float, k: int) -> bool:
    """Is angle `phi` within the arc swept from `phi0` by `sweep` radians in direction k?"""
    d = ((phi - phi0) * k) % (2.0 * math.pi)
    return d <= sweep + 1e-15 or sweep >= 2.0 * math.pi


def arc_hits_triangle(seg: Seg, tri: Tri, tol: float) -> bool:
    """Does the arc `seg` pass deeper than `tol` inside the triangle?"""
    hps = _halfplanes(tri, tol)
    if hps is None:
        return False
    end = seg.end()
    if _inside(hps, seg.x, seg.y) or _inside(hps, end.x, end.y):
        return True
    cx, cy = seg.center()
    r = seg.radius
    phi0 = seg.theta - seg.k * math.pi / 2.0
    sweep = seg.length / r
    verts = _shrunk_vertices(hps)
    for i in range(3):
        a, b = verts[i], verts[(i + 1) % 3]
        d = b - a
        f = a - np.array([cx, cy])
        qa = float(d @ d)
        qb = 2.0 * float(f @ d)
        qc = float(f @ f) - r * r
        disc = qb * qb - 4 * qa * qc
        if disc < 0 or qa == 0.0:
            continue
        sq = math.sqrt(disc)
        for t in ((-qb - sq) / (2 * qa), (-qb + sq) / (2 * qa)):
            if 0.0 <= t <= 1.0:
                px, py = a + t * d
                if _angle_in_span(math.atan2(py - cy, px - cx), phi0, sweep, seg.k):
                    return True
    return False


def segment_hits_triangle(seg: Seg, tri: Tri, tol: float) -> bool:
    if seg.k == 0:
        end = seg.end()
        return line_hits_triangle(seg.x, seg.y, end.x, end.y, tri, tol)
    return arc_hits_triangle(seg, tri, tol)


def segment_bbox(seg: Seg) -> tuple[float, float, float, float]:
    """Exact bounding box (xmin, ymin, xmax, ymax) of a segment."""
    end = seg.end()
    xs = [seg.x, end.x]
    ys = [seg.y, end.y]
    if seg.k:
        cx, cy = seg.center()
        r = seg.radius
        phi0 = seg.theta - seg.k * math.pi / 2.0
        sweep = seg.length / r
        for j, (ox, oy) in enumerate(((r, 0.0), (0.0, r), (-r, 0.0), (0.0, -r))):
            if _angle_in_span(j * math.pi / 2.0, phi0, sweep, seg.k):
                xs.append(cx + ox)
                ys.append(cy + oy)
    return min(xs), min(ys), max(xs), max(ys)


def triangle_bbox(tri: Tri, grow: float = 0.0) -> tuple[float, float, float, float]:
    """Bounding box (xmin, ymin, xmax, ymax) of a triangle, grown by `grow` on every side: a
    segment whose box misses it cannot pass inside the triangle (grown that much)."""
    xs = [float(p[0]) for p in tri]
    ys = [float(p[1]) for p in tri]
    return min(xs) - grow, min(ys) - grow, max(xs) + grow, max(ys) + grow


def box_in_map(box: tuple[float, float, float, float], size: Sequence[float], tol: float) -> bool:
    """Does the box (xmin, ymin, xmax, ymax) lie in the map [0, W] x [0, H] grown by `tol`?"""
    x0, y0, x1, y1 = box
    return x0 >= -tol and y0 >= -tol and x1 <= size[0] + tol and y1 <= size[1] + tol


def segment_in_map(seg: Seg, size: Sequence[float], tol: float) -> bool:
    return box_in_map(segment_bbox(seg), size, tol)


def point_in_triangle(x: float, y: float, tri: Tri, tol: float = 0.0) -> bool:
    """Strictly inside, deeper than `tol`."""
    hps = _halfplanes(tri, tol)
    return hps is not None and _inside(hps, x, y)


def starts_in_keepouts(starts: Sequence[Sequence[float]], keepouts: Sequence[Tri], tol: float) -> dict[int, int]:
    """Starts (by index) that lie strictly inside a keep-out, deeper than `tol`, with the
    first such keep-out: a vehicle starting there cannot fly at all (no point of a path may
    lie inside a keep-out, its first included)."""
    out: dict[int, int] = {}
    for v, (x, y) in enumerate(starts):
        for t, tri in enumerate(keepouts):
            if point_in_triangle(x, y, tri, tol):
                out[v] = t
                break
    return out


def circle_meets_triangle(x: float, y: float, r: float, tri: Tri, tol: float = 0.0) -> bool:
    """Does some point of the disc of radius `r` around (x, y) lie strictly inside the
    triangle, deeper than `tol`? (Its distance to the shrunk triangle is below `r`.)"""
    xs, ys = [float(p[0]) for p in tri], [float(p[1]) for p in tri]
    if x + r <= min(xs) or x - r >= max(xs) or y + r <= min(ys) or y - r >= max(ys):
        return False  # apart from the triangle's bounding box, which holds the shrunk one
    hps = _halfplanes(tri, tol)
    if hps is None:
        return False
    if _inside(hps, x, y):
        return True
    verts = _shrunk_vertices(hps)
    for i in range(3):
        (ax, ay), (bx, by) = verts[i].tolist(), verts[(i + 1) % 3].tolist()
        dx, dy = bx - ax, by - ay
        t = min(1.0, max(0.0, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)))
        if math.hypot(x - (ax + t * dx), y - (ay + t * dy)) < r:
            return True
    return False
