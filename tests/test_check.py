"""The pre-flight check (`wamp check`): one finding per thing that cannot work or looks wrong."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from wamp_cli.check import Finding, check_instance
from wamp_cli.cli import app
from wamp_cli.model import Instance

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = sorted((ROOT / "instances").rglob("*.yaml"))  # every one an instance file


def _instance(vehicles=None, waypoints=None, relative=(), keepouts=(), units=None) -> Instance:
    """Two vehicles in opposite corners of a 100 x 100 map, speed 10, and one waypoint in the
    middle; every argument replaces its list."""
    data = {
        "size": [100, 100],
        "vehicles": vehicles or [
            {"id": "v1", "start": [10, 10], "heading": 0, "speed": 10, "turn_radius": 1},
            {"id": "v2", "start": [90, 90], "heading": 180, "speed": 10, "turn_radius": 1},
        ],
        "waypoints": waypoints or [{"id": "a", "center": [50, 50], "radius": 1}],
        "relative": list(relative),
        "cost": {"base": 1.0},
        "keepouts": list(keepouts),
    }
    if units:
        data["units"] = units
    return Instance.model_validate(data)


def _vehicle(vid: str, start=(10, 10), heading: float = 0.0, speed: float = 10.0) -> dict:
    return {"id": vid, "start": list(start), "heading": heading, "speed": speed, "turn_radius": 1}


def _fields(instance: Instance) -> list[str]:
    return [f.field for f in check_instance(instance)]


def test_a_sound_instance_has_no_findings():
    inst = _instance(
        vehicles=[_vehicle("v1", heading=45.5), _vehicle("v2", (90, 90), heading=5.4)],
        waypoints=[
            {"id": "a", "center": [50, 50], "radius": 1, "heading": [0, 90], "window": [0, 10]},
            {"id": "b", "center": [20, 60], "radius": 2, "heading": [0, 5], "forbidden_vehicles": ["v2"]},
            {"id": "c", "center": [70, 30], "radius": 1, "heading": [350.5, 10.5]},
        ],
        relative=[{"from": "a", "to": "b", "min": 0, "max": 5}, {"from": "b", "to": "a", "min": -5, "max": 0}],
        keepouts=[[[60, 60], [80, 60], [70, 75]]],
    )
    assert check_instance(inst) == []


def test_a_finding_prints_as_field_and_message():
    assert str(Finding("vehicles[0].start", "lies inside keepouts[2]")) == "vehicles[0].start: lies inside keepouts[2]"


# ----------------------------------------------------------------------------- radians


@pytest.mark.parametrize("heading, degrees", [(math.pi / 2, "90"), (1.5708, "90"), (1.57, "90"), (3.14, "179.9"),
                                              (3.14159, "180"), (0.785, "45"), (-0.7854, "-45"), (4.712, "270")])
def test_a_vehicle_heading_near_a_simple_fraction_of_pi_looks_like_radians(heading, degrees):
    inst = _instance(vehicles=[_vehicle("v1", heading=heading), _vehicle("v2", (90, 90), heading=180)])
    (finding,) = check_instance(inst)
    assert finding.field == "vehicles[0].heading"
    assert finding.message == f"{heading:g} looks like radians; headings are degrees (did you mean {degrees}?)"


@pytest.mark.parametrize("heading", [0.0, 1.0, 3.0, 5.5, 5.4, 0.8, 7.3, 45.0, 90.0])
def test_whole_and_one_decimal_vehicle_headings_among_larger_ones_are_degrees(heading):
    """5.5 lies 0.0022 from 7pi/4, 0.8 0.015 from pi/4: one decimal is how degrees are written."""
    inst = _instance(vehicles=[_vehicle("v1", heading=heading), _vehicle("v2", (90, 90), heading=180)])
    assert check_instance(inst) == []


def test_vehicle_headings_all_within_a_turn_look_like_radians_together():
    inst = _instance(vehicles=[_vehicle("v1", heading=0.5), _vehicle("v2", (90, 90), heading=2.3)])
    assert _fields(inst) == ["vehicles[0].heading", "vehicles[1].heading"]
    # One heading alone is not evidence enough; a whole number is degrees either way.
    assert check_instance(_instance(vehicles=[_vehicle("v1", heading=2.3)])) == []
    assert check_instance(_instance(vehicles=[_vehicle("v1", heading=0), _vehicle("v2", (90, 90), heading=2)])) == []


def test_a_waypoint_range_given_like_radians_names_its_degrees():
    inst = _instance(waypoints=[{"id": "a", "center": [50, 50], "radius": 1, "heading": [1.4, 1.75]}])
    assert [str(f) for f in check_instance(inst)] == [
        "waypoints[0].heading: [1.4, 1.75] looks like radians; headings are degrees (did you mean [80.2, 100.3]?)"
    ]


@pytest.mark.parametrize("rng, flagged", [([0, 2 * math.pi], True), ([-0.5, 0.5], True), ([5.9, 0.3], True),
                                          ([0, 5], False), ([0, 6.5], False), ([1.4, 91.75], False)])
def test_waypoint_ranges_within_a_turn_with_fractions_look_like_radians(rng, flagged):
    inst = _instance(waypoints=[{"id": "a", "center": [50, 50], "radius": 1, "heading": rng}])
    assert _fields(inst) == (["waypoints[0].heading"] if flagged else [])


def test_radian_ranges_make_the_vehicle_headings_suspect_too():
    inst = _instance(vehicles=[_vehicle("v1", heading=1.2)],
                     waypoints=[{"id": "a", "center": [50, 50], "radius": 1, "heading": [0.2, 1.1]}])
    assert _fields(inst) == ["vehicles[0].heading", "waypoints[0].heading"]


# ----------------------------------------------------------------------------- keep-outs

TRIANGLE = [[40, 40], [60, 40], [50, 60]]


def test_a_vehicle_starting_inside_a_keepout_is_named_once():
    inst = _instance(
        vehicles=[_vehicle("v1"), _vehicle("v2", (50, 45))],
        waypoints=[{"id": "a", "center": [90, 90], "radius": 1, "forbidden_vehicles": ["v1"]}],
        keepouts=[[[0, 90], [5, 90], [0, 95]], TRIANGLE],
    )
    # a's only allowed vehicle cannot fly: the start says why, a is not listed again.
    assert [str(f) for f in check_instance(inst)] == [
        "vehicles[1].start: [50, 45] lies inside keepouts[1], where no vehicle may fly, so v2 cannot fly at all"
    ]


def test_a_start_on_a_keepouts_edge_is_outside():
    inst = _instance(vehicles=[_vehicle("v1", (50, 40))], waypoints=[{"id": "a", "center": [90, 90], "radius": 1}],
                     keepouts=[TRIANGLE])
    assert check_instance(inst) == []


def test_a_waypoint_circle_inside_a_keepout_cannot_be_achieved():
    inst = _instance(waypoints=[{"id": "a", "center": [50, 47], "radius": 1}], keepouts=[TRIANGLE])
    assert [str(f) for f in check_instance(inst)] == [
        "waypoints[0].center: its circle lies inside a keep-out (keepouts[0]), where no vehicle may fly"
    ]


@pytest.mark.parametrize("center, radius, flagged", [
    ((50, 38), 3, True),      # below the bottom edge, reaching over it
    ((50, 62), 3, True),      # above the top corner, reaching into it
    ((50, 45), 10, True),     # the centre inside, the circle beyond the edges
    ((50, 38), 2, False),     # touching the bottom edge from outside
    ((65, 55), 3, False),     # beside the right edge
])
def test_a_waypoint_circle_reaching_into_a_keepout_is_partly_achievable(center, radius, flagged):
    inst = _instance(waypoints=[{"id": "a", "center": list(center), "radius": radius}], keepouts=[TRIANGLE])
    got = check_instance(inst)
    assert [f.field for f in got] == (["waypoints[0].center"] if flagged else [])
    if flagged:
        assert got[0].message.endswith("reaches into keepouts[0]; only the part outside it can be achieved")


# ----------------------------------------------------------------------------- waypoints alone


def test_a_waypoint_every_vehicle_is_forbidden():
    inst = _instance(waypoints=[{"id": "a", "center": [50, 50], "radius": 1, "forbidden_vehicles": ["v1", "v2"]}])
    assert [str(f) for f in check_instance(inst)] == ["waypoints[0].forbidden_vehicles: every vehicle is forbidden (v1, v2)"]


def test_a_window_no_allowed_vehicle_reaches_flying_straight():
    """From (10, 10) at speed 10 the circle of radius 1 around (60, 70) is 77.1 away: 7.71 h;
    v2, 3.51 h away, is forbidden. An end at 8 is reachable, and so is an end at 5 for v2."""
    wp = {"id": "a", "center": [60, 70], "radius": 1, "window": [0, 5], "forbidden_vehicles": ["v2"]}
    inst = _instance(waypoints=[wp], units={"time": "h"})
    assert [str(f) for f in check_instance(inst)] == [
        "waypoints[0].window: window closes at 5 h; the earliest allowed vehicle arrives at 7.71 h, "
        "flying straight from its start at its speed"
    ]
    assert _fields(_instance(waypoints=[{**wp, "window": [0, 7.7]}])) == ["waypoints[0].window"]
    assert check_instance(_instance(waypoints=[{**wp, "window": [0, 7.72]}])) == []
    assert check_instance(_instance(waypoints=[{**wp, "forbidden_vehicles": []}])) == []


# ----------------------------------------------------------------------------- relative constraints

FOUR = [{"id": w, "center": [20 * (i + 1), 50], "radius": 1} for i, w in enumerate("abcd")]


def test_relative_constraints_that_contradict_each_other_are_one_finding():
    inst = _instance(waypoints=FOUR, relative=[{"from": "a", "to": "b", "min": 2}, {"from": "c", "to": "d", "min": 0},
                                               {"from": "b", "to": "a", "min": 1}])
    assert [str(f) for f in check_instance(inst)] == [
        "relative[0] and relative[2]: contradict each other, so a and b cannot both be achieved"
    ]


def test_a_cycle_of_three_constraints_that_forces_a_contradiction():
    rel = [{"from": "a", "to": "b", "min": 1}, {"from": "b", "to": "c", "min": 1}, {"from": "c", "to": "a", "min": 0}]
    assert [str(f) for f in check_instance(_instance(waypoints=FOUR, relative=rel))] == [
        "relative[0], relative[1] and relative[2]: contradict each other, so a, b and c cannot all be achieved"
    ]


def test_a_relative_constraint_against_the_windows():
    """b must come 5 after a, but a's window opens at 10 and b's closes at 13 (each can be
    reached in time on its own)."""
    wps = [{**FOUR[0], "window": [10, None]}, {**FOUR[1], "window": [0, 13]}]
    inst = _instance(waypoints=wps, relative=[{"from": "a", "to": "b", "min": 5}])
    assert [str(f) for f in check_instance(inst)] == [
        "relative[0]: contradicts the windows, so a and b cannot both be achieved"
    ]


def test_a_consistent_cycle_and_constraints_on_an_impossible_waypoint_are_no_finding():
    both_ways = [{"from": "a", "to": "b", "min": 0, "max": 5}, {"from": "b", "to": "a", "min": 0, "max": 5}]
    assert check_instance(_instance(waypoints=FOUR, relative=both_ways)) == []
    # Constraints bind achieved waypoints only: with b impossible, its contradiction is moot.
    wps = [FOUR[0], {**FOUR[1], "forbidden_vehicles": ["v1", "v2"]}]
    rel = [{"from": "a", "to": "b", "min": 2}, {"from": "b", "to": "a", "min": 1}]
    assert _fields(_instance(waypoints=wps, relative=rel)) == ["waypoints[1].forbidden_vehicles"]


# ----------------------------------------------------------------------------- shipped instances, CLI


def test_every_shipped_instance_file_is_found():
    assert len(SHIPPED) >= 90 and (ROOT / "instances" / "example.yaml") in SHIPPED


@pytest.mark.parametrize("path", SHIPPED, ids=[str(p.relative_to(ROOT / "instances")) for p in SHIPPED])
def test_wamp_check_is_silent_on_a_shipped_instance(path):
    result = CliRunner().invoke(app, ["check", str(path)])
    assert result.exit_code == 0, result.output
    assert result.stdout == ""
    assert result.stderr.startswith(f"ok: {path}: ")


BAD = """\
size: [100, 100]
vehicles:
  - {id: v1, start: [10, 10], heading: 1.5708, speed: 10, turn_radius: 1}
  - {id: v2, start: [50, 45], heading: 90, speed: 10, turn_radius: 1}
