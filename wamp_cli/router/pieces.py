"""Geometry helpers shared by the router: clearance tests, chains of pieces, vectorised poses.

A leg is kept as *pieces* `(k, radius, length)` flown from its start pose (`chain`), so that a
leg can be re-flown from a pose that differs by rounding and every segment starts exactly where
the one before it ends.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterable, Sequence
from typing import Protocol

import numpy as np

from ..compiled import kernel
from ..geometry.arrays import flat_contiguous
from ..geometry.keepout import box_in_map, segment_bbox, segment_hits_triangle, triangle_bbox
from ..geometry.segments import Pose, Seg
from ..model import Instance

Piece = tuple[int, float, float]  # (turn sign k, radius, length)
TWO_PI = 2.0 * math.pi


def pieces_of(segs: Iterable[Seg]) -> list[Piece]:
    return [(s.k, s.radius, s.length) for s in segs]


def rechain(start: Pose, pieces: Iterable[Piece]) -> list[Seg]:
    """Fly pieces from `start`, each segment starting at the computed end of the previous one.

    Zero-length pieces are dropped.
    """
    out: list[Seg] = []
    x, y, t = start.x, start.y, start.theta
    for k, r, length in pieces:
        if not length > 0.0:
            continue
        seg = Seg(x, y, t, float(length), int(k), float(r) if k else 0.0)
        out.append(seg)
        x, y, t = seg_end(seg)
    return out


def seg_end(seg: Seg) -> tuple[float, float, float]:
    """End pose of a segment as plain floats (heading not normalised)."""
    if seg.k == 0:
        return (
            seg.x + seg.length * math.cos(seg.theta),
            seg.y + seg.length * math.sin(seg.theta),
            seg.theta,
        )
    kr = seg.k * seg.radius
    cx, cy = seg.x - kr * math.sin(seg.theta), seg.y + kr * math.cos(seg.theta)
    t = seg.theta + seg.k * seg.length / seg.radius
    return cx + kr * math.sin(t), cy - kr * math.cos(t), t


def end_pose(start: Pose, segs: Sequence[Seg]) -> Pose:
    if not segs:
        return start
    x, y, t = seg_end(segs[-1])
    return Pose(x, y, t)


def sub_seg(seg: Seg, a: float, b: float) -> Seg | None:
    """The part of `seg` between arc lengths a < b (None when empty)."""
    a = max(a, 0.0)
    b = min(b, seg.length)
    if not b > a:
        return None
    if a == 0.0:
        return Seg(seg.x, seg.y, seg.theta, b, seg.k, seg.radius)
    x, y, t = seg_end(Seg(seg.x, seg.y, seg.theta, a, seg.k, seg.radius))
    return Seg(x, y, t, b - a, seg.k, seg.radius)


class ChainGeom:
    """Vectorised poses along a chain of segments (one NumPy pass for any number of points)."""

    def __init__(self, segs: Sequence[Seg]):
        self.segs = list(segs)
        n = len(self.segs)
        self.x = np.array([s.x for s in self.segs], dtype=float)
        self.y = np.array([s.y for s in self.segs], dtype=float)
        self.t = np.array([s.theta for s in self.segs], dtype=float)
        self.k = np.array([s.k for s in self.segs], dtype=float)
        self.r = np.array([s.radius if s.k else 1.0 for s in self.segs], dtype=float)
        lengths = np.array([s.length for s in self.segs], dtype=float)
        self.cum = np.concatenate([[0.0], np.cumsum(lengths)]) if n else np.zeros(1)

    @property
    def length(self) -> float:
        return float(self.cum[-1])

    def index(self, s: np.ndarray) -> np.ndarray:
        idx = np.searchsorted(self.cum, s, side="right") - 1
        return np.clip(idx, 0, max(len(self.segs) - 1, 0))

    def at(self, s: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.length)
        i = self.index(s)
        u = s - self.cum[i]
        x0, y0, t0, k, r = self.x[i], self.y[i], self.t[i], self.k[i], self.r[i]
        arc = k != 0
        t = t0 + k * u / r
        kr = k * r
        # Line: x0 + u cos t0. Arc: centre (x0 - kr sin t0, y0 + kr cos t0) + kr (sin t, -cos t).
        x = np.where(arc, x0 - kr * np.sin(t0) + kr * np.sin(t), x0 + u * np.cos(t0))
        y = np.where(arc, y0 + kr * np.cos(t0) - kr * np.cos(t), y0 + u * np.sin(t0))
        return x, y, t

    def pose(self, s: float) -> Pose:
        x, y, t = self.at(np.array([s]))
        return Pose(float(x[0]), float(y[0]), float(t[0]))

    def slice(self, a: float, b: float) -> list[Seg]:
        """Segments covering arc lengths [a, b]."""
        out: list[Seg] = []
        if not b > a:
            return out
        i0 = int(self.index(np.array([a]))[0])
        for i in range(i0, len(self.segs)):
            c0 = float(self.cum[i])
            if c0 >= b:
                break
            piece = sub_seg(self.segs[i], a - c0, b - c0)
            if piece is not None:
                out.append(piece)
        return out


def _point_tri_distance(x: float, y: float, tri) -> float:
    """Signed-ish test helper: 0 inside, else Euclidean distance to the triangle."""
    best = math.inf
    inside = True
    pts = [(float(p[0]), float(p[1])) for p in tri]
    area2 = (pts[1][0] - pts[0][0]) * (pts[2][1] - pts[0][1]) - (pts[2][0] - pts[0][0]) * (
        pts[1][1] - pts[0][1]
    )
    sign = 1.0 if area2 > 0 else -1.0
    for i in range(3):
        ax, ay = pts[i]
        bx, by = pts[(i + 1) % 3]
        dx, dy = bx - ax, by - ay
        if sign * (dx * (y - ay) - dy * (x - ax)) < 0:
            inside = False
        ll = dx * dx + dy * dy
        u = 0.0 if ll == 0 else min(max(((x - ax) * dx + (y - ay) * dy) / ll, 0.0), 1.0)
        best = min(best, math.hypot(x - ax - u * dx, y - ay - u * dy))
    return 0.0 if inside else best


class Clearance:
    """Exact keep-out and map tests with a clearance margin (paper, "Keepouts").

    A segment is clear when it stays outside every keep-out grown by `margin` and inside the map
    shrunk by `margin`. Near a leg's start pose (given, and possibly closer than the margin to a
    keep-out or the edge) the margin is relaxed to zero for the objects that are that close.
    """

    def __init__(self, instance: Instance, margin: float):
        self.size = (float(instance.size[0]), float(instance.size[1]))
        self.margin = float(margin)
        self.tris = [tuple((float(p[0]), float(p[1])) for p in t) for t in instance.keepouts]
        self.boxes = [triangle_bbox(t, self.margin) for t in self.tris]
        self.tols = [-self.margin] * len(self.tris)
        self.map_tol = -self.margin
        self.checks = 0

    def relaxed_for(self, x: float, y: float) -> Clearance:
        """This clearance, with the margin dropped for objects within the margin of (x, y)."""
        near = [
            i
            for i, t in enumerate(self.tris)
            if self.margin > 0 and _point_tri_distance(x, y, t) <= 2.0 * self.margin
        ]
        sx, sy = self.size
        edge = self.margin > 0 and min(x, y, sx - x, sy - y) <= 2.0 * self.margin
        if not near and not edge:
            return self
        c = Clearance.__new__(Clearance)
        c.size, c.margin, c.tris, c.boxes = self.size, self.margin, self.tris, self.boxes
        c.tols = [0.0 if i in near else tol for i, tol in enumerate(self.tols)]
        c.map_tol = 0.0 if edge else self.map_tol
        c.checks = 0
        return c

    def seg_ok(self, seg: Seg) -> bool:
        self.checks += 1
        box = segment_bbox(seg)
        if not box_in_map(box, self.size, self.map_tol):
            return False
        x0, y0, x1, y1 = box
        for tri, (bx0, by0, bx1, by1), tol in zip(self.tris, self.boxes, self.tols, strict=True):
            if x1 < bx0 or x0 > bx1 or y1 < by0 or y0 > by1:
                continue
            if segment_hits_triangle(seg, tri, tol):
                return False
        return True

    def segs_ok(self, segs: Iterable[Seg]) -> bool:
        return all(self.seg_ok(s) for s in segs)

    def line_ok(self, x0: float, y0: float, x1: float, y1: float) -> bool:
        length = math.hypot(x1 - x0, y1 - y0)
        if length == 0.0:
            return True
        return self.seg_ok(Seg(x0, y0, math.atan2(y1 - y0, x1 - x0), length))

    def circle_in_map(self, cx: np.ndarray, cy: np.ndarray, r: np.ndarray) -> np.ndarray:
        t = self.map_tol
        return (cx - r >= -t) & (cy - r >= -t) & (cx + r <= self.size[0] + t) & (
            cy + r <= self.size[1] + t
        )


@functools.lru_cache(maxsize=256)
def fractions(m: int) -> np.ndarray:
    """np.linspace(0, 1, m), read-only, made once per m (chord and line samples)."""
    t = np.linspace(0.0, 1.0, m)
    t.flags.writeable = False
    return t


def wrap_pi(a: float) -> float:
    """Angle folded into [-pi, pi)."""
    return (a + math.pi) % TWO_PI - math.pi


class RateField(Protocol):
    """Anything with a vectorised cost rate: `geometry.costfield.Field` or `GridRate`."""

    def rate(self, x, y) -> np.ndarray: ...

    def max_rate(self) -> float: ...


class GridRate:
    """The cost rate for scoring: bilinear interpolation of the grid's cell costs.

    The router only ranks candidates with it (the plan's cost is integrated exactly elsewhere);
    cells are a turn radius wide, far below the Gaussians' length scales, and one gather is much
    faster than evaluating every Gaussian at a handful of points.
    """

    def __init__(self, cost: np.ndarray, cell: float, base: float):
        self.c = np.asarray(cost, dtype=float)
        self.ny, self.nx = self.c.shape
        self.flat = self.c.ravel()
        self.cell = float(cell)
        self.base = float(base)
        self._max = float(self.c.max()) if self.c.size else self.base

    def max_rate(self) -> float:
        return self._max

    def rate(self, x, y) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        if self.nx == 1 or self.ny == 1:
            fx = x / self.cell - 0.5
            fy = y / self.cell - 0.5
            ix = np.clip(np.rint(fx), 0, self.nx - 1).astype(np.intp)
            iy = np.clip(np.rint(fy), 0, self.ny - 1).astype(np.intp)
            return self.c[iy, ix]
        # Compiled (`_bilinear`): this runs for every scored chord and arc, thousands of times
        # per solve, on a few dozen points each, where NumPy's twenty-odd array operations cost
        # more than the arithmetic.
        shape = np.broadcast_shapes(x.shape, y.shape)
        xs, ys = flat_contiguous(x, shape), flat_contiguous(y, shape)
        out = np.empty(xs.size)
        _bilinear(xs, ys, self.flat, self.nx, self.ny, self.cell, out)
        return out.reshape(shape)


@kernel
def _bilinear(x, y, flat, nx, ny, cell, out):
    """Bilinear interpolation of the grid `flat` (ny x nx, cell centres at (i + 0.5) * cell) at
    each (x[i], y[i]), into out[i]; points beyond the centres take the edge's values. The
    operations, in their order, are those of the NumPy expression it replaced (the same bits)."""
    for i in range(x.size):
        fx = x[i] / cell - 0.5
        fy = y[i] / cell - 0.5
        ix = int(min(max(math.floor(fx), 0.0), nx - 2))
        iy = int(min(max(math.floor(fy), 0.0), ny - 2))
        tx = min(max(fx - ix, 0.0), 1.0)
        ty = min(max(fy - iy, 0.0), 1.0)
        k = iy * nx + ix
        c00, c01 = flat[k], flat[k + 1]
        k += nx
        c10, c11 = flat[k], flat[k + 1]
        top = c10 * (1.0 - tx) + c11 * tx
        bot = c00 * (1.0 - tx) + c01 * tx
        out[i] = bot * (1.0 - ty) + top * ty


KERNELS = (_bilinear,)


def warm() -> None:
    """Run the kernel on a 2 x 2 grid (the solver's types)."""
    GridRate(np.ones((2, 2)), 1.0, 1.0).rate(np.array([0.5, 1.2]), np.array([0.7, 1.9]))
