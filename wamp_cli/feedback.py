"""The router's feedback: each failed leg's true minimum duration becomes a bound.

Paper, "When Routing Fails": a leg the router cannot fly in time passes its true minimum
duration back; the timetable is solved again with it as the leg's minimum. `BoundRule` adds
one refinement: a leg's reported minimum depends on its start pose, which moves when the legs
before it are routed again on the next timetable, so a leg can fail again by a fraction of a
percent, round after round, until the replans run out and waypoints are dropped. The bound fed
back for a leg that failed before is its reported minimum plus CREEP_PAD, doubling with every
repeat, which ends such a creep in a few rounds at the price of that much idle time on legs
that failed repeatedly (docs/design.md, "Repeated failures escalate").

A second one: vehicles of the same speed and turn radius (and, for the leg from the start, the
same start pose) fly a leg between two waypoints alike, so a bound learned for one of them is
given to all of its twins. Without it the sequencer answers a failure by moving the leg to a
twin, which fails it again, one restart per twin (docs/design.md, "Bounds shared by twins").
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator

from .model import Instance
from .stages import BoundKey, Bounds, RouteFailure

# Relative pad on a bound fed back for a leg that failed before, doubling per repeat.
CREEP_PAD = 0.002


def every_failure(failures: Iterable[RouteFailure]) -> Iterator[RouteFailure]:
    """Each vehicle's first failure and the later ones its look-ahead found."""
    for first in failures:
        yield first
        yield from first.later


def twins_of(instance: Instance) -> tuple[tuple[tuple[int, ...], tuple[int, ...]], ...]:
    """For each vehicle: the vehicles (itself included) of its speed and turn radius, and
    those of them that also share its start pose."""
    vehicles = instance.vehicles

    def flies(v: int) -> tuple[float, float]:
        return (float(vehicles[v].speed), float(vehicles[v].turn_radius))

    def starts(v: int) -> tuple[float, ...]:
        return (*map(float, vehicles[v].start), float(vehicles[v].heading))

    out = []
    for v in range(len(vehicles)):
        alike = tuple(u for u in range(len(vehicles)) if flies(u) == flies(v))
        out.append((alike, tuple(u for u in alike if starts(u) == starts(v))))
    return tuple(out)


class BoundRule:
    """Turns failures into bounds, remembering how often each leg has failed.

    `twins` (`twins_of`): which vehicles share each vehicle's bounds; None, each its own.
    """

    def __init__(self, twins: tuple[tuple[tuple[int, ...], tuple[int, ...]], ...] | None = None) -> None:
        self._failed_before: dict[BoundKey, int] = {}
        self.twins = twins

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
            bound = self.bound(f)
            for u, node in self._twin_legs(f):
                bounds = bounds.with_bound(u, node, f.waypoint, bound)
        return bounds

    def _twin_legs(self, f: RouteFailure) -> list[tuple[int, int]]:
        """(vehicle, from-node) of the failed leg for the vehicle and each of its twins: a
        start node (< the number of vehicles) is each twin's own start."""
        if self.twins is None:
            return [(f.vehicle, f.node)]
        alike, same_start = self.twins[f.vehicle]
        if f.node == f.vehicle:  # the leg from the start
            return [(u, u) for u in same_start]
        return [(u, f.node) for u in alike]
