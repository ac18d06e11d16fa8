"""Turn allowances: the time each leg likely needs to turn."""

from __future__ import annotations

import pytest

from wamp_cli.model import Instance
from wamp_cli.stages import Assignment
from wamp_cli.timetable import turn_allowances


def test_turn_allowance_for_a_route_straight_through_circles():
    """Three waypoints in a row, flown straight through: no turning, but the estimates (centre
    to circle) credit the middle circle's radius on arriving and again on leaving, so the
    second leg gets half that radius back as allowance; a U-turn gets a turn's worth."""
    from wamp_cli.precompute import precompute

    def inst(third: tuple[float, float]) -> Instance:
        return Instance.model_validate({
            "size": [100, 100],
            "vehicles": [{"id": "a", "start": [10, 50], "heading": 0, "speed": 1.0, "turn_radius": 1}],
            "waypoints": [{"id": "w0", "center": [30, 50], "radius": 2},
                          {"id": "w1", "center": list(third), "radius": 2}],
            "cost": {"base": 1.0},
        })

    straight = inst((60, 50))
    allow = turn_allowances(straight, precompute(straight), Assignment(((0, 1),), ()))[0]
    assert allow[0] == pytest.approx(0.0, abs=0.05)
    assert allow[1] == pytest.approx(1.0, abs=0.1)  # half of w0's radius 2
    back = inst((12, 50))  # behind the start: a U-turn after w0
    allow = turn_allowances(back, precompute(back), Assignment(((0, 1),), ()))[0]
    assert allow[1] > 2.0


def test_a_held_arrival_pose_asks_for_the_curve_to_it():
    """With a re-plan's arrival poses, a leg into a waypoint that has one asks for at least the
    Dubins curve from its start (the vehicle's, or the previous waypoint's held pose) to that
    pose; other legs keep their turn allowance."""
    import math

    from wamp_cli.geometry.dubins import dubins_shortest
    from wamp_cli.geometry.segments import Pose
    from wamp_cli.precompute import precompute

    inst = Instance.model_validate({
        "size": [100, 100],
        "vehicles": [{"id": "a", "start": [10, 50], "heading": 0, "speed": 2.0, "turn_radius": 1}],
        "waypoints": [{"id": "w0", "center": [30, 50], "radius": 2},
                      {"id": "w1", "center": [60, 50], "radius": 2}],
        "cost": {"base": 1.0},
    })  # fmt: skip
    est = precompute(inst)
    asg = Assignment(((0, 1),), ())
    plain = turn_allowances(inst, est, asg)[0]
    # w0 was reached heading west last time (a loop): the first leg must fly round to it.
    held = {(0, 0): Pose(31.0, 50.0, math.pi)}
    allow = turn_allowances(inst, est, asg, held)[0]
    exact = float(dubins_shortest(10.0, 50.0, 0.0, 31.0, 50.0, math.pi, 1.0).length) / 2.0
    assert allow[0] == pytest.approx(exact - est.leg(0, 0, 0).t_min)
    assert allow[0] > plain[0] + 1.0
    assert allow[1] == pytest.approx(plain[1])  # w1 has no held pose
