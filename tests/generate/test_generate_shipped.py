"""The shipped instance sets: they load, their plans validate, and the README commands rebuild them."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from wamp_cli.files import load_instance, load_plan
from wamp_cli.generate.commands import app

from ._generate_checks import assert_valid_plan

ROOT = Path(__file__).resolve().parents[2] / "instances"

COUNTS = {"application": 10, "mission": 24, "scaling": 45, "planted": 12, "maze": 3, "tsp": 15, "vrptw": 6}


def test_folders_hold_what_the_readme_says():
    for folder, n in COUNTS.items():
        assert len(list((ROOT / folder).glob("*.yaml"))) == n, folder
    assert len(list((ROOT / "planted").glob("*.plan.json"))) == 12
    assert len(list((ROOT / "mission").glob("*.plan.json"))) == 24
    assert len(list((ROOT / "tsplib").glob("*.tsp"))) == 15
    assert len(list((ROOT / "solomon").glob("*.txt"))) == 56
    for f in ROOT.rglob("*.yaml"):
        load_instance(f)


@pytest.mark.parametrize(
    "plan", sorted(ROOT.glob("*.plan.json")) + sorted((ROOT / "planted").glob("*.plan.json"))
    + sorted((ROOT / "mission").glob("*.plan.json")),
    ids=lambda p: p.name,
)
def test_shipped_plans_are_valid(plan):
    p = load_plan(plan)
    assert p.instance == load_instance(plan.with_name(plan.name.replace(".plan.json", ".yaml")))
    assert_valid_plan(p)


def test_mission_set_is_application_sized_with_every_window_closing():
    files = sorted((ROOT / "mission").glob("*.yaml"))
    slacks = set()
    for f in files:
        inst = load_instance(f)
        assert inst.name == f.stem and inst.size == (200.0, 200.0)
        assert len(inst.vehicles) == 3 and len(inst.waypoints) == 41
        assert all(1.0 <= v.turn_radius <= 1.5 for v in inst.vehicles)
        assert len(inst.cost.gaussians) == 10 and len(inst.keepouts) == 4 and inst.relative
        assert all(w.window[1] is not None for w in inst.waypoints)
        assert any(w.heading != (0.0, 360.0) for w in inst.waypoints)
        assert any(w.forbidden_vehicles for w in inst.waypoints)
        slacks.add(f.stem.split("-")[1])
    assert slacks == {"slack10", "slack25", "slack50"}
    assert {f.stem.split("-")[2] for f in files} == {"tight", "loose"}


def test_example_is_what_the_brief_asks():
    inst = load_instance(ROOT / "example.yaml")
    assert [v.id for v in inst.vehicles] == ["uav1", "uav2"]
    assert [w.id for w in inst.waypoints] == [f"w{i}" for i in range(1, 7)]
    assert inst.size == (200.0, 200.0) and len(inst.keepouts) == 1
    assert 2 <= len(inst.cost.gaussians) <= 3 and inst.relative
    assert any(w.heading != (0.0, 360.0) for w in inst.waypoints)
    assert any(w.forbidden_vehicles for w in inst.waypoints)


@pytest.mark.parametrize(
    "args,files",
    [
        ("planted --vehicles 2 --waypoints 6 --keepouts 1 --gaussians 3 --relative 2 --slack 0.5 "
         "--exact-fraction 0 --tight-fraction 0 --seed 34 --name example --compact",
         ["example.yaml", "example.plan.json"]),
        ("application --count 1 --seed 3", ["application/application-s3.yaml"]),
        ("scaling --count 1 --waypoint-counts 30 --vehicle-counts=", ["scaling/wp30-v4-s0.yaml"]),
        ("planted --vehicles 3 --waypoints 41 --seed 5",
         ["planted/planted-v3-wp41-s5.yaml", "planted/planted-v3-wp41-s5.plan.json"]),
        ("planted --vehicles 3 --waypoints 41 --keepouts 4 --gaussians 10 --relative 6 --no-open-windows "
         "--slack 0.25 --gaussian-height 1 5 --gaussian-sigma 0.15 0.3 --count 1 --seed 12 "
         "--prefix mission-slack25-loose",
         ["mission/mission-slack25-loose-s12.yaml", "mission/mission-slack25-loose-s12.plan.json"]),
        ("maze --count 1 --seed 1", ["maze/maze-w4-s1.yaml"]),
        (f"tsp {ROOT / 'tsplib' / 'eil51.tsp'}", ["tsp/eil51.yaml"]),
        (f"vrptw {ROOT / 'solomon' / 'C101.txt'} --vehicles 10", ["vrptw/C101-m10.yaml"]),
    ],
)
def test_readme_commands_rebuild_identical_files(tmp_path, args, files):
    result = CliRunner().invoke(app, [*args.split(), "-o", str(tmp_path)])
    assert result.exit_code == 0, result.output
    for f in files:
        assert (tmp_path / Path(f).name).read_bytes() == (ROOT / f).read_bytes(), f
