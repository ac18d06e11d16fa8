"""The kept grid and searches (`precompute.kept`): a re-plan's pre-computation is the same."""

from __future__ import annotations

import numpy as np

from wamp_cli.generate import planted
from wamp_cli.model import Waypoint
from wamp_cli.precompute import PrecomputeParams, precompute
from wamp_cli.precompute.kept import forget, kept

FIELDS = ("fast_len", "fast_int", "cheap_len", "cheap_int", "dist_to", "cost_to", "fast_pred", "cheap_pred")
PARAMS = PrecomputeParams(parallel=False)


def same(a, b) -> None:
    for name in FIELDS:
        assert np.array_equal(getattr(a, name), getattr(b, name)), name


def test_an_edited_instance_reuses_the_searches_and_gets_the_same_estimates():
    inst, _ = planted(2, 8, 5)
    w0 = inst.waypoints[0]
    edited = inst.model_copy(update={"waypoints": (*inst.waypoints[1:], Waypoint(id="new", center=(w0.center[0] + 5, w0.center[1]), radius=w0.radius))})
    forget()
    fresh = precompute(edited, PARAMS)
    forget()
    before = precompute(inst, PARAMS)
    assert set(kept().rows) == {g.tobytes() for g in before.goal_cells}
    shared = before.goal_cells[1].tobytes()
    rows = kept().rows[shared]
    warm = precompute(edited, PARAMS)  # 7 of its 8 waypoints' searches come from the kept map
    same(fresh, warm)
    assert kept().rows[shared] is rows  # taken, not searched again
    # Only the latest solve's waypoints stay kept.
    assert set(kept().rows) == {g.tobytes() for g in warm.goal_cells}


def test_another_map_is_searched_afresh():
    inst, _ = planted(2, 6, 6)
    forget()
    precompute(inst, PARAMS)
    moved = inst.model_copy(update={"cost": inst.cost.model_copy(update={"base": inst.cost.base * 2})})
    forget()
    fresh = precompute(moved, PARAMS)
    forget()
    precompute(inst, PARAMS)
    warm = precompute(moved, PARAMS)
    same(fresh, warm)
