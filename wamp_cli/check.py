"""The pre-flight check: what in an instance cannot work, or is probably a mistake, before solving.

`check_instance` reads the instance alone, with no grid, no estimates and no compiled kernel
(nothing here imports Numba or the planner), so it answers in milliseconds. `wamp check`
prints its findings, and `wamp solve` prints them as warnings before it plans. Each `Finding`
names the field to blame by its path, as the instance's own errors do. In reading order:

- a vehicle `heading` or a waypoint `heading` range that looks like radians (the rule below);
- a vehicle start inside a keep-out: no point of a path may lie there, so it cannot fly at all;
- a waypoint circle that reaches into a keep-out: entirely inside, it cannot be achieved;
  partly, only the part outside can;
- a waypoint that every vehicle is forbidden, or whose window closes before any allowed vehicle
  could get there flying straight from its start at its speed (`diagnose.impossible_alone`);
- relative constraints that contradict each other or the windows (`diagnose.conflict_cycles`),
  one finding per group of waypoints joined by them.

A waypoint whose allowed vehicles all start inside keep-outs is not listed again: the vehicles'
starts are.

**Radians.** Headings are degrees. Read in degrees, a heading written in radians is a sliver
near 0° given with fractions, so:

- a waypoint's range `[a, b]` looks like radians when both ends lie within [-2π, 2π] and they
  are not both whole numbers (`[1.4, 1.75]`; `[0, 5]` is taken as degrees);
- a vehicle's `heading` h, not a whole number and 0 < |h| <= 2π, looks like radians when it lies
  within `RADIANS_BY_HAND` of a multiple of π/12 or π/8 and is not written with one decimal (how
  radians are written by hand: 0.785, 1.57, 3.1416; degrees often come with one decimal, and
  5.5 lies 0.0022 from 7π/4), or when the instance gives at least two headings (vehicle
  headings and waypoint ranges other than the default) and every one of them lies within
  [-2π, 2π].

Whole numbers are never taken for radians. The shipped instances give none of these
(`tests/test_check.py` runs `wamp check` on every one).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

from .diagnose import Impossible, conflict_cycles, impossible_alone, straight_line_time
from .geometry.keepout import circle_meets_triangle, starts_in_keepouts
from .model import Instance
from .numeric import InstanceArrays

TAU = 2.0 * math.pi
# How far a hand-written radian value (1.57, 3.14) may lie from its multiple of π/12 or π/8.
RADIANS_BY_HAND = 0.005
_SIMPLE_ANGLES = tuple(sorted({k * math.pi / 12 for k in range(1, 25)} | {k * math.pi / 8 for k in range(1, 17)}))
_MAX_NAMES = 5  # waypoint ids or constraints named in one finding
_DEFAULT_RANGE = (0.0, 360.0)


@dataclass(frozen=True)
class Finding:
    """One thing that cannot work, or is probably a mistake: the field's path and what is wrong."""

    field: str
    message: str

    def __str__(self) -> str:
        return f"{self.field}: {self.message}"


def check_instance(instance: Instance) -> list[Finding]:
    """Every finding of the pre-flight check (module doc), vehicles first, then waypoints, then
    relative constraints, each in instance order."""
    unit = instance.units.time if instance.units else None
    trapped = starts_in_keepouts([v.start for v in instance.vehicles], instance.keepouts, instance.pos_tol)
    alone = [
        impossible_alone(instance, j, trapped, lambda v, j=j: straight_line_time(instance, v, j), unit)
        for j in range(len(instance.waypoints))
    ]
    return [*_vehicles(instance, trapped), *_waypoints(instance, alone), *_relative(instance, alone)]


# ----------------------------------------------------------------------------- headings


def _within_turn(x: float) -> bool:
    return abs(x) <= TAU + 1e-9


def _whole(x: float) -> bool:
    return x == math.floor(x)


def _one_decimal(x: float) -> bool:
    return abs(10.0 * x - round(10.0 * x)) < 1e-6


def _written_as_radians(h: float) -> bool:
    """Near a simple fraction of a turn in radians, with more than one decimal."""
    return not _one_decimal(h) and any(abs(abs(h) - a) <= RADIANS_BY_HAND for a in _SIMPLE_ANGLES)


def _given_ranges(instance: Instance) -> list[tuple[float, float]]:
    return [w.heading for w in instance.waypoints if w.heading != _DEFAULT_RANGE]


def _all_headings_within_turn(instance: Instance) -> bool:
    """At least two headings given, every one (both ends of a range) within [-2π, 2π]."""
    ranges = _given_ranges(instance)
    return (
        len(instance.vehicles) + len(ranges) >= 2
        and all(_within_turn(v.heading) for v in instance.vehicles)
        and all(_within_turn(a) and _within_turn(b) for a, b in ranges)
    )


