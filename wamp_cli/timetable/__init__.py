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
"""

from .route_lp import RouteLP
from .solve import solve_timetable
from .turns import turn_allowances

__all__ = ["RouteLP", "solve_timetable", "turn_allowances"]
