"""What an edit broke: a plan's routes checked against an edited instance (`wamp validate
--against`).

The old plan is carried over to the edited instance by vehicle id and waypoint id: each edited
vehicle keeps its old visits and path (a vehicle the edit added gets none), waypoints the edit
added are unassigned, and what no longer exists is reported. The numbers a plan derives from
its instance (visit poses, costs, makespans, the objective) are recomputed on the edited one, so
that `validate_plan` on the carried-over plan lists exactly the rules the routes now break, not
the stale numbers. Where-paths of vehicles and visits point into the old plan file; the edited
instance's own entries are named `edited.relative[i]`, `keepouts[i]` and so on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from .geometry import Field, PathGeom, Seg, from_model, norm_deg, path_cost
from .model import Instance, Plan, Unassigned, Vehicle, VehiclePlan, Visit, status_for
from .validate import Violation, validate_plan

ADDED_REASON = "added by the edit"
# The vehicle fields whose change moves or reshapes what an old path can fly.
FLIGHT_FIELDS = ("start", "heading", "speed", "turn_radius")


@dataclass(frozen=True)
class Totals:
    """A plan's headline numbers."""

    cost: float
    makespan: float
    objective: float

    @classmethod
    def of(cls, plan: Plan) -> Totals:
        return cls(cost=plan.cost, makespan=plan.makespan, objective=plan.objective)

    def to_dict(self) -> dict[str, float]:
        return {"cost": self.cost, "makespan": self.makespan, "objective": self.objective}


@dataclass(frozen=True)
class AgainstReport:
    """The old plan on the edited instance.

    `plan` is the carried-over plan (edited instance embedded, numbers recomputed); `violations`
    the rules its routes break there; `edits` what the edit changed about the plan's vehicles
    and waypoints, for reading, not violations; `old` the totals the plan reported, `new` the
    recomputed ones (a changed cost is what the edit did, not a violation); `before_edit` the
    rules the plan already broke against its own instance.
    """

    plan: Plan
    violations: tuple[Violation, ...]
    edits: tuple[str, ...]
    old: Totals
    before_edit: tuple[Violation, ...]

    @property
    def new(self) -> Totals:
        return Totals.of(self.plan)

    @property
    def valid(self) -> bool:
        return not self.violations

    @property
    def complete(self) -> bool:
        """Every rule holds and every waypoint of the edited instance is achieved."""
        return self.valid and not self.plan.unassigned

    def to_dict(self) -> dict[str, Any]:
        return {
            "valid": self.valid,
            "complete": self.complete,
            "status": self.plan.status,
            "violations": [v.to_dict() for v in self.violations],
            "unassigned": [u.model_dump() for u in self.plan.unassigned],
            "edits": list(self.edits),
            "old": self.old.to_dict(),
            "new": self.new.to_dict(),
            "before_edit": [v.to_dict() for v in self.before_edit],
        }


def validate_against(plan: Plan, edited: Instance) -> AgainstReport:
    """Check the routes of `plan` against the `edited` instance: every rule they break there."""
    with np.errstate(all="ignore"):
        return _validate_against(plan, edited)


