"""Re-planning in flight (`wamp solve EDITED --from OLD --at T [--lost ID ...]`).

At time T each vehicle has flown the first min(L, speed x T) of its old path's arc length L,
segment for segment (the last one cut there): that part is kept exactly (`freeze`), with the
visits made before T. A vehicle whose old route ended before T circles at its turn radius from
where it ended until T (left if that circle is clear of keep-outs and inside the map, else
right; with neither, it flies nothing more). What is left is planned as an instance of its own
(`InFlight.rest`): each vehicle that goes on starts at its pose at T, times count from T, the
windows and the relative constraints with visits already made become windows of their own,
and a `--lost` vehicle flies nothing after T. `join` puts the kept past and the new future
together into one plan from time 0, which `wamp validate` checks as any other.

An edit that rewrites the past is an input error naming the field: a vehicle removed, or its
start, heading, speed or turn radius changed; a waypoint visited before T removed, or changed
so that the visit no longer achieves it (centre, radius, heading range, window, forbidden
vehicles, pin); a keep-out over a flown part; a relative constraint between two visits made
that no longer holds.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from .assemble import FlownVehicle, assemble_plan
from .errors import InputError, UsageError
from .geometry import (
    PathGeom,
    Seg,
    from_model,
    heading_in_range_deg,
    segment_hits_triangle,
    segment_in_map,
)
from .geometry.angles import norm_deg
from .geometry.segments import arc
from .model import Instance, Plan, Relative, Unassigned, Vehicle, Waypoint
from .planner import SolveParams, solve
from .replan import Previous, differences
from .validate import validate_plan


@dataclass(frozen=True)
class Past:
    """What one vehicle of the edited instance has done by T."""

    segs: tuple[Seg, ...]  # its kept path, up to arc length speed x T
    visits: tuple[tuple[str, float], ...]  # (waypoint id, time) of the visits made before T
    goes_on: bool  # it flies on after T (not lost, and it had room to circle if it had to)


@dataclass(frozen=True)
class InFlight:
    at: float
    past: tuple[Past, ...]  # per vehicle of the edited instance
    rest: Instance | None  # what is left, times since T; None when no vehicle goes on
    rest_vehicles: tuple[int, ...]  # the edited instance's index of each vehicle of `rest`
    closed: tuple[Unassigned, ...]  # waypoints that can no longer be achieved, and why


def freeze(old: Plan, instance: Instance, at: float, lost: Sequence[str] = ()) -> InFlight:
    """The state at time `at` of the old plan flown in the edited `instance` (module doc)."""
    if not (at >= 0 and math.isfinite(at)):
        raise UsageError(f"--at: {at!r} must be a time >= 0")
    vids = {v.id for v in instance.vehicles}
    for vid in lost:
        if vid not in vids:
            raise UsageError(f"--lost: {vid!r} is not a vehicle id of the instance")
    tol = instance.pos_tol
    old_vehicles = {vp.id: vp for vp in old.vehicles}
    old_specs = {v.id: v for v in old.instance.vehicles}
    for vp in old.vehicles:
        if vp.id not in vids and vp.path:
            raise InputError(f"vehicles: {vp.id!r} flew before --at {at:g} and cannot be removed")
    past: list[Past] = []
    for i, v in enumerate(instance.vehicles):
        spec = old_specs.get(v.id)
        if spec is not None:
            for name in ("start", "heading", "speed", "turn_radius"):
                if getattr(spec, name) != getattr(v, name):
                    raise InputError(f"vehicles[{i}].{name}: {_show(getattr(v, name))} differs from "
                                     f"{_show(getattr(spec, name))} in the plan; {v.id} has flown since time 0")
        vp = old_vehicles.get(v.id)
        segs = [from_model(s) for s in vp.path] if vp is not None else []
        kept, end = _cut(segs, v.speed * at)
        _check_flown(instance, i, kept, at, tol)
        visits = tuple((x.waypoint, x.time) for x in (vp.visits if vp is not None else ()) if x.time < at)
        goes_on = v.id not in lost
        if goes_on and end < v.speed * at:  # its route ended before T: it circles until T
            loiter = _loiter(instance, v, kept, v.speed * at - end, tol)
            if loiter is None:
                goes_on = False
            else:
                kept += loiter
        past.append(Past(tuple(kept), visits, goes_on))
    _check_visits(instance, past, at)
    return _rest(instance, past, at, lost)


def join(flight: InFlight, instance: Instance, rest_plan: Plan | None) -> tuple[list[FlownVehicle], list[Unassigned]]:
    """The whole plan's flown vehicles and unassigned waypoints: the past, then the future."""
    future = {}
    if rest_plan is not None:
        for k, vp in zip(flight.rest_vehicles, rest_plan.vehicles, strict=True):
            future[k] = vp
    flown = []
    for k, p in enumerate(flight.past):
        segs, visits = list(p.segs), list(p.visits)
        vp = future.get(k)
        if vp is not None and vp.visits:
            segs += [from_model(s) for s in vp.path]
            visits += [(x.waypoint, x.time + flight.at) for x in vp.visits]
        flown.append(FlownVehicle(segs=tuple(segs), visits=tuple(visits)))
    unassigned = list(flight.closed) + (list(rest_plan.unassigned) if rest_plan is not None else [])
    return flown, unassigned


