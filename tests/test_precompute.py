"""Pre-computation: grid, blocked cells, Dijkstra maps, estimates (paper, "Pre-computation")."""

from __future__ import annotations

import math
import os
import sys

import networkx as nx
import numpy as np
import pytest

from wamp_cli.geometry import Field, line, point_in_triangle, segment_integral
from wamp_cli.geometry.keepout import line_hits_triangle
from wamp_cli.geometry.segments import Pose
from wamp_cli.model import Instance
from wamp_cli.precompute import (
    PrecomputeParams,
    _halfplanes,
    _segments_hit,
    blocked_cells,
    line_integrals,
    precompute,
)


def inst(
    size=(20, 20),
    vehicles=((2, 2),),
    waypoints=((15, 15, 0.0),),
    keepouts=(),
    gaussians=(),
    turn_radius=1.0,
    base=1.0,
) -> Instance:
    return Instance.model_validate(
        {
            "size": list(size),
            "vehicles": [
                {"id": f"v{i}", "start": list(p), "heading": 0, "speed": 2.0, "turn_radius": turn_radius}
                for i, p in enumerate(vehicles)
            ],
            "waypoints": [
                {"id": f"w{j}", "center": [x, y], "radius": r} for j, (x, y, r) in enumerate(waypoints)
            ],
            "cost": {"base": base, "gaussians": list(gaussians)},
            "keepouts": [list(map(list, t)) for t in keepouts],
        }
    )


def random_instance(seed: int, size=60.0, n_w=8, n_v=2, n_k=3, n_g=4) -> Instance:
    rng = np.random.default_rng(seed)
    kos = []
    for _ in range(n_k):
        c = rng.uniform(10, size - 10, 2)
        ang = rng.uniform(0, 2 * np.pi) + np.array([0.0, 2.1, 4.2])
        rr = rng.uniform(3, 8, 3)
        kos.append(tuple((float(c[0] + r * np.cos(a)), float(c[1] + r * np.sin(a))) for r, a in zip(rr, ang, strict=True)))

    def free_point():
        while True:
            p = rng.uniform(1, size - 1, 2)
            if not any(point_in_triangle(p[0], p[1], t, -2.0) for t in kos):
                return float(p[0]), float(p[1])

    gs = [
        {"center": [float(x) for x in rng.uniform(0, size, 2)], "height": float(rng.uniform(2, 20)),
         "sigma": [float(x) for x in rng.uniform(3, 12, 2)], "correlation": float(rng.uniform(-0.6, 0.6))}
        for _ in range(n_g)
    ]  # fmt: skip
    return inst(
        size=(size, size),
        vehicles=[free_point() for _ in range(n_v)],
        waypoints=[(*free_point(), float(rng.uniform(0, 3))) for _ in range(n_w)],
        keepouts=kos,
        gaussians=gs,
    )


# ----------------------------------------------------------------------------- grid


def test_cell_count():
    est = precompute(inst(size=(20, 20), turn_radius=1.0))
    assert (est.grid.nx, est.grid.ny) == (20, 20)
    assert est.grid.cost.shape == est.grid.blocked.shape == (20, 20)
    assert est.dist_to.shape == (1, 400)
    est = precompute(inst(size=(10, 7), waypoints=((5, 5, 0),), vehicles=((1, 1),), turn_radius=2.0))
    assert (est.grid.nx, est.grid.ny) == (5, 4)  # ceil(10/2), ceil(7/2)
    est = precompute(inst(size=(20, 20)), PrecomputeParams(cell_size=3.0))
    assert (est.grid.nx, est.grid.ny, est.grid.cell) == (7, 7, 3.0)
    assert est.warnings == ()


def test_coarsening_warning():
    i = inst(size=(200, 200), vehicles=((10, 10),), waypoints=((150, 150, 2.0),), turn_radius=0.01)
    est = precompute(i, PrecomputeParams(parallel=False))
    assert est.grid.cell == 0.5
    assert est.grid.n_cells <= 160_000
    assert est.warnings == ("grid coarsened: cell 0.01 -> 0.5 to stay under 160000 cells",)
    est = precompute(inst(size=(30, 10), waypoints=((15, 5, 0.0),)), PrecomputeParams(max_cells=50))
    assert est.grid.nx * est.grid.ny <= 50
    assert est.grid.cell >= 1.0 and len(est.warnings) == 1


def test_cell_cost_is_mean_of_samples():
    g = {"center": [7, 9], "height": 10.0, "sigma": [3, 2], "correlation": 0.4}
    i = inst(gaussians=[g])
    est = precompute(i, PrecomputeParams(samples=3))
    field = Field(i.cost)
    iy, ix = 8, 6
    s = (np.arange(3) + 0.5) / 3
    xs, ys = np.meshgrid(ix + s, iy + s)
    assert est.grid.cost[iy, ix] == pytest.approx(field.rate(xs, ys).mean(), rel=1e-12)


# ----------------------------------------------------------------------------- blocked cells


