"""The estimates: searches from every goal, node values, consistency (paper, "Pre-computation")."""

from __future__ import annotations

import math
import os
import sys

import networkx as nx
import numpy as np
import pytest

from wamp_cli.precompute import PrecomputeParams, precompute
from wamp_cli.precompute.estimate import fork_split

from ._precompute_cases import inst, random_instance


@pytest.mark.parametrize("seed", range(4))
def test_estimates_consistent(seed):
    i = random_instance(seed)
    est = precompute(i)
    fin = np.isfinite(est.fast_len)
    assert fin.mean() > 0.9
    assert np.array_equal(fin, np.isfinite(est.cheap_int))
    assert np.all(est.cheap_int[fin] <= est.fast_int[fin] + 1e-9)
    assert np.all(est.cheap_len[fin] >= est.fast_len[fin] - 1e-9)
    assert np.all(est.fast_len[fin] >= 0) and np.all(est.fast_int[fin] >= 0)
    # Never below the straight line, never far above the grid.
    pts = np.array([v.start for v in i.vehicles] + [w.center for w in i.waypoints])
    ctr = np.array([w.center for w in i.waypoints])
    rad = np.array([w.radius for w in i.waypoints])
    euclid = np.hypot(*(ctr[None, :, :] - pts[:, None, :]).transpose(2, 0, 1))
    assert np.all(est.fast_len[fin] >= np.maximum(0.0, euclid - rad)[fin] - 1e-6)
    cells = [est.grid.cell_of(x, y) for x, y in pts]
    grid_len = est.dist_to[:, cells].T  # (K, W)
    ok = fin & np.isfinite(grid_len)
    assert np.all(est.fast_len[ok] <= grid_len[ok] + 3 * est.grid.cell)
    # Symmetric-ish: waypoint a -> b against b -> a (same straight line or detour).
    n_v = len(i.vehicles)
    ww = est.fast_len[n_v:, :]
    sym = np.isfinite(ww) & np.isfinite(ww.T)
    r = rad[None, :] + np.zeros_like(ww)
    assert np.allclose((ww + r)[sym], (ww.T + r.T)[sym], rtol=0.05, atol=2 * est.grid.cell)
    for j, g in enumerate(est.goal_cells):
        assert np.all(est.dist_to[j, g] == 0.0) and np.all(est.cost_to[j, g] == 0.0)
    # Either one point (no slope) or a span of at least 0.1%: no absurd improvement slopes.
    span = est.cheap_len[fin] - est.fast_len[fin]
    assert np.all((span == 0) | (span >= 1e-3 * est.fast_len[fin]))
    # Leg estimates: slopes are non-negative and cost_at interpolates.
    leg = est.leg(0, 0, 0)
    if leg.reachable and leg.t_cheap > leg.t_min:
        mid = 0.5 * (leg.t_min + leg.t_cheap)
        assert leg.cost_at(mid) == pytest.approx(0.5 * (leg.c_fast + leg.c_cheap))


