"""route_vehicle end to end: plans pass the validator; failures report honest minima."""

from __future__ import annotations

import itertools
import math

import pytest

from wamp_cli.generate.planted import planted
from wamp_cli.model import CostField, Gaussian, Instance, Relative, Vehicle, Waypoint
from wamp_cli.router import LegCache, RouterParams, VehicleRoute, route_vehicle
from wamp_cli.stages import RouteFailure

from ._router_support import estimates_for, plan_for, planted_schedule, violations


def hand_instance() -> Instance:
    """Keep-outs between the stops, heading ranges (one wrapping through 0, one a single
    heading), radius-0 waypoints, an exact relative constraint between two vehicles."""
    return Instance(
        size=(80.0, 60.0),
        vehicles=(
            Vehicle(id="a", start=(5.0, 5.0), heading=90.0, speed=100.0, turn_radius=1.0),
            Vehicle(id="b", start=(75.0, 55.0), heading=200.0, speed=120.0, turn_radius=1.3),
        ),
        waypoints=(
            Waypoint(id="w0", center=(30.0, 10.0), radius=1.5, heading=(350.0, 10.0)),
            Waypoint(id="w1", center=(55.0, 30.0), radius=0.0),
            Waypoint(id="w2", center=(20.0, 45.0), radius=2.0, heading=(90.0, 90.0)),
            Waypoint(id="w3", center=(60.0, 10.0), radius=0.0, heading=(180.0, 270.0)),
            Waypoint(id="w4", center=(40.0, 50.0), radius=1.0, heading=(300.0, 30.0)),
        ),
        relative=(Relative(**{"from": "w1", "to": "w3", "min": 0.25, "max": 0.25}),),
        cost=CostField(base=1.0, gaussians=(
            Gaussian(center=(40.0, 30.0), height=15.0, sigma=(8.0, 5.0), correlation=0.3),
        )),
        keepouts=(
            ((15.0, 15.0), (25.0, 15.0), (20.0, 30.0)),
            ((45.0, 20.0), (50.0, 40.0), (42.0, 38.0)),
        ),
    )


@pytest.fixture(scope="module")
def hand():
    inst = hand_instance()
    return inst, estimates_for(inst)


def test_hand_instance_validates(hand):
    inst, est = hand
    # a: w0, w1, w2; b: w4, w3. t(w3) - t(w1) = 0.25 exactly.
    ra, ta = [0, 1, 2], [0.45, 0.95, 1.6]
    rb, tb = [4, 3], [0.6, 0.95 + 0.25]
    va = route_vehicle(inst, est, 0, ra, ta)
    vb = route_vehicle(inst, est, 1, rb, tb)
    assert isinstance(va, VehicleRoute), va
    assert isinstance(vb, VehicleRoute), vb
    plan = plan_for(inst, {0: (ra, ta, va), 1: (rb, tb, vb)})
    assert violations(plan) == []
    assert plan.status == "complete"


def test_equal_times_at_overlapping_waypoints():
    inst = Instance(
        size=(50.0, 50.0),
        vehicles=(Vehicle(id="a", start=(5.0, 25.0), heading=0.0, speed=50.0, turn_radius=1.0),),
        waypoints=(
            Waypoint(id="p", center=(30.0, 25.0), radius=2.0),
            Waypoint(id="q", center=(31.0, 25.0), radius=2.0),
        ),
        cost=CostField(base=1.0),
    )
    est = estimates_for(inst)
    route, times = [0, 1], [0.6, 0.6]
    vr = route_vehicle(inst, est, 0, route, times)
    assert isinstance(vr, VehicleRoute), vr
    assert violations(plan_for(inst, {0: (route, times, vr)})) == []


def grant(times: list[float], k: int, min_duration: float) -> list[float]:
    """The schedule with leg k given min_duration and every later visit shifted with it."""
    prev = times[k - 1] if k else 0.0
    shift = prev + min_duration - times[k]
    return times[:k] + [t + shift for t in times[k:]]


