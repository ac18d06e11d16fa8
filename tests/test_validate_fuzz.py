"""Validator fuzz: thousands of mutated plans. Every rule-breaking mutation is rejected; nothing crashes.

Base plans: planted ones (`generate.planted`, valid by construction) and two solved ones (one
complete, one partial). Each *breaking* mutation is designed to break one rule of the plan
contract by a clear margin (far beyond every tolerance); the mutated plan must be rejected:
`plan_from_data` raises `PlanError` (structurally broken) or `validate_plan` lists >= 1
violation. *Noise* mutations (numbers x (1 +- 1e-2)) and *junk* mutations (any node replaced by
an odd JSON value) may or may not be valid; for them only "never crashes" is asserted: the
reader raises nothing but `PlanError`, the validator raises nothing at all.

WAMP_VALIDATE_FUZZ sets the number of breaking mutations per kind (default 30; about 1000
mutated plans in all, a few seconds).
"""

from __future__ import annotations

import copy
import json
import math
import os
import random
from collections.abc import Callable
from typing import Any

import pytest

from wamp_cli.errors import PlanError
from wamp_cli.files import instance_to_data, plan_from_data, plan_to_json
from wamp_cli.generate import planted
from wamp_cli.model import Instance
from wamp_cli.planner import SolveParams, solve
from wamp_cli.validate import validate_plan

PER_KIND = int(os.environ.get("WAMP_VALIDATE_FUZZ", "30"))


# ----------------------------------------------------------------------------- base plans


def _solved_partial() -> dict:
    inst, _ = planted(2, 5, 11)
    d = instance_to_data(inst)
    d["waypoints"].append({"id": "nobody", "center": [100.0, 100.0], "radius": 1.0,
                           "window": [0.0, None], "heading": [0.0, 360.0],
                           "forbidden_vehicles": [v["id"] for v in d["vehicles"]]})
    plan = solve(Instance.model_validate(d), SolveParams(max_iterations=30))
    assert plan.status == "partial"
    return json.loads(plan_to_json(plan))


def make_bases() -> dict[str, dict]:
    """The valid base plans, as JSON data, by name (also used by scripts/fuzz.py)."""
    out = {}
    for v, w, seed in ((1, 3, 0), (2, 6, 1), (3, 8, 2), (2, 4, 5), (4, 10, 7)):
        _inst, plan = planted(v, w, seed)
        out[f"planted({v},{w},{seed})"] = json.loads(plan_to_json(plan))
    inst, _ = planted(2, 6, 3, makespan_weight=2.0)
    out["solved(2,6,3)"] = json.loads(plan_to_json(solve(inst, SolveParams(max_iterations=30))))
    out["solved-partial"] = _solved_partial()
    for name, d in out.items():
        assert validate_plan(plan_from_data(d)) == [], name
    return out


@pytest.fixture(scope="module")
def bases() -> dict[str, dict]:
    return make_bases()


# ----------------------------------------------------------------------------- helpers


class Skip(Exception):
    """This mutation does not apply to this plan."""


def _ptol(d: dict) -> float:
    return 1e-6 * max(d["instance"]["size"])


def _ttol(d: dict) -> float:
    bounds = [1.0]
    for w in d["instance"]["waypoints"]:
        bounds += [abs(x) for x in w["window"] if x is not None]
    return 1e-9 * max(bounds)


def _vehicles_with(d: dict, key: str) -> list[int]:
    return [i for i, v in enumerate(d["vehicles"]) if v[key]]


def _pick_vehicle(rng: random.Random, d: dict, key: str = "visits") -> int:
    vs = _vehicles_with(d, key)
    if not vs:
        raise Skip
    return rng.choice(vs)


def _pick_visit(rng: random.Random, d: dict) -> tuple[int, int, dict]:
    vi = _pick_vehicle(rng, d)
    k = rng.randrange(len(d["vehicles"][vi]["visits"]))
    return vi, k, d["vehicles"][vi]["visits"][k]


def _waypoint(d: dict, wid: str) -> dict:
    return next(w for w in d["instance"]["waypoints"] if w["id"] == wid)


def _vehicle(d: dict, vi: int) -> dict:
    return d["instance"]["vehicles"][vi]


def _sign(rng: random.Random) -> float:
    return rng.choice((-1.0, 1.0))


def _path_length(d: dict, vi: int) -> float:
    return sum(s["length"] for s in d["vehicles"][vi]["path"])


# ----------------------------------------------------------------------------- breaking mutations
# Each takes (rng, plan dict) and changes the dict in place so that a rule is clearly broken.


