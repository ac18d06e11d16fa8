"""The compiled searches against scipy's Dijkstra on the same graphs."""

import math

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra as scipy_dijkstra

from wamp_cli.precompute import searches as dj

MOVES = [(dy, dx) for dy in (-1, 0, 1) for dx in (-1, 0, 1) if dy or dx]


def grid_graph(free, cost, cell, by_cost):
    """The pre-computation's grid as an explicit sparse graph (scipy's input)."""
    ny, nx = free.shape
    rows, cols, vals = [], [], []
    for y in range(ny):
        for x in range(nx):
            if not free[y, x]:
                continue
            for dy, dx in MOVES:
                v, u = y + dy, x + dx
                if not (0 <= v < ny and 0 <= u < nx) or not free[v, u]:
                    continue
                if dy and dx and not (free[y, u] and free[v, x]):
                    continue
                length = cell * (math.sqrt(2.0) if dy and dx else 1.0)
                w = length * 0.5 * (cost[y, x] + cost[v, u]) if by_cost else length
                rows.append(y * nx + x)
                cols.append(v * nx + u)
                vals.append(w)
    n = ny * nx
    return coo_matrix((vals, (rows, cols)), shape=(n, n)).tocsr()


def world(seed, ny=23, nx=31, p_block=0.2, decades=0.5):
    rng = np.random.default_rng(seed)
    free = rng.uniform(size=(ny, nx)) >= p_block
    cost = 10.0 ** (decades * rng.uniform(size=(ny, nx)))  # from 1 to 10**decades
    n_goals = 4
    goals = []
    for _ in range(n_goals):
        k = rng.integers(1, 4)
        goals.append(np.unique(rng.choice(ny * nx, size=k, replace=False)).astype(np.int64))
    return free, cost, goals


def run(free, cost, cell, goals, by_cost):
    ks = np.arange(len(goals))
    n = free.size
    out = (np.empty((ks.size, n)), np.empty((ks.size, n), np.int32), np.empty((ks.size, n)))
    dj.grid_search(free, cost, cell, tuple(goals), ks, by_cost, out)
    return out


def check_against_scipy(free, cost, cell, goals, by_cost):
    dist, pred, other = run(free, cost, cell, goals, by_cost)
    graph = grid_graph(free, cost, cell, by_cost)
    other_graph = grid_graph(free, cost, cell, not by_cost)
    n = free.size
    for r, g in enumerate(goals):
        want = scipy_dijkstra(graph, directed=True, indices=g, min_only=True)
        want[g] = 0.0
        np.testing.assert_array_equal(np.isfinite(dist[r]), np.isfinite(want))
        fin = np.isfinite(want)
        np.testing.assert_array_equal(dist[r][fin], want[fin])  # bit for bit
        # Each cell's next cell is a neighbour one edge nearer the goal set, and `other` sums
        # the other weight along that path.
        for c in np.flatnonzero(fin):
            p = pred[r, c]
            if c in g:
                assert p == -1 and dist[r, c] == 0.0 and other[r, c] == 0.0
                continue
            assert p >= 0
            assert dist[r, p] + graph[p, c] == pytest.approx(dist[r, c], rel=1e-13)
            assert other[r, p] + other_graph[p, c] == pytest.approx(other[r, c], rel=1e-12)
        assert np.all(pred[r][~fin] == -1) and np.all(np.isinf(other[r][~fin]))
        assert pred[r].max() < n


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("by_cost", [False, True])
def test_bucket_search_matches_scipy(seed, by_cost):
    free, cost, goals = world(seed)
    check_against_scipy(free, cost, 0.7, goals, by_cost)


@pytest.mark.parametrize("seed", range(3))
def test_heap_search_matches_scipy_when_the_weights_spread_too_far(seed):
    # A base rate a million times below the peaks: too many buckets, so the heap is used.
    free, cost, goals = world(10 + seed, decades=6.0)
    lo, hi = cost[free].min(), cost[free].max()
    assert math.sqrt(2) * hi / lo > dj.MAX_BUCKETS
    check_against_scipy(free, cost, 1.3, goals, True)


