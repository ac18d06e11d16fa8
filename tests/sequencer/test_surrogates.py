"""Surrogates on hand-computed cases, greedy against an LP oracle, lp against greedy."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import linprog

from wamp_cli.model import Instance
from wamp_cli.sequencer.problem import build_problem
from wamp_cli.sequencer.state import State
from wamp_cli.sequencer.surrogates import SurrogateObjective, evaluate, greedy_route, min_route
from wamp_cli.stages import Assignment

from ._cases import euclid, make_estimates


def two_leg_case(*, windows=None, makespan_weight: float = 0.0, speed: float = 1.0):
    """start -> w0 -> w1. Leg A (start->w0): fast 10 @ 50, cheap 20 @ 20 (slope 3).
    Leg B (w0->w1): fast 10 @ 30, cheap 30 @ 10 (slope 1)."""
    inf = math.inf
    # rows: node 0 (start), node 1 (w0), node 2 (w1); columns: w0, w1
    fast_len = np.array([[10, 20], [inf, 10], [10, inf]], dtype=float) * speed
    fast_int = np.array([[50, 60], [inf, 30], [30, inf]], dtype=float) * speed
    cheap_len = np.array([[20, 40], [inf, 30], [30, inf]], dtype=float) * speed
    cheap_int = np.array([[20, 30], [inf, 10], [10, inf]], dtype=float) * speed
    est = make_estimates(1, 2, fast_len, fast_int=fast_int, cheap_len=cheap_len, cheap_int=cheap_int, speeds=[speed])
    inst = Instance.model_validate(
        {
            "size": [100, 100],
            "vehicles": [{"id": "v", "start": [0, 0], "heading": 0, "speed": speed, "turn_radius": 1}],
            "waypoints": [
                {"id": "w0", "center": [10, 0], "radius": 0, "window": list((windows or {}).get(0, (0, None)))},
                {"id": "w1", "center": [20, 0], "radius": 0, "window": list((windows or {}).get(1, (0, None)))},
            ],
            "cost": {"base": 1},
            "objective": {"makespan_weight": makespan_weight},
        }
    )
    return inst, est


@pytest.mark.parametrize("speed", [1.0, 2.0])
def test_min_is_the_sum_of_cheapest_costs(speed: float) -> None:
    inst, est = two_leg_case(speed=speed)
    p = build_problem(inst, est)
    assert min_route(p, 0, (0, 1)) == (30.0, 50.0)  # costs 20 + 10, durations 20 + 30
    assert evaluate("min", inst, est, Assignment(((0, 1),))) == 30.0


def test_min_waits_for_windows_and_charges_makespan() -> None:
    inst, est = two_leg_case(windows={1: (70, None)}, makespan_weight=2.0)
    p = build_problem(inst, est, free_rate=0.5)
    cost, end = min_route(p, 0, (0, 1))
    assert end == 70.0 and cost == 30.0 + 0.5 * 20.0
    assert SurrogateObjective("min", p)(State(((0, 1),), ())) == cost + 2.0 * 70.0


def test_greedy_gives_slack_to_the_best_slope_first() -> None:
    # w1 is due by 35: the total is at most 35, at least 20; the steep leg A takes its full 20.
    inst, est = two_leg_case(windows={1: (0, 35)})
    p = build_problem(inst, est)
    cost, end = greedy_route(p, 0, (0, 1))
    assert end == 35.0
    assert cost == pytest.approx(20.0 + (30.0 - 1.0 * 5.0))  # A at its cheapest, B gets 15
    # The min estimate ignores that the window forbids B's cheapest path.
    assert min_route(p, 0, (0, 1))[0] == 30.0


def test_greedy_weighs_makespan_against_slopes() -> None:
    # Weight 2 lies between the slopes: A (3) is lengthened, B (1) is not.
    inst, est = two_leg_case(makespan_weight=2.0)
    p = build_problem(inst, est)
    cost, end = greedy_route(p, 0, (0, 1))
    assert (cost, end) == (pytest.approx(50.0), pytest.approx(30.0))
    assert SurrogateObjective("greedy", p)(State(((0, 1),), ())) == pytest.approx(50.0 + 2.0 * 30.0)


def test_every_surrogate_is_inf_when_infeasible() -> None:
    inst, est = two_leg_case(windows={1: (0, 15)})  # w1 cannot be reached by 15
    p = build_problem(inst, est)
    for kind in ("min", "greedy"):
        assert SurrogateObjective(kind, p)(State(((0, 1),), ())) == math.inf
    assert greedy_route(p, 0, (0, 1))[0] == math.inf
    assert min_route(p, 0, (0, 1))[0] == math.inf


def lp_oracle(p, v: int, route: tuple[int, ...]) -> float:
    """The per-vehicle timetable LP: durations split into reduction and free time."""
    V = p.n_vehicles
    nodes = [v] + [V + j for j in route]
    m = len(route)
    c, bounds, const = [], [], 0.0
    for k in range(1, m + 1):
        a, b = nodes[k - 1], nodes[k]
        t0, tc = p.t_min[v, a, b], p.t_cheap_est[v, a, b]
        c += [-p.slope[v, a, b], p.free_rate]
        bounds += [(0.0, max(0.0, tc - t0)), (max(0.0, t0 - tc), None)]
        const += p.c_fast[v, a, b]
    # t_k = sum_{i<=k} (tmin_i + red_i + free_i)
    A, ub = [], []
    base = np.cumsum([p.t_min[v, nodes[k - 1], nodes[k]] for k in range(1, m + 1)])
    for k in range(m):
        row = np.zeros(2 * m)
        row[: 2 * (k + 1)] = 1.0
        n = nodes[k + 1]
        if math.isfinite(p.window_end[n]):
            A.append(row.copy())
            ub.append(p.window_end[n] - base[k])
        A.append(-row)
        ub.append(base[k] - p.window_start[n])
    cost_vec = np.array(c) + p.makespan_weight  # the end time is the sum of all durations
    res = linprog(cost_vec, A_ub=np.array(A), b_ub=np.array(ub), bounds=bounds, method="highs")
    assert res.status in (0, 2)
    if res.status == 2:
        return math.inf
    return float(res.fun) + const + p.makespan_weight * base[-1]


@pytest.mark.parametrize("seed", range(40))
def test_greedy_is_optimal_for_one_vehicle(seed: int) -> None:
    """Theorem 2: without relative constraints the greedy allocation is optimal (here: the LP)."""
    rng = np.random.default_rng(seed)
    W = int(rng.integers(1, 7))
    pts = [tuple(rng.uniform(0, 100, 2)) for _ in range(W)]
    windows = {}
    t = 0.0
    for j in range(W):
        t += float(rng.uniform(10, 120))
        if rng.random() < 0.7:
            windows[j] = (max(0.0, t - float(rng.uniform(0, 80))), t + float(rng.uniform(0, 60)))
    mw = float(rng.choice([0.0, 0.4, 1.5]))
    inst, est = euclid([(0, 0)], pts, windows=windows, makespan_weight=mw)
    fl = est.fast_len
    cl = fl * rng.uniform(1.0, 2.5, fl.shape)
    fi = fl * rng.uniform(1.5, 4.0, fl.shape)
    ci = fl * rng.uniform(0.5, 1.5, fl.shape)
    est = make_estimates(1, W, fl, fast_int=fi, cheap_len=cl, cheap_int=ci)
    p = build_problem(inst, est, free_rate=float(rng.choice([0.0, 0.3])))
    route = tuple(range(W))
    cost, end = greedy_route(p, 0, route)
    want = lp_oracle(p, 0, route)
    if math.isinf(want):
        assert math.isinf(cost)
    else:
        assert cost + mw * end == pytest.approx(want, rel=1e-7, abs=1e-6)


def _timetable():
    try:
        from wamp_cli.timetable import solve_timetable
    except ImportError:  # pragma: no cover - the timetable stage is written separately
        return None
    return solve_timetable


@pytest.mark.parametrize("seed", range(8))
def test_lp_equals_greedy_without_relative_constraints(seed: int) -> None:
    solve_timetable = _timetable()
    if solve_timetable is None:
        pytest.skip("wamp_cli.timetable.solve_timetable is not available")
    rng = np.random.default_rng(100 + seed)
    V = 1 + seed % 3
    W = 6
    starts = [tuple(rng.uniform(0, 100, 2)) for _ in range(V)]
    pts = [tuple(rng.uniform(0, 100, 2)) for _ in range(W)]
    windows = {j: (float(rng.uniform(0, 60)), float(rng.uniform(150, 300))) for j in range(W) if rng.random() < 0.5}
    mw = 0.7 if V == 1 else 0.0  # the shared makespan is only per-vehicle with one vehicle
    inst, est = euclid(starts, pts, windows=windows, makespan_weight=mw)
    fl = est.fast_len
    est = make_estimates(V, W, fl, fast_int=fl * 3.0, cheap_len=fl * rng.uniform(1.1, 2.0, fl.shape), cheap_int=fl)
    routes = [[] for _ in range(V)]
    for j in range(W):
        routes[j % V].append(j)
    asg = Assignment(tuple(tuple(r) for r in routes))
    p = build_problem(inst, est, free_rate=0.2)
    state = State.from_assignment(asg, W)
    greedy = SurrogateObjective("greedy", p)(state)
    lp = SurrogateObjective("lp", p, instance=inst, estimates=est)(state)
    tt = solve_timetable(inst, est, asg, method="lp", free_rate=0.2)
    assert lp == pytest.approx(tt.objective)
    if math.isinf(greedy):
        assert math.isinf(lp)
    else:
        assert greedy == pytest.approx(lp, rel=1e-6, abs=1e-6)
