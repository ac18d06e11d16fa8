"""Re-planning from an earlier plan (`wamp solve EDITED --from OLD`).

The old plan, of the same instance or an edited one, is read against the instance being
planned, vehicles and waypoints matched by id (`Previous.of`): its visiting orders, without the
waypoints the edit removed, seed the search, and the waypoints the edit added wait in the
holding list. The new plan stays close to the old one by a stated rule (docs/design.md,
"Re-planning"): first the old orders with the waiting waypoints inserted; then the search with
every old waypoint held to its old vehicle (new waypoints free); then freely. A later answer is
taken only when it keeps waypoints the one before cannot (by the plan order of `priority`), or
when its surrogate cost is lower by at least `switch_gain` times the one before's for each
waypoint it reorders (the held search) or gives to another vehicle (the free one).
`differences` counts what changed, for the plan's stats.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from .geometry import PathGeom, from_model
from .geometry.segments import Pose
from .model import Instance, Plan
from .router.cache import CachedLeg, LegCache
from .router.pieces import pieces_of
from .stages import Assignment, Bounds


@dataclass(frozen=True)
class Previous:
    """An earlier plan's orders in the indices of the instance being planned."""

    routes: tuple[tuple[int, ...], ...]  # per vehicle of this instance: its old visits still here
    vehicle_of: dict[int, int]  # waypoint index -> the vehicle index that visited it
    removed: tuple[str, ...]  # ids the old plan visited that this instance no longer has
    added: tuple[int, ...]  # waypoint indices the old plan did not know
    legs: tuple[OldLeg, ...] = ()  # the old plan's legs that still fly in this instance

    @classmethod
    def of(cls, plan: Plan, instance: Instance) -> Previous:
        vindex, windex = instance.vehicle_index(), instance.waypoint_index()
        routes: list[list[int]] = [[] for _ in instance.vehicles]
        removed: list[str] = []
        for vp in plan.vehicles:
            v = vindex.get(vp.id)
            for visit in vp.visits:
                j = windex.get(visit.waypoint)
                if j is None:
                    removed.append(visit.waypoint)
                elif v is not None:
                    routes[v].append(j)
        known = {w.id for w in plan.instance.waypoints}
        added = tuple(j for j, w in enumerate(instance.waypoints) if w.id not in known)
        vehicle_of = {j: v for v, r in enumerate(routes) for j in r}
        return cls(tuple(tuple(r) for r in routes), vehicle_of, tuple(removed), added, _old_legs(plan, instance))

    def bounds(self) -> Bounds:
        """Each old leg's flown duration as its minimum, and kept (`Bounds.kept`): the timetable
        then gives a leg the old plan kept its old duration, which the leg cache (`seed`) holds
        flown, instead of a shorter one the router would first have to fail or a longer one it
        would route again."""
        durations = {(leg.vehicle, leg.node, leg.waypoint): leg.t_end - leg.t_start for leg in self.legs}
        return Bounds(durations, kept=frozenset(durations))

    def seed(self, cache: LegCache) -> None:
        """Put the old legs into a router's leg cache, as if flown in this solve."""
        n_vehicles = len(self.routes)
        for leg in self.legs:
            cache.put(cache.key(leg.vehicle, leg.pose, leg.waypoint, leg.t_start, leg.t_end), CachedLeg(leg.pieces))
            if leg.node >= n_vehicles:  # it departs from a waypoint: arriving there as before re-uses it
                cache.arrivals[(leg.vehicle, leg.node - n_vehicles)] = leg.pose

    def initial(self) -> Assignment:
        """The old orders as a seed (the sequencer repairs what the edit made impossible)."""
        return Assignment(self.routes)

    def held(self, instance: Instance) -> Instance:
        """`instance` with each old waypoint pinned to its old vehicle, where it may still go."""
        ids = [v.id for v in instance.vehicles]
        waypoints = []
        for j, w in enumerate(instance.waypoints):
            v = self.vehicle_of.get(j)
            if v is not None and w.vehicle is None and w.allows(ids[v]):
                w = w.model_copy(update={"vehicle": ids[v]})
            waypoints.append(w)
        return instance.model_copy(update={"waypoints": tuple(waypoints)})


@dataclass(frozen=True)
class OldLeg:
    """One leg of the old plan, in this instance's indices, as the router's cache keeps legs."""

    vehicle: int
    node: int  # the leg's start node: the vehicle (its start) or V + the previous waypoint
    waypoint: int
    t_start: float
    t_end: float
    pose: Pose  # where the leg starts
    pieces: tuple[tuple[int, float, float], ...]