# ----------------------------------------------------------------------------- the past


def _cut(segs: list[Seg], length: float) -> tuple[list[Seg], float]:
    """The first `length` of a path (the last segment cut there), and the length kept."""
    geom = PathGeom(segs)
    return geom.between(0.0, length), min(length, geom.length)


def _end_pose(v: Vehicle, segs: list[Seg]) -> tuple[float, float, float]:
    if not segs:
        return v.start[0], v.start[1], math.radians(v.heading)
    pose = PathGeom(segs).pose_at(sum(s.length for s in segs))
    return pose.x, pose.y, pose.theta


def _loiter(instance: Instance, v: Vehicle, segs: list[Seg], length: float, tol: float) -> list[Seg] | None:
    """Circles at the turn radius from the end of `segs`, `length` long, left or right: the
    first clear of every keep-out and inside the map; None when neither is."""
    x, y, th = _end_pose(v, segs)
    full = 2 * math.pi * v.turn_radius
    for k in (1, -1):
        circle = arc(Seg(x, y, th, 0.0).start, k, v.turn_radius, min(length, full))
        if segment_in_map(circle, instance.size, tol) and not any(
            segment_hits_triangle(circle, tri, tol) for tri in instance.keepouts
        ):
            out, left = [], length
            pose = Seg(x, y, th, 0.0).start
            while left > 0:  # whole turns return to the same pose; then the rest of one
                piece = arc(pose, k, v.turn_radius, min(left, full))
                out.append(piece)
                left -= piece.length
                pose = piece.end()
            return out
    return None


def _check_flown(instance: Instance, i: int, segs: list[Seg], at: float, tol: float) -> None:
    for s in segs:
        for t, tri in enumerate(instance.keepouts):
            if segment_hits_triangle(s, tri, tol):
                raise InputError(f"keepouts[{t}]: lies over {instance.vehicles[i].id}'s path flown before --at {at:g}; "
                                 "an edit cannot put a keep-out over the past")


