"""The router's feedback: each failed leg's true minimum duration becomes a bound.

Paper, "When Routing Fails": a leg the router cannot fly in time passes its true minimum
duration back; the timetable is solved again with it as the leg's minimum. `BoundRule` adds
one refinement: a leg's reported minimum depends on its start pose, which moves when the legs
before it are routed again on the next timetable, so a leg can fail again by a fraction of a
percent, round after round, until the replans run out and waypoints are dropped. The bound fed
back for a leg that failed before is its reported minimum plus CREEP_PAD, doubling with every
repeat, which ends such a creep in a few rounds at the price of that much idle time on legs
that failed repeatedly (docs/design.md, "Repeated failures escalate").
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator

from .stages import BoundKey, Bounds, RouteFailure

# Relative pad on a bound fed back for a leg that failed before, doubling per repeat.
CREEP_PAD = 0.002


def every_failure(failures: Iterable[RouteFailure]) -> Iterator[RouteFailure]:
    """Each vehicle's first failure and the later ones its look-ahead found."""
    for first in failures:
        yield first
        yield from first.later


class BoundRule:
    """Turns failures into bounds, remembering how often each leg has failed."""

    def __init__(self) -> None:
        self._failed_before: dict[BoundKey, int] = {}

    def bound(self, failure: RouteFailure) -> float:
        """The bound fed back for a failed leg: its reported minimum, padded when the same leg
        (vehicle, from-node, waypoint) has failed before, by CREEP_PAD doubling each time."""
        key = (failure.vehicle, failure.node, failure.waypoint)
        again = self._failed_before.get(key, 0)
        self._failed_before[key] = again + 1
        if not again or not math.isfinite(failure.min_duration):
            return failure.min_duration
        return failure.min_duration * (1.0 + CREEP_PAD * 2.0 ** (again - 1))

    def learn(self, bounds: Bounds, failures: Iterable[RouteFailure]) -> Bounds:
        """`bounds` raised by every failure of a round (`every_failure`)."""
        for f in every_failure(failures):
            bounds = bounds.with_bound(f.vehicle, f.node, f.waypoint, self.bound(f))
        return bounds