def _validate_against(plan: Plan, edited: Instance) -> AgainstReport:
    old_inst = plan.instance
    old_waypoints = {w.id for w in old_inst.waypoints}
    old_vehicles = {v.id: v for v in old_inst.vehicles}
    new_waypoints = edited.waypoint_index()
    new_vehicles = {v.id: v for v in edited.vehicles}
    violations: list[Violation] = []
    edits: list[str] = []

    # The old plan's vehicles by id (the first of a repeated id; `before_edit` flags the rest).
    old_index: dict[str, int] = {}
    for i, vp in enumerate(plan.vehicles):
        old_index.setdefault(vp.id, i)

    # Waypoints that lose their visit because the vehicle that flew to them is gone.
    kept_visits = {v.waypoint for vp in plan.vehicles if vp.id in new_vehicles for v in vp.visits}
    orphaned: dict[str, str] = {}
    for i, vp in enumerate(plan.vehicles):
        if vp.id in new_vehicles:
            continue
        lost = [v.waypoint for v in vp.visits if v.waypoint in new_waypoints]
        if not lost:
            edits.append(f"vehicles[{i}] {vp.id}: removed by the edit (nothing it achieved remains)")
            continue
        violations.append(Violation(
            "vehicle-removed", f"vehicles[{i}]",
            f"{vp.id!r} was removed by the edit; what it achieved ({', '.join(lost)}) is now unassigned", i,
        ))
        for wid in lost:
            if wid not in kept_visits:
                orphaned.setdefault(wid, f"{wid}: its vehicle {vp.id} was removed by the edit")

    if edited.cost != old_inst.cost:
        edits.append("cost: the cost field changed; costs are recomputed on the edited one")
    if edited.objective != old_inst.objective:
        edits.append(f"objective.makespan_weight: {old_inst.objective.makespan_weight:g} -> "
                     f"{edited.objective.makespan_weight:g}")

    removed_visits: set[str] = set()
    vehicles: list[VehiclePlan] = []
    new_to_old: list[int | None] = []
    field = Field(edited.cost)
    for j, vehicle in enumerate(edited.vehicles):
        i = old_index.get(vehicle.id)
        new_to_old.append(i)
        if i is None:
            edits.append(f"edited.vehicles[{j}] {vehicle.id}: added by the edit; the plan gives it nothing")
            vehicles.append(VehiclePlan(id=vehicle.id, visits=(), path=(), cost=0.0, makespan=0.0))
            continue
        vp = plan.vehicles[i]
        before = old_vehicles.get(vehicle.id)
        if before is not None:
            edits.extend(
                f"vehicles[{i}] {vehicle.id}: {name} {_show(getattr(before, name))} -> {_show(getattr(vehicle, name))}"
                for name in FLIGHT_FIELDS
                if getattr(before, name) != getattr(vehicle, name)
            )
        for k, visit in enumerate(vp.visits):
            if visit.waypoint not in new_waypoints and visit.waypoint in old_waypoints:
                where = f"vehicles[{i}].visits[{k}]"
                removed_visits.add(where)
                violations.append(Violation(
                    "waypoint-removed", where, f"visits {visit.waypoint!r}, which the edit removed", i
                ))
        vehicles.append(_reflown(vp, vehicle, field))

    # Unassigned: what still exists of the old list, then the orphans, then what the edit added.
    unassigned: list[Unassigned] = []
    listed: set[str] = set()
    for k, u in enumerate(plan.unassigned):
        if u.waypoint in old_waypoints and u.waypoint not in new_waypoints:
            edits.append(f"unassigned[{k}] {u.waypoint}: removed by the edit (it was unassigned)")
        else:
            unassigned.append(u)
            listed.add(u.waypoint)
    for wid, reason in orphaned.items():
        if wid not in listed:
            unassigned.append(Unassigned(waypoint=wid, reason=reason))
            listed.add(wid)
    for w in edited.waypoints:
        if w.id not in old_waypoints and w.id not in listed and w.id not in kept_visits:
            unassigned.append(Unassigned(waypoint=w.id, reason=f"{w.id}: {ADDED_REASON}"))

    cost = sum(v.cost for v in vehicles)
    makespan = max((v.makespan for v in vehicles), default=0.0)
    carried = plan.model_copy(update={
        "instance": edited,
        "status": status_for(len(unassigned), sum(len(v.visits) for v in vehicles)),
        "cost": cost,
        "makespan": makespan,
        "objective": cost + edited.objective.makespan_weight * makespan,
        "unassigned": tuple(unassigned),
        "vehicles": tuple(vehicles),
    })
    for v in validate_plan(carried):
        v = _in_old_plan(v, new_to_old)
        if v.rule == "unknown-waypoint" and v.where in removed_visits:
            continue  # told above, as a waypoint the edit removed
        violations.append(v)
    return AgainstReport(
        plan=carried,
        violations=tuple(violations),
        edits=tuple(edits),
        old=Totals.of(plan),
        before_edit=tuple(validate_plan(plan)),
    )


def _reflown(vp: VehiclePlan, vehicle: Vehicle, field: Field) -> VehiclePlan:
    """The vehicle's old path and visit times, flown by the edited vehicle on the edited cost
    field: visit poses, makespan and cost recomputed as the validator would."""
    segs = [from_model(s) for s in vp.path]
    start = Seg(vehicle.start[0], vehicle.start[1], math.radians(vehicle.heading), 0.0)
    geom = PathGeom(segs or [start])
    visits = []
    for visit in vp.visits:
        s = vehicle.speed * visit.time
        if 0.0 <= s <= geom.length:
            x, y, th = geom.at(np.array([s]))
            pose = (float(x[0]), float(y[0]), norm_deg(math.degrees(float(th[0]))))
            visit = Visit(waypoint=visit.waypoint, time=visit.time, pose=pose)
        visits.append(visit)  # a visit past the path's end keeps its pose: the validator flags it
    makespan = max(0.0, max((v.time for v in vp.visits), default=0.0))
    cost = path_cost(field, segs, vehicle.speed, vehicle.speed * makespan) if segs else 0.0
    return vp.model_copy(update={"visits": tuple(visits), "cost": cost, "makespan": makespan})


def _in_old_plan(v: Violation, new_to_old: list[int | None]) -> Violation:
    """A violation of the carried-over plan, its where-path pointing into the old plan file (or,
    for the instance's own entries, into the edited instance)."""
    if v.vehicle is not None and new_to_old[v.vehicle] is not None:
        prefix, old = f"vehicles[{v.vehicle}]", new_to_old[v.vehicle]
        if v.where.startswith(prefix):
            return replace(v, where=f"vehicles[{old}]{v.where[len(prefix):]}", vehicle=old)
    if v.where.startswith("instance."):
        return replace(v, where=f"edited.{v.where[len('instance.'):]}")
    return v


def _show(value: Any) -> str:
    if isinstance(value, tuple):
        return "[" + ", ".join(f"{x:g}" for x in value) + "]"
    return f"{value:g}"