waypoints:
  - {id: a, center: [20, 80], radius: 1, heading: [1.4, 1.75]}
  - {id: b, center: [80, 80], radius: 1, forbidden_vehicles: [v1, v2]}
  - {id: c, center: [80, 20], radius: 1}
relative:
  - {from: a, to: c, min: 2}
  - {from: c, to: a, min: 1}
cost: {base: 1}
keepouts:
  - [[40, 40], [60, 40], [50, 60]]
"""


def _wamp(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "wamp_cli", *args], input=stdin, capture_output=True, text=True,
                          cwd=ROOT, timeout=120)  # fmt: skip


def test_cli_exit_codes_and_lines(tmp_path):
    bad, invalid = tmp_path / "bad.yaml", tmp_path / "invalid.yaml"
    bad.write_text(BAD)
    invalid.write_text(BAD.replace("[80, 20], radius: 1}", "[80, 20], radius: 1, window: [5, 2]}"))
    ok = _wamp("check", "instances/example.yaml")
    assert (ok.returncode, ok.stdout) == (0, "")
    assert ok.stderr == "ok: instances/example.yaml: 2 vehicles, 6 waypoints, nothing found\n"
    found = _wamp("check", "-", stdin=BAD)
    assert found.returncode == 1, found.stderr
    assert found.stdout.splitlines() == [
        "vehicles[0].heading: 1.5708 looks like radians; headings are degrees (did you mean 90?)",
        "vehicles[1].start: [50, 45] lies inside keepouts[0], where no vehicle may fly, so v2 cannot fly at all",
        "waypoints[0].heading: [1.4, 1.75] looks like radians; headings are degrees (did you mean [80.2, 100.3]?)",
        "waypoints[1].forbidden_vehicles: every vehicle is forbidden (v1, v2)",
        "relative[0] and relative[1]: contradict each other, so a and c cannot both be achieved",
    ]
    assert found.stderr == "standard input: 5 findings\n"
    for path in (invalid, tmp_path / "missing.yaml"):
        check, validate = _wamp("check", str(path)), _wamp("solve", str(path))
        assert check.returncode == 2 and check.stdout == ""
        assert len(check.stderr.splitlines()) == 1 and check.stderr.startswith("error: ")
        assert check.stderr == validate.stderr  # the same line as `wamp solve` gives
    assert "waypoints[2].window: start 5 is after end 2" in _wamp("check", str(invalid)).stderr


def test_wamp_check_imports_neither_numba_nor_the_planner(tmp_path):
    """In a fresh interpreter, through the command line's entry point, on an instance with every
    kind of finding (the contradiction goes through the diagnosis's STN)."""
    bad = tmp_path / "bad.yaml"
    bad.write_text(BAD)
    code = (
        "import sys\n"
        "from wamp_cli import cli\n"
        f"sys.argv = ['wamp', 'check', {str(bad)!r}]\n"
        "try:\n"
        "    cli.main()\n"
        "except SystemExit as exc:\n"
        "    code = exc.code\n"
        "import json\n"
        "loaded = [m for m in ('numba', 'highspy', 'scipy', 'wamp_cli.planner', 'wamp_cli.precompute') if m in sys.modules]\n"
        "print(json.dumps([code, loaded]), file=sys.stderr)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    code_and_loaded = json.loads(out.stderr.splitlines()[-1])
    assert code_and_loaded == [1, []], out.stderr


def test_wamp_solve_warns_with_the_findings_and_plans_anyway(tmp_path):
    inst = tmp_path / "forbidden.yaml"
    inst.write_text("""\
size: [100, 100]
vehicles: [{id: v1, start: [10, 10], heading: 0, speed: 10, turn_radius: 1}]
waypoints:
  - {id: a, center: [50, 50], radius: 1}
  - {id: b, center: [80, 20], radius: 1, forbidden_vehicles: [v1]}
cost: {base: 1}
""")
    out = tmp_path / "plan.json"
    proc = _wamp("solve", str(inst), "-o", str(out), "--max-iterations", "5")
    assert proc.returncode == 1, proc.stderr
    warnings = [ln for ln in proc.stderr.splitlines() if ln.startswith("warning: waypoints")]
    assert warnings == ["warning: waypoints[1].forbidden_vehicles: every vehicle is forbidden (v1)"]
    plan = json.loads(out.read_text())
    assert [u["waypoint"] for u in plan["unassigned"]] == ["b"]
    assert [v["waypoint"] for v in plan["vehicles"][0]["visits"]] == ["a"]
