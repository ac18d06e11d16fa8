"""End to end: planted (feasible by construction) instances solve completely and validly."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from wamp_cli.files import plan_to_json
from wamp_cli.generate import planted
from wamp_cli.planner import SolveParams, solve
from wamp_cli.validate import validate_plan

from .sequencer._cases import turn_mission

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


# With 300 iterations the min surrogate leaves w2 of this instance out: w2 fits only on uav1 in
# [2.00, 2.15] h, at least 0.65 h after w11, and the search has loaded uav1 with eleven other
# waypoints; freeing it takes a chain of count-neutral moves the budget does not reach (800
# iterations do not either). The default search (a stall of 60 iterations) finds it (the test below).
HARD = {((3, 20, 3), "min")}


def _case(vehicles, waypoints, seed, surrogate):
    marks = ()
    if ((vehicles, waypoints, seed), surrogate) in HARD:
        marks = pytest.mark.xfail(reason="needs more search than 300 iterations (see HARD)", strict=False)
    return pytest.param(vehicles, waypoints, seed, surrogate, marks=marks, id=f"{vehicles}v{waypoints}w-s{seed}-{surrogate}")


@pytest.mark.parametrize(("vehicles", "waypoints", "seed", "surrogate"),
                         [_case(*c, s) for c in CASES for s in ("min", "greedy", "lp")])
def test_planted_instance_solves_complete_and_valid(vehicles, waypoints, seed, surrogate):
    inst, _ = planted(vehicles, waypoints, seed)
    plan = solve(inst, SolveParams(surrogate=surrogate, seed=seed, max_iterations=300, time_limit=10))
    violations = validate_plan(plan)
    assert violations == [], [str(v) for v in violations[:5]]
    assert plan.status == "complete", [u.reason for u in plan.unassigned]
    assert plan.stats["stages"]["feedback"]["dropped"] == 0


@pytest.mark.parametrize(("case", "surrogate"), sorted(HARD))
def test_hard_planted_case_completes_with_the_default_stopping_rule(case, surrogate):
    inst, _ = planted(*case)
    # A ceiling well above the work, so that a busy machine cannot cut the search.
    plan = solve(inst, SolveParams(surrogate=surrogate, seed=case[2], time_limit=60))
    assert validate_plan(plan) == []
    assert plan.status == "complete", [u.reason for u in plan.unassigned]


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


def test_a_limit_too_short_to_sequence_says_time_ran_out():
    # 0.3 s for 41 waypoints: the sequencer's share is gone before it starts, so what it left
    # waiting is blamed on the clock, not on the schedule (the plan is still valid).
    inst, _ = planted(3, 41, 0)
    plan = solve(inst, SolveParams(time_limit=0.3))
    assert validate_plan(plan) == []
    assert plan.unassigned
    assert all("time ran out" in u.reason for u in plan.unassigned), plan.unassigned[0].reason


def test_a_late_route_keeps_the_visits_that_still_meet_their_windows():
    """The look-ahead flew the whole route with a late leg: the answer at the deadline keeps
    the visits inside their windows, drops the late one, and flies the same path."""
    from wamp_cli.model import Instance
    from wamp_cli.planner import late_route
    from wamp_cli.stages import RouteFailure

    inst = Instance.model_validate({
        "size": [100, 100],
        "vehicles": [{"id": "v", "start": [0, 0], "heading": 0, "speed": 1, "turn_radius": 1}],
        "waypoints": [{"id": "a", "center": [10, 0], "radius": 0, "window": [0, 20]},
                      {"id": "b", "center": [20, 0], "radius": 0, "window": [0, 21]},
                      {"id": "c", "center": [30, 0], "radius": 0}],
        "cost": {"base": 1.0},
    })
    failure = RouteFailure(vehicle=0, leg=1, node=1, waypoint=1, min_duration=12.0,
                           late_segs=(), late_times=(10.0, 22.0, 32.0))
    kept, flown = late_route(inst, (0, 1, 2), failure)
    assert kept == (0, 2)
    assert flown.visit_times == (10.0, 32.0)
    short = RouteFailure(vehicle=0, leg=1, node=1, waypoint=1, min_duration=12.0)  # stopped early
    assert late_route(inst, (0, 1, 2), short) is None


def test_pinned_waypoints_are_flown_by_their_vehicle_and_pins_stay_out_of_old_plans():
    """Pins move waypoints to the vehicle named; an instance without pins embeds none."""
    inst, _ = planted(3, 12, 0)
    free = solve(inst, SolveParams(max_iterations=100))
    assert '"vehicle":' not in plan_to_json(free)
    on = {v.waypoint: vp.id for vp in free.vehicles for v in vp.visits}
    ids = [v.id for v in inst.vehicles]
    pins = {w.id: ids[(ids.index(on[w.id]) + 1) % len(ids)] for w in inst.waypoints[:4]
            if w.id in on and ids[(ids.index(on[w.id]) + 1) % len(ids)] not in w.forbidden_vehicles}
    assert pins
    pinned = inst.model_copy(update={"waypoints": tuple(
        w.model_copy(update={"vehicle": pins[w.id]}) if w.id in pins else w for w in inst.waypoints)})
    plan = solve(pinned, SolveParams(max_iterations=100))
    assert validate_plan(plan) == []
    got = {v.waypoint: vp.id for vp in plan.vehicles for v in vp.visits}
    assert all(got.get(w, pins[w]) == pins[w] for w in pins)
    assert sum(w in got for w in pins) >= len(pins) - 1


def test_a_finished_solve_leaves_no_garbage_cycle_holding_its_planner():
    """A long-lived process must get a solve's grids and caches back when it returns, without
    waiting for the cyclic garbage collector (which runs rarely when few objects are made)."""
    import gc

    from wamp_cli.fly import Flyer
    from wamp_cli.planner import Planner

    inst, _ = planted(2, 8, 1)
    gc.collect()
    gc.disable()
    try:
        solve(inst, SolveParams(max_iterations=20))
        alive = [o for o in gc.get_objects() if isinstance(o, (Planner, Flyer))]
    finally:
        gc.enable()
    assert alive == []


def test_a_turn_dominated_mission_flies_the_runner_up_when_it_is_cheaper():
    # One vehicle, circles 2-4 turn radii apart (scripts/turns_bench.py's turns-wp6-s6004,
    # moved): the order the turn-aware polish ranks first flies 24.55, a runner-up 22.91.
    plan = solve(turn_mission(6, 6004), SolveParams(seed=0))
    assert not validate_plan(plan)
    assert plan.status == "complete"
    assert plan.stats["stages"]["feedback"]["alternatives"] >= 1
    assert plan.cost < 23.5


def test_visits_that_break_a_relative_constraint_are_given_up_one_per_constraint():
    """Routes cut short by the clock keep their other visits at the times flown, which can break
    a relative constraint; the plan gives up one waypoint of each broken one and stays valid.
    Here the example's planted plan against its instance with w6 -> w1 made exact at a time the
    plan misses by a little."""
    from wamp_cli.assemble import FlownVehicle
    from wamp_cli.files import load_instance, load_plan
    from wamp_cli.geometry import from_model
    from wamp_cli.planner import without_broken_relatives

    root = Path(__file__).resolve().parent.parent / "instances"
    plan = load_plan(root / "example.plan.json")
    times = {v.waypoint: v.time for vp in plan.vehicles for v in vp.visits}
    gap = times["w1"] - times["w6"] + 0.01
    inst = load_instance(root / "example.yaml")
    data = inst.model_dump(by_alias=True, exclude_none=True)
    data["relative"] = [data["relative"][0], {"from": "w6", "to": "w1", "min": gap, "max": gap}]
    edited = type(inst).model_validate(data)
    flown = [FlownVehicle(tuple(from_model(s) for s in vp.path), tuple((v.waypoint, v.time) for v in vp.visits))
             for vp in plan.vehicles]
    assert [v.rule for v in validate_plan(plan.model_copy(update={"instance": edited}))] == ["relative"]
    out, left, gone = without_broken_relatives(edited, flown, [])
    assert (left, gone) == ([], 1) and validate_plan(out) == []
    (u,) = out.unassigned
    assert u.waypoint == ("w1" if times["w1"] > times["w6"] else "w6")
    assert "relative constraint with" in u.reason and out.status == "partial"
    visited = {v.waypoint for vp in out.vehicles for v in vp.visits}
    assert visited == set(times) - {u.waypoint}


def test_the_plan_reports_what_its_turns_add_to_the_surrogate():
    inst, _ = planted(2, 8, 1)
    plan = solve(inst, SolveParams(max_iterations=50))
    seq = plan.stats["stages"]["sequencer"]
    assert seq["turn_cost"] > 0.0 and seq["surrogate_objective"] > 0.0
