"""Grid A* (paper, "Finding a Path"): against a networkx oracle, and the deadline pruning."""

from __future__ import annotations

import heapq
import math

import networkx as nx
import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from wamp_cli.router.grid_astar import AStarStatus, GridSearch
from wamp_cli.stages import Grid

from ._router_support import grid_edges

SQRT2 = math.sqrt(2.0)


def random_grid(nx_: int, ny: int, seed: int, p_block: float = 0.2, cell: float = 1.0) -> Grid:
    rng = np.random.default_rng(seed)
    cost = rng.uniform(1.0, 10.0, (ny, nx_))
    blocked = rng.uniform(size=(ny, nx_)) < p_block
    return Grid(cell=cell, nx=nx_, ny=ny, cost=cost, blocked=blocked)


def maps_to(grid: Grid, goals: list[int]) -> tuple[np.ndarray, np.ndarray]:
    """dist_to and cost_to by Dijkstra from the goal cells (the pre-computation's maps)."""
    e = grid_edges(grid.nx, grid.ny, grid.blocked, grid.cost, grid.cell, set(goals))
    n = grid.nx * grid.ny
    out = []
    for col in (2, 3):
        m = coo_matrix((e[:, col], (e[:, 1].astype(int), e[:, 0].astype(int))), shape=(n, n))
        out.append(dijkstra(m.tocsr(), directed=True, indices=goals, min_only=True))
    return out[0], out[1]


def nx_graph(grid: Grid, goals: list[int]) -> nx.DiGraph:
    g = nx.DiGraph()
    for a, b, ln, c in grid_edges(grid.nx, grid.ny, grid.blocked, grid.cost, grid.cell, set(goals)):
        g.add_edge(int(a), int(b), length=float(ln), cost=float(c))
    for t in goals:
        g.add_edge(int(t), "sink", length=0.0, cost=0.0)
    return g


@pytest.mark.parametrize("seed", range(12))
def test_unconstrained_equals_networkx(seed):
    grid = random_grid(9 + seed % 4, 7 + seed % 3, seed)
    rng = np.random.default_rng(100 + seed)
    free = np.flatnonzero(~grid.blocked.ravel())
    goals = sorted(int(c) for c in rng.choice(free, size=2, replace=False))
    start = int(rng.choice([c for c in free if c not in goals]))
    dist_to, cost_to = maps_to(grid, goals)
    res = GridSearch(grid).astar(start, goals, cost_to, dist_to)
    g = nx_graph(grid, goals)
    if not nx.has_path(g, start, "sink"):
        assert res.status is AStarStatus.NO_PATH
        return
    want = nx.astar_path_length(g, start, "sink", weight="cost")
    assert res.status is AStarStatus.FOUND
    assert res.cost == pytest.approx(want, rel=1e-12)
    assert res.cost == pytest.approx(cost_to[start], rel=1e-12)
    # The path is a real grid path: 8-neighbour steps, no blocked cells, no corner cutting.
    cells = res.cells
    assert cells[0] == start and cells[-1] in goals
    total = 0.0
    for a, b in zip(cells, cells[1:], strict=False):
        assert g.has_edge(a, b)
        total += g[a][b]["cost"]
    assert total == pytest.approx(res.cost, rel=1e-12)


def test_exact_heuristic_expands_only_the_path():
    grid = random_grid(40, 40, 3, p_block=0.0)
    goals = [39 * 40 + 39]
    dist_to, cost_to = maps_to(grid, goals)
    res = GridSearch(grid).astar(0, goals, cost_to, dist_to)
    assert res.found
    assert res.expanded <= 3 * len(res.cells)


def test_no_corner_cutting():
    cost = np.ones((2, 2))
    blocked = np.array([[False, True], [False, False]])  # cell 1 (x=1, y=0) blocked
    grid = Grid(cell=1.0, nx=2, ny=2, cost=cost, blocked=blocked)
    dist_to, cost_to = maps_to(grid, [3])
    res = GridSearch(grid).astar(0, [3], cost_to, dist_to)
    assert res.cells == (0, 2, 3)  # not the diagonal 0 -> 3 past the blocked cell
    assert res.length == pytest.approx(2.0)


def constrained_oracle(grid: Grid, start: int, goals: set[int], budget: float) -> float:
    """Cheapest cost among grid paths of length <= budget: Dijkstra on (cell, #straight, #diag)."""
    g = nx_graph(grid, sorted(goals))
    best: dict[tuple[int, int, int], float] = {}
    heap = [(0.0, start, 0, 0)]
    while heap:
        c, a, ns, nd = heapq.heappop(heap)
        if (a, ns, nd) in best:
            continue
        best[(a, ns, nd)] = c
        if a in goals:
            return c
        for b in g.successors(a):
            if b == "sink":
                continue
            ed = g[a][b]
            diag = ed["length"] > 1.2 * grid.cell
            s2, d2 = ns + (0 if diag else 1), nd + (1 if diag else 0)
            if grid.cell * (s2 + SQRT2 * d2) > budget + 1e-9:
                continue
            if (b, s2, d2) not in best:
                heapq.heappush(heap, (c + ed["cost"], b, s2, d2))
    return math.inf