def route_granting(inst, est, v, route, times, max_rounds=30):
    """Route, granting each failure's min_duration, until success, with a leg cache as the
    planner does. Checks that every granted leg then flies (the feedback loop converges)."""
    cache = LegCache()
    for _ in range(max_rounds):
        res = route_vehicle(inst, est, v, route, times, cache=cache)
        if isinstance(res, VehicleRoute):
            return res, times
        assert isinstance(res, RouteFailure)
        assert res.vehicle == v and res.waypoint == route[res.leg]
        assert math.isfinite(res.min_duration), res
        prev = times[res.leg - 1] if res.leg else 0.0
        assert res.min_duration > times[res.leg] - prev  # progress
        times = grant(times, res.leg, res.min_duration)
        again = route_vehicle(inst, est, v, route, times, cache=cache)
        assert isinstance(again, VehicleRoute) or again.leg > res.leg, (res, again)
    raise AssertionError("did not converge")


@pytest.fixture(scope="module")
def planted_worlds():
    out = []
    for seed in (0, 3, 21):
        inst, plan = planted(3, 20, seed, size=(120.0, 120.0), keepouts=3, exact_fraction=0.5)
        out.append((inst, plan, estimates_for(inst)))
    return out


def test_planted_schedules_validate(planted_worlds):
    complete = 0
    for inst, plan, est in planted_worlds:
        flights = {}
        for v in range(len(inst.vehicles)):
            route, times = planted_schedule(plan, inst, v)
            res = route_vehicle(inst, est, v, route, times)
            if isinstance(res, RouteFailure):
                # The planted schedule was too tight from our poses: grant and go on.
                res, times = route_granting(inst, est, v, route, times)
            flights[v] = (route, times, res)
        p = plan_for(inst, flights)
        bad = [x for x in violations(p) if "[window]" not in x and "[relative]" not in x]
        assert bad == []
        if not violations(p):
            complete += 1
    assert complete >= 1


def test_too_tight_schedule_fails_honestly(planted_worlds):
    inst, plan, est = planted_worlds[0]
    for v in range(len(inst.vehicles)):
        route, times = planted_schedule(plan, inst, v)
        tight = [0.85 * t for t in times]
        res = route_vehicle(inst, est, v, route, tight)
        assert isinstance(res, RouteFailure)
        assert res.node == (v if res.leg == 0 else len(inst.vehicles) + route[res.leg - 1])
        vr, times2 = route_granting(inst, est, v, route, tight)
        p = plan_for(inst, {v: (route, times2, vr)})
        assert [x for x in violations(p) if "[window]" not in x and "[relative]" not in x] == []


def test_unflyable_leg_reports_inf():
    inst = Instance(
        size=(50.0, 50.0),
        vehicles=(Vehicle(id="a", start=(5.0, 25.0), heading=0.0, speed=50.0, turn_radius=1.0),),
        waypoints=(Waypoint(id="p", center=(30.0, 25.0), radius=0.5),),
        cost=CostField(base=1.0),
        keepouts=(((25.0, 20.0), (35.0, 20.0), (30.0, 32.0)),),  # the waypoint is inside it
    )
    res = route_vehicle(inst, estimates_for(inst), 0, [0], [5.0])
    assert isinstance(res, RouteFailure)
    assert res.min_duration == math.inf and res.leg == 0 and res.node == 0


def test_cache_reuses_legs(hand):
    inst, est = hand
    cache = LegCache()
    route, times = [0, 1, 2], [0.45, 0.95, 1.6]
    a = route_vehicle(inst, est, 0, route, times, cache=cache)
    b = route_vehicle(inst, est, 0, route, times, cache=cache)
    assert isinstance(a, VehicleRoute) and isinstance(b, VehicleRoute)
    assert a.cache_hits == 0 and b.cache_hits == 3 and b.legs_routed == 3
    assert a.segs == b.segs
    # A changed last time re-routes only the last leg.
    c = route_vehicle(inst, est, 0, route, [0.45, 0.95, 1.7], cache=cache)
    assert isinstance(c, VehicleRoute) and c.cache_hits == 2


