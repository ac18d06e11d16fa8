"""Values passed between pipeline stages (see docs/design.md).

Each stage takes what it needs and returns one of these; none reaches into another's internals.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Mapping
from dataclasses import dataclass, field

# (vehicle, from-node, to-waypoint) -> minimum duration learned from the router.
BoundKey = tuple[int, int, int]


@dataclass(frozen=True)
class Bounds:
    """Minimum leg durations fed back by the router (paper, "When Routing Fails")."""

    min_duration: Mapping[BoundKey, float] = field(default_factory=dict)

    def get(self, v: int, n: int, j: int, default: float) -> float:
        return max(default, self.min_duration.get((v, n, j), -math.inf))

    def with_bound(self, v: int, n: int, j: int, duration: float) -> Bounds:
        new = dict(self.min_duration)
        new[(v, n, j)] = max(duration, new.get((v, n, j), -math.inf))
        return Bounds(new)


@dataclass(frozen=True)
class Assignment:
    """The sequencer's answer: an ordered route of waypoint indices per vehicle, plus the rest."""

    routes: tuple[tuple[int, ...], ...]
    unassigned: tuple[int, ...] = ()

    def node_before(self, v: int, k: int, n_vehicles: int) -> int:
        """The node the k-th leg of vehicle v starts from (its start, or the previous waypoint)."""
        return v if k == 0 else n_vehicles + self.routes[v][k - 1]

    @property
    def n_assigned(self) -> int:
        return sum(len(r) for r in self.routes)


class LPStatus(enum.Enum):
    OPTIMAL = "optimal"
    INFEASIBLE = "infeasible"
    ERROR = "error"


@dataclass(frozen=True)
class Timetable:
    """Arrival times per vehicle, aligned with `Assignment.routes`, and the estimated objective."""

    status: LPStatus
    times: tuple[tuple[float, ...], ...] = ()
    objective: float = math.inf
    message: str = ""


@dataclass(frozen=True)
class RouteFailure:
    """A leg the router could not fly in time: its true minimum duration goes back upstream."""

    vehicle: int
    leg: int  # index into the vehicle's route
    node: int  # from-node (docs/design.md)
    waypoint: int
    min_duration: float  # what the router found it really needs (inf: not at all)
    reason: str = ""
    # Further legs of the same route that failed when the router went on past this one at its
    # minimum duration (RouterParams.lookahead); their start poses are that continuation's.
    later: tuple[RouteFailure, ...] = ()