def m_shift_segment_start(rng, d):
    vi = _pick_vehicle(rng, d, "path")
    seg = rng.choice(d["vehicles"][vi]["path"])
    seg["start"][rng.randrange(2)] += _sign(rng) * rng.uniform(20, 1000) * _ptol(d)


def m_turn_segment_start(rng, d):
    vi = _pick_vehicle(rng, d, "path")
    seg = rng.choice(d["vehicles"][vi]["path"])
    seg["start"][2] = (seg["start"][2] + _sign(rng) * rng.uniform(5, 90)) % 360.0


def m_scale_vehicle_cost(rng, d):
    vi = _pick_vehicle(rng, d)
    v = d["vehicles"][vi]
    if v["cost"] <= 1e-6:
        raise Skip
    v["cost"] *= rng.choice((1.1, 0.9, 1.5))


def m_scale_plan_number(rng, d):
    key = rng.choice(("cost", "objective", "makespan"))
    if d[key] <= 1e-6:
        raise Skip
    d[key] *= rng.choice((1.1, 0.9))


def m_vehicle_makespan(rng, d):
    vi = _pick_vehicle(rng, d)
    v = d["vehicles"][vi]
    v["makespan"] += _sign(rng) * max(1e-3 * v["makespan"], 1e3 * _ttol(d))


def m_visit_time_past_path_end(rng, d):
    vi, _k, visit = _pick_visit(rng, d)
    speed = _vehicle(d, vi)["speed"]
    visit["time"] = (_path_length(d, vi) / speed) * rng.uniform(1.2, 3.0) + 1e3 * _ttol(d) + 1.0


def m_visit_time_negative(rng, d):
    _vi, _k, visit = _pick_visit(rng, d)
    visit["time"] = -rng.uniform(0.01, 10.0)


def m_visit_time_beyond_window(rng, d):
    vi, _k, visit = _pick_visit(rng, d)
    w = _waypoint(d, visit["waypoint"])
    lo, hi = w["window"]
    choices = []
    if hi is not None:
        choices.append(hi + max(1e-3 * abs(hi), 1e3 * _ttol(d)) * rng.uniform(1, 10))
    if lo > 0:
        choices.append(lo - max(1e-3 * lo, 1e3 * _ttol(d)) * rng.uniform(1, 10))
    if not choices:
        raise Skip
    visit["time"] = rng.choice(choices)


def m_window_excludes_visit(rng, d):
    _vi, _k, visit = _pick_visit(rng, d)
    w = _waypoint(d, visit["waypoint"])
    t = visit["time"]
    gap = max(1e-3 * abs(t), 1e-3) * rng.uniform(1, 100)
    w["window"] = rng.choice(([t + gap, t + 2 * gap], [t - 2 * gap, t - gap], [t + gap, None]))


def m_heading_range_excludes_visit(rng, d):
    _vi, _k, visit = _pick_visit(rng, d)
    w = _waypoint(d, visit["waypoint"])
    h = visit["pose"][2]
    margin = rng.uniform(5, 60)
    w["heading"] = [round(h + margin, 6), round(h + 360 - margin, 6)]


def m_forbid_visiting_vehicle(rng, d):
    vi, _k, visit = _pick_visit(rng, d)
    w = _waypoint(d, visit["waypoint"])
    vid = d["vehicles"][vi]["id"]
    if vid in w["forbidden_vehicles"]:
        raise Skip
    w["forbidden_vehicles"].append(vid)


def m_move_waypoint_away(rng, d):
    _vi, _k, visit = _pick_visit(rng, d)
    w = _waypoint(d, visit["waypoint"])
    sx, sy = d["instance"]["size"]
    px, py = visit["pose"][:2]
    dist = w["radius"] + rng.uniform(0.01, 0.2) * min(sx, sy)
    for _ in range(20):
        a = rng.uniform(0, 2 * math.pi)
        cx, cy = px + dist * math.cos(a), py + dist * math.sin(a)
        if 0 <= cx <= sx and 0 <= cy <= sy:
            w["center"] = [cx, cy]
            return
    raise Skip


def m_shrink_waypoint_radius(rng, d):
    _vi, _k, visit = _pick_visit(rng, d)
    w = _waypoint(d, visit["waypoint"])
    dist = math.hypot(visit["pose"][0] - w["center"][0], visit["pose"][1] - w["center"][1])
    if dist < 100 * _ptol(d):
        raise Skip
    w["radius"] = dist * rng.uniform(0.0, 0.8)


