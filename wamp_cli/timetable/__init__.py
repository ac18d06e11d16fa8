"""Timetables: when each assigned waypoint should be achieved (paper, "Generating a Timetable").

Modules: `legs` (what each leg may take, from the estimates and the router's bounds), `lp` (the
paper's LP, built by a compiled kernel) over `highs` (the HiGHS wrapper), `greedy` (the paper's
greedy technique, over the `stn`), `solve` (`solve_timetable`, either of them), `route_lp` (the
LP's objective for many assignments: the sequencer's `lp` surrogate) and `turns` (the time each
leg likely needs to turn, which the planner asks the LP for).

Bounds fed back by the router ("When Routing Fails") raise a leg's minimum duration. When a
bound exceeds the leg's cheapest duration, the excess is free time (the estimate's cost never
falls below its cheapest path's), so the reported objective always equals
`sum(LegEstimate.cost_at(duration, free_rate)) + makespan_weight * makespan`.

The names below load on first use, so that `timetable.stn` (which the diagnosis and the
pre-flight check use) comes without the LP's compiled kernels, HiGHS and Numba.
"""

from __future__ import annotations

from typing import Any

__all__ = ["RouteLP", "solve_timetable", "turn_allowances"]


def __getattr__(name: str) -> Any:
    if name == "RouteLP":
        from .route_lp import RouteLP

        return RouteLP
    if name == "solve_timetable":
        from .solve import solve_timetable

        return solve_timetable
    if name == "turn_allowances":
        from .turns import turn_allowances

        return turn_allowances
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
