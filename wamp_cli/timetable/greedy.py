"""The paper's greedy timetable (paper, "Generating a Timetable", Theorem 2).

Every leg starts at its minimum duration; in decreasing order of improvement slope each leg is
lengthened towards its cheapest duration as far as a simple temporal network of all the
constraints still allows; the earliest consistent times are returned. Optimal without relative
constraints (Theorem 2), not in general (Theorem 3).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ..model import Instance
from ..numeric import InstanceArrays
from ..stages import Assignment, Timetable, TimetableStatus
from .legs import REL_TOL, TimetableLeg, time_scale, timetable_from
from .stn import STN


def solve_greedy(
    instance: Instance, assignment: Assignment, legs: Sequence[TimetableLeg], rate: float, weight: float
) -> Timetable:
    """The paper's greedy technique over an STN of all the constraints (Theorem 2)."""
    point = {leg.waypoint: i + 1 for i, leg in enumerate(legs)}  # waypoint -> STN time point
    prev = [0 if leg.index == 0 else point[assignment.routes[leg.vehicle][leg.index - 1]] for leg in legs]
    arrays = InstanceArrays.of(instance)
    stn = STN(len(legs) + 1, REL_TOL * time_scale(arrays.window_scale, legs))
    dur = np.array([leg.red_lo + leg.free_lo for leg in legs])  # = the minimum duration
    for i, leg in enumerate(legs):
        p, q = prev[i], point[leg.waypoint]
        stn.add(q, p, -dur[i])  # t_q - t_p >= dur_i
        w = instance.waypoints[leg.waypoint]
        stn.add(q, 0, -w.t_start)  # t_q >= t_start
        if math.isfinite(w.t_end):
            stn.add(0, q, w.t_end)  # t_q <= t_end
    assigned = {j for route in assignment.routes for j in route}
    for a, b, lo, hi in arrays.relative():
        if not (a in assigned and b in assigned):
            continue
        if math.isfinite(hi):
            stn.add(point[a], point[b], hi)
        if math.isfinite(lo):
            stn.add(point[b], point[a], -lo)
    if not stn.close():
        return Timetable(TimetableStatus.INFEASIBLE, message="timetable STN inconsistent")

    order = sorted(range(len(legs)), key=lambda i: -legs[i].slope)
    for i in order:
        leg = legs[i]
        if not leg.slope > 0.0:
            break
        p, q = prev[i], point[leg.waypoint]
        # Lengthen towards the cheapest duration, as far as every other constraint allows:
        # dist[p, q] is the largest t_q - t_p the network still admits.
        room = min(leg.red_hi, float(stn.dist[p, q])) - dur[i]
        if room > 0.0 and stn.tighten(q, p, -(dur[i] + room)):
            dur[i] += room
    times = stn.earliest()
    durations = np.array([times[point[leg.waypoint]] - times[prev[i]] for i, leg in enumerate(legs)])
    return timetable_from(assignment, legs, np.maximum(durations, dur), rate, weight, "greedy")