def m_drop_visit(rng, d):
    vi, k, _visit = _pick_visit(rng, d)
    del d["vehicles"][vi]["visits"][k]


def m_duplicate_visit(rng, d):
    vi, k, visit = _pick_visit(rng, d)
    d["vehicles"][vi]["visits"].insert(k + 1, copy.deepcopy(visit))


def m_visit_also_unassigned(rng, d):
    _vi, _k, visit = _pick_visit(rng, d)
    d["unassigned"].append({"waypoint": visit["waypoint"], "reason": "tampered"})


def m_drop_unassigned(rng, d):
    if not d["unassigned"]:
        raise Skip
    del d["unassigned"][rng.randrange(len(d["unassigned"]))]


def m_visit_unknown_waypoint(rng, d):
    _vi, _k, visit = _pick_visit(rng, d)
    visit["waypoint"] = "no-such-waypoint"


def m_visit_other_waypoint(rng, d):
    _vi, _k, visit = _pick_visit(rng, d)
    others = [w["id"] for w in d["instance"]["waypoints"] if w["id"] != visit["waypoint"]]
    if not others:
        raise Skip
    visit["waypoint"] = rng.choice(others)


def m_change_status(rng, d):
    d["status"] = rng.choice([s for s in ("complete", "partial", "infeasible") if s != d["status"]])


def m_arc_radius_below_turn_radius(rng, d):
    arcs = [(vi, s) for vi, v in enumerate(d["vehicles"]) for s in v["path"] if s["type"] == "arc"]
    if not arcs:
        raise Skip
    vi, seg = rng.choice(arcs)
    seg["radius"] = _vehicle(d, vi)["turn_radius"] * rng.uniform(0.1, 0.95)


def m_turn_radius_above_arcs(rng, d):
    vi = _pick_vehicle(rng, d, "path")
    radii = [s["radius"] for s in d["vehicles"][vi]["path"] if s["type"] == "arc"]
    if not radii:
        raise Skip
    _vehicle(d, vi)["turn_radius"] = min(radii) * rng.uniform(1.05, 3.0)


def m_move_vehicle_start(rng, d):
    vi = _pick_vehicle(rng, d, "path")
    v = _vehicle(d, vi)
    sx, sy = d["instance"]["size"]
    for _ in range(20):
        x = v["start"][0] + _sign(rng) * rng.uniform(20, 1000) * _ptol(d)
        y = v["start"][1] + _sign(rng) * rng.uniform(20, 1000) * _ptol(d)
        if 0 <= x <= sx and 0 <= y <= sy:
            v["start"] = [x, y]
            return
    raise Skip


def m_turn_vehicle_start(rng, d):
    vi = _pick_vehicle(rng, d, "path")
    v = _vehicle(d, vi)
    v["heading"] = v["heading"] + _sign(rng) * rng.uniform(5, 180)


def m_pose_position(rng, d):
    _vi, _k, visit = _pick_visit(rng, d)
    visit["pose"][rng.randrange(2)] += _sign(rng) * rng.uniform(20, 1000) * _ptol(d)


def m_pose_heading(rng, d):
    _vi, _k, visit = _pick_visit(rng, d)
    visit["pose"][2] = (visit["pose"][2] + _sign(rng) * rng.uniform(5, 180)) % 360.0


def m_visits_out_of_order(rng, d):
    cands = [vi for vi, v in enumerate(d["vehicles"])
             if len(v["visits"]) >= 2 and v["visits"][-1]["time"] - v["visits"][0]["time"] > 1e3 * _ttol(d)]
    if not cands:
        raise Skip
    visits = d["vehicles"][rng.choice(cands)]["visits"]
    visits[0], visits[-1] = visits[-1], visits[0]


def m_add_relative_violated(rng, d):
    visits = [x for v in d["vehicles"] for x in v["visits"]]
    if len(visits) < 2:
        raise Skip
    a, b = rng.sample(visits, 2)
    diff = b["time"] - a["time"]
    gap = max(1e-3, 1e3 * _ttol(d)) * rng.uniform(1, 100)
    rel = rng.choice(({"from": a["waypoint"], "to": b["waypoint"], "min": diff + gap, "max": None},
                      {"from": a["waypoint"], "to": b["waypoint"], "min": None, "max": diff - gap},
                      {"from": a["waypoint"], "to": b["waypoint"], "min": diff + gap, "max": diff + gap}))
    d["instance"]["relative"].append(rel)


