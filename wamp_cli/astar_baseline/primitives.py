"""The search's operators: straight, and 45 degree arcs left and right, with the quadrature
of their cost."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..geometry.costfield import Field

QUARTER = math.pi / 4.0
GL_X, GL_W = np.polynomial.legendre.leggauss(4)
MAX_PIECES = 64
REACH_SIGMAS = 10.0  # a Gaussian is ignored beyond this many (largest) standard deviations


class CostRate:
    """Pure-Python cost rate, fast for single points (the A* inner loop)."""

    def __init__(self, field: Field):
        self.base = field.base
        self.uniform = field.uniform
        self.g = [
            (
                float(field.cx[i]),
                float(field.cy[i]),
                float(field.h[i]),
                float(field.qa[i]),
                float(field.qb[i]),
                float(field.qc[i]),
                (REACH_SIGMAS * float(field.sig_max[i])) ** 2,
            )
            for i in range(field.h.size)
        ]
        self.piece = float(field.scale) / 2.0 if not field.uniform else math.inf

    def at(self, x: float, y: float) -> float:
        total = self.base
        exp = math.exp
        for cx, cy, h, qa, qb, qc, reach2 in self.g:
            dx = x - cx
            dy = y - cy
            if dx * dx + dy * dy > reach2:
                continue
            total += h * exp(-0.5 * (qa * dx * dx + qb * dx * dy + qc * dy * dy))
        return total


@dataclass(frozen=True)
class Primitive:
    """One operator from heading index k: displacement, new heading index, quadrature."""

    turn: int  # 0 straight, +1 left, -1 right
    length: float
    radius: float
    dx: float
    dy: float
    k_next: int
    nodes: tuple[tuple[float, float, float], ...]  # (ox, oy, weight) quadrature points


def point_on(theta: float, turn: int, radius: float, s: float) -> tuple[float, float, float]:
    """Offset and heading at arc length s along a primitive that starts at the origin."""
    if turn == 0:
        return s * math.cos(theta), s * math.sin(theta), theta
    if turn > 0:
        phi = theta + s / radius
        return radius * (math.sin(phi) - math.sin(theta)), radius * (math.cos(theta) - math.cos(phi)), phi
    phi = theta - s / radius
    return radius * (math.sin(theta) - math.sin(phi)), radius * (math.cos(phi) - math.cos(theta)), phi


def motion_primitives(theta0: float, radius: float, step: float, piece: float) -> list[list[Primitive]]:
    out = []
    for k in range(8):
        theta = theta0 + k * QUARTER
        row = []
        for turn, length in ((0, step), (1, radius * QUARTER), (-1, radius * QUARTER)):
            dx, dy, _ = point_on(theta, turn, radius, length)
            # Pieces of half the smallest sigma, at most MAX_PIECES: a valid sigma can be as
            # small as 1e-300, and the search only ranks with these sums (the plan's cost is
            # integrated exactly when it is assembled).
            n = 1 if not math.isfinite(piece) else int(min(MAX_PIECES, max(1, math.ceil(length / piece))))
            h = length / n
            nodes = []
            for p in range(n):
                for xg, wg in zip(GL_X, GL_W, strict=True):
                    s = (p + 0.5) * h + 0.5 * h * float(xg)
                    ox, oy, _ = point_on(theta, turn, radius, s)
                    nodes.append((ox, oy, 0.5 * h * float(wg)))
            row.append(Primitive(turn, length, radius if turn else 0.0, dx, dy, (k + turn) % 8, tuple(nodes)))
        out.append(row)
    return out
