"""Hypothesis strategies for random *valid* WAMP instances, and the checks every solve must pass.

Shared by `tests/test_properties.py` (a bounded run in CI) and `scripts/fuzz.py` (thousands of
examples). The strategy builds plain dicts in the instance schema, deliberately full of corner
cases: zero-width and impossible windows, single-heading and wrapping heading ranges, waypoints
forbidden to every vehicle, exact / one-sided / contradictory / cyclic relative constraints,
keep-outs next to or over waypoints, right next to vehicle starts and over them (a vehicle that
cannot fly at all; left out with `starts_in_keepouts=False`), radius-0 waypoints and centres on
the map edge. Every dict is checked with `files.instance_from_data`, so only valid instances
are produced.
"""

from __future__ import annotations

import json
import math
from typing import Any

from hypothesis import assume
from hypothesis import strategies as st

from wamp_cli.errors import InstanceError
from wamp_cli.files import instance_from_data, plan_from_data, plan_to_json
from wamp_cli.geometry.keepout import point_in_triangle
from wamp_cli.model import Instance, Plan, status_for
from wamp_cli.validate import validate_plan

# ----------------------------------------------------------------------------- numbers


def _num(lo: float, hi: float) -> st.SearchStrategy[float]:
    """A number in [lo, hi]: often a tidy integer or a bound, sometimes an arbitrary float."""
    ints = st.integers(math.ceil(lo), math.floor(hi)) if math.ceil(lo) <= math.floor(hi) else st.nothing()
    return st.one_of(
        st.sampled_from([lo, hi]),
        ints,
        st.floats(lo, hi, allow_nan=False, allow_infinity=False).map(lambda x: round(x, 3)).filter(lambda x: lo <= x <= hi),
    )


def _coord(hi: float) -> st.SearchStrategy[float]:
    """A coordinate in [0, hi], with the map edges 0 and hi on purpose."""
    return st.one_of(st.sampled_from([0, hi]), _num(0, hi))


def _tri_around(draw: Any, cx: float, cy: float, scale: float) -> list[list[float]]:
    """A non-degenerate triangle whose interior holds (cx, cy)."""
    a0 = draw(st.floats(0, 2 * math.pi))
    pts = []
    for k in range(3):
        a = a0 + 2 * math.pi * k / 3 + draw(st.floats(-0.5, 0.5))
        r = scale * draw(st.floats(0.5, 1.0))
        pts.append([round(cx + r * math.cos(a), 3), round(cy + r * math.sin(a), 3)])
    return pts


# ----------------------------------------------------------------------------- the strategy


def _earliest(vehicles: list[dict], cx: float, cy: float, radius: float) -> float:
    """Euclidean lower bound on the arrival time of the fastest vehicle at a circle."""
    return min(
        max(0.0, math.hypot(cx - v["start"][0], cy - v["start"][1]) - radius) / v["speed"]
        for v in vehicles
    )


def _covers_a_start(tri: list[list[float]], vehicles: list[dict], margin: float) -> bool:
    """Does the triangle, grown by `margin`, hold some vehicle's start?"""
    return any(point_in_triangle(v["start"][0], v["start"][1], tri, -margin) for v in vehicles)