def test_empty_route(hand):
    inst, est = hand
    vr = route_vehicle(inst, est, 0, [], [])
    assert isinstance(vr, VehicleRoute) and vr.segs == () and vr.legs_routed == 0


@pytest.mark.parametrize("bad", [
    {"connect": ()}, {"connect": (0.0,)}, {"headings": 0}, {"targets": 0},
    {"time_weight": -1.0}, {"next_weight": math.nan}, {"margin": 0.5}, {"max_checks": 0},
    {"max_expansions": 0.0}, {"tighten": -1}, {"repairs": -1}, {"label_gap": -1.0},
])
def test_params_check_themselves(bad):
    with pytest.raises(ValueError):
        RouterParams(**bad)


def _half_circle_leg(r: float, speed: float, waypoint_radius: float) -> Instance:
    """A vehicle heading east and a waypoint 2r to its left, to be reached heading west."""
    return Instance(
        size=(40.0, 40.0),
        vehicles=(Vehicle(id="a", start=(20.0, 20.0), heading=0.0, speed=speed, turn_radius=r),),
        waypoints=(Waypoint(id="p", center=(20.0, 20.0 + 2 * r), radius=waypoint_radius,
                            heading=(180.0, 180.0)),),
        cost=CostField(base=1.0),
    )


def test_early_by_less_than_a_loop_asks_for_loop_time():
    # The waypoint is a point straight to the left at 2r, to be reached heading back: the fastest
    # leg is a half circle (no straight piece, so no S-bump fits). Given a little more time than
    # that, the router asks for enough time to fly a loop, and that much time then works.
    r, speed = 1.0, 10.0
    inst = _half_circle_leg(r, speed, waypoint_radius=0.0)
    est = estimates_for(inst)
    fastest = math.pi * r / speed
    exact = route_vehicle(inst, est, 0, [0], [fastest])
    assert isinstance(exact, VehicleRoute)
    res = route_vehicle(inst, est, 0, [0], [fastest + 0.5 / speed])
    if isinstance(res, VehicleRoute):  # some other flyable leg of exactly this length was found
        assert violations(plan_for(inst, {0: ([0], [fastest + 0.5 / speed], res)})) == []
        return
    assert "loop" in res.reason
    assert res.min_duration > fastest + 0.5 / speed
    assert res.min_duration <= (fastest + 2 * math.pi * r / speed) * (1 + 2e-4)  # + BOUND_PAD
    ok = route_vehicle(inst, est, 0, [0], [res.min_duration])
    assert isinstance(ok, VehicleRoute)
    assert violations(plan_for(inst, {0: ([0], [res.min_duration], ok)})) == []


def test_small_extra_time_flies_on_inside_the_circle():
    # The same half-circle leg, but to a waypoint circle of radius 1: a little more time than
    # the half circle is absorbed by flying on straight inside the circle (no loop, no S-bump
    # fits), so the leg is flown at exactly the scheduled time and ends inside the circle.
    r, speed = 1.0, 10.0
    inst = _half_circle_leg(r, speed, waypoint_radius=1.0)
    est = estimates_for(inst)
    for extra in (0.3, 0.8):  # miles beyond the half circle ending at the centre
        t = (math.pi * r + extra) / speed
        res = route_vehicle(inst, est, 0, [0], [t])
        assert isinstance(res, VehicleRoute), res
        assert sum(s.length for s in res.segs) == pytest.approx(speed * t, rel=1e-9)
        assert res.segs[-1].k == 0  # ends on a straight
        assert violations(plan_for(inst, {0: ([0], [t], res)})) == []