def _check_visits(instance: Instance, past: list[Past], at: float) -> None:
    """Every visit made before T still achieves its waypoint in the edited instance."""
    windex = instance.waypoint_index()
    ttol, ptol = instance.time_tol, instance.pos_tol
    times: dict[str, float] = {}
    for i, p in enumerate(past):
        v = instance.vehicles[i]
        geom = PathGeom(p.segs) if p.segs else None
        for wid, t in p.visits:
            j = windex.get(wid)
            if j is None:
                raise InputError(f"waypoints: {wid!r} was visited at {t:g}, before --at {at:g}, and cannot be removed")
            w = instance.waypoints[j]
            where = f"waypoints[{j}]"
            if not w.allows(v.id):
                raise InputError(f"{where}: {v.id} visited {wid} at {t:g}, before --at {at:g}; the edit cannot "
                                 f"forbid it or pin {wid} to another vehicle")
            if not (w.t_start - ttol <= t <= w.t_end + ttol):
                raise InputError(f"{where}.window: {_window(w)} no longer contains {v.id}'s visit at {t:g}, "
                                 f"made before --at {at:g}")
            if geom is not None:
                x, y, th = (float(a[0]) for a in geom.at([v.speed * t]))
                if math.hypot(x - w.center[0], y - w.center[1]) > w.radius + ptol:
                    raise InputError(f"{where}: its circle (radius {w.radius:g} around {list(w.center)}) no longer "
                                     f"holds {v.id}'s visit at {t:g}, made before --at {at:g}")
                if not heading_in_range_deg(norm_deg(math.degrees(th)), w.heading[0], w.heading[1], 1e-3):
                    raise InputError(f"{where}.heading: {list(w.heading)} no longer holds {v.id}'s heading "
                                     f"{norm_deg(math.degrees(th)):.4g} at its visit at {t:g}, made before --at {at:g}")
            times[wid] = t
    for r_i, r in enumerate(instance.relative):
        if r.from_ in times and r.to in times:
            gap = times[r.to] - times[r.from_]
            if not (r.lo - ttol <= gap <= r.hi + ttol):
                raise InputError(f"relative[{r_i}]: t({r.to}) - t({r.from_}) = {gap:g} of visits made before "
                                 f"--at {at:g} breaks [{_show(r.min)}, {_show(r.max)}]")


# ----------------------------------------------------------------------------- the rest


def _rest(instance: Instance, past: list[Past], at: float, lost: Sequence[str]) -> InFlight:
    done = {wid: t for p in past for wid, t in p.visits}
    going = [k for k, p in enumerate(past) if p.goes_on]
    going_ids = {instance.vehicles[k].id for k in going}
    closed: list[Unassigned] = []
    # Each waypoint left: its window since T, narrowed by relative constraints with visits made.
    windows: dict[str, tuple[float, float]] = {}
    for w in instance.waypoints:
        if w.id in done:
            continue
        windows[w.id] = (w.t_start - at, w.t_end - at)
    for r in instance.relative:
        if r.from_ in done and r.to in windows:
            lo, hi = windows[r.to]
            windows[r.to] = (max(lo, done[r.from_] + r.lo - at), min(hi, done[r.from_] + r.hi - at))
        elif r.to in done and r.from_ in windows:
            lo, hi = windows[r.from_]
            windows[r.from_] = (max(lo, done[r.to] - r.hi - at), min(hi, done[r.to] - r.lo - at))
    waypoints: list[Waypoint] = []
    for w in instance.waypoints:
        if w.id not in windows:
            continue
        lo, hi = windows[w.id]
        lo = max(lo, 0.0)
        if hi < -instance.time_tol or hi < lo - instance.time_tol:
            why = (f"its window closes at {w.t_end:g}, before --at {at:g}" if w.t_end < at
                   else "its relative constraints with visits made before --at cannot be met after it")
            closed.append(Unassigned(waypoint=w.id, reason=f"{w.id}: {why}"))
            continue
        if w.vehicle is not None and w.vehicle not in going_ids:
            closed.append(Unassigned(waypoint=w.id, reason=f"{w.id}: pinned to {w.vehicle}, which flies nothing after "
                                     f"--at {at:g}" + (" (--lost)" if w.vehicle in lost else "")))
            continue
        allowed = [v.id for v in instance.vehicles if w.allows(v.id)]
        if allowed and not any(vid in going_ids for vid in allowed):
            closed.append(Unassigned(waypoint=w.id, reason=f"{w.id}: the only vehicles allowed ({', '.join(allowed)}) "
                                     f"fly nothing after --at {at:g}"))
            continue
        hi = max(hi, lo)
        waypoints.append(w.model_copy(update={
            "window": (lo, None if math.isinf(hi) else hi),
            "forbidden_vehicles": tuple(f for f in w.forbidden_vehicles if f in going_ids),
        }))
    kept = {w.id for w in waypoints}
    relative = tuple(Relative.model_validate({"from": r.from_, "to": r.to, "min": r.min, "max": r.max})
                     for r in instance.relative if r.from_ in kept and r.to in kept)  # fmt: skip
    if not going:
        for w in waypoints:
            closed.append(Unassigned(waypoint=w.id, reason=f"{w.id}: no vehicle flies on after --at {at:g}"))
        return InFlight(at, tuple(past), None, (), tuple(closed))
    vehicles = []
    for k in going:
        v = instance.vehicles[k]
        x, y, th = _end_pose(v, list(past[k].segs))
        x = min(max(x, 0.0), instance.size[0])
        y = min(max(y, 0.0), instance.size[1])
        vehicles.append(v.model_copy(update={"start": (x, y), "heading": norm_deg(math.degrees(th))}))
    rest = instance.model_copy(update={"vehicles": tuple(vehicles), "waypoints": tuple(waypoints),
                                       "relative": relative})  # fmt: skip
    return InFlight(at, tuple(past), Instance.model_validate(rest.model_dump(by_alias=True)), tuple(going), tuple(closed))


