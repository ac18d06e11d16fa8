"""The `generate` typer app, driven through CliRunner."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from wamp_cli.errors import UsageError
from wamp_cli.files import load_instance, load_plan
from wamp_cli.generate import planted
from wamp_cli.generate.commands import app

ROOT = Path(__file__).resolve().parents[2] / "instances"
runner = CliRunner()


def _run(*args: str):
    result = runner.invoke(app, list(args))
    if result.exception and not isinstance(result.exception, SystemExit):
        raise result.exception
    assert result.exit_code == 0, result.output
    return result.output.splitlines()


def test_planted_writes_instance_and_plan(tmp_path, check_plan):
    lines = _run("planted", "-o", str(tmp_path), "--vehicles", "2", "--waypoints", "5",
                 "--count", "2", "--seed", "3")
    names = ["planted-v2-wp5-s3", "planted-v2-wp5-s4"]
    assert lines == [f"wrote {tmp_path / n}{ext}" for n in names for ext in (".yaml", ".plan.json")]
    for n in names:
        inst = load_instance(tmp_path / f"{n}.yaml")
        plan = load_plan(tmp_path / f"{n}.plan.json")
        assert plan.instance == inst
        assert inst == planted(2, 5, int(n[-1]))[0]
        check_plan(plan)


def test_planted_compact_and_name(tmp_path):
    _run("planted", "-o", str(tmp_path), "--vehicles", "2", "--waypoints", "4", "--name", "ex",
         "--compact", "--keepouts", "1")
    text = (tmp_path / "ex.yaml").read_text()
    assert "forbidden_vehicles: []" not in text
    assert load_instance(tmp_path / "ex.yaml") == load_plan(tmp_path / "ex.plan.json").instance


def test_planted_prefix_names_files_and_instances(tmp_path):
    lines = _run("planted", "-o", str(tmp_path), "--waypoints", "4", "--count", "2", "--seed", "7",
                 "--prefix", "mission-x")
    assert [Path(line.split()[-1]).name for line in lines] == [
        "mission-x-s7.yaml", "mission-x-s7.plan.json", "mission-x-s8.yaml", "mission-x-s8.plan.json"]
    assert load_instance(tmp_path / "mission-x-s8.yaml").name == "mission-x-s8"


def test_other_commands(tmp_path):
    out = str(tmp_path)
    assert len(_run("application", "-o", out, "--count", "2", "--seed", "5")) == 2
    assert (tmp_path / "application-s6.yaml").exists()
    assert not list(tmp_path.glob("*.plan.json"))
    lines = _run("scaling", "-o", out, "--count", "1", "--waypoint-counts", "10",
                 "--vehicle-counts", "1,2")
    assert [Path(line.split()[-1]).name for line in lines] == [
        "wp10-v4-s0.yaml", "v1-wp20-s0.yaml", "v2-wp20-s0.yaml"]
    _run("tsp", str(ROOT / "tsplib" / "eil51.tsp"), str(ROOT / "tsplib" / "st70.tsp"), "-o", out)
    assert len(load_instance(tmp_path / "st70.yaml").waypoints) == 70
    _run("vrptw", str(ROOT / "solomon" / "R101.txt"), "--vehicles", "19", "-o", out)
    assert len(load_instance(tmp_path / "R101-m19.yaml").vehicles) == 19
    assert len(_run("maze", "-o", out, "--count", "3", "--walls", "3")) == 3
    for f in tmp_path.glob("*.yaml"):
        load_instance(f)


def test_same_seed_same_bytes(tmp_path):
    for d in ("a", "b"):
        _run("planted", "-o", str(tmp_path / d), "--seed", "9")
        _run("maze", "-o", str(tmp_path / d), "--seed", "9")
    for f in (tmp_path / "a").iterdir():
        assert f.read_bytes() == (tmp_path / "b" / f.name).read_bytes()


@pytest.mark.parametrize(
    "args",
    [
        ["planted", "-o", "{out}", "--count", "0"],
        ["planted", "-o", "{out}", "--vehicles", "0"],
        ["planted", "-o", "{out}", "--count", "2", "--name", "x"],
        ["planted", "-o", "{out}", "--name", "a/b"],
        ["planted", "-o", "{out}", "--name", "a", "--prefix", "b"],
        ["planted", "-o", "{out}", "--prefix", "a/b"],
        ["scaling", "-o", "{out}", "--waypoint-counts", "ten"],
        ["vrptw", str(ROOT / "solomon" / "C101.txt"), "-o", "{out}", "--vehicles", "0"],
        ["maze", "-o", "{out}", "--walls", "0"],
        ["application", "-o", "{file}"],
    ],
)
def test_bad_options_are_usage_errors(tmp_path, args):
    f = tmp_path / "file"
    f.write_text("x")
    args = [a.format(out=tmp_path / "o", file=f) for a in args]
    with pytest.raises(UsageError):
        _run(*args)
