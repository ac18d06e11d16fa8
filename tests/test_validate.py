"""The validator accepts a hand-built valid plan and catches each broken rule on its own."""

from __future__ import annotations

import copy
import json
import math
import subprocess
import sys

import pytest

from wamp_cli.assemble import FlownVehicle, assemble_plan
from wamp_cli.files import instance_from_data, plan_from_data, plan_to_json
from wamp_cli.geometry import Pose, chain
from wamp_cli.model import Plan, Unassigned
from wamp_cli.validate import validate_plan

R = 5.0  # arc radius flown by vehicle a
ARC = R * math.pi / 2  # a quarter turn


def base_instance() -> dict:
    return {
        "name": "validator-fixture",
        "size": [100, 100],
        "vehicles": [
            {"id": "a", "start": [10, 10], "heading": 0, "speed": 10, "turn_radius": 2},
            {"id": "b", "start": [90, 90], "heading": 180, "speed": 20, "turn_radius": 1},
            {"id": "c", "start": [10, 80], "heading": 0, "speed": 10, "turn_radius": 1},
        ],
        "waypoints": [
            {"id": "w1", "center": [20, 10], "radius": 1.0, "window": [0.5, 1.5]},
            # On the arc, halfway round: heading 45.
            {"id": "w2", "center": [30 + R * math.sqrt(0.5), 15 - R * math.sqrt(0.5)], "radius": 0.5,
             "heading": [30, 60]},
            {"id": "w3", "center": [35, 35], "radius": 1.0, "heading": [80, 100], "window": [0, None]},
            {"id": "w4", "center": [80, 90], "radius": 1.0, "heading": [170, 190], "forbidden_vehicles": ["a"]},
            {"id": "w5", "center": [25, 80], "radius": 0.0, "heading": [350, 10]},
        ],
        "relative": [{"from": "w1", "to": "w3", "min": 0}],
        "cost": {"base": 1.0, "gaussians": [{"center": [30, 30], "height": 5, "sigma": [6, 4], "correlation": 0.4}]},
        "keepouts": [[[60, 10], [80, 10], [70, 30]]],
        "objective": {"makespan_weight": 2.0},
    }


def build_plan(inst_data: dict | None = None) -> Plan:
    inst = instance_from_data(inst_data or base_instance())
    a = chain(Pose(10, 10, 0.0), [(0, 0, 20), (1, R, ARC), (0, 0, 30)])
    b = chain(Pose(90, 90, math.pi), [(0, 0, 10), (0, 0, 5)])
    c = chain(Pose(10, 80, 0.0), [(0, 0, 15)])
    t_w2 = (20 + ARC / 2) / 10
    t_w3 = (20 + ARC + 20) / 10
    flown = [
        FlownVehicle(tuple(a), (("w1", 1.0), ("w2", t_w2), ("w3", t_w3))),
        FlownVehicle(tuple(b), (("w4", 0.5),)),
        FlownVehicle(tuple(c), (("w5", 1.5),)),
    ]
    return assemble_plan(inst, flown)


def data(plan: Plan) -> dict:
    return json.loads(plan_to_json(plan))


def rules(d: dict) -> set[str]:
    return {v.rule for v in validate_plan(plan_from_data(d))}


def test_hand_built_plan_is_valid():
    plan = build_plan()
    assert validate_plan(plan) == []
    assert plan.status == "complete"
    # Round trip through JSON keeps it valid.
    assert validate_plan(plan_from_data(data(plan))) == []


def test_partial_plan_with_reason_is_valid():
    d = data(build_plan())
    d["vehicles"][2] = {"id": "c", "visits": [], "path": [], "cost": 0.0, "makespan": 0.0}
    d["unassigned"] = [{"waypoint": "w5", "reason": "test"}]
    d["status"] = "partial"
    d["cost"] -= data(build_plan())["vehicles"][2]["cost"]
    d["objective"] = d["cost"] + 2.0 * d["makespan"]
    assert rules(d) == set()


def mutate_instance(fn) -> dict:
    inst = base_instance()
    fn(inst)
    plan = build_plan()
    d = data(plan)
    d["instance"] = json.loads(json.dumps(instance_from_data(inst).model_dump(mode="json", by_alias=True)))
    return d


