"""Routes reordered by the turns they fly (`sequencer.turn_polish`), through `sequence`."""

from __future__ import annotations

import math

import pytest

from wamp_cli.model import Instance
from wamp_cli.planner import SolveParams, estimates_for
from wamp_cli.sequencer import SequencerParams, sequence
from wamp_cli.sequencer.problem import build_problem
from wamp_cli.sequencer.state import State
from wamp_cli.sequencer.turn_polish import MIN_TURN_SHARE, turn_share

from ._cases import turn_mission


def _run(inst: Instance, polish: float, seed: int = 0):
    est = estimates_for(inst, SolveParams())
    params = SequencerParams(method="auto", seed=seed, time_limit=math.inf, max_iterations=200, turn_polish=polish)
    res = sequence(inst, est, params=params)
    problem = build_problem(inst, est)
    state = State.from_assignment(res.assignment, len(inst.waypoints))
    return res, turn_share(inst, problem, state), problem, state


def _estimate(inst: Instance, problem, state: State) -> float:
    """The chained estimate of the polish, from its share: legs / (1 - share)."""
    legs = sum(float(problem.c_cheap[0][0 if k == 0 else 1 + r[k - 1], 1 + j]) for r in state.routes
               for k, j in enumerate(r))  # fmt: skip
    return legs / (1.0 - turn_share(inst, problem, state))


@pytest.mark.parametrize("seed", [5003, 5004, 7001])
def test_the_polish_lowers_the_chained_estimate_of_a_turn_dominated_route(seed):
    inst = turn_mission(6 if seed > 6000 else 5, seed)
    plain, plain_share, problem, plain_state = _run(inst, 0.0)
    polished, _share, _, state = _run(inst, 1.0)
    assert plain_share >= MIN_TURN_SHARE  # the turns are worth it here
    assert sorted(polished.assignment.routes[0]) == sorted(plain.assignment.routes[0])
    assert _estimate(inst, problem, state) <= _estimate(inst, problem, plain_state) + 1e-9
    assert polished.evaluations > plain.evaluations  # the candidate orders are counted as work


def test_the_polish_finds_a_better_order_than_straight_lines_on_a_known_case():
    # turns_bench's turns-wp5-s5004 (moved): the straight-line order flew 1.38 x the best one;
    # the chained estimate of it is 9 % above the polished order's.
    inst = turn_mission(5, 5004)
    plain, _, problem, plain_state = _run(inst, 0.0)
    polished, _, _, state = _run(inst, 1.0)
    assert polished.assignment.routes != plain.assignment.routes
    assert _estimate(inst, problem, state) < 0.95 * _estimate(inst, problem, plain_state)


def test_the_same_seed_gives_the_same_routes_and_a_final_return_stays_last():
    inst = turn_mission(7, 31, ret=True)
    first, share, _, _ = _run(inst, 1.0, seed=3)
    again, _, _, _ = _run(inst, 1.0, seed=3)
    assert share > 0.0
    assert first.assignment == again.assignment
    assert first.assignment.routes[0][-1] == 6  # the `return`


def test_instances_with_a_window_are_left_to_the_search():
    inst = turn_mission(5, 5004, window=True)
    plain, *_ = _run(inst, 0.0)
    polished, *_ = _run(inst, 1.0)
    assert polished.assignment == plain.assignment
    assert polished.evaluations == plain.evaluations


def test_turn_polish_must_not_be_negative():
    with pytest.raises(ValueError, match="turn_polish"):
        SequencerParams(turn_polish=-1.0)


def test_the_clock_cuts_a_long_polish_and_the_routes_stay_whole():
    import time

    from wamp_cli.sequencer.turn_polish import polish_turns

    inst = turn_mission(30, 11)
    est = estimates_for(inst, SolveParams())
    problem = build_problem(inst, est)
    state = State((tuple(range(30)),), ())
    polish_turns(inst, problem, state, effort=0.01)  # compiled before the clock starts
    t0 = time.perf_counter()
    best, others, scored, cut = polish_turns(inst, problem, state, effort=1000.0, end_time=t0 + 0.3)
    assert cut
    assert time.perf_counter() - t0 < 3.0  # one chunk past the limit at the most
    assert 0 < scored < 1000 * 400 * 30
    assert sorted(best.routes[0]) == list(range(30))
    assert others == ()  # routes beyond ALTERNATIVE_ROUTE have no runners-up
