"""Checks shared by the generator tests (a uniquely named module, imported by the tests).

`plan_problems` is an independent re-check of a planted plan against every rule of the plan
contract (FORMATS.md, "Plan file"); `assert_valid_plan` runs it and `wamp_cli.validate`.
"""

from __future__ import annotations

import math

import numpy as np
import yaml

from wamp_cli.files import instance_from_data, instance_to_data, plan_from_data, plan_to_json
from wamp_cli.geometry.angles import heading_in_range_deg, norm_deg
from wamp_cli.geometry.costfield import Field
from wamp_cli.geometry.keepout import segment_hits_triangle, segment_in_map
from wamp_cli.geometry.segments import PathGeom, from_model
from wamp_cli.model import Instance, Plan


def _ang_diff(a: float, b: float) -> float:
    d = abs(norm_deg(a) - norm_deg(b))
    return min(d, 360.0 - d)


def plan_problems(plan: Plan) -> list[str]:
    """Every broken rule of the plan contract, as text (empty: valid and complete)."""
    inst = plan.instance
    out: list[str] = []
    ptol, ttol = inst.pos_tol, inst.time_tol
    wps = {w.id: w for w in inst.waypoints}
    times: dict[str, float] = {}
    if plan.status != "complete" or plan.unassigned:
        out.append(f"status {plan.status}, unassigned {plan.unassigned}")
    if [v.id for v in plan.vehicles] != [v.id for v in inst.vehicles]:
        out.append("vehicles not in instance order")
    field = Field(inst.cost)
    for v, vp in zip(inst.vehicles, plan.vehicles, strict=False):
        segs = [from_model(s) for s in vp.path]
        if not vp.visits:
            if vp.path or vp.cost != 0 or vp.makespan != 0:
                out.append(f"{v.id}: no visits but a path/cost/makespan")
            continue
        # continuity
        x, y, h = v.start[0], v.start[1], v.heading
        for k, s in enumerate(segs):
            if math.hypot(s.x - x, s.y - y) > ptol or _ang_diff(math.degrees(s.theta), h) > 1e-3:
                out.append(f"{v.id}: segment {k} does not start where the last ended")
            if s.k and s.radius < v.turn_radius * (1 - 1e-9):
                out.append(f"{v.id}: segment {k} radius {s.radius} < turn radius")
            if not segment_in_map(s, inst.size, ptol):
                out.append(f"{v.id}: segment {k} leaves the map")
            for j, tri in enumerate(inst.keepouts):
                if segment_hits_triangle(s, tri, ptol):
                    out.append(f"{v.id}: segment {k} enters keepout {j}")
            e = s.end()
            x, y, h = e.x, e.y, math.degrees(e.theta)
        geom = PathGeom(segs)
        if geom.length < v.speed * vp.makespan * (1 - 1e-12) - ptol:
            out.append(f"{v.id}: path shorter than speed x makespan")
        prev = -math.inf
        for vis in vp.visits:
            w = wps.get(vis.waypoint)
            if w is None:
                out.append(f"{v.id}: unknown waypoint {vis.waypoint}")
                continue
            if vis.waypoint in times:
                out.append(f"{vis.waypoint} visited twice")
            times[vis.waypoint] = vis.time
            if vis.time < prev:
                out.append(f"{v.id}: visits out of time order")
            prev = vis.time
            px, py, pt = geom.at(np.array([v.speed * vis.time]))
            px, py, ph = float(px[0]), float(py[0]), math.degrees(float(pt[0]))
            if math.hypot(px - w.center[0], py - w.center[1]) > w.radius + ptol:
                out.append(f"{vis.waypoint}: not within radius")
            if not heading_in_range_deg(ph, w.heading[0], w.heading[1], 1e-3):
                out.append(f"{vis.waypoint}: heading {ph} outside {w.heading}")
            if not (w.t_start - ttol <= vis.time <= w.t_end + ttol):
                out.append(f"{vis.waypoint}: time {vis.time} outside {w.window}")
            if v.id in w.forbidden_vehicles:
                out.append(f"{vis.waypoint}: forbidden vehicle {v.id}")
            if math.hypot(px - vis.pose[0], py - vis.pose[1]) > ptol or _ang_diff(ph, vis.pose[2]) > 1e-3:
                out.append(f"{vis.waypoint}: reported pose disagrees")
            if not (0 <= vis.pose[2] < 360):
                out.append(f"{vis.waypoint}: pose heading not normalised")
        if abs(vp.makespan - vp.visits[-1].time) > ttol:
            out.append(f"{v.id}: makespan is not the last visit time")
        # cost: brute-force midpoint sum, independent of the quadrature in costfield
        s_end = v.speed * vp.makespan
        n = 20000
        ss = (np.arange(n) + 0.5) * (s_end / n)
        bx, by, _ = geom.at(ss)
        brute = float(field.rate(bx, by).sum()) * (s_end / n) / v.speed
        if abs(brute - vp.cost) > 1e-3 * max(abs(brute), 1e-9):
            out.append(f"{v.id}: cost {vp.cost} vs integral {brute}")
    missing = set(wps) - set(times)
    if missing:
        out.append(f"waypoints not visited: {sorted(missing)}")
    for r in inst.relative:
        if r.from_ in times and r.to in times:
            d = times[r.to] - times[r.from_]
            if not (r.lo - ttol <= d <= r.hi + ttol):
                out.append(f"relative {r.from_}->{r.to}: {d} outside [{r.min}, {r.max}]")
    if abs(plan.cost - sum(vp.cost for vp in plan.vehicles)) > 1e-9 * max(1.0, abs(plan.cost)):
        out.append("plan cost is not the sum")
    if abs(plan.makespan - max(vp.makespan for vp in plan.vehicles)) > ttol:
        out.append("plan makespan is not the max")
    obj = plan.cost + inst.objective.makespan_weight * plan.makespan
    if abs(plan.objective - obj) > 1e-9 * max(1.0, abs(obj)):
        out.append("objective disagrees")
    return out


def roundtrip(inst: Instance) -> Instance:
    """Dump to YAML text and read back through the loader."""
    data = yaml.safe_load(yaml.safe_dump(instance_to_data(inst), sort_keys=False))
    back = instance_from_data(data)
    assert back == inst
    return back


def plan_roundtrip(plan: Plan) -> Plan:
    import json

    back = plan_from_data(json.loads(plan_to_json(plan)))
    assert back == plan
    return back


def assert_valid_plan(plan: Plan) -> None:
    problems = plan_problems(plan)
    assert not problems, "\n".join(problems[:20])
    from wamp_cli.validate import validate_plan

    violations = validate_plan(plan)
    assert not violations, "\n".join(str(v) for v in violations[:20])