@st.composite
def instance_dicts(draw: Any, max_vehicles: int = 4, max_waypoints: int = 15, starts_in_keepouts: bool = True) -> dict:
    xmax = draw(_num(20, 200))
    ymax = draw(_num(20, 200))
    side = min(xmax, ymax)
    nv = draw(st.integers(1, max_vehicles))
    vehicles = []
    for i in range(nv):
        vehicles.append({
            "id": f"uav{i + 1}",
            "start": [draw(_coord(xmax)), draw(_coord(ymax))],
            "heading": draw(st.one_of(_num(0, 360), _num(-720, 720))),
            "speed": draw(st.one_of(st.sampled_from([1, 10, 100, 120]), _num(0.5, 200))),
            "turn_radius": draw(st.one_of(st.sampled_from([0.5, 1, 1.5]), _num(0.2, max(0.3, side / 10)), _num(0.2, side / 3))),
        })
    vids = [v["id"] for v in vehicles]

    nw = draw(st.integers(0, max_waypoints))
    waypoints = []
    for j in range(nw):
        cx, cy = draw(_coord(xmax)), draw(_coord(ymax))
        radius = draw(st.one_of(st.just(0), _num(0, 5)))
        w: dict[str, Any] = {"id": f"w{j + 1}", "center": [cx, cy], "radius": radius}
        # Windows: none, wide, tight, zero-width, impossible (ends before anyone can arrive).
        lb = _earliest(vehicles, cx, cy, radius)
        kind = draw(st.sampled_from(["none", "open", "wide", "tight", "zero", "impossible", "negative"]))
        if kind == "open":
            w["window"] = [draw(_num(-5, 5)), None]
        elif kind == "wide":
            a = draw(_num(-1, 2))
            w["window"] = [a, a + draw(_num(5, 100))]
        elif kind == "tight":
            a = round(lb * draw(st.floats(0.8, 3.0)), 4)
            w["window"] = [a, round(a + draw(st.floats(0.0, 0.2)), 4)]
        elif kind == "zero":
            a = draw(st.one_of(st.just(0), _num(0, 5), st.just(round(lb * 1.5, 4))))
            w["window"] = [a, a]
        elif kind == "impossible" and lb > 1e-3:
            end = round(lb * draw(st.floats(0.0, 0.5)), 6)
            w["window"] = [draw(st.sampled_from([0, end])), end]
        elif kind in ("impossible", "negative"):
            end = -draw(_num(0.001, 10))
            w["window"] = [end - draw(_num(0, 5)), end]
        # Headings: any, single heading, wrapping through 0, arbitrary, full turn written out.
        hk = draw(st.sampled_from(["none", "any", "zero", "wrap", "range", "full"]))
        if hk == "any":
            w["heading"] = [0, 360]
        elif hk == "zero":
            a = draw(_num(0, 359))
            w["heading"] = [a, a]
        elif hk == "wrap":
            w["heading"] = [draw(_num(300, 359.9)), draw(_num(0, 60))]
        elif hk == "range":
            w["heading"] = [draw(_num(-360, 360)), draw(_num(-360, 360))]
        elif hk == "full":
            a = draw(_num(-180, 180))
            w["heading"] = [a, a + 360 + draw(st.sampled_from([0, 1, 100]))]
        fk = draw(st.sampled_from(["none", "none", "some", "all"]))
        if fk == "some":
            w["forbidden_vehicles"] = draw(st.lists(st.sampled_from(vids), unique=True, max_size=nv))
        elif fk == "all":
            w["forbidden_vehicles"] = list(vids)
        waypoints.append(w)
    wids = [w["id"] for w in waypoints]

    relative: list[dict] = []
    if len(wids) >= 2:
        pair = st.lists(st.sampled_from(wids), min_size=2, max_size=2, unique=True)
        for _ in range(draw(st.integers(0, 6))):
            rk = draw(st.sampled_from(["exact", "min", "max", "both", "none", "contradict", "cycle"]))
            a, b = draw(pair)
            if rk == "exact":
                m = draw(_num(-2, 2))
                relative.append({"from": a, "to": b, "min": m, "max": m})
            elif rk == "min":
                relative.append({"from": a, "to": b, "min": draw(_num(-2, 2))})
            elif rk == "max":
                relative.append({"from": a, "to": b, "max": draw(_num(-2, 2))})
            elif rk == "both":
                lo = draw(_num(-2, 2))
                relative.append({"from": a, "to": b, "min": lo, "max": lo + draw(_num(0, 3))})
            elif rk == "none":
                relative.append({"from": a, "to": b})
            elif rk == "contradict":
                relative.append({"from": a, "to": b, "min": 1})
                relative.append({"from": b, "to": a, "min": 1})
            elif rk == "cycle" and len(wids) >= 3:
                c = draw(st.sampled_from([x for x in wids if x not in (a, b)]))
                relative += [{"from": a, "to": b, "min": 0.5}, {"from": b, "to": c, "min": 0.5},
                             {"from": c, "to": a, "min": 0.5}]

    keepouts: list[list[list[float]]] = []
    for _ in range(draw(st.integers(0, 3))):
        kinds = ["free", "over_waypoint", "next_to_waypoint", "next_to_start"]
        kk = draw(st.sampled_from(kinds + ["over_start"] if starts_in_keepouts else kinds))
        scale = draw(st.floats(0.5, max(1.0, side / 6)))
        if kk == "over_waypoint" and waypoints:
            w = draw(st.sampled_from(waypoints))
            tri = _tri_around(draw, w["center"][0], w["center"][1], scale)
        elif kk == "next_to_waypoint" and waypoints:
            w = draw(st.sampled_from(waypoints))
            off = w["radius"] + scale + 0.01
            ang = draw(st.floats(0, 2 * math.pi))
            tri = _tri_around(draw, w["center"][0] + off * math.cos(ang), w["center"][1] + off * math.sin(ang), scale)
        elif kk == "over_start":
            v = draw(st.sampled_from(vehicles))
            tri = _tri_around(draw, v["start"][0], v["start"][1], scale)
        elif kk == "next_to_start":  # just clear of the start: the vehicle must turn away at once
            v = draw(st.sampled_from(vehicles))
            ang = draw(st.floats(0, 2 * math.pi))
            off = scale + draw(st.sampled_from([0.01, 0.1, 1.0]))
            tri = _tri_around(draw, v["start"][0] + off * math.cos(ang), v["start"][1] + off * math.sin(ang), scale)
        else:
            tri = _tri_around(draw, draw(_coord(xmax)), draw(_coord(ymax)), scale)
        if not starts_in_keepouts and _covers_a_start(tri, vehicles, 1e-5 * max(xmax, ymax)):
            continue  # e.g. a keep-out over a waypoint that sits on a start
        keepouts.append(tri)

    gaussians = []
    for _ in range(draw(st.integers(0, 3))):
        g: dict[str, Any] = {
            "center": [draw(_num(-20, xmax + 20)), draw(_num(-20, ymax + 20))],
            "height": draw(st.one_of(st.just(0), _num(0, 50))),
            "sigma": draw(st.one_of(_num(0.5, 50), st.tuples(_num(0.5, 50), _num(0.5, 50)).map(list))),
        }
        if draw(st.booleans()):
            g["correlation"] = draw(st.floats(-0.95, 0.95).map(lambda x: round(x, 3)))
        gaussians.append(g)

    data: dict[str, Any] = {
        "size": [xmax, ymax],
        "vehicles": vehicles,
        "waypoints": waypoints,
        "cost": {"base": draw(st.one_of(st.just(1), _num(0.01, 10))), "gaussians": gaussians},
    }
    if relative:
        data["relative"] = relative
    if keepouts:
        data["keepouts"] = keepouts
    if draw(st.booleans()):
        data["objective"] = {"makespan_weight": draw(st.one_of(st.just(0), _num(0, 100)))}
    try:
        instance_from_data(data)
    except InstanceError:
        assume(False)  # e.g. a degenerate keep-out after rounding; very rare
    return data