def test_both_queues_give_the_same_distances(monkeypatch):
    free, cost, goals = world(7, ny=40, nx=40, p_block=0.15)
    bucket = run(free, cost, 1.0, goals, True)
    monkeypatch.setattr(dj, "MAX_BUCKETS", 0)
    heap = run(free, cost, 1.0, goals, True)
    np.testing.assert_array_equal(bucket[0], heap[0])


def test_blocked_goal_cell_leads_nowhere():
    free = np.ones((5, 6), dtype=bool)
    free[2, 3] = False
    cost = np.ones((5, 6))
    goal = np.array([2 * 6 + 3], dtype=np.int64)
    dist, pred, _ = run(free, cost, 1.0, [goal], False)
    assert dist[0, goal[0]] == 0.0 and pred[0, goal[0]] == -1
    assert np.all(np.isinf(np.delete(dist[0], goal[0])))


def test_no_corner_cutting():
    # Two blocked cells on a diagonal: the other diagonal may not squeeze between them.
    free = np.ones((2, 2), dtype=bool)
    free[0, 1] = free[1, 0] = False
    dist, _, _ = run(free, np.ones((2, 2)), 1.0, [np.array([0], dtype=np.int64)], False)
    assert np.isinf(dist[0, 3])


def test_graph_search_matches_scipy():
    rng = np.random.default_rng(3)
    m = 60
    w = np.where(rng.uniform(size=(m, m)) < 0.15, rng.uniform(0.1, 5.0, size=(m, m)), np.inf)
    w = np.minimum(w, w.T)
    np.fill_diagonal(w, np.inf)
    sources = np.array([0, 5, 17])
    dist, pred = dj.graph_search(w, sources)
    finite = np.where(np.isfinite(w), w, 0.0)
    want, want_pred = scipy_dijkstra(finite, directed=True, indices=sources, return_predecessors=True)
    np.testing.assert_allclose(dist, want, rtol=1e-13)
    np.testing.assert_array_equal(pred, want_pred)  # continuous weights: no ties


def test_far_out_rounding_does_not_lose_cells():
    # A 1-row corridor of costly cells then cheap ones (found by a reviewer): 144,307 cells out,
    # 1e8 bucket widths from the goal, nd's rounding exceeds the width's margin and a relaxed
    # cell lands in the bucket being drained; it used to be dropped (every cell beyond: inf).
    from scipy.sparse import diags

    cell = (46976204 + 0.4) / 2**26
    c = np.full(147_000, 700.0)
    c[143_000:] = 1.0
    c[1] = 650.3999102251463
    out = run(np.ones((1, c.size), bool), c[None, :], cell, [np.array([0], np.int64)], True)
    w = cell * 0.5 * (c[:-1] + c[1:])
    want = scipy_dijkstra(diags([w, w], [1, -1], shape=(c.size, c.size), format="csr"), indices=0)
    np.testing.assert_array_equal(out[0][0], want)


def test_bad_inputs_are_refused():
    free, cost = np.ones((3, 3), bool), np.ones((3, 3))
    out = (np.empty((1, 9)), np.empty((1, 9), np.int32), np.empty((1, 9)))
    ks = np.zeros(1, np.int64)
    for goals, c, cell in (
        ((np.array([4, 4], np.int64),), cost, 1.0),  # a goal cell twice
        ((np.array([9], np.int64),), cost, 1.0),  # outside the grid
        ((np.array([4], np.int64),), np.ones((2, 3)), 1.0),  # costs of another shape
        ((np.array([4], np.int64),), np.full((3, 3), np.inf), 1.0),  # infinite costs
        ((np.array([4], np.int64),), cost, 0.0),  # no cell size
    ):
        with pytest.raises(ValueError):
            dj.grid_search(free, c, cell, goals, ks, True, out)