def test_lookahead_reports_later_failing_legs(planted_worlds):
    inst, plan, est = planted_worlds[0]
    V = len(inst.vehicles)
    seen_later = 0
    for v in range(V):
        route, times = planted_schedule(plan, inst, v)
        tight = [0.85 * t for t in times]
        first_only = route_vehicle(inst, est, v, route, tight, params=RouterParams(lookahead=0))
        res = route_vehicle(inst, est, v, route, tight, params=RouterParams(lookahead=4))
        assert isinstance(res, RouteFailure) and isinstance(first_only, RouteFailure)
        assert first_only.later == ()
        assert (res.leg, res.waypoint) == (first_only.leg, first_only.waypoint)
        assert len(res.later) <= 4
        legs = [f.leg for f in res.later]
        assert legs == sorted(legs) and all(k > res.leg for k in legs)
        for f in res.later:
            # Each later leg, flown (later) from where the look-ahead got to, needs more than the
            # scheduled duration, and names its from-node as the route does.
            assert f.min_duration > tight[f.leg] - tight[f.leg - 1]
            assert f.node == V + route[f.leg - 1] and f.waypoint == route[f.leg]
        seen_later += len(res.later)
    assert seen_later > 0


def test_look_ahead_legs_are_cached_for_the_next_timetable(planted_worlds):
    """Each failing leg, flown at its reported minimum, is cached under that duration: when the
    next timetable gives the failing legs exactly their minima and keeps the other durations,
    every leg comes from the cache instead of being routed again."""
    inst, plan, est = planted_worlds[0]
    for v in range(len(inst.vehicles)):
        route, times = planted_schedule(plan, inst, v)
        tight = [0.85 * t for t in times]
        cache = LegCache()
        res = route_vehicle(inst, est, v, route, tight, cache=cache)
        assert isinstance(res, RouteFailure)
        durations = [t - (tight[i - 1] if i else 0.0) for i, t in enumerate(tight)]
        for f in (res, *res.later):
            assert f.min_duration > durations[f.leg]
            durations[f.leg] = f.min_duration
        again = list(itertools.accumulate(durations))
        before = cache.hits
        redo = route_vehicle(inst, est, v, route, again, cache=cache)
        assert isinstance(redo, VehicleRoute), redo
        assert redo.cache_hits == len(route) == cache.hits - before


def test_solves_do_not_keep_each_others_grids_alive():
    # The router's per-grid memo holds only the latest pre-computation: one after another, the
    # solves of a long-lived process keep at most one Estimates (it once kept 256 of them).
    import gc

    from wamp_cli.planner import SolveParams, solve
    from wamp_cli.stages import Estimates

    def alive() -> int:
        gc.collect()
        return sum(isinstance(o, Estimates) for o in gc.get_objects())

    before = alive()  # other tests' fixtures may hold some
    for seed in range(4):
        inst, _ = planted(1, 4, 30 + seed)
        assert solve(inst, SolveParams(max_iterations=20, parallel=False)).status == "complete"
    assert alive() <= before + 1


def test_an_open_field_leg_is_the_shortest_dubins_curve():
    """Without Gaussians or keep-outs a leg flown in its shortest time is one Dubins word from
    the start pose to the waypoint, of exactly the scheduled length; across a Gaussian the
    same leg, given more time, still flies."""
    from wamp_cli.geometry.dubins import dubins_shortest

    start, goal = (5.0, 5.0), (30.0, 22.0)
    inst = Instance(
        size=(40.0, 40.0),
        vehicles=(Vehicle(id="a", start=start, heading=90.0, speed=2.0, turn_radius=1.5),),
        waypoints=(Waypoint(id="p", center=goal, radius=0.0, heading=(0.0, 0.0)),),
        cost=CostField(base=1.0),
    )
    t = float(dubins_shortest(*start, math.pi / 2, *goal, 0.0, 1.5).length) / 2.0
    res = route_vehicle(inst, estimates_for(inst), 0, [0], [t])
    assert isinstance(res, VehicleRoute), res
    assert len(res.segs) <= 3 and sum(s.length for s in res.segs) == pytest.approx(2.0 * t, rel=1e-9)
    assert violations(plan_for(inst, {0: ([0], [t], res)})) == []
    hilly = inst.model_copy(update={"cost": CostField(
        base=1.0, gaussians=(Gaussian(center=(18.0, 14.0), height=3.0, sigma=(4.0, 4.0)),))})
    res = route_vehicle(hilly, estimates_for(hilly), 0, [0], [1.2 * t])
    assert isinstance(res, VehicleRoute), res
    assert violations(plan_for(hilly, {0: ([0], [1.2 * t], res)})) == []