def scale_instance(data: dict, k: float, m: float, c: float) -> dict:
    """The same instance with distances x k, times x m and cost rates x c (speeds x k / m).

    Geometrically the same problem: a planner without hidden absolute epsilons should treat it
    alike. Values are rounded to 12 significant digits."""

    def r(x: float | None) -> float | None:
        return None if x is None else float(f"{x:.12g}")

    def pt(p: list) -> list:
        return [r(p[0] * k), r(p[1] * k)]

    d = json.loads(json.dumps(data))
    d["size"] = pt(d["size"])
    for v in d["vehicles"]:
        v["start"] = pt(v["start"])
        v["speed"] = r(v["speed"] * k / m)
        v["turn_radius"] = r(v["turn_radius"] * k)
    for w in d["waypoints"]:
        w["center"] = pt(w["center"])
        w["radius"] = r(w["radius"] * k)
        if "window" in w:
            w["window"] = [r(w["window"][0] * m), r(None if w["window"][1] is None else w["window"][1] * m)]
    for q in d.get("relative", []):
        for key in ("min", "max"):
            if key in q:
                q[key] = r(q[key] * m)
    d["cost"]["base"] = r(d["cost"]["base"] * c)
    for g in d["cost"].get("gaussians", []):
        g["center"] = pt(g["center"])
        g["height"] = r(g["height"] * c)
        g["sigma"] = r(g["sigma"] * k) if not isinstance(g["sigma"], list) else pt(g["sigma"])
    d["keepouts"] = [[pt(p) for p in tri] for tri in d.get("keepouts", [])] or []
    if not d["keepouts"]:
        del d["keepouts"]
    if "objective" in d:
        d["objective"]["makespan_weight"] = r(d["objective"]["makespan_weight"] * c)
    return d


