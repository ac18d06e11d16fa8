"""Turn allowances: the time each leg of a route likely needs to turn, beyond its estimate.

The estimates are straight lines between circles; the router flies Dubins curves with the
vehicle's turn radius. The planner asks the timetable LP (softly) for this much more time on each
leg, so that fewer legs come back from the router as too short.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from ..geometry.angles import clip_heading_rad
from ..geometry.dubins import dubins_shortest
from ..geometry.segments import Pose
from ..model import Instance
from ..stages import Assignment, Estimates

ARRIVAL_OFFSETS = np.radians([0.0, -30.0, 30.0, -60.0, 60.0, -90.0, 90.0, 180.0])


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
    out = []
    for v, route in enumerate(assignment.routes):
        veh = instance.vehicles[v]
        x, y = veh.start
        heading = math.radians(veh.heading)
        row = []
        for k, j in enumerate(route):
            w = instance.waypoints[j]
            direct = math.atan2(w.center[1] - y, w.center[0] - x)
            finals = np.array([clip_heading_rad(direct + o, *w.heading) for o in ARRIVAL_OFFSETS])
            lengths = dubins_shortest(x, y, heading, w.center[0], w.center[1], finals, veh.turn_radius).length
            best = int(np.argmin(lengths))
            flown = float(lengths[best]) - w.radius
            t_min = estimates.leg(v, assignment.node_before(v, k, n_v), j).t_min
            want = max(0.0, flown / veh.speed - t_min) if math.isfinite(t_min) else 0.0
            held = _held_length(instance, v, route, k, arrivals) if arrivals else None
            if held is not None and math.isfinite(t_min):
                want = max(want, held / veh.speed - t_min)
            row.append(want)
            heading = float(finals[best])
            back = min(0.5 * float(w.radius), float(lengths[best]))
            x, y = w.center[0] - back * math.cos(heading), w.center[1] - back * math.sin(heading)
        out.append(tuple(row))
    return tuple(out)


def _held_length(instance: Instance, v: int, route: Sequence[int], k: int,
                 arrivals: Mapping[tuple[int, int], Pose]) -> float | None:  # fmt: skip
    """The Dubins curve from where leg k of vehicle v starts (its start pose, or the pose held
    at the waypoint before) to the pose held at its waypoint; None unless both are known."""
    target = arrivals.get((v, route[k]))
    if target is None:
        return None
    veh = instance.vehicles[v]
    start = Pose(*veh.start, math.radians(veh.heading)) if k == 0 else arrivals.get((v, route[k - 1]))
    if start is None:
        return None
    return float(dubins_shortest(start.x, start.y, start.theta, target.x, target.y, target.theta,
                                 veh.turn_radius).length)  # fmt: skip
