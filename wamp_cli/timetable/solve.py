"""`solve_timetable`: when each assigned waypoint should be achieved (paper, "Generating a
Timetable"), by the LP (`lp`) or the greedy technique (`greedy`), over the legs of `legs`."""

from __future__ import annotations

import math
from collections.abc import Sequence

from ..errors import ParamError
from ..model import Instance
from ..options import TimetableMethod, one_of
from ..stages import Assignment, Bounds, Estimates, Timetable, TimetableStatus
from .greedy import solve_greedy
from .legs import legs_of
from .lp import solve_lp


def solve_timetable(
    instance: Instance,
    estimates: Estimates,
    assignment: Assignment,
    bounds: Bounds = Bounds(),
    *,
    method: TimetableMethod | str = TimetableMethod.LP,
    free_rate: float | None = None,
    makespan_weight: float | None = None,
    allowance: Sequence[Sequence[float]] | None = None,
    presolve: bool = True,
) -> Timetable:
    """Arrival times for `assignment` (paper, "Generating a Timetable").

    `allowance` (LP only), aligned with the routes, is extra time each leg would like beyond its
    minimum (the planner's estimate of turning); it is soft: the LP grants it wherever the
    constraints allow, at a price per unit of shortfall above any slope or rate, so it never makes
    a feasible timetable infeasible.

    `method` is `TimetableMethod.LP` (the paper's LP, HiGHS) or `GREEDY` (the greedy technique
    of Theorem 2). `free_rate` prices time beyond a leg's cheapest duration (default 0, as in the
    paper); `makespan_weight` defaults to the instance's. The result's `times` follow
    `assignment.routes`; its `objective` is the estimated cost plus makespan_weight times the
    makespan. Infeasibility is a status (`TimetableStatus.INFEASIBLE`), never an exception.

    `presolve=False` skips HiGHS's presolve: the same optimal objective sooner on these small
    LPs, but where several timetables are optimal it may return another one. The `lp`
    surrogate, which uses only the objective, turns it off; the final timetable keeps it (the
    timetables it picks are easier to fly: docs/design.md).
    """
    if method not in tuple(TimetableMethod):
        raise ParamError("method", method, f"is not one of {one_of(TimetableMethod)}")
    rate = 0.0 if free_rate is None else float(free_rate)
    weight = float(instance.objective.makespan_weight if makespan_weight is None else makespan_weight)
    if not (rate >= 0.0 and math.isfinite(rate)):
        raise ParamError("free_rate", free_rate, "must be a finite number >= 0")
    if not (weight >= 0.0 and math.isfinite(weight)):
        raise ParamError("makespan_weight", makespan_weight, "must be a finite number >= 0")

    estimates.check_sizes(len(instance.vehicles), len(instance.waypoints))
    legs, problem = legs_of(instance, estimates, assignment, bounds)
    if problem:
        return Timetable(TimetableStatus.INFEASIBLE, message=problem)
    if not legs:
        return Timetable(TimetableStatus.OPTIMAL, tuple(() for _ in assignment.routes), 0.0, "no legs")
    if method == TimetableMethod.LP:
        return solve_lp(instance, assignment, legs, rate, weight, allowance, presolve)
    return solve_greedy(instance, assignment, legs, rate, weight)
