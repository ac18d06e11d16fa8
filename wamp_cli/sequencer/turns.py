"""The turn each leg forces, which the straight-line estimates leave out (the sequencer's STN).

The estimates run straight from circle to circle; the router flies Dubins curves of the
vehicle's turn radius, and a visit must pass with a heading inside the waypoint's range. Two
turns on a leg follow from the leg alone, whatever comes before or after it: leaving a vehicle's
start (its heading is given) or a waypoint with a heading range (the vehicle passes it with a
heading inside the range) towards the next waypoint, and arriving at a waypoint with a heading
range from the direction of the leg. `turn_lengths` gives, per vehicle and leg, how much longer
than the straight line between the two centres the shortest Dubins curve is that leaves at the
nearest allowed heading to that line and arrives at the nearest allowed heading to it. Where both
ends allow any heading it is zero: the turn at a waypoint between two such legs depends on the
waypoints on both sides of it, and the router takes most of it inside the circle.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ..geometry.angles import clip_headings_rad, range_width_deg
from ..geometry.dubins import dubins_shortest
from ..model import Instance
from ..stages import Estimates
from ..timetable.turns import Circles

_LATEST: list = []  # [instance, lengths]: the lengths of the latest instance asked for


class ChainedTurns:
    """What a route's turns add to its cost, as the router flies them: the legs chained as the
    timetable's turn allowances chain them (`timetable.turns.chain_route`: from where and with
    the heading the vehicle arrived, a Dubins curve into the next circle), each leg's length
    beyond the pre-computation's fastest grid path priced at that path's own cost rate. The
    grid paths turn without a radius: this is most of what a flown plan costs above the
    sequencer's estimate (docs/design.md, "The turns in the estimate")."""

    def __init__(self, instance: Instance, estimates: Estimates) -> None:
        self.circles = Circles(instance)
        self.shortest = np.asarray(estimates.fast_len, dtype=float)  # (V + W, W) node -> waypoint
        with np.errstate(divide="ignore", invalid="ignore"):
            rate = np.asarray(estimates.fast_int, dtype=float) / self.shortest
        # Where the estimate has no length (the node lies in the waypoint's circle) its rate is
        # unknown: the extra length costs at least the field's base rate there.
        self.rate = np.where(np.isfinite(rate) & (self.shortest > 0.0), rate, float(instance.cost.base))
        self.starts = [(float(v.start[0]), float(v.start[1]), math.radians(float(v.heading)), float(v.turn_radius),
                        float(v.speed)) for v in instance.vehicles]  # fmt: skip
        self.V = len(instance.vehicles)

    def cost(self, v: int, route: Sequence[int]) -> float:
        """The extra cost of vehicle v's route turning (0 for an empty route)."""
        if not route:
            return 0.0
        x, y, heading, turn_radius, speed = self.starts[v]
        order = np.array(route, dtype=np.int64)
        flown = self.circles.chain(x, y, heading, turn_radius, order)
        prev = np.concatenate(([v], self.V + order[:-1]))
        extra = np.maximum(flown - self.shortest[prev, order], 0.0)
        # Costs accrue per unit of time (a leg's cost is its path integral over the speed).
        return float(np.dot(np.where(np.isfinite(extra), extra, 0.0), self.rate[prev, order])) / speed

    def total(self, routes: Sequence[Sequence[int]]) -> float:
        """The extra cost of every vehicle's route turning."""
        return sum(self.cost(v, r) for v, r in enumerate(routes))


def turn_lengths(instance: Instance) -> np.ndarray:
    """(V, V + W, W) extra length each vehicle flies turning on the leg from node n (its own
    start, or a waypoint) to waypoint j, beyond the straight line between them; 0 on legs
    from other vehicles' starts (see the module doc). Kept for the latest instance asked for."""
    if _LATEST and _LATEST[0] is instance:
        return _LATEST[1]
    out = _make(instance)
    _LATEST[:] = [instance, out]
    return out


def _make(instance: Instance) -> np.ndarray:
    vehicles, wps = instance.vehicles, instance.waypoints
    V, W = len(vehicles), len(wps)
    out = np.zeros((V, V + W, W))
    if W == 0:
        return out
    cx = np.array([float(w.center[0]) for w in wps])
    cy = np.array([float(w.center[1]) for w in wps])
    lo = np.array([float(w.heading[0]) for w in wps])
    width = np.array([range_width_deg(*map(float, w.heading)) for w in wps])
    ranged = width < 360.0
    for v, veh in enumerate(vehicles):
        # From the vehicle's own start: its heading is given.
        x0, y0 = float(veh.start[0]), float(veh.start[1])
        direct = np.arctan2(cy - y0, cx - x0)
        arrive = clip_headings_rad(direct, lo, width)
        out[v, v] = _extra(x0, y0, math.radians(float(veh.heading)), cx, cy, arrive, float(veh.turn_radius))
    if not ranged.any():
        return out
    # Between waypoints, where either end has a heading range; vehicles of one turn radius alike.
    n, j = np.nonzero(ranged[:, None] | ranged[None, :])
    keep = n != j
    n, j = n[keep], j[keep]
    direct = np.arctan2(cy[j] - cy[n], cx[j] - cx[n])
    leave = clip_headings_rad(direct, lo[n], width[n])
    arrive = clip_headings_rad(direct, lo[j], width[j])
    by_radius: dict[float, np.ndarray] = {}
    for v, veh in enumerate(vehicles):
        r = float(veh.turn_radius)
        if r not in by_radius:
            by_radius[r] = _extra(cx[n], cy[n], leave, cx[j], cy[j], arrive, r)
        out[v, V + n, j] = by_radius[r]
    return out


def _extra(x0, y0, t0, x1, y1, t1, radius: float) -> np.ndarray:
    """Dubins length less the straight distance, at least 0."""
    length = dubins_shortest(x0, y0, t0, x1, y1, t1, radius).length
    return np.maximum(0.0, length - np.hypot(np.asarray(x1) - x0, np.asarray(y1) - y0))
