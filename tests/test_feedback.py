"""The router's feedback: failed legs' true minimum durations as bounds."""

from __future__ import annotations

import pytest

from wamp_cli.feedback import CREEP_PAD, BoundRule, every_failure
from wamp_cli.stages import Bounds, RouteFailure


def test_a_leg_that_fails_again_gets_an_escalating_pad():
    """The first failure of a leg feeds back its reported minimum; each repeat of the same leg
    (vehicle, from-node, waypoint) pads it by CREEP_PAD, doubling, so that a minimum creeping
    up by a fraction of a percent per round cannot use up every replan."""
    rule = BoundRule()
    leg = RouteFailure(vehicle=0, leg=2, node=3, waypoint=4, min_duration=1.0)
    other = RouteFailure(vehicle=0, leg=3, node=5, waypoint=1, min_duration=2.0)
    got = [rule.bound(leg) for _ in range(4)]
    assert got[0] == 1.0
    assert got[1:] == pytest.approx([1.0 + CREEP_PAD, 1.0 + 2 * CREEP_PAD, 1.0 + 4 * CREEP_PAD])
    assert rule.bound(other) == 2.0  # another leg: its own count
    inf = RouteFailure(vehicle=0, leg=2, node=3, waypoint=4, min_duration=float("inf"))
    assert rule.bound(inf) == float("inf")


def test_learn_raises_the_bound_of_every_failure_a_round_found():
    later = RouteFailure(vehicle=1, leg=4, node=7, waypoint=2, min_duration=5.0)
    first = RouteFailure(vehicle=1, leg=1, node=6, waypoint=3, min_duration=3.0, later=(later,))
    alone = RouteFailure(vehicle=0, leg=0, node=0, waypoint=0, min_duration=1.5)
    assert list(every_failure([first, alone])) == [first, later, alone]
    before = Bounds().with_bound(1, 6, 3, 4.0)  # a higher bound stays
    after = BoundRule().learn(before, [first, alone])
    assert after.min_duration == {(1, 6, 3): 4.0, (1, 7, 2): 5.0, (0, 0, 0): 1.5}
    assert before.min_duration == {(1, 6, 3): 4.0}  # Bounds are values: the old one is unchanged


def _fleet(*vehicles):
    from wamp_cli.model import Instance

    return Instance.model_validate({
        "size": [100, 100],
        "vehicles": [{"id": f"v{i}", "start": list(start), "heading": heading, "speed": speed, "turn_radius": r}
                     for i, (start, heading, speed, r) in enumerate(vehicles)],
        "waypoints": [{"id": "a", "center": [50, 50], "radius": 1}],
        "cost": {"base": 1.0},
    })


def test_twins_share_a_leg_between_waypoints_and_a_start_only_with_the_same_start():
    """v0, v1 and v2 fly alike (v2 starts elsewhere); v3 is faster: a leg between waypoints
    learnt by v0 binds v0-v2, its leg from the start binds v0 and v1 (their own starts)."""
    from wamp_cli.feedback import twins_of

    inst = _fleet(((1, 1), 0, 1, 2), ((1, 1), 0, 1, 2), ((9, 9), 0, 1, 2), ((1, 1), 0, 2, 2))
    twins = twins_of(inst)
    assert twins[0] == ((0, 1, 2), (0, 1))
    assert twins[3] == ((3,), (3,))
    V = 4
    between = RouteFailure(vehicle=0, leg=3, node=V + 0, waypoint=0, min_duration=7.0)
    start = RouteFailure(vehicle=1, leg=0, node=1, waypoint=0, min_duration=3.0)
    got = BoundRule(twins).learn(Bounds(), [between, start]).min_duration
    assert got == {(0, V, 0): 7.0, (1, V, 0): 7.0, (2, V, 0): 7.0, (0, 0, 0): 3.0, (1, 1, 0): 3.0}
    assert BoundRule().learn(Bounds(), [between]).min_duration == {(0, V, 0): 7.0}  # no twins: its own