def m_keepout_on_path(rng, d):
    vi = _pick_vehicle(rng, d, "path")
    segs = [s for s in d["vehicles"][vi]["path"] if s["length"] > 0]
    if not segs:
        raise Skip
    x, y = rng.choice(segs)["start"][:2]
    r = rng.uniform(0.005, 0.05) * max(d["instance"]["size"])
    a0 = rng.uniform(0, 2 * math.pi)
    d["instance"]["keepouts"].append(
        [[x + r * math.cos(a0 + 2 * math.pi * i / 3), y + r * math.sin(a0 + 2 * math.pi * i / 3)] for i in range(3)])


def m_path_leaves_map(rng, d):
    vi = _pick_vehicle(rng, d, "path")
    line = [s for s in d["vehicles"][vi]["path"] if s["type"] == "line"]
    if not line:
        raise Skip
    seg = line[-1]
    seg["length"] += 3 * max(d["instance"]["size"])  # flies far off the map (and on from a gap)


def m_truncate_path(rng, d):
    """Cut the path so it ends clearly before the last visit's arc length."""
    vi = _pick_vehicle(rng, d, "path")
    v = d["vehicles"][vi]
    need = _vehicle(d, vi)["speed"] * max(x["time"] for x in v["visits"])
    cut = need - max(1e3 * _ptol(d), 0.01 * need) * rng.uniform(1, 5)
    if cut <= 0:
        raise Skip
    kept, total = [], 0.0
    for seg in v["path"]:
        if total + seg["length"] >= cut:
            seg["length"] = cut - total
            kept.append(seg)
            break
        kept.append(seg)
        total += seg["length"]
    v["path"] = kept


def m_path_without_visits(rng, d):
    vi = _pick_vehicle(rng, d, "path")
    v = d["vehicles"][vi]
    d["unassigned"] += [{"waypoint": x["waypoint"], "reason": "moved"} for x in v["visits"]]
    v["visits"] = []
    v["cost"] = 0.0
    v["makespan"] = 0.0
    d["status"] = "partial" if any(x["visits"] for x in d["vehicles"]) else "infeasible"
    d["cost"] = sum(x["cost"] for x in d["vehicles"])
    d["makespan"] = max(x["makespan"] for x in d["vehicles"])
    d["objective"] = d["cost"] + d["instance"]["objective"]["makespan_weight"] * d["makespan"]


def m_swap_vehicles(rng, d):
    if len(d["vehicles"]) < 2:
        raise Skip
    i, j = rng.sample(range(len(d["vehicles"])), 2)
    d["vehicles"][i], d["vehicles"][j] = d["vehicles"][j], d["vehicles"][i]


def m_drop_vehicle_entry(rng, d):
    del d["vehicles"][rng.randrange(len(d["vehicles"]))]


def m_cost_field_changed(rng, d):
    """A new tall Gaussian right on a flown path: the reported costs no longer agree."""
    vi = _pick_vehicle(rng, d, "path")
    v = d["vehicles"][vi]
    if v["makespan"] <= 0:
        raise Skip
    x, y = v["visits"][-1]["pose"][:2]
    sigma = 0.1 * max(d["instance"]["size"])
    d["instance"]["cost"]["gaussians"].append(
        {"center": [x, y], "height": 50.0 * d["instance"]["cost"]["base"], "sigma": [sigma, sigma], "correlation": 0.0})


def m_makespan_weight_changed(rng, d):
    if d["makespan"] <= 1e-6:
        raise Skip
    d["instance"]["objective"]["makespan_weight"] += rng.uniform(1.0, 10.0) * max(1.0, d["cost"] / d["makespan"])


def m_segment_length_negative(rng, d):
    vi = _pick_vehicle(rng, d, "path")
    rng.choice(d["vehicles"][vi]["path"])["length"] = -rng.uniform(0.1, 10)


def m_format_string(rng, d):
    d["format"] = rng.choice(("wamp-plan/2", "wamp-plan/1 ", "WAMP-PLAN/1", "", "plan"))


def m_segment_type(rng, d):
    vi = _pick_vehicle(rng, d, "path")
    rng.choice(d["vehicles"][vi]["path"])["type"] = rng.choice(("curve", "Line", "ARC", "", "dubins"))


_HUGE = (1e12, 1e100, 1e300, 1.7976931348623157e308)


def m_visit_time_huge(rng, d):
    """Finite but astronomically late: readable, and far beyond the flown path."""
    _vi, _k, visit = _pick_visit(rng, d)
    visit["time"] = rng.choice(_HUGE)


