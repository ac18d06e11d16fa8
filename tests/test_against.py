"""`wamp validate PLAN --against EDITED`: the shipped example plan checked against scripted edits
of its instance."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from wamp_cli import commands
from wamp_cli.against import validate_against
from wamp_cli.files import instance_from_data, load_plan

ROOT = Path(__file__).resolve().parent.parent
PLAN = ROOT / "instances" / "example.plan.json"
INSTANCE = ROOT / "instances" / "example.yaml"
# In the shipped plan uav1 visits w6, w4 (at 0.7213 h), w2 and uav2 visits w3, w1, w5.


def edit(fn) -> dict:
    data = yaml.safe_load(INSTANCE.read_text())
    fn(data)
    return data


def against(fn):
    return validate_against(load_plan(PLAN), instance_from_data(edit(fn)))


def wamp(capsys, *args: str) -> tuple[int, str, str]:
    code = commands.run(["validate", *args])
    out = capsys.readouterr()
    return code, out.out, out.err


def written(tmp_path: Path, fn) -> str:
    path = tmp_path / "edited.yaml"
    path.write_text(yaml.safe_dump(edit(fn)))
    return str(path)


def unchanged(data: dict) -> None:
    pass


def shift_window(data: dict) -> None:
    data["waypoints"][3]["window"] = [0.8, 1.3]  # w4, visited at 0.7213


def remove_w3(data: dict) -> None:
    data["waypoints"] = [w for w in data["waypoints"] if w["id"] != "w3"]


def add_w7(data: dict) -> None:
    data["waypoints"].append({"id": "w7", "center": [100, 100], "radius": 1})


def keepout_over_uav1(data: dict) -> None:
    data["keepouts"].append([[50, 90], [70, 90], [60, 110]])  # across uav1's legs to and from w4


def heavier_cost(data: dict) -> None:
    data["cost"]["base"] = 1.5
    data["cost"]["gaussians"][0]["height"] = 40


def test_unchanged_instance_still_holds(capsys):
    code, out, err = wamp(capsys, str(PLAN), "--against", str(INSTANCE))
    assert code == 0, out + err
    assert out.startswith("still holds: complete")
    report = against(unchanged)
    assert report.violations == () and report.edits == () and report.before_edit == ()
    assert report.new.cost == pytest.approx(report.old.cost, rel=1e-6)


def test_shifted_window_that_a_visit_misses(capsys, tmp_path):
    code, out, _ = wamp(capsys, str(PLAN), "--against", written(tmp_path, shift_window))
    assert code == 1
    assert "vehicles[0].visits[1]: time 0.721257919 is outside w4's window [0.8, 1.3] [window]" in out
    assert out.splitlines()[-1].startswith("broken: 1 violation,")


def test_removed_waypoint_that_was_visited(capsys, tmp_path):
    report = against(remove_w3)
    assert [(v.rule, v.where) for v in report.violations] == [("waypoint-removed", "vehicles[1].visits[0]")]
    code, out, _ = wamp(capsys, str(PLAN), "--against", written(tmp_path, remove_w3))
    assert code == 1 and "visits 'w3', which the edit removed" in out


def test_added_waypoint_is_missing(capsys, tmp_path):
    report = against(add_w7)
    assert report.valid and not report.complete
    assert report.plan.status == "partial"
    assert [u.waypoint for u in report.plan.unassigned] == ["w7"]
    code, out, _ = wamp(capsys, str(PLAN), "--against", written(tmp_path, add_w7))
    assert code == 1
    assert "unassigned w7: added by the edit" in out
    assert "holds but incomplete: 1 waypoint missing" in out


def test_keepout_added_over_a_route(capsys, tmp_path):
    code, out, _ = wamp(capsys, str(PLAN), "--against", written(tmp_path, keepout_over_uav1))
    assert code == 1
    assert "vehicles[0].path[1]: line passes inside keepouts[1] [keepout]" in out
    assert {v.rule for v in against(keepout_over_uav1).violations} == {"keepout"}


def test_changed_cost_field_still_holds_at_a_new_cost(capsys, tmp_path):
    report = against(heavier_cost)
    assert report.complete
    assert report.new.cost > 1.4 * report.old.cost
    assert report.new.objective == report.new.cost  # makespan weight 0
    code, out, _ = wamp(capsys, str(PLAN), "--against", written(tmp_path, heavier_cost))
    assert code == 0
    assert f"cost {report.new.cost:.6g} (was {report.old.cost:.6g})" in out
    assert "edit: cost: the cost field changed" in out


def test_json_report(capsys, tmp_path):
    code, out, _ = wamp(capsys, str(PLAN), "--against", written(tmp_path, add_w7), "--format", "json")
    doc = json.loads(out)
    assert code == 1
    assert doc["valid"] is True and doc["complete"] is False and doc["status"] == "partial"
    assert doc["unassigned"] == [{"waypoint": "w7", "reason": "w7: added by the edit"}]
    assert set(doc["old"]) == set(doc["new"]) == {"cost", "makespan", "objective"}


def test_removed_vehicle_leaves_its_waypoints_unassigned():
    def remove_uav2(data: dict) -> None:
        data["vehicles"] = data["vehicles"][:1]
        for w in data["waypoints"]:
            w.pop("forbidden_vehicles", None)

    report = against(remove_uav2)
    assert [(v.rule, v.where) for v in report.violations] == [("vehicle-removed", "vehicles[1]")]
    assert [u.waypoint for u in report.plan.unassigned] == ["w3", "w1", "w5"]
    assert report.new.cost < report.old.cost  # uav2's share is gone


def test_slower_vehicle_misses_its_waypoints():
    def slower(data: dict) -> None:
        data["vehicles"][0]["speed"] = 90

    report = against(slower)
    assert report.edits == ("vehicles[0] uav1: speed 100.2 -> 90",)
    assert {v.rule for v in report.violations} >= {"circle"}
    assert all(v.where.startswith("vehicles[0].visits[") for v in report.violations)


def test_moved_start_is_a_gap():
    def moved(data: dict) -> None:
        data["vehicles"][1]["start"] = [160, 103.61]

    report = against(moved)
    assert [(v.rule, v.where) for v in report.violations] == [("gap", "vehicles[1].path[0]")]


def test_pin_and_relative_constraint_of_the_edit():
    def pinned_and_tighter(data: dict) -> None:
        data["waypoints"][0]["vehicle"] = "uav1"  # w1, flown by uav2
        data["relative"][1]["max"] = 0.12  # t(w1) - t(w6) is 0.147

    report = against(pinned_and_tighter)
    assert {(v.rule, v.where) for v in report.violations} == {
        ("pinned", "vehicles[1].visits[1]"),
        ("relative", "edited.relative[1]"),
    }


def test_where_paths_point_into_the_old_plan_when_the_edit_reorders_vehicles():
    def reordered(data: dict) -> None:
        data["vehicles"].reverse()
        data["vehicles"].append({"id": "uav3", "start": [1, 1], "heading": 0, "speed": 1, "turn_radius": 1})
        shift_window(data)

    report = against(reordered)
    assert [(v.rule, v.where) for v in report.violations] == [("window", "vehicles[0].visits[1]")]
    assert report.edits == ("edited.vehicles[2] uav3: added by the edit; the plan gives it nothing",)
    assert [v.id for v in report.plan.vehicles] == ["uav2", "uav1", "uav3"]


def test_both_options_are_refused(capsys):
    code, _, err = wamp(capsys, str(PLAN), "--instance", str(INSTANCE), "--against", str(INSTANCE))
    assert code == 2
    assert len(err.strip().splitlines()) == 1
    assert "--instance and --against cannot be given together" in err


@pytest.mark.parametrize("case", ["missing", "invalid", "plan-missing"])
def test_unreadable_files(capsys, tmp_path, case):
    bad = tmp_path / "bad.yaml"
    bad.write_text("size: [10, 10]\nvehicles: []\ncost: {base: 1}\n")
    plan, edited = {
        "missing": (str(PLAN), str(tmp_path / "none.yaml")),
        "invalid": (str(PLAN), str(bad)),
        "plan-missing": (str(tmp_path / "none.json"), str(INSTANCE)),
    }[case]
    code, out, err = wamp(capsys, plan, "--against", edited)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and err.startswith("error: ")


def test_command_line_smoke(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "wamp_cli", "validate", str(PLAN), "--against", written(tmp_path, remove_w3)],
        capture_output=True, text=True, timeout=60,
    )
    assert proc.returncode == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    assert "[waypoint-removed]" in proc.stdout
