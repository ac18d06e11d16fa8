"""Application-like instances: the paper's shape, feasible, deterministic."""

from __future__ import annotations

from wamp_cli.files import instance_to_data
from wamp_cli.generate import application, application_with_plan
from wamp_cli.geometry.keepout import point_in_triangle

from ._generate_checks import roundtrip


def test_shape_and_feasibility(check_plan):
    for seed in range(4):
        inst, plan = application_with_plan(seed)
        assert inst.size == (200.0, 200.0)
        assert len(inst.vehicles) == 3 and len(inst.waypoints) == 41
        assert 8 <= len(inst.cost.gaussians) <= 12
        assert 2 <= len(inst.keepouts) <= 4
        assert 1 <= len(inst.relative) <= 6
        assert all(r.min != r.max for r in inst.relative)  # no exact ones
        assert inst.units is not None and inst.units.time == "h"
        for v in inst.vehicles:
            assert 100 <= v.speed <= 150 and 1 <= v.turn_radius <= 1.5
            for tri in inst.keepouts:
                assert not point_in_triangle(v.start[0], v.start[1], tri)
        ends = [w.window[1] for w in inst.waypoints if w.window[1] is not None]
        assert ends and max(ends) < 24  # a few hours
        assert any(w.heading != (0.0, 360.0) for w in inst.waypoints)
        for w in inst.waypoints:
            for tri in inst.keepouts:
                assert not point_in_triangle(w.center[0], w.center[1], tri)
        roundtrip(inst)
        check_plan(plan)


def test_deterministic():
    assert instance_to_data(application(3)) == instance_to_data(application(3))
    assert instance_to_data(application(3)) != instance_to_data(application(4))
    assert application(2).name == "application-s2"


def test_parameters():
    inst = application(0, vehicles=2, waypoints=10, size=(150.0, 120.0))
    assert len(inst.vehicles) == 2 and len(inst.waypoints) == 10 and inst.size == (150.0, 120.0)
