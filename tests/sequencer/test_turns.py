"""The turns the legs force (`sequencer.turns`) and the STN's `turn_share`."""

from __future__ import annotations

import math

import pytest

from wamp_cli.model import Instance
from wamp_cli.precompute import precompute
from wamp_cli.sequencer.problem import build_problem
from wamp_cli.sequencer.turns import turn_lengths


def _instance(start_heading: float, ahead_range: list[float], behind_range: list[float]) -> Instance:
    return Instance.model_validate({
        "size": [100.0, 100.0],
        "vehicles": [{"id": "a", "start": [50.0, 50.0], "heading": start_heading, "speed": 10.0, "turn_radius": 2.0}],
        "waypoints": [{"id": "ahead", "center": [80.0, 50.0], "radius": 1.0, "heading": ahead_range},
                      {"id": "behind", "center": [20.0, 50.0], "radius": 1.0, "heading": behind_range}],
        "cost": {"base": 1.0},
    })  # fmt: skip


def test_a_start_facing_away_must_turn_and_open_ranges_need_nothing():
    inst = _instance(0.0, [0.0, 360.0], [0.0, 360.0])
    lengths = turn_lengths(inst)
    assert lengths.shape == (1, 3, 2)
    assert lengths[0, 0, 0] == pytest.approx(0.0, abs=1e-9)  # straight ahead
    assert lengths[0, 0, 1] > 2.0  # behind: a half turn at least, pi r less what it saves
    assert lengths[0, 1:, :] == pytest.approx(0.0)  # between waypoints that allow any heading


def test_a_heading_range_across_the_leg_forces_a_turn():
    # `behind` must be passed heading north: the leg from `ahead` (flying west) turns into it.
    inst = _instance(0.0, [0.0, 360.0], [80.0, 100.0])
    lengths = turn_lengths(inst)
    assert lengths[0, 1, 1] > 0.5
    assert lengths[0, 2, 0] > 0.5  # and leaving it heading north towards `ahead`, due east


def test_turn_share_lengthens_the_stn_durations_but_not_what_is_reachable():
    inst = _instance(0.0, [0.0, 360.0], [0.0, 360.0])
    est = precompute(inst)
    bare = build_problem(inst, est)
    turned = build_problem(inst, est, turn_share=1.0)
    extra = turned.t_min[0, 0, 1 + 1] - bare.t_min[0, 0, 1 + 1]
    assert extra == pytest.approx(turn_lengths(inst)[0, 0, 1] / 10.0)
    assert turned.t_min[0, 0, 1] == pytest.approx(bare.t_min[0, 0, 1])
    assert (turned.allowed == bare.allowed).all()
    assert math.isfinite(extra)


def test_a_search_the_turns_leave_short_goes_on_under_the_bare_estimates():
    """`behind` (window closing just after the straight line's arrival) does not fit once the
    start's turn is added to the leg; the search under the bare estimates takes it."""
    from wamp_cli.sequencer import SequencerParams, sequence

    base = _instance(0.0, [0.0, 360.0], [0.0, 360.0])
    est = precompute(base)
    bare = build_problem(base, est)
    arrive = float(bare.t_min[0, 0, 1 + 1])  # start -> behind, straight line
    extra = turn_lengths(base)[0, 0, 1] / 10.0
    data = base.model_dump(by_alias=True, exclude_none=True)
    data["waypoints"] = [data["waypoints"][0], {**data["waypoints"][1], "window": [0.0, arrive + 0.3 * extra]}]
    inst = Instance.model_validate(data)
    est = precompute(inst)
    turned = build_problem(inst, est, turn_share=1.0)
    assert turned.t_min[0, 0, 1 + 1] > arrive + 0.3 * extra  # with the turn it cannot be in time
    params = SequencerParams(turn_share=1.0, max_iterations=40, stall_iterations=20, time_limit=math.inf)
    res = sequence(inst, est, params=params)
    assert res.assignment.unassigned == () and 1 in res.assignment.routes[0]


def test_chained_turns_cost_what_a_route_turning_back_flies_beyond_its_estimate():
    """Straight on from the start costs nothing more; turning back to `behind` after `ahead`
    costs at least the half turn's length over the speed (base rate 1)."""
    from wamp_cli.sequencer.turns import ChainedTurns

    inst = _instance(0.0, [0.0, 360.0], [0.0, 360.0])
    turns = ChainedTurns(inst, precompute(inst))
    assert turns.cost(0, ()) == 0.0
    assert turns.cost(0, (0,)) == pytest.approx(0.0, abs=1e-9)
    back = turns.cost(0, (0, 1))
    assert back > (math.pi - 2.0) * 2.0 / 10.0  # a half turn of radius 2, less the circle it may cut
    assert turns.total([(0, 1)]) == back


def test_the_surrogate_counts_the_turns_when_asked():
    from wamp_cli.sequencer.state import State
    from wamp_cli.sequencer.surrogates import SurrogateObjective
    from wamp_cli.sequencer.turns import ChainedTurns

    inst = _instance(0.0, [0.0, 360.0], [0.0, 360.0])
    data = inst.model_dump(by_alias=True, exclude_none=True)
    data["waypoints"] = [{**w, "window": [0.0, 50.0]} for w in data["waypoints"]]  # windows: greedy is not min
    inst = Instance.model_validate(data)
    est = precompute(inst)
    problem = build_problem(inst, est)
    state = State(((0, 1),), ())
    plain = SurrogateObjective("greedy", problem, instance=inst, estimates=est)
    turned = SurrogateObjective("greedy", problem, instance=inst, estimates=est, turns=True)
    extra = ChainedTurns(inst, est).total(state.routes)
    assert extra > 0.0 and turned.value(state) == pytest.approx(plain.value(state) + extra)


def test_a_turn_on_a_leg_of_no_estimated_length_costs_at_least_the_base_rate():
    """`near`'s circle holds `ahead`'s centre, so the estimate from `ahead` to it is 0 long, but
    passing it heading west after flying east means a half turn."""
    from wamp_cli.sequencer.turns import ChainedTurns

    inst = Instance.model_validate({
        "size": [100.0, 100.0],
        "vehicles": [{"id": "a", "start": [50.0, 50.0], "heading": 0.0, "speed": 10.0, "turn_radius": 2.0}],
        "waypoints": [{"id": "ahead", "center": [80.0, 50.0], "radius": 1.0},
                      {"id": "near", "center": [80.5, 50.0], "radius": 1.0, "heading": [170.0, 190.0]}],
        "cost": {"base": 1.0},
    })  # fmt: skip
    est = precompute(inst)
    assert est.fast_len[1 + 0, 1] == 0.0
    turns = ChainedTurns(inst, est)
    assert turns.cost(0, (0, 1)) - turns.cost(0, (0,)) > 2.0 / 10.0  # more than a radius of flying