def test_visit_outside_window():
    d = mutate_instance(lambda i: i["waypoints"][0].update(window=[1.2, 2.0]))
    assert rules(d) == {"window"}


def test_visit_pose_outside_circle():
    d = mutate_instance(lambda i: i["waypoints"][0].update(center=[20, 12]))
    assert rules(d) == {"circle"}


def test_heading_outside_range():
    d = mutate_instance(lambda i: i["waypoints"][2].update(heading=[100, 120]))
    assert rules(d) == {"heading"}


def test_heading_range_wrapping_through_zero():
    # [350, 10] holds heading 0 (base plan is valid); [10, 350] is the complement and does not.
    d = mutate_instance(lambda i: i["waypoints"][4].update(heading=[10, 350]))
    assert rules(d) == {"heading"}
    d = mutate_instance(lambda i: i["waypoints"][4].update(heading=[-10, 5]))
    assert rules(d) == set()


def test_forbidden_vehicle():
    d = mutate_instance(lambda i: i["waypoints"][0].update(forbidden_vehicles=["a"]))
    assert rules(d) == {"forbidden"}


def test_pinned_waypoint_visited_by_another_vehicle():
    d = mutate_instance(lambda i: i["waypoints"][0].update(vehicle="b"))
    assert rules(d) == {"pinned"}
    assert rules(mutate_instance(lambda i: i["waypoints"][0].update(vehicle="a"))) == set()  # its own pin


def test_waypoint_visited_twice():
    d = data(build_plan())
    d["unassigned"] = [{"waypoint": "w1", "reason": "x"}]
    d["status"] = "partial"
    assert "duplicate" in rules(d)


def test_waypoint_neither_visited_nor_unassigned():
    d = data(build_plan())
    d["vehicles"][2] = {"id": "c", "visits": [], "path": [], "cost": 0.0, "makespan": 0.0}
    assert "missing" in rules(d)


def test_broken_relative_constraint():
    d = mutate_instance(lambda i: i.update(relative=[{"from": "w3", "to": "w1", "min": 0}]))
    assert rules(d) == {"relative"}
    d = mutate_instance(lambda i: i.update(relative=[{"from": "w1", "to": "w4", "min": 0.1, "max": 0.2}]))
    assert rules(d) == {"relative"}


def test_gap_between_segments():
    d = data(build_plan())
    d["vehicles"][0]["path"][1]["start"][0] += 0.5
    assert "gap" in rules(d)


def test_heading_jump_between_segments():
    d = data(build_plan())
    d["vehicles"][0]["path"][2]["start"][2] += 5.0
    assert "heading-jump" in rules(d)


def test_arc_tighter_than_turn_radius():
    d = mutate_instance(lambda i: i["vehicles"][0].update(turn_radius=6))
    assert rules(d) == {"turn-radius"}


def test_line_through_keepout():
    d = mutate_instance(lambda i: i["keepouts"].append([[15, 5], [18, 15], [12, 15]]))
    assert rules(d) == {"keepout"}


def test_arc_dipping_into_keepout_through_one_edge():
    # The edge y = x - 21 cuts only the arc's bulge; both arc ends and the lines stay outside.
    tri = [[32, 11], [40, 19], [45, 5]]
    d = mutate_instance(lambda i: i["keepouts"].append(tri))
    assert rules(d) == {"keepout"}
    assert any(v.where == "vehicles[0].path[1]" for v in validate_plan(plan_from_data(d)))


def test_path_leaving_map():
    d = data(build_plan())
    d["vehicles"][0]["path"][2]["length"] = 95.0  # after the last visit: costs nothing, still must stay in
    assert rules(d) == {"map"}


def test_path_shorter_than_last_visit():
    d = data(build_plan())
    d["vehicles"][0]["path"][2]["length"] = 10.0
    assert "path-short" in rules(d)


@pytest.mark.parametrize("key", ["cost", "objective"])
def test_reported_totals_off(key):
    d = data(build_plan())
    d[key] *= 1.01
    assert rules(d) == {key}


