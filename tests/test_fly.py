"""Flying a given assignment: the public round of timetable and router."""

from __future__ import annotations

import pytest

from wamp_cli.assemble import assemble_plan
from wamp_cli.feedback import BoundRule
from wamp_cli.fly import Flyer, fly
from wamp_cli.generate import planted
from wamp_cli.planner import estimates_for
from wamp_cli.router import LegCache
from wamp_cli.stages import Assignment, Bounds, TimetableStatus
from wamp_cli.validate import validate_plan


def _planted_assignment(inst, plan) -> Assignment:
    """The order of the plan that proves a planted instance feasible."""
    index = inst.waypoint_index()
    return Assignment(tuple(tuple(index[v.waypoint] for v in vp.visits) for vp in plan.vehicles), ())


@pytest.mark.parametrize("seed", [0, 1])
def test_the_planted_order_flies_with_feedback_and_validates(seed):
    inst, proof = planted(3, 12, seed)
    est = estimates_for(inst)
    asg = _planted_assignment(inst, proof)
    cache, rule, bounds = LegCache(), BoundRule(), Bounds()
    for _ in range(30):
        flight = fly(inst, est, asg, bounds, cache)
        assert flight.timetable.status is TimetableStatus.OPTIMAL
        if flight.flown:
            break
        assert flight.failures and all(r is None for r, v in zip(flight.routes, range(3), strict=True)
                                       if any(f.vehicle == v for f in flight.failures))
        bounds = rule.learn(bounds, flight.failures)
    assert flight.flown
    plan = assemble_plan(inst, flight.vehicles(inst))
    assert validate_plan(plan) == [] and plan.status == "complete"
    # The order is the one given: fly never changes it.
    assert [[v.waypoint for v in vp.visits] for vp in plan.vehicles] == [
        [v.waypoint for v in vp.visits] for vp in proof.vehicles]
    # A second flight of the same assignment and bounds comes from the cache alone.
    again = Flyer(inst, est, cache=cache)
    assert again.fly(asg, bounds).flown and again.log.legs == again.log.cache_hits


def test_an_infeasible_timetable_routes_nothing():
    inst, proof = planted(2, 6, 3)
    est = estimates_for(inst)
    asg = _planted_assignment(inst, proof)
    v = next(v for v, r in enumerate(asg.routes) if r)
    huge = Bounds().with_bound(v, v, asg.routes[v][0], 1e7)  # longer than any window allows
    flight = fly(inst, est, asg, huge)
    assert flight.timetable.status is TimetableStatus.INFEASIBLE
    assert flight.routes == () and flight.failures == () and not flight.flown
    with pytest.raises(ValueError):
        flight.vehicles(inst)


def test_a_stop_leaves_vehicles_unrouted():
    inst, proof = planted(2, 6, 3)
    est = estimates_for(inst)
    flight = fly(inst, est, _planted_assignment(inst, proof), should_stop=lambda: True)
    assert flight.timetable.status is TimetableStatus.OPTIMAL
    assert all(r is None for r, route in zip(flight.routes, flight.assignment.routes, strict=True) if route)
    assert not flight.flown and flight.failures == ()


def test_a_route_stopped_part_way_counts_the_legs_it_flew():
    """A stop between two legs fails the route there (router.STOPPED), and the legs flown
    before it still count in the log, as on a route that succeeds."""
    from wamp_cli.router import STOPPED

    inst, proof = planted(1, 6, 3)
    est = estimates_for(inst)
    asg = _planted_assignment(inst, proof)
    rule, bounds = BoundRule(), Bounds()
    for _ in range(30):  # bounds under which the whole route flies
        flight = fly(inst, est, asg, bounds)
        if flight.flown:
            break
        bounds = rule.learn(bounds, flight.failures)
    assert flight.flown
    asks = []

    def stop_at_the_fourth_ask() -> bool:  # one ask before the vehicle, then one per leg
        asks.append(1)
        return len(asks) > 3

    flyer = Flyer(inst, est, should_stop=stop_at_the_fourth_ask)
    flight = flyer.fly(asg, bounds)
    assert [f.reason for f in flight.failures] == [STOPPED]
    assert flight.failures[0].leg == 2 and flight.failures[0].legs_routed == 2
    assert flyer.log.legs == 2 and flyer.log.failures == 1
