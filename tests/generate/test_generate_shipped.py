"""The shipped instance sets: they load, their plans validate, and the README commands rebuild them."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from wamp_cli.files import load_instance, load_plan
from wamp_cli.generate.commands import app

from ._generate_checks import assert_valid_plan

ROOT = Path(__file__).resolve().parents[2] / "instances"

COUNTS = {"application": 10, "scaling": 45, "planted": 12, "maze": 3, "tsp": 15, "vrptw": 6}


def test_folders_hold_what_the_readme_says():
    for folder, n in COUNTS.items():
        assert len(list((ROOT / folder).glob("*.yaml"))) == n, folder
    assert len(list((ROOT / "planted").glob("*.plan.json"))) == 12
    assert len(list((ROOT / "tsplib").glob("*.tsp"))) == 15
    assert len(list((ROOT / "solomon").glob("*.txt"))) == 56
    for f in ROOT.rglob("*.yaml"):
        load_instance(f)


@pytest.mark.parametrize(
    "plan", sorted(ROOT.glob("*.plan.json")) + sorted((ROOT / "planted").glob("*.plan.json")),
    ids=lambda p: p.name,
)
def test_shipped_plans_are_valid(plan):
    p = load_plan(plan)
    assert p.instance == load_instance(plan.with_name(plan.name.replace(".plan.json", ".yaml")))
    assert_valid_plan(p)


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
