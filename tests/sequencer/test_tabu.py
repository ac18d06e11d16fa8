"""The tabu search end to end: optimality on small cases, constraints respected, determinism."""

from __future__ import annotations

import itertools
import math
import re

import numpy as np
import pytest

from wamp_cli.errors import ParamError
from wamp_cli.sequencer import SequencerParams, sequence, stn
from wamp_cli.sequencer.problem import build_problem
from wamp_cli.sequencer.state import State
from wamp_cli.stages import Assignment, Bounds

from ._cases import euclid

FAST = dict(max_iterations=300, stall_iterations=60)


def path_length(est, route) -> float:
    total, prev = 0.0, 0
    for j in route:
        total += float(est.fast_len[prev, j])
        prev = 1 + j
    return total


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("surrogate", ["min", "greedy"])
def test_finds_the_optimal_order_of_six_waypoints(seed: int, surrogate: str) -> None:
    rng = np.random.default_rng(seed)
    pts = [tuple(rng.uniform(0, 100, 2)) for _ in range(6)]
    inst, est = euclid([(50.0, 50.0)], pts)
    best = min(path_length(est, p) for p in itertools.permutations(range(6)))
    res = sequence(inst, est, params=SequencerParams(surrogate=surrogate, seed=seed, **FAST))
    assert res.assignment.unassigned == ()
    assert sorted(res.assignment.routes[0]) == list(range(6))
    assert path_length(est, res.assignment.routes[0]) == pytest.approx(best)
    assert res.objective == pytest.approx(best)


def test_tsp_return_stays_last_and_tour_is_optimal() -> None:
    rng = np.random.default_rng(3)
    cities = [tuple(rng.uniform(0, 100, 2)) for _ in range(6)]
    pts = [*cities, (50.0, 50.0)]  # the last waypoint returns to the start
    inst, est = euclid([(50.0, 50.0)], pts, relative=[(j, 6, 0.0, None) for j in range(6)])
    best = min(path_length(est, (*p, 6)) for p in itertools.permutations(range(6)))
    res = sequence(inst, est, params=SequencerParams(surrogate="min", **FAST))
    route = res.assignment.routes[0]
    assert route[-1] == 6 and sorted(route) == list(range(7))
    assert path_length(est, route) == pytest.approx(best)


def test_forbidden_vehicles_never_get_the_waypoint() -> None:
    rng = np.random.default_rng(5)
    pts = [tuple(rng.uniform(0, 100, 2)) for _ in range(10)]
    forbidden = {j: [0] for j in range(0, 10, 2)} | {j: [1] for j in range(1, 10, 4)}
    inst, est = euclid([(0.0, 0.0), (100.0, 100.0)], pts, forbidden=forbidden)
    res = sequence(inst, est, params=SequencerParams(**FAST))
    assert res.assignment.unassigned == ()
    for v, route in enumerate(res.assignment.routes):
        for j in route:
            assert v not in forbidden.get(j, [])


def test_window_reachable_by_one_vehicle_only_goes_to_it() -> None:
    # w0 must be reached by t = 15: only the vehicle starting 10 away (v1) can, although v0 is
    # nearer to everything else.
    pts = [(110.0, 0.0), (5.0, 0.0), (8.0, 3.0), (3.0, 6.0)]
    inst, est = euclid([(0.0, 0.0), (100.0, 0.0)], pts, windows={0: (0.0, 15.0)})
    res = sequence(inst, est, params=SequencerParams(**FAST))
    assert res.assignment.unassigned == ()
    assert 0 in res.assignment.routes[1]
    problem = build_problem(inst, est)
    assert stn.consistent(problem, State.from_assignment(res.assignment, 4))


def test_an_impossible_waypoint_stays_in_the_holding_list() -> None:
    pts = [(10.0, 0.0), (20.0, 0.0), (500.0, 500.0), (30.0, 10.0)]
    inst, est = euclid([(0.0, 0.0)], pts, windows={2: (0.0, 100.0)})  # 707 away, due by 100
    res = sequence(inst, est, params=SequencerParams(**FAST))
    assert res.assignment.unassigned == (2,)
    assert sorted(res.assignment.routes[0]) == [0, 1, 3]


def test_an_impossible_waypoint_does_not_hold_the_clock() -> None:
    pts = [(10.0, 0.0), (20.0, 0.0), (500.0, 500.0)]
    inst, est = euclid([(0.0, 0.0)], pts, windows={2: (0.0, 100.0)})
    res = sequence(inst, est, params=SequencerParams(time_limit=5.0, stall_seconds=0.05))
    assert res.assignment.unassigned == (2,)
    assert res.seconds < 2.0  # stopped by the stall rule: the rest is a full schedule