def square_touches_triangle(x0: float, y0: float, c: float, tri) -> bool:
    """Brute force: vertex in square, corner in triangle, or crossing edges."""
    corners = [(x0, y0), (x0 + c, y0), (x0 + c, y0 + c), (x0, y0 + c)]

    def in_tri(px, py):
        s = []
        for i in range(3):
            (ax, ay), (bx, by) = tri[i], tri[(i + 1) % 3]
            s.append((bx - ax) * (py - ay) - (by - ay) * (px - ax))
        return all(v >= 0 for v in s) or all(v <= 0 for v in s)

    def cross(p, q, r, s_):
        def orient(a, b, c_):
            return (b[0] - a[0]) * (c_[1] - a[1]) - (b[1] - a[1]) * (c_[0] - a[0])

        d1, d2 = orient(r, s_, p), orient(r, s_, q)
        d3, d4 = orient(p, q, r), orient(p, q, s_)
        return d1 * d2 <= 0 and d3 * d4 <= 0

    if any(x0 <= px <= x0 + c and y0 <= py <= y0 + c for px, py in tri):
        return True
    if any(in_tri(px, py) for px, py in corners):
        return True
    return any(
        cross(tri[i], tri[(i + 1) % 3], corners[k], corners[(k + 1) % 4]) for i in range(3) for k in range(4)
    )


def test_blocked_cells_match_brute_force():
    rng = np.random.default_rng(3)
    for _ in range(20):
        tri = [tuple(p) for p in rng.uniform(0, 12, (3, 2))]
        got = blocked_cells([tri], 1.0, 12, 12)
        want = np.array([[square_touches_triangle(ix, iy, 1.0, tri) for ix in range(12)] for iy in range(12)])
        assert np.array_equal(got, want)


def test_blocked_under_keepout_and_corner_touch():
    tri = ((4.5, 4.5), (9.5, 4.5), (7.0, 9.5))
    est = precompute(inst(keepouts=[tri]))
    b = est.grid.blocked
    assert b[6, 7]  # inside
    assert not b[0, 0] and not b[12, 7]
    # A tip that just pokes into a cell's corner blocks that cell.
    tip = ((3.02, 3.02), (1.0, 2.9), (2.9, 1.0))
    b = precompute(inst(keepouts=[tip], vehicles=((15, 2),))).grid.blocked
    assert b[3, 3]  # cell [3,4]x[3,4] is only touched near its corner
    assert not b[3, 4] and not b[4, 3]
    # Blocked cells have no edges: nothing is reachable from them.
    assert np.all(np.isinf(est.dist_to[0][est.grid.blocked.ravel()]))


# ----------------------------------------------------------------------------- estimates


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
    import wamp_cli.precompute as pre

    monkeypatch.setattr("wamp_cli.parallel.busy", lambda: False)  # fork even on a loaded machine
    i = random_instance(11, size=100.0, n_w=41, n_v=3)  # 10,000 cells x 41: big enough to fork
    assert pre._fork_split(41, 10_000, True) == 20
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
    nrm, off = _halfplanes(tris, 0.01)
    p = rng.uniform(0, 10, (400, 4))
    got = _segments_hit(p[:, 0], p[:, 1], p[:, 2], p[:, 3], nrm, off)
    want = [any(line_hits_triangle(*row, t, 0.01) for t in tris) for row in p]
    assert got.tolist() == want


def test_no_waypoints():
    est = precompute(inst(waypoints=()))
    assert est.fast_len.shape == (1, 0) and est.dist_to.shape == (0, 400)


@pytest.mark.parametrize("chunk", [None, 1000])
def test_cell_costs_match_the_rate_everywhere_for_every_kind_of_gaussian(monkeypatch, chunk) -> None:
    # Per-Gaussian boxes and a factored exponent must give what `Field.rate` gives at the same
    # points: wide, narrow (the overflow-proof branch), strongly correlated, off the map, at
    # its edge; in one block and in row chunks (a small `_MAX_POINTS`).
    from wamp_cli import precompute as P
    from wamp_cli.model import CostField

    if chunk is not None:
        monkeypatch.setattr(P, "_MAX_POINTS", chunk)
    cell, nx_, ny_, s = 0.8, 25, 23, 3
    off = (np.arange(s) + 0.5) / s * cell
    xs = (np.arange(nx_)[:, None] * cell + off).ravel()
    ys = (np.arange(ny_)[:, None] * cell + off).ravel()
    gs = [
        {"center": [7.0, 9.0], "height": 5.0, "sigma": [3.0, 1.5], "correlation": 0.6},
        {"center": [18.0, 2.0], "height": 2.0, "sigma": [0.4, 0.3], "correlation": -0.95},
        # Narrow in x, on a column of samples (else it adds exactly 0 everywhere).
        {"center": [float(xs[16]), 16.0], "height": 9.0, "sigma": [1e-120, 2.0]},
        {"center": [11.0, 6.0], "height": 4.0, "sigma": [2.0, 3.0], "correlation": 0.999995},
        {"center": [60.0, -40.0], "height": 50.0, "sigma": [5.0, 5.0]},  # off the map
        {"center": [0.0, 20.0], "height": 3.0, "sigma": [8.0, 0.7], "correlation": 0.3},
    ]
    f = Field(CostField.model_validate({"base": 0.5, "gaussians": gs}))
    assert list(f.axes_formula) == [False, False, True, True, False, False]
    want = f.rate(xs[None, :], ys[:, None]).reshape(ny_, s, nx_, s).mean(axis=(1, 3))
    got = P.cell_costs(f, cell, nx_, ny_, s)
    assert got.shape == (ny_, nx_)
    np.testing.assert_allclose(got, want, rtol=1e-13, atol=0)
    assert np.all(got >= 0.5)