def test_reported_vehicle_cost_off():
    d = data(build_plan())
    d["vehicles"][0]["cost"] *= 1.002
    assert rules(d) == {"cost"}
    d = data(build_plan())
    d["vehicles"][0]["cost"] *= 1.0005  # inside the 1e-3 tolerance
    assert rules(d) == set()


def test_reported_makespan_off():
    d = data(build_plan())
    d["makespan"] += 0.01
    assert "makespan" in rules(d)
    d = data(build_plan())
    d["vehicles"][1]["makespan"] += 0.01
    assert "makespan" in rules(d)


def test_status_disagrees_with_unassigned():
    d = data(build_plan())
    d["status"] = "partial"
    assert rules(d) == {"status"}
    d["status"] = "infeasible"
    assert rules(d) == {"status"}


def test_reported_pose_off():
    d = data(build_plan())
    d["vehicles"][0]["visits"][0]["pose"][1] += 0.3
    assert rules(d) == {"pose"}


def test_visits_out_of_order():
    d = data(build_plan())
    v = d["vehicles"][0]["visits"]
    v[0], v[1] = v[1], v[0]
    assert "order" in rules(d)


def test_vehicle_order_must_match_instance():
    d = data(build_plan())
    d["vehicles"] = [d["vehicles"][1], d["vehicles"][0], d["vehicles"][2]]
    assert "vehicles" in rules(d)


def test_mutations_do_not_touch_base():
    base = data(build_plan())
    snapshot = copy.deepcopy(base)
    assert rules(base) == set()
    assert base == snapshot


def _wamp(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "wamp_cli", *args], input=stdin, capture_output=True, text=True, timeout=60
    )


def test_cli_exit_codes(tmp_path):
    good = tmp_path / "good.json"
    good.write_text(plan_to_json(build_plan()))
    r = _wamp("validate", str(good))
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.startswith("valid")

    bad = data(build_plan())
    bad["vehicles"][0]["path"][1]["start"][0] += 0.5
    bad_path = tmp_path / "bad.json"
    bad_path.write_text(json.dumps(bad))
    r = _wamp("validate", str(bad_path), "--format", "json")
    assert r.returncode == 1
    doc = json.loads(r.stdout)
    assert doc["valid"] is False and any(v["rule"] == "gap" for v in doc["violations"])

    r = _wamp("validate", "-", stdin="{not json")
    assert r.returncode == 2
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1

    partial = data(build_plan())
    partial["vehicles"][2] = {"id": "c", "visits": [], "path": [], "cost": 0.0, "makespan": 0.0}
    partial["unassigned"] = [{"waypoint": "w5", "reason": "because"}]
    partial["status"] = "partial"
    partial["cost"] = sum(v["cost"] for v in partial["vehicles"])
    partial["objective"] = partial["cost"] + 2.0 * partial["makespan"]
    p = tmp_path / "partial.json"
    p.write_text(json.dumps(partial))
    r = _wamp("validate", str(p))
    assert r.returncode == 1 and "unassigned w5: because" in r.stdout


def test_cli_instance_comparison(tmp_path):
    import yaml

    good = tmp_path / "good.json"
    good.write_text(plan_to_json(build_plan()))
    same = tmp_path / "same.yaml"
    same.write_text(yaml.safe_dump(base_instance()))
    assert _wamp("validate", str(good), "--instance", str(same)).returncode == 0
    other = base_instance()
    other["waypoints"][0]["window"] = [0.5, 1.6]
    diff = tmp_path / "diff.yaml"
    diff.write_text(yaml.safe_dump(other))
    r = _wamp("validate", str(good), "--instance", str(diff))
    assert r.returncode == 2 and "waypoints[0].window" in r.stderr


def test_unassigned_accepts_bare_ids():
    d = data(build_plan())
    d["vehicles"][2] = {"id": "c", "visits": [], "path": [], "cost": 0.0, "makespan": 0.0}
    d["unassigned"] = ["w5"]
    d["status"] = "partial"
    d["cost"] = sum(v["cost"] for v in d["vehicles"])
    d["objective"] = d["cost"] + 2.0 * d["makespan"]
    plan = plan_from_data(d)
    assert plan.unassigned == (Unassigned(waypoint="w5"),)
    assert validate_plan(plan) == []
