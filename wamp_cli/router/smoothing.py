"""Smoothing a grid path into a flyable path (paper, "Routing: Smoothing").

1. The cell-centre polyline (starting at the leg's exact start point) is string-pulled: from
   each anchor the farthest later vertex in line of sight is taken (exponential then binary
   search), where a shortcut is in sight when it crosses no blocked cell (sampled every third of
   a cell), clears every keep-out exactly (with the router's margin) and does not score worse
   than the grid sub-path it replaces (sampled cost + time weight x length), so pulling never
   cuts through a high-cost region the grid path went around.
2. Corners are filleted with arcs of the vehicle's turn radius, tangent to both lines, where the
   tangent length r tan(phi / 2) fits on both lines (each line keeps room for its next corner).
   A corner that does not fit is first removed if the line joining its neighbours is in sight;
   otherwise its two lines are joined by the shortest Dubins curve between their midpoints.
3. Every segment is checked exactly against the keep-outs and the map; the arc-length intervals
   of segments that fail are recorded as `bad` so no connection uses them.

The Dubins connections from the leg's start pose and to the waypoint are in `connect.py`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..geometry.dubins import dubins_path
from ..geometry.segments import Pose, Seg
from ..stages import Grid
from .pieces import ChainGeom, Clearance, RateField, fractions, pieces_of, rechain, wrap_pi


@dataclass
class SmoothContext:
    """What smoothing needs to know about the vehicle and the instance."""

    grid: Grid
    blocked: np.ndarray  # flat bool
    field: RateField  # cost rate used for scoring
    clearance: Clearance
    radius: float  # the vehicle's turn radius
    time_weight: float  # per unit length, in cost-rate units (params.time_weight x base)


@dataclass
class Smoothed:
    """A flyable path (lines and arcs) from the leg's start point along the grid path."""

    segs: list[Seg]
    geom: ChainGeom
    bad: list[tuple[float, float]] = field(default_factory=list)
    cum_s: np.ndarray = field(default_factory=lambda: np.zeros(1))  # sample arc lengths
    cum_c: np.ndarray = field(default_factory=lambda: np.zeros(1))  # cost integral up to them
    sample_xy: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    min_rate: float = math.inf

    @property
    def length(self) -> float:
        return self.geom.length

    def cost_between(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return np.interp(b, self.cum_s, self.cum_c) - np.interp(a, self.cum_s, self.cum_c)

    def clear_between(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        ok = np.ones(np.broadcast(a, b).shape, dtype=bool)
        for lo, hi in self.bad:
            ok &= ~((a < hi) & (b > lo))
        return ok


def grid_polyline(grid: Grid, start_xy: tuple[float, float], cells: tuple[int, ...]) -> np.ndarray:
    """Points of the grid path: the exact start point, then the centres of the later cells."""
    xs, ys = grid.center(np.asarray(cells[1:], dtype=np.int64))
    pts = np.empty((len(cells), 2))
    pts[0] = start_xy
    pts[1:, 0] = xs
    pts[1:, 1] = ys
    return pts


def _rates_on_line(fld: RateField, p: np.ndarray, q: np.ndarray, h: float) -> tuple[float, float]:
    """Sampled cost integral and length of the straight line p -> q (midpoint rule, step <= h)."""
    length = float(math.hypot(q[0] - p[0], q[1] - p[1]))
    if length == 0.0:
        return 0.0, 0.0
    n = max(1, math.ceil(length / h))
    u = (np.arange(n) + 0.5) / n
    rate = fld.rate(p[0] + u * (q[0] - p[0]), p[1] + u * (q[1] - p[1]))
    return float(rate.sum()) * length / n, length


class _Puller:
    def __init__(self, ctx: SmoothContext, pts: np.ndarray):
        self.ctx = ctx
        self.pts = pts
        d = np.diff(pts, axis=0)
        lens = np.hypot(d[:, 0], d[:, 1])
        # Each grid edge's cost at 1/4 and 3/4 along it.
        q = np.stack([pts[:-1] + 0.25 * d, pts[:-1] + 0.75 * d], axis=0)
        rates = ctx.field.rate(q[..., 0], q[..., 1]).mean(axis=0) if len(d) else np.zeros(0)
        self.cum_len = np.concatenate([[0.0], np.cumsum(lens)])
        self.cum_cost = np.concatenate([[0.0], np.cumsum(rates * lens)])
        self.h = 0.5 * ctx.grid.cell

    def blocked_on(self, p: np.ndarray, q: np.ndarray) -> bool:
        g = self.ctx.grid
        length = math.hypot(q[0] - p[0], q[1] - p[1])
        n = max(2, math.ceil(3.0 * length / g.cell) + 1)
        u = fractions(n)[1:-1]
        if u.size == 0:
            return False
        x = p[0] + u * (q[0] - p[0])
        y = p[1] + u * (q[1] - p[1])
        ix = np.minimum(np.maximum((x // g.cell).astype(np.int64), 0), g.nx - 1)
        iy = np.minimum(np.maximum((y // g.cell).astype(np.int64), 0), g.ny - 1)
        cells = iy * g.nx + ix
        ends = {int(cells[0]), int(cells[-1])}
        hit = self.ctx.blocked[cells]
        if not hit.any():
            return False
        return any(int(c) not in ends for c in cells[hit])

    def visible(self, i: int, j: int, cost_check: bool = True) -> bool:
        p, q = self.pts[i], self.pts[j]
        if self.blocked_on(p, q):
            return False
        if not self.ctx.clearance.line_ok(float(p[0]), float(p[1]), float(q[0]), float(q[1])):
            return False
        if not cost_check:
            return True
        c_line, l_line = _rates_on_line(self.ctx.field, p, q, self.h)
        tw = self.ctx.time_weight
        c_poly = float(self.cum_cost[j] - self.cum_cost[i])
        l_poly = float(self.cum_len[j] - self.cum_len[i])
        return c_line + tw * l_line <= (c_poly + tw * l_poly) * (1.0 + 1e-9) + 1e-12

    def pull(self) -> list[int]:
        n = len(self.pts)
        keep = [0]
        i = 0
        while i < n - 1:
            best = i + 1
            step = 2
            bad = None
            while i + step < n:
                if self.visible(i, i + step):
                    best = i + step
                    step *= 2
                else:
                    bad = i + step
                    break
            if bad is None and best < n - 1 and self.visible(i, n - 1):
                best = n - 1
            elif bad is not None:
                lo, hi = best, bad  # lo visible, hi not
                while hi - lo > 1:
                    mid = (lo + hi) // 2
                    if self.visible(i, mid):
                        lo = mid
                    else:
                        hi = mid
                best = lo
            keep.append(best)
            i = best
        return keep


def string_pull(ctx: SmoothContext, pts: np.ndarray) -> np.ndarray:
    """The string-pulled polyline (a subset of `pts`, first and last kept)."""
    if len(pts) <= 2:
        return pts
    puller = _Puller(ctx, pts)
    return pts[puller.pull()]


def _fillet_plan(ctx: SmoothContext, pts: np.ndarray) -> np.ndarray:
    """Remove corners whose fillet does not fit when the line joining their neighbours is clear."""
    r = ctx.radius
    changed = True
    passes = 0
    while changed and len(pts) > 2 and passes < len(pts):
        changed = False
        passes += 1
        d = np.diff(pts, axis=0)
        lens = np.hypot(d[:, 0], d[:, 1])
        th = np.arctan2(d[:, 1], d[:, 0])
        n = len(lens)
        for c in range(1, n):
            phi = abs(wrap_pi(float(th[c] - th[c - 1])))
            need = r * math.tan(phi / 2.0) if phi < math.pi - 1e-9 else math.inf
            room_prev = lens[c - 1] if c == 1 else 0.5 * lens[c - 1]
            room_next = lens[c] if c == n - 1 else 0.5 * lens[c]
            if need <= min(room_prev, room_next) + 1e-12:
                continue
            puller = _Puller(ctx, pts[c - 1 : c + 2])
            if puller.visible(0, 2, cost_check=False):
                pts = np.delete(pts, c, axis=0)
                changed = True
                break
    return pts


def fillet(ctx: SmoothContext, pts: np.ndarray) -> Smoothed:
    """Lines through `pts` with turn-radius arcs at the corners (Dubins joins where none fit)."""
    r = ctx.radius
    d = np.diff(pts, axis=0)
    lens = np.hypot(d[:, 0], d[:, 1])
    keep = lens > 1e-12 * max(1.0, float(np.abs(pts).max(initial=1.0)))
    if not keep.all():
        pts = np.concatenate([pts[:1], pts[1:][keep]])
        d = np.diff(pts, axis=0)
        lens = np.hypot(d[:, 0], d[:, 1])
    n = len(lens)
    if n == 0:
        return _finish(ctx, [], Pose(float(pts[0, 0]), float(pts[0, 1]), 0.0))
    th = np.arctan2(d[:, 1], d[:, 0])
    phis = [wrap_pi(float(th[c] - th[c - 1])) for c in range(1, n)]
    need = [r * math.tan(abs(p) / 2.0) if abs(p) < math.pi - 1e-9 else math.inf for p in phis]
    segs: list[Seg] = []

    def line_piece(i: int, a: float, b: float) -> None:
        if b - a > 1e-12:
            segs.append(Seg(float(pts[i, 0] + a * math.cos(th[i])),
                            float(pts[i, 1] + a * math.sin(th[i])), float(th[i]), float(b - a)))

    start_off = 0.0  # where the current line's free part starts
    for c in range(1, n):
        phi = phis[c - 1]
        dc = need[c - 1]
        rem_prev = lens[c - 1] - start_off
        reserve = 0.0 if c == n - 1 else min(need[c], 0.5 * lens[c])
        if abs(phi) < 1e-12:
            line_piece(c - 1, start_off, lens[c - 1])
            start_off = 0.0
            continue
        if dc <= rem_prev + 1e-12 and dc <= lens[c] - reserve + 1e-12:
            line_piece(c - 1, start_off, lens[c - 1] - dc)
            x = float(pts[c, 0] - dc * math.cos(th[c - 1]))
            y = float(pts[c, 1] - dc * math.sin(th[c - 1]))
            segs.append(Seg(x, y, float(th[c - 1]), r * abs(phi), 1 if phi > 0 else -1, r))
            start_off = min(dc, lens[c])
        else:
            a = start_off + 0.5 * (lens[c - 1] - start_off)
            b = 0.5 * lens[c]
            line_piece(c - 1, start_off, a)
            pa = Pose(float(pts[c - 1, 0] + a * math.cos(th[c - 1])),
                      float(pts[c - 1, 1] + a * math.sin(th[c - 1])), float(th[c - 1]))
            pb = Pose(float(pts[c, 0] + b * math.cos(th[c])),
                      float(pts[c, 1] + b * math.sin(th[c])), float(th[c]))
            segs.extend(dubins_path(pa, pb, r))
            start_off = b
    line_piece(n - 1, start_off, lens[n - 1])
    start = Pose(float(pts[0, 0]), float(pts[0, 1]), float(th[0]))
    return _finish(ctx, segs, start)


def _finish(ctx: SmoothContext, segs: list[Seg], start: Pose) -> Smoothed:
    segs = rechain(start, pieces_of(segs))
    geom = ChainGeom(segs)
    bad = []
    for i, s in enumerate(segs):
        if not ctx.clearance.seg_ok(s):
            bad.append((float(geom.cum[i]), float(geom.cum[i + 1])))
    total = geom.length
    h = 0.5 * ctx.grid.cell
    m = max(1, math.ceil(total / h))
    edges = np.linspace(0.0, total, m + 1)
    mids = 0.5 * (edges[:-1] + edges[1:])
    if segs:
        x, y, _ = geom.at(mids)
        rate = ctx.field.rate(x, y)
    else:
        x = y = np.array([start.x])
        rate = ctx.field.rate(x, y)
    cum_c = np.concatenate([[0.0], np.cumsum(rate * (total / m))])
    return Smoothed(
        segs=segs, geom=geom, bad=bad, cum_s=edges, cum_c=cum_c,
        sample_xy=np.stack([x, y], axis=1), min_rate=float(rate.min()),
    )


def smooth(ctx: SmoothContext, start_xy: tuple[float, float], cells: tuple[int, ...]) -> Smoothed:
    """The grid path `cells` (first cell holding `start_xy`) as a flyable path from `start_xy`."""
    pts = grid_polyline(ctx.grid, start_xy, cells)
    pts = string_pull(ctx, pts)
    pts = _fillet_plan(ctx, pts)
    return fillet(ctx, pts)
