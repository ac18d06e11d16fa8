"""Re-planning from an earlier plan (`wamp solve EDITED --from OLD`).

The old plan, of the same instance or an edited one, is read against the instance being
planned, vehicles and waypoints matched by id (`Previous.of`): its visiting orders, without the
waypoints the edit removed, seed the search, and the waypoints the edit added wait in the
holding list. The new plan stays close to the old one by a stated rule (docs/design.md,
"Re-planning"): the search runs first with every old waypoint held to its old vehicle (new
waypoints free), then freely from that answer; the free answer is taken only when it keeps
waypoints the held one cannot (by the plan order of `priority`), or when its surrogate cost is
lower by at least `switch_gain` times the held answer's for each waypoint that changes vehicle.
`differences` counts what changed, for the plan's stats.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from .model import Instance, Plan
from .stages import Assignment

# What one waypoint's move to another vehicle must buy, as a fraction of the surrogate cost.
DEFAULT_SWITCH_GAIN = 0.01


@dataclass(frozen=True)
class Previous:
    """An earlier plan's orders in the indices of the instance being planned."""

    routes: tuple[tuple[int, ...], ...]  # per vehicle of this instance: its old visits still here
    vehicle_of: dict[int, int]  # waypoint index -> the vehicle index that visited it
    removed: tuple[str, ...]  # ids the old plan visited that this instance no longer has
    added: tuple[int, ...]  # waypoint indices the old plan did not know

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
        return cls(tuple(tuple(r) for r in routes), vehicle_of, tuple(removed), added)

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


def moved(previous: Previous, assignment: Assignment) -> int:
    """Old waypoints `assignment` gives to another vehicle than before."""
    return sum(1 for v, r in enumerate(assignment.routes) for j in r
               if previous.vehicle_of.get(j, v) != v)  # fmt: skip


def take_free(held_score: int, held_value: float, free_score: int, free_value: float, n_moved: int,
              switch_gain: float) -> bool:
    """The rule of the module doc: whether the free search's answer replaces the held one."""
    if free_score != held_score:
        return free_score > held_score
    return free_value < held_value - switch_gain * abs(held_value) * max(1, n_moved)


def differences(previous: Previous, routes: Sequence[Sequence[int]]) -> dict[str, Any]:
    """What a re-plan changed: old waypoints now on another vehicle, old waypoints on their old
    vehicle but out of their old order (those a vehicle's new order must move to restore the
    old one: the longest common subsequence's complement), waypoints added and removed."""
    changed_order = 0
    for v, new in enumerate(routes):
        old = [j for j in previous.routes[v] if j in set(new)]
        common = [j for j in new if previous.vehicle_of.get(j) == v]
        changed_order += len(common) - _lcs(old, common)
    kept = sum(1 for r in routes for j in r if j in previous.vehicle_of)
    return {
        "kept_from_previous": kept,
        "changed_vehicle": moved(previous, Assignment(tuple(tuple(r) for r in routes))),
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