@pytest.mark.parametrize("surrogate", ["min", "greedy"])
def test_same_seed_and_max_iterations_give_the_same_assignment(surrogate: str) -> None:
    rng = np.random.default_rng(11)
    pts = [tuple(rng.uniform(0, 100, 2)) for _ in range(25)]
    windows = {j: (float(rng.uniform(0, 50)), float(rng.uniform(150, 400))) for j in range(0, 25, 3)}
    inst, est = euclid([(0.0, 0.0), (100.0, 0.0), (50.0, 100.0)], pts, windows=windows, makespan_weight=0.3)
    params = SequencerParams(surrogate=surrogate, seed=4, max_iterations=150, stall_iterations=40, free_rate=0.2)
    a = sequence(inst, est, params=params)
    b = sequence(inst, est, params=params)
    assert a.assignment == b.assignment
    assert a.objective == b.objective and a.iterations == b.iterations


def test_exact_relative_constraints_between_vehicles_hold() -> None:
    rng = np.random.default_rng(2)
    pts = [tuple(rng.uniform(0, 100, 2)) for _ in range(12)]
    # w0 and w1 are far apart (different vehicles); w1 exactly 5 after w0, w3 exactly 0 after w2.
    pts[0], pts[1] = (5.0, 5.0), (95.0, 95.0)
    rel = [(0, 1, 5.0, 5.0), (2, 3, 0.0, 0.0), (4, 5, -10.0, 30.0)]
    inst, est = euclid([(0.0, 0.0), (100.0, 100.0)], pts, relative=rel)
    res = sequence(inst, est, params=SequencerParams(**FAST))
    problem = build_problem(inst, est)
    state = State.from_assignment(res.assignment, 12)
    check = stn.check(problem, state)
    assert check.consistent and res.assignment.unassigned == ()
    at = {j: t for r, ts in zip(state.routes, check.times, strict=True) for j, t in zip(r, ts, strict=True)}
    # The STN's earliest times are a timetable that meets every constraint.
    assert at[1] - at[0] == pytest.approx(5.0)
    assert at[3] - at[2] == pytest.approx(0.0, abs=1e-9)
    assert -10.0 - 1e-9 <= at[5] - at[4] <= 30.0 + 1e-9


def test_nearest_neighbour_baseline() -> None:
    pts = [(10.0, 0.0), (30.0, 0.0), (20.0, 0.0), (100.0, 0.0)]
    inst, est = euclid([(0.0, 0.0)], pts)
    res = sequence(inst, est, params=SequencerParams(method="nn"))
    assert res.assignment.routes == ((0, 2, 1, 3),)
    assert res.objective == pytest.approx(100.0)


def test_initial_assignment_is_repaired_under_new_bounds() -> None:
    pts = [(10.0, 0.0), (20.0, 0.0), (30.0, 0.0)]
    inst, est = euclid([(0.0, 0.0)], pts, windows={1: (0.0, 25.0)})
    # The router found that w0 -> w1 really takes 40: w1 can no longer follow w0.
    bounds = Bounds().with_bound(0, 1 + 0, 1, 40.0)
    res = sequence(inst, est, bounds, SequencerParams(**FAST), initial=Assignment(((0, 1, 2),)))
    problem = build_problem(inst, est, bounds)
    assert stn.consistent(problem, State.from_assignment(res.assignment, 3))
    assert res.assignment.unassigned == ()
    assert res.assignment.routes[0].index(1) < res.assignment.routes[0].index(0)


def test_time_limit_and_deadline_are_respected() -> None:
    rng = np.random.default_rng(0)
    pts = [tuple(rng.uniform(0, 100, 2)) for _ in range(40)]
    inst, est = euclid([(0.0, 0.0)], pts)
    import time

    res = sequence(inst, est, params=SequencerParams(time_limit=10.0, stall_seconds=10.0), deadline=time.perf_counter() + 0.3)
    assert res.seconds < 0.3 + 0.2
    assert res.assignment.n_assigned > 0


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"tabu_tenure": 0}, "tabu_tenure: 0 must be at least 1"),
        ({"surrogate": "max"}, "surrogate: 'max' is not one of min, greedy, lp"),
        ({"method": "ga"}, "method: 'ga' is not one of auto, tabu, pyvrp, tour, nn"),
        ({"time_limit": 0.0}, "time_limit: 0.0 must be a positive number of seconds"),
        ({"max_iterations": -1}, "max_iterations: -1 must be a whole number >= 0"),
        ({"stall_seconds": 0.0}, "stall_seconds: 0.0 must be positive"),
        ({"stall_iterations": 0}, "stall_iterations: 0 must be at least 1"),
        ({"free_rate": math.inf}, "free_rate: inf must be a finite number >= 0"),
    ],
)
def test_params_check_themselves(kwargs, message) -> None:
    field = next(iter(kwargs))
    with pytest.raises(ParamError, match=re.escape(message)) as info:
        SequencerParams(**kwargs)
    assert info.value.field == field and info.value.value == kwargs[field]


