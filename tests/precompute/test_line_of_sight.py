"""The line-of-sight correction of the grid estimates."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.geometry import Field, line, segment_integral
from wamp_cli.geometry.keepout import line_hits_triangle
from wamp_cli.geometry.segments import Pose
from wamp_cli.precompute import precompute
from wamp_cli.precompute.line_of_sight import halfplanes, line_integrals, segments_hit

from ._precompute_cases import inst


def test_uniform_field_straight_line():
    i = inst(size=(40, 30), vehicles=((2, 3), (30, 25)), waypoints=((35, 5, 2.0), (10, 20, 0.5), (20, 10, 0)),
             base=2.0)  # fmt: skip
    est = precompute(i)
    pts = np.array([v.start for v in i.vehicles] + [w.center for w in i.waypoints])
    ctr = np.array([w.center for w in i.waypoints])
    rad = np.array([w.radius for w in i.waypoints])
    euclid = np.hypot(*(ctr[None, :, :] - pts[:, None, :]).transpose(2, 0, 1))
    want = np.maximum(0.0, euclid - rad[None, :])
    assert est.fast_len == pytest.approx(want, abs=1e-9)
    assert est.fast_int == pytest.approx(2.0 * want, abs=1e-9)
    # Uniform cost: the cheapest path is the fastest.
    assert est.cheap_len == pytest.approx(est.fast_len)
    assert est.cheap_int == pytest.approx(est.fast_int)
    # The raw grid overestimates the straight line (up to 8%); the estimate does not.
    v0 = est.grid.cell_of(2, 3)
    assert est.dist_to[0, v0] > est.fast_len[0, 0]
    assert np.all(np.diag(est.fast_len[2:, :]) == 0.0)
    leg = est.leg(1, 0, 2)
    assert leg.t_min == pytest.approx(est.fast_len[0, 2] / 2.0)
    assert leg.slope == 0.0


def test_wall_between_points():
    wall = ((10.0, 2.0), (10.0, 18.0), (10.6, 10.0))
    i = inst(vehicles=((5, 10),), waypoints=((15, 10, 0.0),), keepouts=[wall])
    est = precompute(i)
    # Around the nearer tip: (10, 2) or (10, 18), both 2 * hypot(5, 8) long.
    assert est.fast_len[0, 0] > 10.0
    assert est.fast_len[0, 0] == pytest.approx(2 * math.hypot(5, 8), rel=1e-4)
    assert est.cheap_len[0, 0] >= est.fast_len[0, 0]
    assert est.dist_to[0, est.grid.cell_of(5, 10)] >= est.fast_len[0, 0]


def test_gap_narrower_than_the_grid_is_not_counted():
    # A wall with a slit 0.3 wide (cells are 1): the straight line passes, the grid does not.
    wall = [((10.0, 0.0), (10.5, 0.0), (10.25, 9.85)), ((10.0, 17.0), (10.5, 17.0), (10.25, 10.15))]
    i = inst(vehicles=((5, 10),), waypoints=((15, 10, 0.0),), keepouts=wall)
    est = precompute(i)
    # The grid's way round the top, not the straight 10 through the slit.
    assert 15.0 < est.fast_len[0, 0] < est.dist_to[0, est.grid.cell_of(5, 10)]
    assert est.fast_int[0, 0] == pytest.approx(est.fast_len[0, 0])  # base rate 1


def test_composite_keepout_blocks_its_inner_edge():
    # A square made of two triangles: no path through the shared diagonal.
    sq = [((8, 8), (12, 8), (12, 12)), ((8, 8), (12, 12), (8, 12))]
    i = inst(vehicles=((7, 7),), waypoints=((13, 13, 0.0),), keepouts=sq)
    est = precompute(i)
    assert est.fast_len[0, 0] > math.hypot(6, 6) + 0.5


def test_line_integrals_match_geometry():
    gs = [{"center": [30, 40], "height": 12.0, "sigma": [2, 6], "correlation": -0.5},
          {"center": [70, 20], "height": 4.0, "sigma": [15, 9]}]  # fmt: skip
    field = Field(inst(size=(100, 100), gaussians=gs).cost)
    rng = np.random.default_rng(5)
    p = rng.uniform(0, 100, (50, 4))
    got = line_integrals(field, p[:, 0], p[:, 1], p[:, 2], p[:, 3])
    for (x0, y0, x1, y1), val in zip(p, got, strict=True):
        seg = line(Pose(x0, y0, math.atan2(y1 - y0, x1 - x0)), math.hypot(x1 - x0, y1 - y0))
        assert val == pytest.approx(segment_integral(field, seg), rel=1e-8)


def test_segments_hit_matches_geometry():
    rng = np.random.default_rng(9)
    tris = [tuple(tuple(q) for q in rng.uniform(0, 10, (3, 2))) for _ in range(3)]
    def area2(t):
        return (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1])

    tris = [t for t in tris if abs(area2(t)) > 1.0]
    nrm, off = halfplanes(tris, 0.01)
    p = rng.uniform(0, 10, (400, 4))
    got = segments_hit(p[:, 0], p[:, 1], p[:, 2], p[:, 3], nrm, off)
    want = [any(line_hits_triangle(*row, t, 0.01) for t in tris) for row in p]
    assert got.tolist() == want
