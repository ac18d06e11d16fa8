"""What waiting costs near each node (`precompute.loiter`)."""

from __future__ import annotations

import pytest

from wamp_cli.model import Instance
from wamp_cli.precompute import precompute
from wamp_cli.precompute.loiter import loiter_factors


def _instance(gaussians: list[dict]) -> Instance:
    return Instance.model_validate({
        "size": [100.0, 100.0],
        "vehicles": [{"id": "a", "start": [10.0, 10.0], "heading": 0.0, "speed": 10.0, "turn_radius": 1.0}],
        "waypoints": [{"id": "hot", "center": [50.0, 50.0], "radius": 2.0},
                      {"id": "cool", "center": [90.0, 90.0], "radius": 2.0}],
        "cost": {"base": 2.0, "gaussians": gaussians},
    })  # fmt: skip


def test_a_uniform_field_has_no_factors():
    inst = _instance([])
    assert loiter_factors(inst, precompute(inst).grid) is None
    assert precompute(inst).loiter is None


def test_a_bump_on_a_waypoint_makes_waiting_there_dear():
    inst = _instance([{"center": [50.0, 50.0], "sigma": 10.0, "height": 6.0}])
    est = precompute(inst)
    start, hot, cool = est.loiter
    assert hot > 3.0  # close to (2 + 6) / 2 at the bump's top, a little lower off it
    assert cool == pytest.approx(1.0, abs=1e-3)
    assert start == pytest.approx(1.0, abs=0.05)
    # A leg's wait factor is the lower of its ends': waiting from the start into `hot` is cheap
    # at the start, and between the two waypoints cheap at `cool`.
    assert est.leg(0, 0, 0).wait_factor == pytest.approx(start)
    assert est.leg(0, 1 + 1, 0).wait_factor == pytest.approx(cool)


def test_the_sequencer_waits_at_the_leg_factors_and_min_at_the_lowest():
    from wamp_cli.sequencer.problem import build_problem

    inst = _instance([{"center": [50.0, 50.0], "sigma": 10.0, "height": 6.0}])
    est = precompute(inst)
    problem = build_problem(inst, est, free_rate=2.0)
    assert problem.loiter[:3] == pytest.approx(est.loiter)
    assert problem.min_wait_rate == pytest.approx(2.0 * min(est.loiter[1:]))


def test_the_free_rate_option_keeps_or_drops_the_factors():
    from wamp_cli.planner import SolveParams, estimates_for

    inst = _instance([{"center": [50.0, 50.0], "sigma": 10.0, "height": 6.0}])
    assert estimates_for(inst).loiter is not None  # FreeRate.LOCAL, the default
    for other in ("base", "zero"):
        est = estimates_for(inst, SolveParams(free_rate=other))
        assert est.loiter is None and est.leg(0, 0, 0).wait_factor == 1.0