def m_segment_length_huge(rng, d):
    """A line flown far off the map. (Not an arc: a huge arc after the last visit is a loiter
    circle, valid when the whole circle stays on the map and clear of the keep-outs.)"""
    vi = _pick_vehicle(rng, d, "path")
    lines = [s for s in d["vehicles"][vi]["path"] if s["type"] == "line"]
    if not lines:
        raise Skip
    rng.choice(lines)["length"] = rng.choice(_HUGE)


def m_reported_number_huge(rng, d):
    if rng.random() < 0.5:
        d[rng.choice(("cost", "objective", "makespan"))] = _sign(rng) * rng.choice(_HUGE)
    else:
        vi = _pick_vehicle(rng, d)
        d["vehicles"][vi][rng.choice(("cost", "makespan"))] = _sign(rng) * rng.choice(_HUGE)


def m_keepout_over_start(rng, d):
    """A keep-out around the start of a vehicle that has visits: its path begins inside it."""
    vi = _pick_vehicle(rng, d)
    x, y = _vehicle(d, vi)["start"]
    r = rng.uniform(0.005, 0.05) * max(d["instance"]["size"])
    a0 = rng.uniform(0, 2 * math.pi)
    d["instance"]["keepouts"].append(
        [[x + r * math.cos(a0 + 2 * math.pi * i / 3), y + r * math.sin(a0 + 2 * math.pi * i / 3)] for i in range(3)])


BREAKING: dict[str, Callable[[random.Random, dict], None]] = {
    name[2:]: fn for name, fn in sorted(globals().items()) if name.startswith("m_") and callable(fn)
}


def rejected(d: dict) -> tuple[bool, str]:
    """(rejected?, how). Raises whatever the reader or validator raise besides PlanError."""
    try:
        plan = plan_from_data(d)
    except PlanError as exc:
        return True, f"PlanError: {exc}"
    violations = validate_plan(plan)
    return bool(violations), "; ".join(str(v) for v in violations[:3])


@pytest.mark.parametrize("kind", sorted(BREAKING))
def test_breaking_mutation_is_rejected(kind: str, bases: dict[str, dict]) -> None:
    mutate = BREAKING[kind]
    rng = random.Random(f"validate-fuzz-{kind}")
    names = sorted(bases)
    applied, failures, crashes = 0, [], []
    for i in range(PER_KIND * 3):
        if applied >= PER_KIND:
            break
        name = names[i % len(names)]
        d = copy.deepcopy(bases[name])
        try:
            mutate(rng, d)
        except Skip:
            continue
        applied += 1
        try:
            ok, how = rejected(d)
        except Exception as exc:  # noqa: BLE001 - the validator must never raise
            crashes.append(f"{name} #{i}: {type(exc).__name__}: {exc}")
            continue
        if not ok:
            failures.append(f"{name} #{i}: accepted")
    assert applied >= min(PER_KIND, 5), f"mutation {kind} applied only {applied} times"
    assert crashes == [], "\n".join(crashes[:5])
    assert failures == [], f"{len(failures)}/{applied} mutated plans accepted:\n" + "\n".join(failures[:5])


# ----------------------------------------------------------------------------- noise and junk


