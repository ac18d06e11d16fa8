"""Smoothing and Dubins connections (paper, "Smoothing"): flyable, continuous, clear."""

from __future__ import annotations

import math

import pytest

from wamp_cli.generate.planted import planted
from wamp_cli.geometry.keepout import segment_hits_triangle, segment_in_map
from wamp_cli.geometry.segments import Pose
from wamp_cli.router.legs import FlownLeg, LegRouter
from wamp_cli.router.params import RouterParams
from wamp_cli.router.pieces import end_pose, rechain
from wamp_cli.router.smoothing import SmoothContext, smooth

from ._router_support import estimates_for, planted_schedule


def assert_flyable(segs, start: Pose, radius: float, inst, tol_keepout: float = 0.0):
    if segs:
        assert math.hypot(segs[0].x - start.x, segs[0].y - start.y) <= 1e-9
    for a, b in zip(segs, segs[1:], strict=False):
        e = end_pose(Pose(a.x, a.y, a.theta), [a])
        assert math.hypot(e.x - b.x, e.y - b.y) <= 1e-9
        assert abs(math.remainder(e.theta - b.theta, 2 * math.pi)) <= 1e-9
    for s in segs:
        assert s.length > 0
        if s.k:
            assert s.radius >= radius * (1 - 1e-9)
        for tri in inst.keepouts:
            assert not segment_hits_triangle(s, tri, tol_keepout)
        assert segment_in_map(s, inst.size, 0.0)


@pytest.fixture(scope="module")
def world():
    inst, plan = planted(2, 12, 11, size=(120.0, 120.0), keepouts=4)
    return inst, plan, estimates_for(inst)


def test_smoothed_grid_paths_are_flyable(world):
    inst, _plan, est = world
    router = LegRouter(inst, est, 0, RouterParams())
    ctx = SmoothContext(est.grid, router.blocked, router.field, router.clearance, router.r,
                        router.tw)
    n_paths = 0
    for j in range(len(inst.waypoints)):
        start = router.start
        cell = est.grid.cell_of(start.x, start.y)
        gp = router.search.astar(cell, router.rows.goals_of(j), router.rows.cost_to(j), router.rows.dist_to(j))
        if not gp.found or len(gp.cells) < 3:
            continue
        s = smooth(ctx, (start.x, start.y), gp.cells)
        n_paths += 1
        good = [seg for i, seg in enumerate(s.segs)
                if not any(lo <= s.geom.cum[i] < hi for lo, hi in s.bad)]
        assert_flyable(good, Pose(s.segs[0].x, s.segs[0].y, s.segs[0].theta), router.r, inst)
        # Continuity of the whole smoothed path, and it is not longer than the grid path.
        assert_flyable([], Pose(0, 0, 0), router.r, inst)
        for a, b in zip(s.segs, s.segs[1:], strict=False):
            e = end_pose(Pose(a.x, a.y, a.theta), [a])
            assert math.hypot(e.x - b.x, e.y - b.y) <= 1e-9
        assert s.length <= gp.length + 4 * router.r
    assert n_paths >= 5


def test_legs_are_flyable_and_land_in_the_waypoint(world):
    inst, plan, est = world
    for v in range(len(inst.vehicles)):
        route, times = planted_schedule(plan, inst, v)
        router = LegRouter(inst, est, v, RouterParams())
        start = router.start
        t_prev = 0.0
        for j, t in zip(route, times, strict=True):
            need = router.speed * (t - t_prev)
            res = router.leg(start, need * 1.5, j, None)
            assert isinstance(res, FlownLeg)
            segs = rechain(start, res.pieces)
            assert sum(s.length for s in segs) == pytest.approx(need * 1.5, rel=1e-9)
            assert_flyable(segs, start, router.r, inst, tol_keepout=-0.5 * router.clearance.margin)
            end = end_pose(start, segs)
            w = inst.waypoints[j]
            assert math.hypot(end.x - w.center[0], end.y - w.center[1]) <= w.radius + 1e-9
            start, t_prev = end, t
