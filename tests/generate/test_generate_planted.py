"""Planted instances: deterministic, as specified, and the planted plan is valid."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.errors import UsageError
from wamp_cli.files import instance_to_data
from wamp_cli.generate import planted
from wamp_cli.geometry.angles import range_width_deg
from wamp_cli.geometry.keepout import point_in_triangle

from ._generate_checks import plan_roundtrip, roundtrip


def test_same_seed_same_data_different_seed_differs():
    a, pa = planted(3, 12, 7)
    b, pb = planted(3, 12, 7)
    c, _ = planted(3, 12, 8)
    assert instance_to_data(a) == instance_to_data(b)
    assert pa.model_dump() == pb.model_dump()
    assert instance_to_data(a) != instance_to_data(c)


def test_counts_and_ranges():
    inst, plan = planted(4, 30, 1, keepouts=3, gaussians=5, relative=6)
    assert inst.size == (200.0, 200.0)
    assert [v.id for v in inst.vehicles] == ["uav1", "uav2", "uav3", "uav4"]
    assert [w.id for w in inst.waypoints] == [f"w{i}" for i in range(1, 31)]
    assert len(inst.keepouts) == 3
    assert len(inst.cost.gaussians) == 5
    assert len(inst.relative) == 6
    for v in inst.vehicles:
        assert 100 <= v.speed <= 150 and 1 <= v.turn_radius <= 1.5
    for w in inst.waypoints:
        assert 0.5 <= w.radius <= 3.0
    roundtrip(inst)
    plan_roundtrip(plan)
    assert plan.status == "complete" and plan.unassigned == ()
    assert sum(len(vp.visits) for vp in plan.vehicles) == 30


@pytest.mark.parametrize(
    "vehicles,waypoints,seeds,kwargs",
    [
        (1, 5, range(8), {}),
        (3, 41, range(6), {"keepouts": 4}),
        (8, 30, range(4), {"exact_fraction": 1.0, "relative": 10}),
        (2, 6, range(8), {"keepouts": 1, "gaussians": 3, "relative": 1}),
        (16, 20, range(2), {}),
        (3, 12, range(3), {"size": (60.0, 40.0), "slack": 0.0, "tight_fraction": 1.0}),
        (2, 0, range(2), {}),
        (3, 10, range(2), {"makespan_weight": 5.0}),
    ],
)
def test_planted_plans_are_valid(check_plan, vehicles, waypoints, seeds, kwargs):
    for seed in seeds:
        inst, plan = planted(vehicles, waypoints, seed, **kwargs)
        assert plan.instance == inst
        check_plan(plan)


def test_features_appear_across_seeds():
    wraps = exact = one_sided = forb = any_heading = open_end = tight = 0
    for seed in range(12):
        inst, plan = planted(3, 20, seed, relative=5)
        owner = {v.waypoint: vp.id for vp in plan.vehicles for v in vp.visits}
        for w in inst.waypoints:
            lo, hi = w.heading
            if range_width_deg(lo, hi) >= 360:
                any_heading += 1
            elif hi < lo:
                wraps += 1
            if w.forbidden_vehicles:
                forb += 1
                assert owner[w.id] not in w.forbidden_vehicles
            if w.window[1] is None and w.window[0] > 0:
                open_end += 1
            if w.window[1] is not None and w.window[1] - w.window[0] < 0.25 * plan.makespan * 0.25:
                tight += 1
        for r in inst.relative:
            if r.min is not None and r.min == r.max:
                exact += 1
            if (r.min is None) != (r.max is None):
                one_sided += 1
    assert min(wraps, exact, one_sided, forb, any_heading, open_end, tight) > 0


def test_switches_turn_features_off():
    inst, _ = planted(3, 15, 2, keepouts=0, gaussians=0, relative=0, heading_ranges=False,
                      forbidden=False)
    assert inst.keepouts == () and inst.cost.gaussians == () and inst.relative == ()
    assert all(w.heading == (0.0, 360.0) for w in inst.waypoints)
    assert all(w.forbidden_vehicles == () for w in inst.waypoints)


def test_no_open_windows_closes_every_window_and_changes_nothing_else(check_plan):
    for seed in range(3):
        default, _ = planted(3, 30, seed)
        closed, plan = planted(3, 30, seed, open_windows=False)
        assert any(w.window[1] is None for w in default.waypoints)
        assert all(w.window[1] is not None for w in closed.waypoints)
        assert [w.model_copy(update={"window": None}) for w in closed.waypoints] == [
            w.model_copy(update={"window": None}) for w in default.waypoints]
        assert (closed.vehicles, closed.relative, closed.cost) == (default.vehicles, default.relative, default.cost)
        check_plan(plan)


def test_gaussian_ranges_shape_the_cost_field():
    inst, _ = planted(3, 10, 4, gaussians=20, gaussian_height=(10.0, 40.0), gaussian_sigma=(0.02, 0.06))
    for g in inst.cost.gaussians:
        assert 10.0 <= g.height <= 40.0
        assert all(0.02 * 200 - 0.01 <= s <= 0.06 * 200 + 0.01 for s in g.sigma)


def _circle_points(w, n=32):
    a = np.linspace(0, 2 * math.pi, n, endpoint=False)
    return [(w.center[0] + w.radius * math.cos(t), w.center[1] + w.radius * math.sin(t)) for t in a]


def test_keepouts_avoid_starts_and_waypoint_circles():
    for seed in range(6):
        inst, _ = planted(3, 25, seed, keepouts=4)
        for tri in inst.keepouts:
            for v in inst.vehicles:
                assert not point_in_triangle(v.start[0], v.start[1], tri)
            for w in inst.waypoints:
                for x, y in [w.center, *_circle_points(w)]:
                    assert not point_in_triangle(x, y, tri)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"vehicles": 0},
        {"waypoints": -1},
        {"size": (10.0, 10.0)},
        {"size": (0.0, 100.0)},
        {"slack": -1.0},
        {"exact_fraction": 1.5},
        {"speed": (150.0, 100.0)},
        {"turn_radius": (0.0, 1.0)},
        {"gaussian_height": (5.0, 1.0)},
        {"gaussian_sigma": (0.0, 0.1)},
    ],
)
def test_bad_arguments_are_usage_errors(kwargs):
    args = {"vehicles": 2, "waypoints": 5, "seed": 0}
    args.update(kwargs)
    with pytest.raises(UsageError):
        planted(args.pop("vehicles"), args.pop("waypoints"), args.pop("seed"), **args)
