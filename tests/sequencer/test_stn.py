"""STN feasibility: the fast check against a slow, obvious Floyd-Warshall oracle."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.sequencer import stn
from wamp_cli.sequencer.problem import Problem, build_problem
from wamp_cli.sequencer.state import State
from wamp_cli.stages import Bounds

from ._cases import euclid


def oracle_consistent(problem: Problem, state: State, tol: float = 1e-7) -> bool:
    """Distance graph over the origin and every assigned waypoint; consistent iff no negative cycle.

    Edge x -> y with weight w encodes t(y) - t(x) <= w.
    """
    V = problem.n_vehicles
    pts = [j for r in state.routes for j in r]
    idx = {j: i + 1 for i, j in enumerate(pts)}
    n = len(pts) + 1
    d = np.full((n, n), np.inf)
    np.fill_diagonal(d, 0.0)

    def edge(x: int, y: int, w: float) -> None:
        d[x, y] = min(d[x, y], w)

    for v, r in enumerate(state.routes):
        prev = 0
        prev_node = v
        for j in r:
            lo = problem.t_min[v, prev_node, V + j]
            if not math.isfinite(lo):
                return False
            edge(idx[j], prev, -lo)  # t(j) - t(prev) >= lo
            prev, prev_node = idx[j], V + j
    for j in pts:
        edge(idx[j], 0, -problem.window_start[V + j])
        if math.isfinite(problem.window_end[V + j]):
            edge(0, idx[j], problem.window_end[V + j])
    for r in problem.relative:
        if r.a in idx and r.b in idx:
            if math.isfinite(r.hi):
                edge(idx[r.a], idx[r.b], r.hi)
            if math.isfinite(r.lo):
                edge(idx[r.b], idx[r.a], -r.lo)
    for k in range(n):
        d = np.minimum(d, d[:, k : k + 1] + d[k : k + 1, :])
    return bool(np.all(np.diag(d) >= -tol))


def random_case(rng: np.random.Generator):
    V = int(rng.integers(1, 4))
    W = int(rng.integers(2, 8))
    starts = [tuple(rng.uniform(0, 100, 2)) for _ in range(V)]
    points = [tuple(rng.uniform(0, 100, 2)) for _ in range(W)]
    windows = {}
    for j in range(W):
        if rng.random() < 0.5:
            a = float(rng.uniform(0, 150))
            windows[j] = (a, a + float(rng.uniform(0, 120))) if rng.random() < 0.7 else (a, None)
    rel = []
    for _ in range(int(rng.integers(0, 4))):
        a, b = rng.choice(W, size=2, replace=False)
        lo = float(rng.uniform(-60, 60)) if rng.random() < 0.8 else None
        hi = None if rng.random() < 0.3 else (lo if lo is not None and rng.random() < 0.3 else float((lo or -60) + rng.uniform(0, 80)))
        rel.append((int(a), int(b), lo, hi))
    inst, est = euclid(starts, points, windows=windows, relative=rel)
    bounds = Bounds()
    if rng.random() < 0.3:
        bounds = bounds.with_bound(0, 0, int(rng.integers(W)), float(rng.uniform(0, 200)))
    problem = build_problem(inst, est, bounds)
    # A random partial assignment.
    order = list(rng.permutation(W))
    routes: list[list[int]] = [[] for _ in range(V)]
    holding = []
    for j in order:
        if rng.random() < 0.2:
            holding.append(int(j))
        else:
            routes[int(rng.integers(V))].append(int(j))
    return problem, State(tuple(tuple(r) for r in routes), tuple(sorted(holding)))


def test_fast_check_equals_oracle_on_random_cases() -> None:
    rng = np.random.default_rng(7)
    agree = {True: 0, False: 0}
    for _ in range(600):
        problem, state = random_case(rng)
        want = oracle_consistent(problem, state)
        got = stn.check(problem, state)
        assert got.consistent == want, (state, problem.relative)
        agree[want] += 1
        if got.consistent:
            # The earliest times satisfy every constraint.
            assert_times_satisfy(problem, state, got.times)
        else:
            assert got.culprit is not None
    assert agree[True] > 50 and agree[False] > 50  # both outcomes exercised


def assert_times_satisfy(problem: Problem, state: State, times, tol: float = 1e-6) -> None:
    V = problem.n_vehicles
    at = {}
    for v, (r, ts) in enumerate(zip(state.routes, times, strict=True)):
        prev_t, prev_node = 0.0, v
        for j, t in zip(r, ts, strict=True):
            assert t >= prev_t + problem.t_min[v, prev_node, V + j] - tol
            assert problem.window_start[V + j] - tol <= t <= problem.window_end[V + j] + tol
            at[j] = t
            prev_t, prev_node = t, V + j
    for rel in problem.relative:
        if rel.a in at and rel.b in at:
            gap = at[rel.b] - at[rel.a]
            assert rel.lo - tol <= gap <= rel.hi + tol


def test_route_earliest_reports_the_first_missed_window() -> None:
    inst, est = euclid([(0, 0)], [(10, 0), (20, 0), (30, 0)], windows={0: (15, None), 1: (0, 24)})
    p = build_problem(inst, est)
    times, _, failed = stn.route_earliest(p, 0, (0, 1, 2))
    assert failed == 1 and times == [15.0]  # waits at w0 until 15, reaches w1 at 25 > 24
    times, prefix, failed = stn.route_earliest(p, 0, (1, 2))
    assert failed == -1 and times == [20.0, 30.0] and prefix == [20.0, 30.0]


def test_relative_constraint_across_vehicles() -> None:
    # w1 (vehicle 1, at t >= 50) exactly 10 after w0 (vehicle 0): w0 must wait until 40.
    inst, est = euclid([(0, 0), (0, 50)], [(10, 0), (0, 100)], windows={0: (0, 45)}, relative=[(0, 1, 10.0, 10.0)])
    p = build_problem(inst, est)
    res = stn.check(p, State(((0,), (1,)), ()))
    assert res.consistent
    assert res.times == ((40.0,), (50.0,))
    # With w0 due by 35 it cannot be.
    inst, est = euclid([(0, 0), (0, 50)], [(10, 0), (0, 100)], windows={0: (0, 35)}, relative=[(0, 1, 10.0, 10.0)])
    p = build_problem(inst, est)
    assert not stn.consistent(p, State(((0,), (1,)), ()))
    assert oracle_consistent(p, State(((0,), (1,)), ())) is False


def test_positive_cycle_is_inconsistent() -> None:
    # t1 - t0 >= 5 and t0 - t1 >= 5 at once.
    inst, est = euclid([(0, 0), (0, 1)], [(1, 0), (1, 1)], relative=[(0, 1, 5.0, None), (1, 0, 5.0, None)])
    p = build_problem(inst, est)
    state = State(((0,), (1,)), ())
    assert not stn.consistent(p, state)
    assert not oracle_consistent(p, state)


@pytest.mark.parametrize("last", [True, False])
def test_return_after_everything_is_implied_when_last(last: bool) -> None:
    pts = [(10, 0), (20, 0), (30, 0), (0, 0)]
    inst, est = euclid([(0, 0)], pts, relative=[(j, 3, 0.0, None) for j in range(3)])
    p = build_problem(inst, est)
    assert bool(p.pinned[3]) and not p.pinned[:3].any()
    route = (0, 1, 2, 3) if last else (0, 3, 1, 2)
    state = State((route,), ())
    assert stn.consistent(p, state) is last
    assert oracle_consistent(p, state) is last
