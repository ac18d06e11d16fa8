"""The time limit of one solve, and how it is shared between the stages.

`--time-limit S` counts from when the solve began (for `wamp solve`, from the first import).
The planner keeps `reserve` back at the end for routing prefixes, assembling the plan (its exact
cost integrals) and validating it: ASSEMBLE_SECONDS_PER_WAYPOINT each (twice what the project's
2-core machine measures), plus min(0.5 s, 10 %), at most a quarter of the limit. The sequencer
stops in time to leave the router `routing_time` before the reserve, but always gets
MIN_SEQUENCER_SHARE of the limit. With an iteration budget (`clocked=False`) no stage stops on
the clock: the plan depends on the instance, the seed and the options alone.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

ROUTE_SECONDS_PER_WAYPOINT = 0.02  # what a routing round with its replans takes, roughly
ASSEMBLE_SECONDS_PER_WAYPOINT = 0.003  # assembling and self-validating a plan, per waypoint
# The sequencer's least share of the limit, even when start-up and pre-computation used its own:
# enough for a first full schedule of a few dozen waypoints, so that the router has something.
MIN_SEQUENCER_SHARE = 0.05


@dataclass(frozen=True)
class TimeBudget:
    started: float  # `time.perf_counter()` when the limit began
    limit: float  # seconds
    n_waypoints: int
    clocked: bool = True  # False: an iteration budget, no stop on the clock

    @property
    def deadline(self) -> float:
        return self.started + self.limit

    @property
    def reserve(self) -> float:
        """Seconds kept back for assembling and validating the plan."""
        t = self.limit
        return min(0.25 * t, min(0.5, 0.1 * t) + ASSEMBLE_SECONDS_PER_WAYPOINT * self.n_waypoints)

    @property
    def routing_time(self) -> float:
        """Seconds kept from the sequencer for routing (besides the reserve): 15 % of the limit,
        more with many waypoints (ROUTE_SECONDS_PER_WAYPOINT each), at most half."""
        t = self.limit
        return min(0.5 * t, max(0.15 * t, ROUTE_SECONDS_PER_WAYPOINT * self.n_waypoints))

    @property
    def routing_deadline(self) -> float | None:
        """When routing must stop (None: no clock)."""
        return self.deadline - self.reserve if self.clocked else None

    def used_up(self) -> bool:
        """The whole limit has passed (before planning began, say)."""
        return self.clocked and time.perf_counter() >= self.deadline

    def out_of_time(self) -> bool:
        """Only the reserve is left: routing stops, the best plan so far is assembled."""
        return self.clocked and time.perf_counter() > self.deadline - self.reserve

    def sequencer_stop_by(self) -> float | None:
        """When the sequencer must stop (None: no clock)."""
        if not self.clocked:
            return None
        return max(self.deadline - self.reserve - self.routing_time,
                   time.perf_counter() + MIN_SEQUENCER_SHARE * self.limit)  # fmt: skip

    def remaining(self) -> float:
        """Seconds left of the limit, at least 0.05."""
        return max(0.05, self.deadline - time.perf_counter())