def vehicle_heading_looks_like_radians(h: float, all_within_turn: bool) -> bool:
    """The vehicle rule of the module doc; `all_within_turn`: every heading of the instance is."""
    if h == 0.0 or _whole(h) or not _within_turn(h):
        return False
    return _written_as_radians(h) or all_within_turn


def range_looks_like_radians(a: float, b: float) -> bool:
    """The waypoint rule of the module doc."""
    return _within_turn(a) and _within_turn(b) and not (_whole(a) and _whole(b))


def _degrees(x: float) -> str:
    return f"{round(math.degrees(x), 1):g}"


_RADIANS = "looks like radians; headings are degrees"


# ----------------------------------------------------------------------------- findings


def _vehicles(instance: Instance, trapped: dict[int, int]) -> Iterator[Finding]:
    all_within_turn = _all_headings_within_turn(instance)
    for i, v in enumerate(instance.vehicles):
        if vehicle_heading_looks_like_radians(v.heading, all_within_turn):
            yield Finding(f"vehicles[{i}].heading", f"{v.heading:g} {_RADIANS} (did you mean {_degrees(v.heading)}?)")
        if i in trapped:
            yield Finding(
                f"vehicles[{i}].start",
                f"{_point(v.start)} lies inside keepouts[{trapped[i]}], where no vehicle may fly, "
                f"so {v.id} cannot fly at all",
            )


def _waypoints(instance: Instance, alone: list[Impossible | None]) -> Iterator[Finding]:
    for j, w in enumerate(instance.waypoints):
        a, b = w.heading
        if w.heading != _DEFAULT_RANGE and range_looks_like_radians(a, b):
            yield Finding(
                f"waypoints[{j}].heading",
                f"[{a:g}, {b:g}] {_RADIANS} (did you mean [{_degrees(a)}, {_degrees(b)}]?)",
            )
        why = alone[j]
        if why is not None and why.field == "window":
            yield Finding(f"waypoints[{j}].window", f"{why.reason}, flying straight from its start at its speed")
        elif why is not None and why.field:  # the vehicles' starts are reported on the vehicles
            yield Finding(f"waypoints[{j}].{why.field}", why.reason)
        if why is None or why.field != "center":
            for t, tri in enumerate(instance.keepouts):
                if circle_meets_triangle(w.center[0], w.center[1], w.radius, tri, instance.pos_tol):
                    yield Finding(
                        f"waypoints[{j}].center",
                        f"its circle (radius {w.radius:g} around {_point(w.center)}) reaches into keepouts[{t}]; "
                        "only the part outside it can be achieved",
                    )


def _relative(instance: Instance, alone: list[Impossible | None]) -> Iterator[Finding]:
    """One finding per group of conflicting waypoints joined by relative constraints; those that
    are impossible on their own do not count (constraints bind achieved waypoints only)."""
    if not instance.relative:
        return
    cycles = conflict_cycles(instance, {j for j, why in enumerate(alone) if why is None})
    if not cycles:
        return
    rels = [(i, a, b) for i, (a, b, _, _) in enumerate(InstanceArrays.of(instance).relative()) if a in cycles and b in cycles]
    group = {j: j for j in cycles}  # union-find over the constraints between conflicting waypoints

    def root(j: int) -> int:
        while group[j] != j:
            group[j] = group[group[j]]
            j = group[j]
        return j

    for _, a, b in rels:
        group[root(a)] = root(b)
    members: dict[int, list[int]] = {}
    for j in sorted(cycles):
        members.setdefault(root(j), []).append(j)
    for js in sorted(members.values()):
        inside = set(js)
        paths = [f"relative[{i}]" for i, a, b in rels if a in inside]
        windows = any(cycles[j].windows for j in js)
        names = _names([instance.waypoints[j].id for j in js])
        verb = "contradicts" if len(paths) == 1 else "contradict"
        what = ("the windows" if len(paths) == 1 else "each other and the windows") if windows else "each other"
        both = "both" if len(js) == 2 else "all"
        yield Finding(_names(paths) if paths else "relative", f"{verb} {what}, so {names} cannot {both} be achieved")


def _names(items: list[str]) -> str:
    if len(items) == 1:
        return items[0]
    shown = items[:_MAX_NAMES]
    if len(items) > len(shown):
        return f"{', '.join(shown)} and {len(items) - len(shown)} more"
    return f"{', '.join(shown[:-1])} and {shown[-1]}"


def _point(p: tuple[float, float]) -> str:
    return f"[{p[0]:g}, {p[1]:g}]"
