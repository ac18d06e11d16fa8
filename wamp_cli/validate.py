"""The independent plan validator: every rule of the plan contract, recomputed from scratch.

Nothing reported in a plan is trusted. Poses come from flying the segments from the vehicle's
start, costs from an accurate integral of the instance's cost field, makespans from the visit
times, and every constraint is checked against the embedded instance. Each broken rule is one
`Violation`; an empty list means the plan is valid.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from .geometry import (
    Field,
    PathGeom,
    Seg,
    from_model,
    path_integral,
    segment_hits_triangle,
)
from .geometry.angles import heading_in_range_deg, norm_deg
from .geometry.keepout import box_in_map, segment_bbox, triangle_bbox
from .model import Instance, Plan, status_for

HEADING_TOL = 1e-3  # degrees
COST_RTOL = 1e-3
COST_ATOL = 1e-9


@dataclass(frozen=True)
class Violation:
    rule: str  # a short stable name, e.g. "window", "keepout"
    where: str  # a path into the plan, e.g. "vehicles[0].visits[2]"
    message: str
    vehicle: int | None = field(default=None, compare=False)  # the vehicle (index) it is about, if one

    def __str__(self) -> str:
        return f"{self.where}: {self.message} [{self.rule}]"

    def to_dict(self) -> dict[str, str]:
        return {"rule": self.rule, "where": self.where, "message": self.message}


def _angle_diff_deg(a: float, b: float) -> float:
    d = abs(norm_deg(a) - norm_deg(b))
    return min(d, 360.0 - d)


def _close(reported: float, true: float) -> bool:
    """Reported agrees with recomputed; never for a recomputed number that is not finite."""
    if not math.isfinite(true):
        return False
    if true == 0.0:
        return abs(reported) <= COST_ATOL
    return abs(reported - true) <= COST_RTOL * abs(true) + COST_ATOL


@dataclass
class _VehicleResult:
    makespan: float
    cost: float
    visit_times: dict[str, float]


def validate_plan(plan: Plan) -> list[Violation]:
    """Every violation of the plan contract; empty when the plan is valid.

    Every comparison fails closed: a recomputed number that is not finite (a path flown to
    astronomical lengths, say) is a violation, never a pass.
    """
    with np.errstate(all="ignore"):
        return _validate(plan)


def _validate(plan: Plan) -> list[Violation]:
    inst = plan.instance
    out: list[Violation] = []
    field = Field(inst.cost)
    wp_index = inst.waypoint_index()

    # Structure: one entry per vehicle in instance order.
    ids = [v.id for v in plan.vehicles]
    want = [v.id for v in inst.vehicles]
    if ids != want:
        out.append(Violation("vehicles", "vehicles", f"vehicle ids {ids} must be the instance's {want}, in order"))

    # Every waypoint exactly once, in visits or unassigned.
    seen: dict[str, str] = {}
    for vi, vp in enumerate(plan.vehicles):
        for k, visit in enumerate(vp.visits):
            where = f"vehicles[{vi}].visits[{k}]"
            if visit.waypoint not in wp_index:
                out.append(Violation("unknown-waypoint", where, f"{visit.waypoint!r} is not a waypoint of the instance", vi))
                continue
            if visit.waypoint in seen:
                out.append(Violation("duplicate", where, f"{visit.waypoint!r} is already listed at {seen[visit.waypoint]}", vi))
            else:
                seen[visit.waypoint] = where
    for k, un in enumerate(plan.unassigned):
        where = f"unassigned[{k}]"
        if un.waypoint not in wp_index:
            out.append(Violation("unknown-waypoint", where, f"{un.waypoint!r} is not a waypoint of the instance"))
        elif un.waypoint in seen:
            out.append(Violation("duplicate", where, f"{un.waypoint!r} is already listed at {seen[un.waypoint]}"))
        else:
            seen[un.waypoint] = where
    for w in inst.waypoints:
        if w.id not in seen:
            out.append(Violation("missing", "unassigned", f"waypoint {w.id!r} is neither visited nor unassigned"))

    n_visits = sum(len(vp.visits) for vp in plan.vehicles)
    want_status = status_for(len(plan.unassigned), n_visits)
    if plan.status != want_status:
        out.append(Violation(
            "status", "status",
            f"status {plan.status!r} disagrees with {len(plan.unassigned)} unassigned and {n_visits} visits "
            f"(should be {want_status!r})",
        ))

    # Per vehicle: the path, the visits, cost and makespan.
    results: list[_VehicleResult] = []
    by_id = {v.id: v for v in inst.vehicles}
    for vi, vp in enumerate(plan.vehicles):
        vehicle = by_id.get(vp.id)
        if vehicle is None:
            continue
        first = len(out)
        results.append(_check_vehicle(inst, field, vi, vp, vehicle, out))
        out[first:] = [replace(v, vehicle=vi) for v in out[first:]]

    # Relative constraints between achieved waypoints (any vehicles).
    times: dict[str, float] = {}
    for r in results:
        times.update(r.visit_times)
    ttol = inst.time_tol
    for i, rel in enumerate(inst.relative):
        if rel.from_ in times and rel.to in times:
            d = times[rel.to] - times[rel.from_]
            if not (rel.lo - ttol <= d <= rel.hi + ttol):
                out.append(Violation(
                    "relative", f"instance.relative[{i}]",
                    f"t({rel.to}) - t({rel.from_}) = {d:.9g} is outside [{rel.lo:g}, {rel.hi:g}]",
                ))

    # Plan totals, from recomputed vehicle numbers.
    true_cost = sum(r.cost for r in results)
    true_makespan = max((r.makespan for r in results), default=0.0)
    true_objective = true_cost + inst.objective.makespan_weight * true_makespan
    if not _close(plan.cost, true_cost):
        out.append(Violation("cost", "cost", f"reported {plan.cost:.9g}, recomputed {true_cost:.9g}"))
    if not abs(plan.makespan - true_makespan) <= ttol:
        out.append(Violation("makespan", "makespan", f"reported {plan.makespan:.9g}, recomputed {true_makespan:.9g}"))
    if not _close(plan.objective, true_objective):
        out.append(Violation("objective", "objective", f"reported {plan.objective:.9g}, recomputed {true_objective:.9g}"))
    return out


def _check_vehicle(inst: Instance, field: Field, vi: int, vp: Any, vehicle: Any, out: list[Violation]) -> _VehicleResult:
    base = f"vehicles[{vi}]"
    ptol = inst.pos_tol
    ttol = inst.time_tol
    wps = {w.id: w for w in inst.waypoints}
    segs = [from_model(s) for s in vp.path]
    boxes = [triangle_bbox(tri) for tri in inst.keepouts]

    # Headings as written must be normalised.
    for k, s in enumerate(vp.path):
        if not (0.0 <= s.start[2] <= 360.0):
            out.append(Violation("heading-range", f"{base}.path[{k}]", f"heading {s.start[2]:g} is outside [0, 360)"))
    for k, v in enumerate(vp.visits):
        if not (0.0 <= v.pose[2] <= 360.0):
            out.append(Violation("heading-range", f"{base}.visits[{k}].pose", f"heading {v.pose[2]:g} is outside [0, 360)"))

    if not vp.visits and segs:
        out.append(Violation("empty-vehicle", f"{base}.path", "a vehicle with no visits must have an empty path"))

    # Continuity from the start pose.
    prev = (vehicle.start[0], vehicle.start[1], vehicle.heading)
    for k, (s, seg) in enumerate(zip(vp.path, segs, strict=True)):
        where = f"{base}.path[{k}]"
        gap = math.hypot(s.start[0] - prev[0], s.start[1] - prev[1])
        turn = _angle_diff_deg(s.start[2], prev[2])
        what = "the vehicle's start pose" if k == 0 else "the end of the previous segment"
        if not gap <= ptol:
            out.append(Violation("gap", where, f"starts {gap:.6g} away from {what}"))
        if not turn <= HEADING_TOL:
            out.append(Violation("heading-jump", where, f"heading differs by {turn:.6g} deg from {what}"))
        if s.type == "arc" and s.radius < vehicle.turn_radius * (1.0 - 1e-9):
            out.append(Violation("turn-radius", where, f"arc radius {s.radius:g} is below the turn radius {vehicle.turn_radius:g}"))
        box = segment_bbox(seg)
        x0, y0, x1, y1 = box
        for t, (tri, (tx0, ty0, tx1, ty1)) in enumerate(zip(inst.keepouts, boxes, strict=True)):
            # A segment whose bounding box misses the triangle's cannot pass inside it.
            if x1 > tx0 and x0 < tx1 and y1 > ty0 and y0 < ty1 and segment_hits_triangle(seg, tri, ptol):
                out.append(Violation("keepout", where, f"{s.type} passes inside keepouts[{t}]"))
        if not box_in_map(box, inst.size, ptol):
            out.append(Violation("map", where, f"{s.type} leaves the map [0, {inst.size[0]:g}] x [0, {inst.size[1]:g}]"))
        end = seg.end()
        prev = (end.x, end.y, math.degrees(end.theta))
        if not all(math.isfinite(c) for c in prev):
            out.append(Violation("numeric", where, f"{s.type} ends at a pose that is not finite {list(prev)}"))

    if vp.visits and not segs:
        # A vehicle that achieves something without moving is still at its start pose.
        start_seg = Seg(vehicle.start[0], vehicle.start[1], math.radians(vehicle.heading), 0.0)
        for t, tri in enumerate(inst.keepouts):
            if segment_hits_triangle(start_seg, tri, ptol):
                out.append(Violation("keepout", f"{base}.path", f"the start pose lies inside keepouts[{t}]"))

    # An empty path still has a pose: the start, at arc length 0.
    start = Seg(vehicle.start[0], vehicle.start[1], math.radians(vehicle.heading), 0.0)
    geom = PathGeom(segs or [start])
    length = geom.length
    visit_times: dict[str, float] = {}
    last = -math.inf
    for k, visit in enumerate(vp.visits):
        where = f"{base}.visits[{k}]"
        t = visit.time
        if t < last - ttol:
            out.append(Violation("order", where, f"time {t:.9g} is before the previous visit's {last:.9g}"))
        last = max(last, t)
        w = wps.get(visit.waypoint)
        if w is None:
            continue
        visit_times[w.id] = t
        if vehicle.id in w.forbidden_vehicles:
            out.append(Violation("forbidden", where, f"{vehicle.id!r} is forbidden from {w.id!r}"))
        elif w.vehicle is not None and w.vehicle != vehicle.id:
            out.append(Violation("pinned", where, f"{w.id!r} is pinned to {w.vehicle!r}, not {vehicle.id!r}"))
        if t < w.t_start - ttol or t > w.t_end + ttol:
            out.append(Violation("window", where, f"time {t:.9g} is outside {w.id}'s window [{w.t_start:g}, {w.t_end:g}]"))
        s = vehicle.speed * t
        if t < -ttol:
            out.append(Violation("time", where, f"time {t:.9g} is before the start at 0"))
            continue
        if not s <= length + ptol:
            out.append(Violation("path-short", where, f"the path ({length:.9g} long) ends before arc length {s:.9g} of this visit"))
            continue
        x, y, th = geom.at(np.array([s]))
        x, y, h = float(x[0]), float(y[0]), math.degrees(float(th[0]))
        dist = math.hypot(x - w.center[0], y - w.center[1])
        if not dist <= w.radius + ptol:
            out.append(Violation("circle", where, f"pose ({x:.6g}, {y:.6g}) is {dist:.6g} from {w.id}'s centre, radius {w.radius:g}"))
        if not heading_in_range_deg(h, w.heading[0], w.heading[1], HEADING_TOL):
            out.append(Violation("heading", where, f"heading {norm_deg(h):.6g} is outside {w.id}'s range [{w.heading[0]:g}, {w.heading[1]:g}]"))
        px, py, ph = visit.pose
        if not (math.hypot(px - x, py - y) <= ptol and _angle_diff_deg(ph, h) <= HEADING_TOL):
            out.append(Violation("pose", where, f"reported pose {list(visit.pose)} differs from the flown pose [{x:.9g}, {y:.9g}, {norm_deg(h):.9g}]"))

    makespan = max((v.time for v in vp.visits), default=0.0)
    makespan = max(makespan, 0.0)
    if not length >= vehicle.speed * makespan - ptol:
        out.append(Violation("path-short", f"{base}.path", f"path length {length:.9g} is below speed x makespan {vehicle.speed * makespan:.9g}"))
    cost = path_integral(field, segs, vehicle.speed * makespan) / vehicle.speed if segs else 0.0
    if not abs(vp.makespan - makespan) <= ttol:
        out.append(Violation("makespan", f"{base}.makespan", f"reported {vp.makespan:.9g}, last visit at {makespan:.9g}"))
    if not _close(vp.cost, cost):
        out.append(Violation("cost", f"{base}.cost", f"reported {vp.cost:.9g}, recomputed {cost:.9g}"))
    return _VehicleResult(makespan=makespan, cost=cost, visit_times=visit_times)


def instance_difference(a: Instance, b: Instance) -> str | None:
    """The first field where two instances differ in meaning (numbers to a relative 1e-9)."""
    from .files import instance_to_data

    return _diff(instance_to_data(a), instance_to_data(b), "instance")


def _diff(x: Any, y: Any, path: str) -> str | None:
    if isinstance(x, dict) and isinstance(y, dict):
        for key in list(x) + [k for k in y if k not in x]:
            if key not in x or key not in y:
                return f"{path}.{key}: present in only one"
            d = _diff(x[key], y[key], f"{path}.{key}")
            if d:
                return d
        return None
    if isinstance(x, list) and isinstance(y, list):
        if len(x) != len(y):
            return f"{path}: {len(x)} entries vs {len(y)}"
        for i, (p, q) in enumerate(zip(x, y, strict=True)):
            d = _diff(p, q, f"{path}[{i}]")
            if d:
                return d
        return None
    if isinstance(x, (int, float)) and isinstance(y, (int, float)) and not isinstance(x, bool):
        if abs(x - y) <= 1e-9 * max(abs(x), abs(y)):
            return None
        return f"{path}: {x!r} vs {y!r}"
    return None if x == y else f"{path}: {x!r} vs {y!r}"