@st.composite
def scaled_instance_dicts(draw: Any, max_vehicles: int = 3, max_waypoints: int = 8) -> dict:
    """`instance_dicts` with every distance, time and cost rate rescaled (1e-3 .. 1e5)."""
    data = draw(instance_dicts(max_vehicles=max_vehicles, max_waypoints=max_waypoints))
    k = draw(st.sampled_from([1e-3, 0.01, 0.1, 10.0, 1000.0, 1e5]))
    m = draw(st.sampled_from([1e-3, 0.1, 1.0, 10.0, 1000.0]))
    c = draw(st.sampled_from([1e-3, 1.0, 1000.0]))
    out = scale_instance(data, k, m, c)
    try:
        instance_from_data(out)
    except InstanceError:
        assume(False)  # a number left the allowed range [-1e9, 1e9]
    return out


# ----------------------------------------------------------------------------- the checks


def clearly_impossible_window(inst: Instance, j: int) -> bool:
    """The window of waypoint j ends before any allowed vehicle could reach its circle
    (Euclidean lower bound, with a wide margin), so the reason must speak of the window."""
    w = inst.waypoints[j]
    allowed = [v for v in inst.vehicles if v.id not in w.forbidden_vehicles]
    if not allowed or w.window[1] is None:
        return False
    lb = min(
        max(0.0, math.hypot(w.center[0] - v.start[0], w.center[1] - v.start[1]) - w.radius) / v.speed
        for v in allowed
    )
    end = w.window[1]
    return end < 0 or end < 0.9 * lb - 1e-9


def inside_keepout(inst: Instance, j: int) -> bool:
    """Waypoint j's whole circle lies inside a keep-out, clearly deeper than the tolerance."""
    w = inst.waypoints[j]
    return any(point_in_triangle(w.center[0], w.center[1], tri, w.radius + 10 * inst.pos_tol) for tri in inst.keepouts)


def on_contradictory_cycle(inst: Instance, excused: set[str] = frozenset()) -> set[str]:
    """Waypoints on a simple cycle of relative constraints that contradict each other by a clear
    margin (e.g. a->b min 1 and b->a min 1), whatever the windows: not all of them can be achieved.

    Only simple cycles count: a waypoint tied by an exact constraint to one of a contradictory
    pair is not itself in contradiction (dropping the other of the pair frees it), though a
    closed walk through it is negative. Relative constraints bind achieved waypoints only, so
    constraints that touch an `excused` waypoint (one that cannot be achieved on its own) take
    no part."""
    ids = [w.id for w in inst.waypoints]
    idx = {w: i for i, w in enumerate(ids)}
    weight: dict[tuple[int, int], float] = {}  # edge a -> b: t_b - t_a <= weight
    for r in inst.relative:
        if r.from_ in excused or r.to in excused:
            continue
        a, b = idx[r.from_], idx[r.to]
        for key, w in (((a, b), r.hi), ((b, a), -r.lo)):
            if w < math.inf:
                weight[key] = min(weight.get(key, math.inf), w)
    succ: dict[int, list[int]] = {}
    for a, b in weight:
        succ.setdefault(a, []).append(b)
    found: set[int] = set()
    budget = [200_000]  # DFS steps; the strategy's instances need far fewer

    def dfs(start: int, node: int, path: list[int], total: float) -> None:
        for nxt in succ.get(node, ()):
            budget[0] -= 1
            if budget[0] < 0:
                raise RuntimeError("too many cycles to enumerate")
            w = total + weight[(node, nxt)]
            if nxt == start:
                if w < -1e-6:
                    found.update(path)
            elif nxt > start and nxt not in path:
                dfs(start, nxt, [*path, nxt], w)

    for start in sorted(succ):  # each simple cycle once, from its smallest node
        dfs(start, start, [start], 0.0)
    return {ids[i] for i in found}


# Words of a reason that says a waypoint cannot be achieved even on its own.
ALONE = ("forbidden", "window closes", "reach", "keep-out")


