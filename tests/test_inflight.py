"""Re-planning in flight (`solve_in_flight`, `wamp solve --from OLD --at T [--lost ID]`)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from wamp_cli.errors import InputError, UsageError
from wamp_cli.files import instance_to_data, plan_to_json
from wamp_cli.generate import planted
from wamp_cli.inflight import solve_in_flight
from wamp_cli.model import Waypoint
from wamp_cli.planner import SolveParams, solve
from wamp_cli.validate import validate_plan

PARAMS = SolveParams(seed=0, time_limit=60)


@pytest.fixture(scope="module")
def cold():
    inst, _ = planted(3, 14, 22)
    return inst, solve(inst, PARAMS)


def half_time(plan) -> float:
    return 0.5 * plan.makespan


def test_the_past_is_kept_exactly_and_the_plan_is_valid(cold):
    inst, old = cold
    at = half_time(old)
    plan = solve_in_flight(inst, old, at, params=PARAMS)
    assert validate_plan(plan) == [] and plan.status == "complete"
    for before, after in zip(old.vehicles, plan.vehicles, strict=True):
        made = [x for x in before.visits if x.time < at]
        assert [(x.waypoint, x.time) for x in after.visits[: len(made)]] == [(x.waypoint, x.time) for x in made]
        assert all(x.time >= at for x in after.visits[len(made):])
        # Every old segment that ends before the cut is flown unchanged.
        speed = next(v.speed for v in inst.vehicles if v.id == before.id)
        done = 0.0
        for k, seg in enumerate(before.path):
            if done + seg.length >= speed * at or not after.visits[len(made):]:
                break
            a, b = after.path[k].model_dump(), seg.model_dump()
            assert a.pop("start") == pytest.approx(b.pop("start"), rel=1e-12, abs=1e-9)  # degrees -> radians -> degrees
            assert a == pytest.approx(b)
            done += seg.length
    assert plan.stats["in_flight"]["at"] == at


def test_a_lost_vehicle_flies_nothing_after_the_time(cold):
    inst, old = cold
    at = half_time(old)
    busiest = max(old.vehicles, key=lambda vp: len(vp.visits))
    plan = solve_in_flight(inst, old, at, [busiest.id], params=PARAMS)
    assert validate_plan(plan) == []
    lost = next(vp for vp in plan.vehicles if vp.id == busiest.id)
    assert all(x.time < at for x in lost.visits)
    # What it would have flown later went to the others (all of it, on this instance).
    later = {x.waypoint for x in busiest.visits if x.time >= at}
    others = {x.waypoint for vp in plan.vehicles if vp.id != busiest.id for x in vp.visits}
    assert later <= others | {u.waypoint for u in plan.unassigned}
    assert plan.status == "complete"


def test_a_vehicle_whose_route_ended_circles_and_takes_a_new_waypoint(cold):
    inst, old = cold
    at = old.makespan + 0.1
    w0 = inst.waypoints[0]
    extra = Waypoint(id="late", center=(w0.center[0] + 2, w0.center[1] + 2), radius=w0.radius)
    edited = inst.model_copy(update={"waypoints": (*inst.waypoints, extra)})
    plan = solve_in_flight(edited, old, at, params=PARAMS)
    assert validate_plan(plan) == [] and plan.status == "complete"
    visit = next(x for vp in plan.vehicles for x in vp.visits if x.waypoint == "late")
    assert visit.time >= at


def test_edits_that_rewrite_the_past_are_input_errors(cold):
    inst, old = cold
    at = half_time(old)
    made = next(x for vp in old.vehicles for x in vp.visits if x.time < at)
    gone = inst.model_copy(update={
        "waypoints": tuple(w for w in inst.waypoints if w.id != made.waypoint),
        "relative": tuple(r for r in inst.relative if made.waypoint not in (r.from_, r.to)),
    })
    with pytest.raises(InputError, match=rf"waypoints: '{made.waypoint}' was visited"):
        solve_in_flight(gone, old, at, params=PARAMS)
    slower = inst.model_copy(update={"vehicles": (inst.vehicles[0].model_copy(update={"speed": inst.vehicles[0].speed * 0.9}),
                                                  *inst.vehicles[1:])})
    with pytest.raises(InputError, match=r"vehicles\[0\]\.speed"):
        solve_in_flight(slower, old, at, params=PARAMS)
    j = inst.waypoint_index()[made.waypoint]
    shifted = list(inst.waypoints)
    shifted[j] = shifted[j].model_copy(update={"window": (made.time + 1.0, None)})
    with pytest.raises(InputError, match=rf"waypoints\[{j}\]\.window"):
        solve_in_flight(inst.model_copy(update={"waypoints": tuple(shifted)}), old, at, params=PARAMS)
    x, y, _h = made.pose
    over = inst.model_copy(update={"keepouts": (*inst.keepouts, ((x - 1, y - 1), (x + 1, y - 1), (x, y + 1)))})
    with pytest.raises(InputError, match=r"keepouts\[\d+\]: lies over"):
        solve_in_flight(over, old, at, params=PARAMS)
    with pytest.raises(UsageError, match="--lost"):
        solve_in_flight(inst, old, at, ["nobody"], params=PARAMS)


def test_the_command_line_needs_from_for_at_and_at_for_lost(tmp_path, cold):
    inst, old = cold
    (tmp_path / "old.json").write_text(plan_to_json(old))
    (tmp_path / "i.json").write_text(json.dumps(instance_to_data(inst)))
    for args, word in ((["--at", "1"], "--at"), (["--lost", "uav1"], "--lost")):
        proc = subprocess.run([sys.executable, "-m", "wamp_cli", "solve", str(tmp_path / "i.json"), *args],
                              capture_output=True, text=True, timeout=120)  # fmt: skip
        assert proc.returncode == 2 and proc.stderr.startswith(f"error: {word}"), proc.stderr
    out = tmp_path / "new.json"
    proc = subprocess.run([sys.executable, "-m", "wamp_cli", "solve", str(tmp_path / "i.json"), "--from",
                           str(tmp_path / "old.json"), "--at", str(half_time(old)), "-o", str(out)],
                          capture_output=True, text=True, timeout=120)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    proc = subprocess.run([sys.executable, "-m", "wamp_cli", "validate", str(out)], capture_output=True, text=True,
                          timeout=120)  # fmt: skip
    assert proc.returncode == 0, proc.stdout