def test_deadline_finds_faster_costlier_path():
    # A cheap detour around an expensive band; the direct way is short but costly.
    nx_, ny = 15, 9
    cost = np.ones((ny, nx_))
    cost[:, 5:10] = 30.0
    cost[7:, 5:10] = 1.0  # cheap corridor along the top
    grid = Grid(cell=1.0, nx=nx_, ny=ny, cost=cost, blocked=np.zeros((ny, nx_), bool))
    start, goal = 2 * nx_ + 1, 2 * nx_ + 13
    dist_to, cost_to = maps_to(grid, [goal])
    s = GridSearch(grid)
    cheap = s.astar(start, [goal], cost_to, dist_to)
    assert cheap.length > dist_to[start] + 2.0  # the cheapest path detours
    budget = dist_to[start] + 1.0
    fast = s.astar(start, [goal], cost_to, dist_to, budget=budget)
    assert fast.found
    assert fast.length <= budget + 1e-9
    assert fast.cost > cheap.cost
    assert fast.cost == pytest.approx(constrained_oracle(grid, start, {goal}, budget), rel=1e-12)


@pytest.mark.parametrize("seed", range(6))
def test_constrained_equals_oracle(seed):
    grid = random_grid(8, 7, 50 + seed, p_block=0.1)
    rng = np.random.default_rng(seed)
    free = np.flatnonzero(~grid.blocked.ravel())
    goal = int(free[-1])
    start = int(free[0])
    dist_to, cost_to = maps_to(grid, [goal])
    if not math.isfinite(dist_to[start]):
        pytest.skip("unreachable draw")
    s = GridSearch(grid)
    cheap = s.astar(start, [goal], cost_to, dist_to)
    for frac in (0.0, 0.3, 0.7):
        budget = dist_to[start] + frac * (cheap.length - dist_to[start]) + rng.uniform(0, 0.01)
        res = s.astar(start, [goal], cost_to, dist_to, budget=budget)
        want = constrained_oracle(grid, start, {goal}, budget)
        assert res.found
        assert res.length <= budget + 1e-9
        assert res.cost == pytest.approx(want, rel=1e-12)


def test_statuses():
    grid = random_grid(6, 6, 1, p_block=0.0)
    dist_to, cost_to = maps_to(grid, [35])
    s = GridSearch(grid)
    assert s.astar(-1, [35], cost_to, dist_to).status is AStarStatus.BAD_START
    assert s.astar(0, [], cost_to, dist_to).status is AStarStatus.NO_GOAL
    r = s.astar(35, [35], cost_to, dist_to)
    assert r.status is AStarStatus.START_IS_GOAL and r.cells == (35,) and r.length == 0.0
    assert s.astar(0, [35], cost_to, dist_to, budget=1.0).status is AStarStatus.NO_PATH
    wall = grid.blocked.copy()
    wall[:, 3] = True
    g2 = Grid(cell=1.0, nx=6, ny=6, cost=grid.cost, blocked=wall)
    d2, c2 = maps_to(g2, [35])
    assert GridSearch(g2).astar(0, [35], c2, d2).status is AStarStatus.NO_PATH
    # An inexact (zero) heuristic with a tiny cap runs out of expansions.
    zero = np.zeros(36)
    assert s.astar(0, [35], zero, None, max_expansions=3).status is AStarStatus.LIMIT


def test_descend_follows_the_fastest_path():
    grid = random_grid(12, 10, 7, p_block=0.15)
    free = np.flatnonzero(~grid.blocked.ravel())
    goal, start = int(free[-1]), int(free[0])
    dist_to, cost_to = maps_to(grid, [goal])
    s = GridSearch(grid)
    fast = s.descend(start, [goal], dist_to)
    if not math.isfinite(dist_to[start]):
        assert not fast.found
        return
    assert fast.found and fast.length == pytest.approx(dist_to[start], rel=1e-12)
    cheap = s.descend(start, [goal], cost_to, by_cost=True)
    assert cheap.cost == pytest.approx(cost_to[start], rel=1e-12)


def test_label_gap_stays_within_budget():
    grid = random_grid(20, 16, 9, p_block=0.1)
    free = np.flatnonzero(~grid.blocked.ravel())
    goal, start = int(free[-1]), int(free[0])
    dist_to, cost_to = maps_to(grid, [goal])
    s = GridSearch(grid)
    cheap = s.astar(start, [goal], cost_to, dist_to)
    budget = dist_to[start] + 0.3 * (cheap.length - dist_to[start])
    exact = s.astar(start, [goal], cost_to, dist_to, budget=budget)
    gap = s.astar(start, [goal], cost_to, dist_to, budget=budget, delta=1.0)
    assert gap.found and gap.length <= budget + 1e-9
    assert gap.cost >= exact.cost - 1e-9 and gap.expanded <= exact.expanded
