"""The default solve is repeatable: the same file, seed and options give the same plan on a quiet
and on a busy machine (the sequencer stops on work done, not on the clock)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from wamp_cli.generate import planted
from wamp_cli.planner import SolveParams, solve

ROOT = Path(__file__).resolve().parents[1]
APPLICATION = ROOT / "instances" / "application" / "application-s2.yaml"
BUSY = "while True: pass"


def _solve(out: Path) -> dict:
    # A ceiling far above the work: what is tested is that the work budget, not the clock, decides.
    proc = subprocess.run([sys.executable, "-m", "wamp_cli", "solve", str(APPLICATION), "-o", str(out), "--time-limit", "60"],
                          capture_output=True, text=True, timeout=120, cwd=ROOT)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    plan = json.loads(out.read_text())
    assert plan["stats"]["stages"]["sequencer"]["stopped"] == "work", proc.stderr
    plan.pop("stats")
    return plan


def test_the_default_solve_gives_the_same_plan_beside_three_busy_loops(tmp_path):
    quiet = _solve(tmp_path / "quiet.json")
    loops = [subprocess.Popen([sys.executable, "-c", BUSY]) for _ in range(3)]
    try:
        busy = _solve(tmp_path / "busy.json")
    finally:
        for p in loops:
            p.kill()
            p.wait()
    assert busy == quiet


def test_stopped_says_when_the_time_limit_cut_the_search():
    inst, _ = planted(3, 30, 1)
    plan = solve(inst, SolveParams(time_limit=0.6, effort=50.0))
    assert plan.stats["stages"]["sequencer"]["stopped"] == "time_limit"
    fine = solve(inst, SolveParams(seed=1))
    assert fine.stats["stages"]["sequencer"]["stopped"] == "work"
    clock = solve(inst, SolveParams(stop="clock"))
    assert clock.stats["stages"]["sequencer"]["stopped"] == "stall"
    assert clock.solver["stop"] == "clock" and "stop" not in fine.solver


def test_more_effort_searches_more():
    inst, _ = planted(2, 15, 3)
    little = solve(inst, SolveParams(effort=0.5)).stats["stages"]["sequencer"]["iterations"]
    more = solve(inst, SolveParams(effort=3.0)).stats["stages"]["sequencer"]["iterations"]
    assert more > little


@pytest.mark.parametrize("effort", [0.0, -1.0, float("inf"), float("nan"), 1e6, True])
def test_effort_checks_itself(effort):
    from wamp_cli.errors import ParamError

    with pytest.raises(ParamError, match="effort"):
        SolveParams(effort=effort)
