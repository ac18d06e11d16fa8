"""Re-planning from an earlier plan (`solve(..., previous=OLD)`, `wamp solve --from`)."""

from __future__ import annotations

import pytest

from wamp_cli.generate import planted
from wamp_cli.model import Waypoint
from wamp_cli.planner import SolveParams, solve
from wamp_cli.replan import Previous, differences
from wamp_cli.validate import validate_plan

PARAMS = SolveParams(seed=0, time_limit=60)


@pytest.fixture(scope="module")
def cold():
    inst, _ = planted(3, 14, 21)
    return inst, solve(inst, PARAMS)


def routes_of(plan):
    return {vp.id: [x.waypoint for x in vp.visits] for vp in plan.vehicles}


def test_replanning_the_same_instance_keeps_every_vehicle_when_moves_must_pay_fully(cold):
    inst, old = cold
    plan = solve(inst, SolveParams(seed=0, time_limit=60, switch_gain=1.0), previous=old)
    assert validate_plan(plan) == [] and plan.status == "complete"
    replan = plan.stats["replan"]
    assert replan["changed_vehicle"] == 0 and replan["added"] == 0 and replan["removed"] == 0
    assert all(set(r) == set(routes_of(old)[v]) for v, r in routes_of(plan).items())


def test_an_added_waypoint_is_planned_and_counted(cold):
    inst, old = cold
    w0 = inst.waypoints[0]
    extra = Waypoint(id="added", center=(w0.center[0] + 3, w0.center[1]), radius=w0.radius)
    edited = inst.model_copy(update={"waypoints": (*inst.waypoints, extra)})
    plan = solve(edited, PARAMS, previous=old)
    assert validate_plan(plan) == []
    assert plan.status == "complete"
    assert plan.stats["replan"]["added"] == 1 and plan.stats["replan"]["kept_from_previous"] == len(inst.waypoints)


def test_a_removed_waypoint_is_counted_and_the_rest_kept(cold):
    inst, old = cold
    gone = old.vehicles[0].visits[0].waypoint
    edited = inst.model_copy(update={
        "waypoints": tuple(w for w in inst.waypoints if w.id != gone),
        "relative": tuple(r for r in inst.relative if gone not in (r.from_, r.to)),
    })
    plan = solve(edited, PARAMS, previous=old)
    assert validate_plan(plan) == [] and plan.status == "complete"
    assert plan.stats["replan"]["removed"] == 1
    assert gone not in {x.waypoint for vp in plan.vehicles for x in vp.visits}


def test_differences_count_vehicle_changes_and_order_changes(cold):
    inst, old = cold
    prev = Previous.of(old, inst)
    same = differences(prev, prev.routes)
    assert same["changed_vehicle"] == 0 and same["changed_order"] == 0
    longest = max(range(len(prev.routes)), key=lambda v: len(prev.routes[v]))
    reversed_routes = [tuple(reversed(r)) if v == longest else r for v, r in enumerate(prev.routes)]
    n = len(prev.routes[longest])
    assert differences(prev, reversed_routes)["changed_order"] == n - 1
    other = (longest + 1) % len(prev.routes)
    moved = [list(r) for r in prev.routes]
    moved[other].append(moved[longest].pop())
    assert differences(prev, moved)["changed_vehicle"] == 1


def test_a_change_must_buy_its_stated_gain():
    from wamp_cli.replan import buys_enough, reordered
    from wamp_cli.stages import Assignment

    # Keeping more waypoints always wins; otherwise 1 % per waypoint changed, at least one.
    assert buys_enough(5, 100.0, 6, 150.0, 3, 0.01)
    assert not buys_enough(6, 100.0, 5, 50.0, 0, 0.01)
    assert buys_enough(5, 100.0, 5, 97.9, 2, 0.01) and not buys_enough(5, 100.0, 5, 98.1, 2, 0.01)
    assert not buys_enough(5, 100.0, 5, 99.5, 0, 0.01)
    assert buys_enough(5, 100.0, 5, 99.999, 3, 0.0)
    base = Assignment(((0, 1, 2, 3), (4,)))
    assert reordered(base, Assignment(((0, 1, 2, 3), (4,)))) == 0
    assert reordered(base, Assignment(((1, 0, 2, 3), (4,)))) == 1
    assert reordered(base, Assignment(((3, 2, 1, 0), (4,)))) == 3


def test_a_re_plan_flies_the_rest_of_a_route_as_before(cold):
    """Removing a visit changes only the legs next to it: the legs before it, and those after
    the next visit, keep their durations (`Bounds.kept`), and the next visit is reached at its
    old pose, so that the rest of the route is the old one (the leg cache's `arrival`)."""
    inst, old = cold
    vp = max(old.vehicles, key=lambda v: len(v.visits))
    k = len(vp.visits) // 2
    gone = vp.visits[k].waypoint
    edited = inst.model_copy(update={
        "waypoints": tuple(w for w in inst.waypoints if w.id != gone),
        "relative": tuple(r for r in inst.relative if gone not in (r.from_, r.to)),
    })
    plan = solve(edited, SolveParams(seed=0, time_limit=60, switch_gain=1.0), previous=old)
    assert validate_plan(plan) == [] and plan.status == "complete"
    new = next(v for v in plan.vehicles if v.id == vp.id)
    was = [x for x in vp.visits if x.waypoint != gone]
    assert [x.waypoint for x in new.visits] == [x.waypoint for x in was]
    assert [x.time for x in new.visits[:k]] == pytest.approx([x.time for x in was[:k]], abs=1e-9)
    durations = lambda visits: [b.time - a.time for a, b in zip(visits[k:-1], visits[k + 1:], strict=True)]  # noqa: E731
    assert durations(new.visits) == pytest.approx(durations(was), abs=1e-9)
    for a, b in zip(new.visits[k:], was[k:], strict=True):
        assert a.pose[:2] == pytest.approx(b.pose[:2], abs=1e-6)
        assert abs((a.pose[2] - b.pose[2] + 180.0) % 360.0 - 180.0) < 1e-6


def test_legs_from_or_to_a_moved_waypoint_are_not_reused(cold):
    """An old leg is held (cached, its duration kept) only when both its waypoints are as they
    were: one that starts at a moved waypoint started from a pose that means nothing now."""
    inst, old = cold
    vp = max(old.vehicles, key=lambda v: len(v.visits))
    moved = vp.visits[1].waypoint
    j = inst.waypoint_index()[moved]
    w = inst.waypoints[j]
    waypoints = list(inst.waypoints)
    waypoints[j] = w.model_copy(update={"center": (w.center[0] + 1.0, w.center[1])})
    edited = inst.model_copy(update={"waypoints": tuple(waypoints)})
    n_vehicles = len(inst.vehicles)
    before = Previous.of(old, inst).legs
    after = Previous.of(old, edited).legs
    assert any(leg.node == n_vehicles + j for leg in before) and any(leg.waypoint == j for leg in before)
    assert not any(leg.node == n_vehicles + j or leg.waypoint == j for leg in after)
    assert len(after) == len(before) - 2