def test_lp_surrogate_runs_when_the_timetable_exists() -> None:
    pytest.importorskip("wamp_cli.timetable")
    rng = np.random.default_rng(1)
    pts = [tuple(rng.uniform(0, 100, 2)) for _ in range(5)]
    inst, est = euclid([(0.0, 0.0), (100.0, 0.0)], pts, windows={0: (0.0, 200.0)})
    res = sequence(inst, est, params=SequencerParams(surrogate="lp", max_iterations=15, stall_iterations=5))
    assert res.assignment.unassigned == ()
    assert math.isfinite(res.objective)


def test_with_real_precompute_if_available() -> None:
    from wamp_cli import precompute as pre

    if not hasattr(pre, "precompute"):
        pytest.skip("precompute() is not available")
    from wamp_cli.model import Instance

    inst = Instance.model_validate(
        {
            "size": [60, 60],
            "vehicles": [
                {"id": "a", "start": [5, 5], "heading": 0, "speed": 10, "turn_radius": 2},
                {"id": "b", "start": [55, 55], "heading": 180, "speed": 12, "turn_radius": 2},
            ],
            "waypoints": [
                {"id": f"w{i}", "center": [float(x), float(y)], "radius": 1.0, "window": [0, 30]}
                for i, (x, y) in enumerate([(10, 50), (50, 10), (30, 30), (20, 20), (40, 45), (15, 35)])
            ],
            "relative": [{"from": "w0", "to": "w1", "min": 0.5}],
            "cost": {"base": 1.0, "gaussians": [{"center": [30, 30], "height": 5, "sigma": 8}]},
            "keepouts": [[[25, 5], [35, 5], [30, 15]]],
        }
    )
    est = pre.precompute(inst)
    res = sequence(inst, est, params=SequencerParams(**FAST))
    problem = build_problem(inst, est)
    assert stn.consistent(problem, State.from_assignment(res.assignment, 6))
    assert res.assignment.unassigned == ()


def test_on_steady_hears_a_standing_incumbent_again_and_again() -> None:
    # The planner forks its speculative router from `on_steady`; when the other core was busy
    # the first time, a later call must give it another chance with the same incumbent.
    from wamp_cli.sequencer import STEADY_ITERATIONS

    rng = np.random.default_rng(3)
    pts = [tuple(rng.uniform(0, 100, 2)) for _ in range(12)]
    inst, est = euclid([(0.0, 0.0), (100.0, 100.0)], pts)
    heard: list[Assignment] = []
    params = SequencerParams(surrogate="greedy", seed=1, max_iterations=400, stall_iterations=100)
    res = sequence(inst, est, params=params, on_steady=heard.append)
    assert heard, "a full schedule stood for 100 iterations at the end"
    assert all(a.unassigned == () for a in heard)
    # The final incumbent stood for the whole stall (100 iterations): it was heard at every
    # multiple of STEADY_ITERATIONS, 100 // 10 - 1 times and more (the stall ends the run).
    finals = [a for a in heard if a == res.assignment]
    assert len(finals) >= 100 // STEADY_ITERATIONS - 1
    # The same run without a listener gives the same answer: listening changes nothing.
    assert sequence(inst, est, params=params).assignment == res.assignment


def test_a_priced_search_left_short_goes_on_with_free_waiting() -> None:
    """Ten iterations insert at most ten of twenty waypoints; with waiting priced, a search that
    ends short gets a search with free waiting from its incumbent, and the priced search again
    from that one's answer when it scheduled more: about three times the work, more scheduled."""
    from dataclasses import replace

    from wamp_cli.generate import planted
    from wamp_cli.precompute import precompute

    inst, _ = planted(3, 20, 5)
    est = precompute(inst)
    params = SequencerParams(max_iterations=10, stall_iterations=10, time_limit=math.inf, method="tabu")
    free = sequence(inst, est, params=params)
    priced = sequence(inst, est, params=replace(params, free_rate=1.0))
    assert free.iterations == 10 and free.assignment.n_assigned <= 10
    assert priced.iterations > 20 and priced.assignment.n_assigned > free.assignment.n_assigned