CATEGORIES = (
    "violation",  # the validator rejects the plan solve returned
    "structure",  # embedded instance, vehicle entries, partition of the waypoints, status
    "roundtrip",  # the written JSON does not read back into an equally valid plan
    "reason-internal",  # the planner caught an invalid route of its own ("internal: ...")
    "reason-prefix",  # a reason does not start with its waypoint's id
    "reason-forbidden",  # every vehicle forbidden, but the reason does not say so
    "reason-window",  # the window ends before anyone can arrive, but the reason does not say so
    "reason-keepout",  # the waypoint's circle lies inside a keep-out, but the reason does not say so
    "reason-relative",  # contradictory relative constraints, but the reason does not say so
)


def check_plan(inst: Instance, plan: Plan) -> list[str]:
    """Every property a returned plan must have: failures as "category: message" strings."""
    problems: list[str] = []
    problems += [f"violation: {v}" for v in validate_plan(plan)]
    if plan.instance != inst:
        problems.append("structure: the plan embeds a different instance")
    if [v.id for v in plan.vehicles] != [v.id for v in inst.vehicles]:
        problems.append("structure: vehicle entries differ from the instance's vehicles")
    visited = [x.waypoint for vp in plan.vehicles for x in vp.visits]
    unassigned = [u.waypoint for u in plan.unassigned]
    if sorted(visited + unassigned) != sorted(w.id for w in inst.waypoints):
        problems.append(f"structure: waypoints not partitioned: visited {visited}, unassigned {unassigned}")
    want = status_for(len(unassigned), len(visited))
    if plan.status != want:
        problems.append(f"structure: status {plan.status!r}, expected {want!r}")
    idx = inst.waypoint_index()
    vids = {v.id for v in inst.vehicles}
    excused = {w.id for j, w in enumerate(inst.waypoints)
               if vids <= set(w.forbidden_vehicles) or clearly_impossible_window(inst, j)}
    excused |= {u.waypoint for u in plan.unassigned if any(x in (u.reason or "") for x in ALONE)}
    cyclic = on_contradictory_cycle(inst, excused)
    for u in plan.unassigned:
        r = u.reason or ""
        if r.startswith("internal"):
            problems.append(f"reason-internal: unassigned {u.waypoint!r}: {r!r}")
        elif not (r.startswith(u.waypoint) and r[len(u.waypoint):len(u.waypoint) + 1] in (":", ",", " ")
                  and len(r.strip()) > len(u.waypoint) + 2):
            problems.append(f"reason-prefix: unassigned {u.waypoint!r}: reason {r!r} does not start with its id")
        j = idx.get(u.waypoint)
        if j is None:
            continue
        w = inst.waypoints[j]
        if vids <= set(w.forbidden_vehicles):
            if "forbidden" not in r:
                problems.append(f"reason-forbidden: unassigned {u.waypoint!r} is forbidden to every vehicle; reason {r!r}")
        elif inside_keepout(inst, j):
            if "keep-out" not in r:
                problems.append(f"reason-keepout: unassigned {u.waypoint!r} lies inside a keep-out; reason {r!r}")
        elif clearly_impossible_window(inst, j):
            if "window" not in r and "keep-out" not in r:
                problems.append(f"reason-window: unassigned {u.waypoint!r} has an impossible window {list(w.window)}; reason {r!r}")
        elif u.waypoint in cyclic and "relative" not in r and not any(x in r for x in ALONE):
            problems.append(f"reason-relative: unassigned {u.waypoint!r} is on contradictory relative constraints; reason {r!r}")
    # The written plan must read back and still validate (JSON round trip).
    try:
        again = plan_from_data(json.loads(plan_to_json(plan)))
    except Exception as exc:  # noqa: BLE001 - any failure is the finding
        problems.append(f"roundtrip: written plan does not read back: {type(exc).__name__}: {exc}")
    else:
        problems += [f"roundtrip: violation after JSON round trip: {v}" for v in validate_plan(again)]
    return problems


def by_category(problems: list[str]) -> dict[str, list[str]]:
    out: dict[str, list[str]] = {c: [] for c in CATEGORIES}
    for p in problems:
        out[p.split(":", 1)[0]].append(p)
    return out


def to_yaml(data: dict) -> str:
    import yaml

    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None)
