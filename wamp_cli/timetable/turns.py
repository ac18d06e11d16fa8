"""Turn allowances: the time each leg of a route likely needs to turn, beyond its estimate.

The estimates are straight lines between circles; the router flies Dubins curves with the
vehicle's turn radius. The planner asks the timetable LP (softly) for this much more time on each
leg, so that fewer legs come back from the router as too short.

The legs of a route are chained (each starts where the one before arrived), so a route is one
call of a compiled loop (`chain_route`, which the sequencer's `turn_polish` uses to rank orders
too); eight Dubins curves per leg through NumPy cost a quarter of a millisecond each in call
overhead alone, more than the arithmetic.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from ..compiled import kernel
from ..geometry.angles import range_width_deg
from ..geometry.dubins import dubins_shortest, words_into
from ..geometry.segments import Pose
from ..model import Instance
from ..stages import Assignment, Estimates

ARRIVAL_OFFSETS = np.radians([0.0, -30.0, 30.0, -60.0, 60.0, -90.0, 90.0, 180.0])


class Circles:
    """The waypoints' circles and heading ranges as `chain_route` takes them, built once per
    instance and indexed by route."""

    def __init__(self, instance: Instance) -> None:
        wps = instance.waypoints
        self.cx = np.array([float(w.center[0]) for w in wps])
        self.cy = np.array([float(w.center[1]) for w in wps])
        self.radius = np.array([float(w.radius) for w in wps])
        self.lo = np.array([float(w.heading[0]) for w in wps])
        self.hi = np.array([float(w.heading[1]) for w in wps])
        self.width = np.array([range_width_deg(float(w.heading[0]), float(w.heading[1])) for w in wps])

    def chain(self, x: float, y: float, heading: float, turn_radius: float, order: np.ndarray) -> np.ndarray:
        """`chain_route`'s length of each leg of the route `order` (waypoint indices) flown from
        the pose (x, y, heading in radians)."""
        return chain_route(x, y, heading, self.cx[order], self.cy[order], self.radius[order], self.lo[order],
                           self.hi[order], self.width[order], ARRIVAL_OFFSETS, turn_radius, np.empty(order.size),
                           np.empty((order.size, 3)))  # fmt: skip


def turn_allowances(
    instance: Instance, estimates: Estimates, assignment: Assignment, arrivals: Mapping[tuple[int, int], Pose] | None = None
) -> tuple[tuple[float, ...], ...]:
    """Extra time each leg likely needs to turn, beyond the straight-line estimate `t_min`.

    Legs are chained as the router flies them: from where and with the heading it arrived, a
    Dubins curve of the vehicle's turn radius to the next waypoint's centre, arriving at the
    best of a few headings around the direct one (clipped into the waypoint's heading range);
    the allowance is how much longer that is, less the circle's radius it may cut, than the
    estimate. The leg is taken to arrive half a radius inside the circle (back along the
    arrival heading from the centre), and the next leg starts there: the estimates run from
    centre to circle, so a route passing straight through a circle is credited its radius
    twice, once on arriving and once on leaving. Half a radius, not the whole: where the
    schedule allows, the router arrives at points on the way to the next waypoint (docs/design.md,
    "Turn allowances").

    `arrivals` (a re-plan's `LegCache.arrivals`: per (vehicle, waypoint), the pose an old leg
    out of it starts from): a leg into such a waypoint, from the vehicle's start or from
    another such waypoint, asks for at least the Dubins curve between those poses, so that the
    router can arrive as before and find the rest of the old route in its cache.
    """
    n_v = estimates.n_vehicles
    circles = Circles(instance)
    out = []
    for v, route in enumerate(assignment.routes):
        if not route:
            out.append(())
            continue
        veh = instance.vehicles[v]
        flown = circles.chain(float(veh.start[0]), float(veh.start[1]), math.radians(veh.heading), float(veh.turn_radius),
                              np.array(route, dtype=np.int64))  # fmt: skip
        held = _held_lengths(instance, v, route, arrivals) if arrivals else None
        row = []
        for k, j in enumerate(route):
            t_min = estimates.leg(v, assignment.node_before(v, k, n_v), j).t_min
            if not math.isfinite(t_min):
                row.append(0.0)
                continue
            want = max(0.0, float(flown[k]) / veh.speed - t_min)
            if held is not None and math.isfinite(held[k]):
                want = max(want, float(held[k]) / veh.speed - t_min)
            row.append(want)
        out.append(tuple(row))
    return tuple(out)


@kernel
def chain_route(x, y, heading, cx, cy, radius, lo, hi, width, offsets, turn_radius, flown, poses):
    """Into flown[k]: the Dubins curve of leg k of one route (see `turn_allowances`) less the
    circle's radius, starting from pose (x, y, heading); into poses[k]: the pose leg k + 1
    starts from (x, y, heading in radians). Headings outside a range go to its nearer end, as
    `clip_heading_rad`."""
    m = offsets.size
    dx, dy, t0, t1 = np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    s0, c0, s1, c1 = np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    finals = np.empty(m)
    words = np.empty((m, 6, 3))
    r = turn_radius
    for k in range(cx.size):
        direct = math.atan2(cy[k] - y, cx[k] - x)
        for i in range(m):
            h = direct + offsets[i]
            if width[k] < 360.0:
                off = (math.degrees(h) - lo[k]) % 360.0
                if off > width[k]:
                    h = math.radians(hi[k]) if off - width[k] <= 360.0 - off else math.radians(lo[k])
            finals[i] = h
            dx[i], dy[i] = (cx[k] - x) / r, (cy[k] - y) / r
            t0[i], t1[i] = heading, h
            s0[i], c0[i], s1[i], c1[i] = math.sin(heading), math.cos(heading), math.sin(h), math.cos(h)
        words_into(dx, dy, t0, t1, s0, c0, s1, c1, words)
        best, best_len = 0, np.inf
        for i in range(m):
            shortest = np.inf
            for w in range(6):
                length = words[i, w, 0] * r + words[i, w, 1] * r + words[i, w, 2] * r
                if length < shortest:
                    shortest = length
            if shortest < best_len:
                best, best_len = i, shortest
        flown[k] = best_len - radius[k]
        heading = finals[best]
        back = min(0.5 * radius[k], best_len)
        x, y = cx[k] - back * math.cos(heading), cy[k] - back * math.sin(heading)
        poses[k, 0], poses[k, 1], poses[k, 2] = x, y, heading
    return flown


def _held_lengths(instance: Instance, v: int, route: Sequence[int],
                  arrivals: Mapping[tuple[int, int], Pose]) -> np.ndarray:  # fmt: skip
    """Per leg k of vehicle v: the Dubins curve from where it starts (its start pose, or the
    pose held at the waypoint before) to the pose held at its waypoint; inf unless both are
    known. One batch of Dubins curves for the route."""
    veh = instance.vehicles[v]
    start = Pose(*veh.start, math.radians(veh.heading))
    pairs = []
    for k, j in enumerate(route):
        target = arrivals.get((v, j))
        begin = start if k == 0 else arrivals.get((v, route[k - 1]))
        if target is not None and begin is not None:
            pairs.append((k, begin, target))
    held = np.full(len(route), np.inf)
    if pairs:
        a = np.array([(b.x, b.y, b.theta, t.x, t.y, t.theta) for _k, b, t in pairs])
        held[[k for k, _b, _t in pairs]] = dubins_shortest(*a.T, veh.turn_radius).length
    return held


KERNELS = (chain_route,)


def warm() -> None:
    """Compile (or load) the chain on a one-leg route."""
    one = np.ones(1)
    chain_route(0.0, 0.0, 0.0, one * 5.0, one, one, one * 0.0, one * 90.0, one * 90.0, ARRIVAL_OFFSETS, 1.0,
                np.empty(1), np.empty((1, 3)))  # fmt: skip