def _old_legs(plan: Plan, instance: Instance) -> tuple[OldLeg, ...]:
    """The old plan's legs that are still flyable as they were: same map, keep-outs and cost
    field, same vehicle, both its waypoints unchanged (circle and heading range). A leg is
    re-used only from the very pose it started at (the cache's key), so a leg after a change
    in its route is simply never looked up."""
    old = plan.instance
    if (old.size, old.keepouts, old.cost) != (instance.size, instance.keepouts, instance.cost):
        return ()
    vindex, windex = instance.vehicle_index(), instance.waypoint_index()
    old_vehicles = {v.id: v for v in old.vehicles}
    old_waypoints = {w.id: w for w in old.waypoints}
    n_vehicles = len(instance.vehicles)
    out: list[OldLeg] = []
    for vp in plan.vehicles:
        v = vindex.get(vp.id)
        if v is None or not vp.path:
            continue
        veh = instance.vehicles[v]
        if old_vehicles.get(vp.id) != veh:
            continue
        segs = [from_model(s) for s in vp.path]
        geom = PathGeom(segs)
        node, t_prev = v, 0.0
        pose = Pose(float(veh.start[0]), float(veh.start[1]), math.radians(veh.heading))
        for visit in vp.visits:
            j = windex.get(visit.waypoint)
            w_old = old_waypoints.get(visit.waypoint)
            piece = geom.between(veh.speed * t_prev, veh.speed * visit.time)
            end = geom.pose_at(veh.speed * visit.time)
            same = j is not None and w_old is not None and _same_target(w_old, instance.waypoints[j])
            if same and node is not None and piece:
                out.append(OldLeg(v, node, j, t_prev, visit.time, pose, tuple(pieces_of(piece))))
            # A leg from a waypoint that moved (or went) starts from a pose that means nothing
            # now: it is neither re-used nor kept.
            node = n_vehicles + j if same else None
            t_prev, pose = visit.time, end
    return tuple(out)


def _same_target(a, b) -> bool:
    return (a.center, a.radius, a.heading) == (b.center, b.radius, b.heading)


def moved(previous: Previous, assignment: Assignment) -> int:
    """Old waypoints `assignment` gives to another vehicle than before."""
    return sum(1 for v, r in enumerate(assignment.routes) for j in r
               if previous.vehicle_of.get(j, v) != v)  # fmt: skip


def buys_enough(base_score: int, base_value: float, score: int, value: float, n_changed: int,
                switch_gain: float) -> bool:
    """Whether an answer that changes `n_changed` waypoints (of vehicle, or of order) replaces
    the base answer: it keeps more by the plan order, or at an equal score its surrogate is
    lower by `switch_gain` x the base's per waypoint changed (at least one)."""
    if score != base_score:
        return score > base_score
    return value < base_value - switch_gain * abs(base_value) * max(1, n_changed)


def reordered(a: Assignment, b: Assignment) -> int:
    """Waypoints `b` must move to restore `a`'s order on each vehicle (of those both put on
    that vehicle: the longest common subsequence's complement)."""
    n = 0
    for ra, rb in zip(a.routes, b.routes, strict=True):
        common = [j for j in rb if j in set(ra)]
        n += len(common) - _lcs([j for j in ra if j in set(rb)], common)
    return n


def differences(previous: Previous, routes: Sequence[Sequence[int]]) -> dict[str, Any]:
    """What a re-plan changed: old waypoints now on another vehicle, old waypoints on their old
    vehicle but out of their old order (those a vehicle's new order must move to restore the
    old one: the longest common subsequence's complement), waypoints added and removed."""
    new = Assignment(tuple(tuple(r) for r in routes))
    changed_order = reordered(Assignment(previous.routes), new)
    kept = sum(1 for r in routes for j in r if j in previous.vehicle_of)
    return {
        "kept_from_previous": kept,
        "changed_vehicle": moved(previous, new),
        "changed_order": changed_order,
        "added": len(previous.added),
        "removed": len(previous.removed),
    }


def _lcs(a: Sequence[int], b: Sequence[int]) -> int:
    """Length of the longest common subsequence of two short sequences."""
    row = [0] * (len(b) + 1)
    for x in a:
        prev = 0
        for k, y in enumerate(b):
            cur = row[k + 1]
            row[k + 1] = prev + 1 if x == y else max(row[k + 1], row[k])
            prev = cur
    return row[-1]
