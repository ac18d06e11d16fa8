"""Kicks: random, consistent, and not a move the neighbourhood can undo in one step."""

from __future__ import annotations

import numpy as np

from wamp_cli.sequencer import stn
from wamp_cli.sequencer.kick import kick, ruin_and_recreate
from wamp_cli.sequencer.problem import build_problem
from wamp_cli.sequencer.state import State

from ._cases import euclid


def test_kicks_are_consistent_permutations_of_the_same_waypoints() -> None:
    rng = np.random.default_rng(0)
    pts = [tuple(rng.uniform(0, 100, 2)) for _ in range(12)] + [(0.0, 0.0)]
    rel = [(j, 12, 0.0, None) for j in range(12)]  # a final return
    inst, est = euclid([(0.0, 0.0), (100.0, 100.0)], pts, relative=rel)
    p = build_problem(inst, est)
    state = State(((0, 1, 2, 3, 4, 5, 6), (7, 8, 9, 10, 11, 12)), ())
    assert stn.consistent(p, state)
    seen = set()
    for seed in range(30):
        res = kick(p, state, np.random.default_rng(seed))
        assert res is not None
        out, moved = res
        assert out != state and moved
        assert stn.consistent(p, out)
        assert sorted(j for r in out.routes for j in r) == list(range(13))
        assert 12 not in out.routes[0] or out.routes[0][-1] == 12
        assert 12 not in out.routes[1] or out.routes[1][-1] == 12
        seen.add(out)
    assert len(seen) > 10


def test_no_kick_when_nothing_can_move() -> None:
    inst, est = euclid([(0.0, 0.0)], [(1.0, 0.0), (2.0, 0.0)])
    p = build_problem(inst, est)
    assert kick(p, State(((0, 1),), ()), np.random.default_rng(0)) is None


def test_ruin_and_recreate_frees_the_only_vehicle_of_a_waiting_waypoint() -> None:
    # w0 only v0 may take, at t in [10, 11]; v0 is busy with w1 then, which v1 can take instead.
    inst, est = euclid([(0.0, 0.0), (0.0, 20.0)], [(10.0, 0.0), (0.0, 10.0)],
                       windows={0: (10.0, 11.0), 1: (10.0, 11.0)}, forbidden={0: [1]})
    p = build_problem(inst, est)
    state = State(((1,), ()), (0,))
    assert stn.consistent(p, state)
    outs = [ruin_and_recreate(p, state, 0, np.random.default_rng(seed)) for seed in range(10)]
    for out in outs:
        assert out is not None
        cand, moved = out
        assert moved == [0] and stn.consistent(p, cand)
        assert cand.routes == ((0,), (1,)) and cand.holding == ()