@pytest.mark.skipif(not sys.platform.startswith("linux") or (os.cpu_count() or 1) < 2, reason="no fork")
def test_parallel_equals_serial(monkeypatch):
    monkeypatch.setattr("wamp_cli.parallel.fork.busy", lambda: False)  # fork even on a loaded machine
    i = random_instance(11, size=100.0, n_w=41, n_v=3)  # 10,000 cells x 41: big enough to fork
    assert fork_split(41, 10_000, True) == 20
    a = precompute(i, PrecomputeParams(parallel=True))
    b = precompute(i, PrecomputeParams(parallel=False))
    for name in ("fast_len", "fast_int", "cheap_len", "cheap_int", "dist_to", "cost_to", "fast_pred", "cheap_pred"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name


def grid_oracle(est, i):
    """networkx Dijkstra over the same grid, built cell by cell."""
    g = est.grid
    graph = nx.Graph()
    for iy in range(g.ny):
        for ix in range(g.nx):
            if g.blocked[iy, ix]:
                continue
            graph.add_node(iy * g.nx + ix)
            for dx, dy in ((1, 0), (0, 1), (1, 1), (-1, 1)):
                jx, jy = ix + dx, iy + dy
                if not (0 <= jx < g.nx and 0 <= jy < g.ny) or g.blocked[jy, jx]:
                    continue
                if dx and dy and (g.blocked[iy, jx] or g.blocked[jy, ix]):
                    continue
                length = g.cell * (math.sqrt(2) if dx and dy else 1.0)
                cost = length * 0.5 * (g.cost[iy, ix] + g.cost[jy, jx])
                graph.add_edge(iy * g.nx + ix, jy * g.nx + jx, length=length, cost=cost)
    return graph


def test_maps_match_networkx_oracle():
    g1 = {"center": [6, 4], "height": 8.0, "sigma": [2, 3], "correlation": 0.3}
    g2 = {"center": [11, 7], "height": 5.0, "sigma": [1.5, 1.5]}
    i = inst(size=(14, 9), vehicles=((1, 1), (12.5, 1.2)), waypoints=((12, 7, 1.2), (3, 7.5, 0.2)),
             keepouts=[((5, 2), (8, 3), (6, 6.5))], gaussians=[g1, g2])  # fmt: skip
    est = precompute(i)
    graph = grid_oracle(est, i)
    for j, goals in enumerate(est.goal_cells):
        for kind, maps in (("length", est.dist_to), ("cost", est.cost_to)):
            dist, paths = nx.multi_source_dijkstra(graph, {int(c) for c in goals}, weight=kind)
            want = np.full(est.grid.n_cells, np.inf)
            for c, d in dist.items():
                want[c] = d
            assert maps[j] == pytest.approx(want, rel=1e-12, abs=1e-12)
            # Secondary sums along each predecessor tree equal sums along the oracle's paths
            # (ties aside: random costs make the cheapest paths unique).
            if kind == "cost":
                other = est.cheap_len_map(j)
                for c, path in paths.items():
                    plen = sum(graph.edges[a, b]["length"] for a, b in zip(path, path[1:], strict=False))
                    assert other[c] == pytest.approx(plen, abs=1e-9)
                    assert est.grid_path(j, c).tolist() == path[::-1]
        assert np.all(np.isfinite(est.fast_int_map(j)) == np.isfinite(est.dist_to[j]))


def test_unreachable_waypoint():
    # Waypoint at (10, 10) enclosed by a ring of four trapezoids (eight triangles).
    a, b = 6.0, 8.0  # inner and outer half-width
    ring = []
    for sx, sy in ((1, 0), (0, 1), (-1, 0), (0, -1)):
        # outer edge and inner edge of one side, as two triangles
        ox, oy = 10 + sx * b, 10 + sy * b
        ix_, iy_ = 10 + sx * a, 10 + sy * a
        tx, ty = -sy, sx  # tangent
        p1, p2 = (ox - tx * b, oy - ty * b), (ox + tx * b, oy + ty * b)
        q1, q2 = (ix_ - tx * b, iy_ - ty * b), (ix_ + tx * b, iy_ + ty * b)
        ring += [(p1, p2, q2), (p1, q2, q1)]
    i = inst(vehicles=((1, 1),), waypoints=((10, 10, 1.0), (19, 1, 0.0)), keepouts=ring)
    est = precompute(i)
    assert math.isinf(est.fast_len[0, 0]) and math.isinf(est.cheap_int[0, 0])
    assert math.isinf(est.fast_len[1 + 1, 0])  # from the other waypoint too
    assert not est.leg(0, 0, 0).reachable
    assert math.isinf(est.dist_to[0, est.grid.cell_of(1, 1)])
    assert math.isfinite(est.fast_len[0, 1])
    assert est.fast_len[1, 0] == 0.0  # itself


def test_start_in_touched_cell_still_reaches():
    # The start sits just outside a keep-out, inside a cell that the keep-out touches.
    tri = ((3.0, 0.5), (8.0, 0.5), (5.5, 2.02))
    i = inst(vehicles=((5.5, 2.1),), waypoints=((15, 15, 0.0),), keepouts=[tri])
    est = precompute(i)
    assert est.grid.blocked.ravel()[est.grid.cell_of(5.5, 2.1)]
    assert math.isfinite(est.fast_len[0, 0])
    assert est.fast_len[0, 0] == pytest.approx(math.hypot(9.5, 12.9), rel=1e-9)
    assert math.isfinite(est.cheap_len[0, 0])


def test_waypoint_next_to_keepout_reachable():
    tri = ((9.0, 9.0), (9.9, 9.0), (9.5, 9.95))
    i = inst(vehicles=((1, 1),), waypoints=((10.05, 9.5, 0.0),), keepouts=[tri])
    est = precompute(i)
    assert math.isfinite(est.fast_len[0, 0])
    assert not any(est.grid.blocked.ravel()[est.goal_cells[0]])


# ----------------------------------------------------------------------------- helpers


def test_no_waypoints():
    est = precompute(inst(waypoints=()))
    assert est.fast_len.shape == (1, 0) and est.dist_to.shape == (0, 400)


def test_rows_index_as_the_stacked_array_would():
    from wamp_cli.stages import Rows

    a = np.arange(12.0).reshape(3, 4)
    rows = Rows(list(a), 4)
    assert rows.shape == (3, 4) and len(rows) == 3
    np.testing.assert_array_equal(rows[1], a[1])
    assert rows[1, 2] == a[1, 2]
    np.testing.assert_array_equal(rows[:, [0, 3]], a[:, [0, 3]])
    np.testing.assert_array_equal(rows[[2, 0]], a[[2, 0]])
    np.testing.assert_array_equal(np.asarray(rows), a)
    assert np.asarray(Rows([], 4)).shape == (0, 4)
