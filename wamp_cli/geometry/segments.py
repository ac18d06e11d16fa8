"""Poses and path segments (lines and circular arcs), with positions along them.

A `Seg` is the geometry core's segment: start pose (heading in radians), length, and a turn
sign `k` (+1 left / counter-clockwise, -1 right, 0 straight) with its radius. Positions at arc
lengths are vectorised over NumPy arrays. `to_model` / `from_model` convert to the plan's
segments (degrees, normalised headings).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from ..model import ArcSegment, LineSegment
from .angles import norm_deg, norm_rad


@dataclass(frozen=True, slots=True)
class Pose:
    x: float
    y: float
    theta: float  # radians


@dataclass(frozen=True, slots=True)
class Seg:
    x: float
    y: float
    theta: float  # radians
    length: float
    k: int = 0  # +1 left, -1 right, 0 line
    radius: float = 0.0

    @property
    def start(self) -> Pose:
        return Pose(self.x, self.y, self.theta)

    @property
    def is_arc(self) -> bool:
        return self.k != 0

    def center(self) -> tuple[float, float]:
        """Centre of an arc's circle (contract: left is (x - r sin t, y + r cos t))."""
        r = self.radius * self.k
        return self.x - r * math.sin(self.theta), self.y + r * math.cos(self.theta)

    def end(self) -> Pose:
        x, y, t = self.at(np.array([self.length]))
        return Pose(float(x[0]), float(y[0]), float(t[0]))

    def at(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Positions and headings (radians, not normalised) at arc lengths `s` from the start."""
        s = np.asarray(s, dtype=float)
        if self.k == 0:
            c, sn = math.cos(self.theta), math.sin(self.theta)
            return self.x + s * c, self.y + s * sn, np.full_like(s, self.theta)
        cx, cy = self.center()
        phi0 = self.theta - self.k * math.pi / 2.0
        phi = phi0 + self.k * s / self.radius
        return (
            cx + self.radius * np.cos(phi),
            cy + self.radius * np.sin(phi),
            self.theta + self.k * s / self.radius,
        )


def line(p: Pose, length: float) -> Seg:
    return Seg(p.x, p.y, p.theta, float(length))


def arc(p: Pose, k: int, radius: float, length: float) -> Seg:
    return Seg(p.x, p.y, p.theta, float(length), int(k), float(radius))


def chain(start: Pose, pieces: Sequence[tuple[int, float, float]]) -> list[Seg]:
    """Segments from `start`, each piece (k, radius, length), every next starting where the last ended."""
    out: list[Seg] = []
    p = start
    for k, radius, length in pieces:
        seg = Seg(p.x, p.y, p.theta, float(length), int(k), float(radius) if k else 0.0)
        out.append(seg)
        p = seg.end()
    return out


class PathGeom:
    """A path as consecutive segments, with vectorised pose look-up by arc length."""

    def __init__(self, segs: Sequence[Seg]):
        self.segs = list(segs)
        lengths = np.array([s.length for s in self.segs], dtype=float)
        self.cum = np.concatenate([[0.0], np.cumsum(lengths)])

    @property
    def length(self) -> float:
        return float(self.cum[-1])

    def at(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Poses at arc lengths `s` (clipped to [0, length]); headings in radians, normalised."""
        s = np.atleast_1d(np.asarray(s, dtype=float))
        if not self.segs:
            raise ValueError("empty path has no poses")
        s = np.clip(s, 0.0, self.length)
        idx = np.searchsorted(self.cum, s, side="right") - 1
        idx = np.clip(idx, 0, len(self.segs) - 1)
        x = np.empty_like(s)
        y = np.empty_like(s)
        t = np.empty_like(s)
        for i in np.unique(idx):
            m = idx == i
            xi, yi, ti = self.segs[i].at(s[m] - self.cum[i])
            x[m], y[m], t[m] = xi, yi, ti
        return x, y, norm_rad(t)

    def pose_at(self, s: float) -> Pose:
        """The pose at one arc length `s` (`at`)."""
        x, y, t = self.at([s])
        return Pose(float(x[0]), float(y[0]), float(t[0]))

    def between(self, s0: float, s1: float) -> list[Seg]:
        """The segments between arc lengths s0 and s1, the first starting at s0 and the last
        cut at s1 (a segment that starts inside the span keeps its own start pose)."""
        out = []
        for k, seg in enumerate(self.segs):
            a, b = float(self.cum[k]), float(self.cum[k + 1])
            lo, hi = max(a, s0), min(b, s1)
            if hi - lo <= 0:
                continue
            start = self.pose_at(lo) if lo > a else seg.start
            out.append(replace(seg, x=start.x, y=start.y, theta=start.theta, length=hi - lo))
        return out


def from_model(seg: LineSegment | ArcSegment) -> Seg:
    x, y, h = seg.start
    theta = math.radians(h)
    if seg.type == "line":
        return Seg(x, y, theta, seg.length)
    return Seg(x, y, theta, seg.length, 1 if seg.turn == "left" else -1, seg.radius)


def to_model(seg: Seg) -> LineSegment | ArcSegment:
    start = (float(seg.x), float(seg.y), norm_deg(math.degrees(seg.theta)))
    if seg.k == 0:
        return LineSegment(type="line", start=start, length=float(seg.length))
    return ArcSegment(
        type="arc",
        start=start,
        turn="left" if seg.k > 0 else "right",
        radius=float(seg.radius),
        length=float(seg.length),
    )
