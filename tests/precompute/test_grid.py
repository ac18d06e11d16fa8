"""The grid: cell size, cell costs, blocked cells (paper, "Pre-computation")."""

from __future__ import annotations

import numpy as np
import pytest

from wamp_cli.geometry import Field
from wamp_cli.precompute import PrecomputeParams, precompute
from wamp_cli.precompute.grid import blocked_cells

from ._precompute_cases import inst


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


@pytest.mark.parametrize("chunk", [None, 1000])
def test_cell_costs_match_the_rate_everywhere_for_every_kind_of_gaussian(monkeypatch, chunk) -> None:
    # Per-Gaussian boxes and a factored exponent must give what `Field.rate` gives at the same
    # points: wide, narrow (the overflow-proof branch), strongly correlated, off the map, at
    # its edge; in one block and in row chunks (a small `MAX_POINTS`).
    from wamp_cli.model import CostField
    from wamp_cli.precompute import grid as P

    if chunk is not None:
        monkeypatch.setattr(P, "MAX_POINTS", chunk)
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
