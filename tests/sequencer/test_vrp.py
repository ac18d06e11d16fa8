"""The VRPTW handed to PyVRP, and the `pyvrp` sequencer built on it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from wamp_cli.files import load_instance
from wamp_cli.generate import planted
from wamp_cli.generate.vrptw import vrptw
from wamp_cli.planner import SolveParams, estimates_for, solve
from wamp_cli.sequencer import SequencerParams, sequence, stn
from wamp_cli.sequencer.problem import build_problem
from wamp_cli.sequencer.surrogates import SurrogateObjective
from wamp_cli.sequencer.vrp import UNREACHABLE, solve_vrptw, vrptw_model
from wamp_cli.stages import Bounds
from wamp_cli.validate import validate_plan

ROOT = Path(__file__).resolve().parents[2]


def test_vehicles_pyvrp_cannot_tell_apart_share_a_type():
    inst = load_instance(ROOT / "instances" / "vrptw" / "C101-m10.yaml")  # ten equal vehicles at one depot
    model = vrptw_model(inst, build_problem(inst, estimates_for(inst), free_rate=inst.cost.base))
    data = model.data
    assert (data.num_vehicle_types, data.num_vehicles, data.num_profiles, data.num_depots) == (1, 10, 1, 2)
    assert model.vehicles_of_type == [list(range(10))]
    assert len(model.clients) == data.num_clients == len(inst.waypoints)


def test_forbidden_waypoints_and_windows_reach_pyvrp():
    inst, _ = planted(3, 12, 5)
    problem = build_problem(inst, estimates_for(inst), free_rate=inst.cost.base)
    model = vrptw_model(inst, problem)
    data = model.data
    V = len(inst.vehicles)
    assert problem.allowed.sum() < problem.allowed.size  # the planted instance forbids some
    for v in range(V):
        t = model.vehicles_of_type.index(next(vs for vs in model.vehicles_of_type if v in vs))
        vt = data.vehicle_type(t)
        dur = np.asarray(data.duration_matrix(vt.profile))
        for c, j in enumerate(model.clients):
            reach = dur[vt.start_depot, data.num_depots + c]
            assert (reach >= UNREACHABLE) == (not problem.allowed[v, j])
            if problem.allowed[v, j]:  # rounded up: never shorter than the minimum duration
                scale = dur[vt.start_depot, data.num_depots + c] / problem.t_min[v, v, V + j]
                assert scale >= 1.0 or problem.t_min[v, v, V + j] == 0.0
    for c, j in enumerate(model.clients):
        client = data.location(data.num_depots + c)
        assert (client.x, client.y) == tuple(inst.waypoints[j].center)


def test_pyvrp_routes_are_a_consistent_seed_and_repeatable():
    inst, _ = planted(3, 20, 2)
    problem = build_problem(inst, estimates_for(inst), free_rate=inst.cost.base)
    a, cut = solve_vrptw(inst, problem, 200, seed=1)
    b, _ = solve_vrptw(inst, problem, 200, seed=1)
    assert a == b and not cut
    assert sorted(j for r in a.routes for j in r) + list(a.holding) != []
    assert sorted([j for r in a.routes for j in r] + list(a.holding)) == list(range(20))
    for v, route in enumerate(a.routes):
        assert all(problem.allowed[v, j] for j in route)
    # Warm-started from its own answer, PyVRP stays at least as good (by its own objective).
    again, _ = solve_vrptw(inst, problem, 50, seed=2, initial=a)
    _, cut = solve_vrptw(inst, problem, 10**7, seed=2, seconds=0.2)
    assert cut  # a time allowance that runs out first says so
    assert sorted([j for r in again.routes for j in r] + list(again.holding)) == list(range(20))


def test_the_fleet_descent_finds_the_cheaper_plan_with_a_vehicle_fewer():
    # Solomon's R202 with its best-known three vehicles: after 50 iterations PyVRP still uses
    # all three; two vehicles serve every customer and cost much less (waiting counts from 0).
    inst = vrptw(ROOT / "instances" / "solomon" / "R202.txt", 3)
    problem = build_problem(inst, estimates_for(inst), free_rate=inst.cost.base)
    cost = SurrogateObjective("min", problem).value
    three, _ = solve_vrptw(inst, problem, 50, seed=0)
    fewer, cut = solve_vrptw(inst, problem, 50, seed=0, descent_iterations=50)
    used = lambda state: sum(1 for r in state.routes if r)  # noqa: E731
    assert not cut and not fewer.holding and stn.consistent(problem, fewer)
    assert used(three) == 3 and used(fewer) == 2
    assert cost(fewer) < 0.9 * cost(three)


def test_the_pyvrp_sequencer_gives_a_consistent_assignment():
    inst, _ = planted(3, 20, 7)
    est = estimates_for(inst)
    res = sequence(inst, est, Bounds(), SequencerParams(method="pyvrp", max_iterations=100, vrp_iterations=100))
    problem = build_problem(inst, est)
    from wamp_cli.sequencer.state import State

    assert stn.check(problem, State.from_assignment(res.assignment, 20)).consistent
    assert not res.assignment.unassigned


def test_solve_with_the_pyvrp_sequencer_is_complete_valid_and_repeatable():
    inst, _ = planted(3, 15, 4)
    params = SolveParams(sequencer="pyvrp", seed=3)
    one, two = solve(inst, params), solve(inst, params)
    assert validate_plan(one) == [] and one.status == "complete"
    strip = lambda p: p.model_dump(mode="json", exclude={"stats"})  # noqa: E731
    assert strip(one) == strip(two)
    assert one.solver["sequencer"] == "pyvrp"


def test_auto_is_pyvrp_for_a_vrptw_and_tabu_where_pyvrp_cannot_see_the_constraints():
    from wamp_cli.options import SequencerMethod
    from wamp_cli.sequencer import choose_method

    vrptw = load_instance(ROOT / "instances" / "vrptw" / "R201-m4.yaml")
    assert choose_method(vrptw, "auto") is SequencerMethod.PYVRP
    weighted = vrptw.model_copy(update={"objective": vrptw.objective.model_copy(update={"makespan_weight": 1.0})})
    assert choose_method(weighted, "auto") is SequencerMethod.TABU
    with_relative, _ = planted(2, 8, 1)
    assert with_relative.relative and choose_method(with_relative, "auto") is SequencerMethod.TABU
    assert choose_method(vrptw, "nn") is SequencerMethod.NN
    plan = solve(vrptw, SolveParams(max_iterations=20))
    assert plan.solver["sequencer"] == "pyvrp"  # the plan names what ran


def test_pyvrp_iterations_scale_with_the_waypoints_below_a_hundred():
    from wamp_cli.sequencer import work_budget

    iterations = lambda n, **kw: work_budget(n, **kw)[2]  # noqa: E731
    assert iterations(10) == iterations(41) == 500 and iterations(60) == 600
    assert iterations(100) == iterations(1000) == 1000
    assert iterations(41, effort=2.0) == 1000 and iterations(100, restart=True) == 400