def _window(w: Waypoint) -> str:
    return f"[{w.window[0]:g}, {'null' if w.window[1] is None else format(w.window[1], 'g')}]"


def _show(x: object) -> str:
    if isinstance(x, tuple):
        return "[" + ", ".join(_show(a) for a in x) + "]"
    if x is None:
        return "null"
    return format(x, "g") if isinstance(x, float) else str(x)


def solve_in_flight(instance: Instance, old: Plan, at: float, lost: Sequence[str] = (),
                    params: SolveParams | None = None, *, started: float | None = None) -> Plan:
    """Re-plan `instance` (an edit of the old plan's, or the same) at time `at`: the past of
    `old` kept, the rest planned from where the vehicles are (module doc), seeded by `old`."""
    params = params or SolveParams()
    flight = freeze(old, instance, at, lost)
    rest_plan = None if flight.rest is None else solve(flight.rest, params, started=started, previous=old)
    flown, unassigned = join(flight, instance, rest_plan)
    stats = dict(rest_plan.stats or {}) if rest_plan is not None else {}
    stats["in_flight"] = {"at": at, "lost": list(lost),
                          "visits_made": sum(len(p.visits) for p in flight.past),
                          "closed": len(flight.closed)}  # fmt: skip
    solver = dict(rest_plan.solver or {}) if rest_plan is not None else {}
    windex = instance.waypoint_index()
    routes = [[windex[wid] for wid, _t in fv.visits] for fv in flown]
    stats["replan"] = differences(Previous.of(old, instance), routes)
    plan = assemble_plan(instance, flown, unassigned, stats=stats, solver=solver)
    violations = validate_plan(plan)
    if violations:  # never write an invalid plan: such a vehicle keeps its past only
        bad = {v.vehicle for v in violations if v.vehicle is not None}
        extra = []
        for k in sorted(bad):
            p = flight.past[k]
            made = {wid for wid, _t in p.visits}
            for wid, _t in flown[k].visits:
                if wid not in made:
                    extra.append(Unassigned(waypoint=wid, reason=f"{wid}: internal: the joined path failed "
                                            f"validation ({violations[0]})"))
            flown[k] = FlownVehicle(segs=p.segs, visits=p.visits)
        plan = assemble_plan(instance, flown, unassigned + extra, stats=stats, solver=solver)
    return plan