def _leaves(node: Any, path: tuple = ()) -> list[tuple]:
    out = []
    if isinstance(node, dict):
        for k, v in node.items():
            out += _leaves(v, (*path, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _leaves(v, (*path, i))
    out.append(path)
    return out


def _get(node: Any, path: tuple) -> Any:
    for p in path:
        node = node[p]
    return node


def _set(node: Any, path: tuple, value: Any) -> None:
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value


JUNK = [None, True, False, 0, -1, 1e9, -1e9, 1e-300, 5e-324, 1e300, -1e300, 1.7e308, 0.5, "", "x", "360", [], [0],
        [0, 0, 0], {}, {"type": "line"}]


def _never_crashes(d: dict) -> str | None:
    try:
        plan = plan_from_data(d)
    except PlanError:
        return None
    except Exception as exc:  # noqa: BLE001
        return f"plan_from_data raised {type(exc).__name__}: {exc}"
    try:
        validate_plan(plan)
    except Exception as exc:  # noqa: BLE001
        return f"validate_plan raised {type(exc).__name__}: {exc}"
    return None


def test_numeric_noise_never_crashes(bases: dict[str, dict]) -> None:
    rng = random.Random("validate-fuzz-noise")
    problems = []
    n = PER_KIND * 8
    for i in range(n):
        name = sorted(bases)[i % len(bases)]
        d = copy.deepcopy(bases[name])
        nums = [p for p in _leaves(d) if p and isinstance(_get(d, p), (int, float)) and not isinstance(_get(d, p), bool)]
        picks = nums if i % 10 == 0 else rng.sample(nums, min(len(nums), rng.randint(1, 3)))
        for p in picks:
            _set(d, p, _get(d, p) * (1 + _sign(rng) * 1e-2))
        why = _never_crashes(d)
        if why:
            problems.append(f"{name} #{i}: {why}")
    assert problems == [], "\n".join(problems[:5])


def test_junk_values_never_crash(bases: dict[str, dict]) -> None:
    rng = random.Random("validate-fuzz-junk")
    problems = []
    n = PER_KIND * 8
    for i in range(n):
        name = sorted(bases)[i % len(bases)]
        d = copy.deepcopy(bases[name])
        paths = [p for p in _leaves(d) if p and p[0] not in ("stats", "solver")]
        p = rng.choice(paths)
        value = copy.deepcopy(rng.choice(JUNK))
        _set(d, p, value)
        why = _never_crashes(d)
        if why:
            problems.append(f"{name} #{i}: {'.'.join(map(str, p))} = {value!r}: {why}")
    assert problems == [], "\n".join(problems[:5])


def test_visit_without_moving_is_checked_at_the_start_pose() -> None:
    """A visit at time 0 with an empty path is valid; the vehicle still sits at its start pose,
    so a keep-out over that start breaks the rule (as a zero-length segment there would)."""
    inst = {
        "size": [20.0, 20.0],
        "vehicles": [{"id": "v", "start": [5.0, 5.0], "heading": 30.0, "speed": 1.0, "turn_radius": 1.0}],
        "waypoints": [{"id": "w", "center": [5.0, 5.0], "radius": 0.0}],
        "cost": {"base": 1.0},
    }
    plan = {
        "format": "wamp-plan/1", "instance": inst, "status": "complete", "objective": 0.0, "cost": 0.0,
        "makespan": 0.0, "unassigned": [],
        "vehicles": [{"id": "v", "visits": [{"waypoint": "w", "time": 0.0, "pose": [5.0, 5.0, 30.0]}], "path": [],
                      "cost": 0.0, "makespan": 0.0}],
    }
    assert validate_plan(plan_from_data(plan)) == []
    for path in ([], [{"type": "line", "start": [5.0, 5.0, 30.0], "length": 0.0}]):
        bad = copy.deepcopy(plan)
        bad["vehicles"][0]["path"] = path
        bad["instance"]["keepouts"] = [[[4.0, 4.0], [7.0, 5.0], [5.0, 7.0]]]
        assert [v.rule for v in validate_plan(plan_from_data(bad))] == ["keepout"], path


def test_endless_loiter_after_the_last_visit_is_valid() -> None:
    """An arc of length 1e300 after the last visit circles on the map forever: valid, costs nothing."""
    inst = {
        "size": [20.0, 20.0],
        "vehicles": [{"id": "v", "start": [10.0, 10.0], "heading": 0.0, "speed": 2.0, "turn_radius": 1.0}],
        "waypoints": [{"id": "w", "center": [11.0, 11.0], "radius": 0.01}],
        "cost": {"base": 1.0, "gaussians": [{"center": [10.0, 11.0], "height": 3.0, "sigma": 0.5}]},
    }
    t = (math.pi / 2) / 2.0  # a quarter turn at speed 2 reaches (11, 11) heading 90
    cost = (1.0 * math.pi / 2 + 3.0 * math.exp(-0.5 * 4.0) * math.pi / 2) / 2.0
    plan = {
        "format": "wamp-plan/1", "instance": inst, "status": "complete", "objective": cost, "cost": cost,
        "makespan": t, "unassigned": [],
        "vehicles": [{"id": "v", "visits": [{"waypoint": "w", "time": t, "pose": [11.0, 11.0, 90.0]}],
                      "path": [{"type": "arc", "start": [10.0, 10.0, 0.0], "turn": "left", "radius": 1.0,
                                "length": 1e300}], "cost": cost, "makespan": t}],
    }
    assert validate_plan(plan_from_data(plan)) == []
    plan["instance"]["keepouts"] = [[[8.5, 10.5], [9.5, 10.0], [9.5, 11.0]]]  # on the far side of the circle
    assert [v.rule for v in validate_plan(plan_from_data(plan))] == ["keepout"]
