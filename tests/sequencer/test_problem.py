"""The numeric view: leg tables, bounds, who may take what, pinned returns."""

from __future__ import annotations

import math

import numpy as np

from wamp_cli.sequencer.problem import build_problem
from wamp_cli.stages import Bounds

from ._cases import euclid


def test_leg_tables_follow_the_node_convention_and_speeds() -> None:
    inst, est = euclid([(0.0, 0.0), (0.0, 10.0)], [(30.0, 0.0), (30.0, 40.0)], speeds=[1.0, 2.0])
    p = build_problem(inst, est, Bounds().with_bound(1, 0 + 2, 1, 99.0))
    V = 2
    assert p.t_min[0, 0, V + 0] == 30.0  # vehicle 0 from its start to w0
    assert p.t_min[1, V + 0, V + 1] == 99.0  # the bound raised w0 -> w1 for vehicle 1 (40 / 2 = 20)
    assert p.t_min_est[1, V + 0, V + 1] == 20.0
    assert p.t_cheap[1, V + 0, V + 1] == 99.0  # never below the minimum
    assert p.t_min[0, V + 1, p.end_node] == 0.0 and math.isinf(p.t_min[0, p.end_node, V])


def test_forbidden_and_unreachable_waypoints_are_not_allowed() -> None:
    inst, est = euclid(
        [(0.0, 0.0), (100.0, 0.0)],
        [(10.0, 0.0), (90.0, 0.0), (500.0, 0.0)],
        windows={1: (0.0, 20.0), 2: (0.0, 50.0)},
        forbidden={0: [1]},
    )
    p = build_problem(inst, est)
    assert p.allowed.tolist() == [[True, False, False], [False, True, False]]
    assert p.possible.tolist() == [True, True, False] and p.n_possible == 2


def test_a_return_after_every_other_waypoint_is_pinned() -> None:
    pts = [(10.0, 0.0), (20.0, 0.0), (0.0, 0.0)]
    inst, est = euclid([(0.0, 0.0)], pts, relative=[(0, 2, 0.0, None), (1, 2, 0.0, None)])
    assert build_problem(inst, est).pinned.tolist() == [False, False, True]
    inst, est = euclid([(0.0, 0.0)], pts, relative=[(0, 2, 0.0, None)])  # w1 is free
    assert not build_problem(inst, est).pinned.any()
    inst, est = euclid([(0.0, 0.0)], pts, relative=[(2, 0, None, 0.0), (1, 2, 1.0, 5.0)])
    assert build_problem(inst, est).pinned.tolist() == [False, False, True]
    assert np.array_equal(build_problem(inst, est).rel_arrays[0], [2, 1])


def test_turn_pad_lengthens_legs_without_a_bound_only() -> None:
    inst, est = euclid([(0.0, 0.0)], [(30.0, 0.0), (30.0, 40.0)], speeds=[2.0])  # turn radius 1
    V = 1
    p = build_problem(inst, est, Bounds().with_bound(0, V + 0, 1, 25.0), turn_pad=1.0)
    assert p.turn_pad == 1.0
    assert p.t_min[0, 0, V + 0] == 15.0 + 0.5  # 30 / 2, and one radius at speed 2
    assert p.t_min[0, V + 1, V + 0] == 20.0 + 0.5
    assert p.t_min[0, V + 0, V + 1] == 25.0  # the bound includes the turn: nothing on top
    assert p.t_min_est[0, 0, V + 0] == 15.0  # the estimates stay bare
    assert p.t_min[0, V + 1, p.end_node] == 0.0  # ending takes no time
    bare = build_problem(inst, est, Bounds().with_bound(0, V + 0, 1, 25.0))
    assert bare.t_min[0, 0, V + 0] == 15.0 and bare.turn_pad == 0.0
