"""End to end: planted (feasible by construction) instances solve completely and validly."""

from __future__ import annotations

import json

import pytest

from wamp_cli.files import plan_to_json
from wamp_cli.generate import planted
from wamp_cli.planner import SolveParams, solve
from wamp_cli.validate import validate_plan

# (vehicles, waypoints, seed): 1x5 up to 3x41 and 8x30, 30 instances.
CASES = (
    [(1, 5, s) for s in range(4)]
    + [(1, 10, s) for s in range(3)]
    + [(2, 8, s) for s in range(4)]
    + [(2, 15, s) for s in range(3)]
    + [(3, 20, s) for s in range(4)]
    + [(3, 41, s) for s in range(4)]
    + [(4, 16, s) for s in range(3)]
    + [(8, 30, s) for s in range(5)]
)


@pytest.mark.parametrize("surrogate", ["min", "greedy", "lp"])
@pytest.mark.parametrize(("vehicles", "waypoints", "seed"), CASES, ids=[f"{v}v{w}w-s{s}" for v, w, s in CASES])
def test_planted_instance_solves_complete_and_valid(vehicles, waypoints, seed, surrogate):
    inst, _ = planted(vehicles, waypoints, seed)
    plan = solve(inst, SolveParams(surrogate=surrogate, seed=seed, max_iterations=150, time_limit=10))
    violations = validate_plan(plan)
    assert violations == [], [str(v) for v in violations[:5]]
    assert plan.status == "complete", [u.reason for u in plan.unassigned]
    assert plan.stats["stages"]["feedback"]["dropped"] == 0


def test_same_seed_and_budget_give_the_same_plan():
    inst, _ = planted(3, 20, 11)
    params = SolveParams(surrogate="greedy", seed=5, max_iterations=120)
    a = json.loads(plan_to_json(solve(inst, params)))
    b = json.loads(plan_to_json(solve(inst, params)))
    a.pop("stats")
    b.pop("stats")
    assert a == b


def test_stats_report_every_stage():
    inst, _ = planted(2, 8, 1)
    plan = solve(inst, SolveParams(max_iterations=50))
    stages = plan.stats["stages"]
    for stage in ("precompute", "sequencer", "timetable", "router"):
        assert stages[stage]["seconds"] >= 0
    assert stages["sequencer"]["iterations"] > 0
    assert stages["timetable"]["lp_solves"] >= 1
    assert stages["router"]["legs"] >= 8 - stages["router"]["cache_hits"]
    assert plan.solver["surrogate"] == "greedy" and plan.solver["seed"] == 0
