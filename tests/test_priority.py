"""Priorities: the plan order of docs/formats.md (unassigned counts per priority, highest first)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import yaml

from wamp_cli import load_instance, solve, validate_plan
from wamp_cli.errors import WampError
from wamp_cli.files import instance_from_data
from wamp_cli.priority import Priorities


def instance_from_text(text: str):
    return instance_from_data(yaml.safe_load(text))


def run_cli(*args: str) -> tuple[int, str, str]:
    """`wamp ARGS` in a fresh process (a solve's time limit counts from its process's start)."""
    proc = subprocess.run([sys.executable, "-m", "wamp_cli", *args], capture_output=True, text=True, timeout=120)
    return proc.returncode, proc.stdout, proc.stderr

# One vehicle; `high`'s window and those of `low1`, `low2` exclude each other: it can fly either
# `high` alone or both lows. Fewest unassigned keeps the lows; a priority on `high` keeps it.
CONFLICT = """
size: [100, 100]
vehicles:
  - {id: uav1, start: [10, 10], heading: 0, speed: 1, turn_radius: 1}
waypoints:
  - {id: high, center: [60, 10], radius: 1, window: [48, 52]PRIORITY}
  - {id: low1, center: [10, 60], radius: 1, window: [48, 54]}
  - {id: low2, center: [10, 64], radius: 1, window: [52, 60]}
cost: {base: 1}
"""


def conflict(priority: int | None):
    return instance_from_text(CONFLICT.replace("PRIORITY", "" if priority is None else f", priority: {priority}"))


def unassigned(plan) -> set[str]:
    return {u.waypoint for u in plan.unassigned}


def test_scores_rank_counts_lexicographically():
    inst = instance_from_text(CONFLICT.replace("PRIORITY", ", priority: 3"))
    pr = Priorities.of(inst)
    assert not pr.uniform and pr.levels == (1, 0, 0)
    # One waypoint of the higher priority outweighs every waypoint below it.
    assert pr.score([0]) > pr.score([1, 2])
    assert pr.counts([1, 2]) == {3: 0, 0: 2}
    assert pr.first_to_drop([0, 1, 2]) == 2  # the last of the lowest priority
    plain = Priorities.of(conflict(None))
    assert plain.uniform and plain.score([1, 2]) == 2 > plain.score([0])


@pytest.mark.parametrize(("priority", "dropped"), [(None, {"high"}), (0, {"high"}), (1, {"low1", "low2"})])
def test_the_solver_keeps_the_higher_priority_first(priority, dropped):
    plan = solve(conflict(priority), seed=0, time_limit=30)
    assert validate_plan(plan) == []
    assert unassigned(plan) == dropped
    # The written objective has no priority term: it is the cost of what was flown.
    assert plan.objective == pytest.approx(plan.cost)


def test_priority_is_a_whole_number_and_written_only_when_set(tmp_path):
    for bad in ("true", "1.5", "-1", '"2"'):
        with pytest.raises(WampError, match=r"waypoints\[0\]\.priority"):
            instance_from_text(CONFLICT.replace("PRIORITY", f", priority: {bad}"))
    dumped = conflict(None).model_dump(mode="json", by_alias=True)
    assert all("priority" not in w for w in dumped["waypoints"])
    dumped = conflict(2).model_dump(mode="json", by_alias=True)
    assert dumped["waypoints"][0]["priority"] == 2 and "priority" not in dumped["waypoints"][1]


def test_validate_prints_the_unassigned_count_per_priority(tmp_path):
    (tmp_path / "i.yaml").write_text(CONFLICT.replace("PRIORITY", ", priority: 2"))
    plan_file = tmp_path / "p.json"
    code, _out, err = run_cli("solve", str(tmp_path / "i.yaml"), "-o", str(plan_file))
    assert code == 1 and "unassigned by priority: 2: 0, 0: 2" in err
    code, out, _err = run_cli("validate", str(plan_file))
    assert code == 1 and "unassigned by priority: 2: 0, 0: 2" in out
    code, out, _err = run_cli("validate", str(plan_file), "--format", "json")
    assert json.loads(out)["unassigned_by_priority"] == {"2": 0, "0": 2}


def test_shipped_instances_have_no_priorities():
    # Old files stay as they were: their plans' embedded instances carry no priority.
    inst = load_instance("instances/example.yaml")
    assert all(w.priority == 0 for w in inst.waypoints)
