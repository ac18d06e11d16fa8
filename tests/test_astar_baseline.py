"""The paper's unified A* baseline (Figure 1c): solved plans are contract-exact, limits give up cleanly."""

from __future__ import annotations

import math

import pytest

from wamp_cli.astar_baseline import STATE_BYTES, BaselineStatus, motion_primitives, solve_astar
from wamp_cli.generate import planted
from wamp_cli.geometry import Seg
from wamp_cli.geometry.keepout import segment_hits_triangle
from wamp_cli.model import Instance
from wamp_cli.validate import validate_plan


def _inst(waypoints, *, size=(40.0, 40.0), start=(5.0, 20.0), heading=0.0, gaussians=(), keepouts=(),
          vehicles=None, relative=()):  # fmt: skip
    data = {
        "size": list(size),
        "vehicles": vehicles
        or [{"id": "uav1", "start": list(start), "heading": heading, "speed": 100.0, "turn_radius": 1.0}],
        "waypoints": waypoints,
        "cost": {"base": 1.0, "gaussians": list(gaussians)},
        "keepouts": [list(map(list, t)) for t in keepouts],
        "relative": list(relative),
    }
    return Instance.model_validate(data)


def _valid_complete(res):
    violations = validate_plan(res.plan)
    assert violations == [], [str(v) for v in violations[:5]]
    assert res.status is BaselineStatus.SOLVED, res.message
    assert res.plan.status == "complete"
    assert res.plan.unassigned == ()
    # A*'s own cost (fast quadrature) agrees with the exactly recomputed plan cost.
    assert res.cost == pytest.approx(res.plan.cost, rel=1e-7)


def test_primitive_end_poses_match_the_contract_geometry():
    prims = motion_primitives(0.3, 1.3, 1.1, 2.0)
    for k in range(8):
        theta = 0.3 + k * math.pi / 4
        for p in prims[k]:
            end = Seg(2.0, 3.0, theta, p.length, p.turn, p.radius).end()
            assert end.x == pytest.approx(2.0 + p.dx, abs=1e-12)
            assert end.y == pytest.approx(3.0 + p.dy, abs=1e-12)
            assert end.theta == pytest.approx(0.3 + (k + p.turn) * math.pi / 4, abs=1e-12)


def test_one_waypoint_straight_ahead():
    inst = _inst([{"id": "w1", "center": [25.0, 20.0], "radius": 1.0}])
    res = solve_astar(inst)
    _valid_complete(res)
    vp = res.plan.vehicles[0]
    assert all(s.type == "line" for s in vp.path)
    assert sum(s.length for s in vp.path) == pytest.approx(19.0, abs=1e-9)  # stops at the circle
    assert res.expanded < 100
    assert res.h_start <= res.cost + 1e-12
    assert "solved" in res.message


@pytest.mark.parametrize("heuristic", ["paper", "euclid"])
def test_three_waypoints_with_costs_solve_validly(heuristic):
    inst = _inst(
        [
            {"id": "a", "center": [15.0, 26.0], "radius": 1.5},
            {"id": "b", "center": [24.0, 16.0], "radius": 1.0},
            {"id": "c", "center": [12.0, 12.0], "radius": 1.0},
        ],
        gaussians=[{"center": [17.0, 19.0], "height": 4.0, "sigma": 4.0}],
    )
    res = solve_astar(inst, heuristic=heuristic)
    _valid_complete(res)
    assert {v.waypoint for v in res.plan.vehicles[0].visits} == {"a", "b", "c"}
    assert res.h_start <= res.cost + 1e-12


def test_two_waypoints_behind_the_start_need_turns():
    inst = _inst(
        [{"id": "a", "center": [5.0, 30.0], "radius": 1.0}, {"id": "b", "center": [3.0, 10.0], "radius": 1.0}],
        start=(10.0, 20.0),
    )
    res = solve_astar(inst)
    _valid_complete(res)
    arcs = [s for s in res.plan.vehicles[0].path if s.type == "arc"]
    assert arcs and all(s.radius == pytest.approx(1.0) for s in arcs)


def test_heuristic_is_admissible_on_small_cases():
    # Euclid (admissible by construction) finds the lattice optimum; the paper's grid-cost
    # heuristic at the start must not exceed it either.
    for seed in range(2):
        inst = _inst(
            [
                {"id": "a", "center": [12.0 + 5 * seed, 30.0], "radius": 1.0},
                {"id": "b", "center": [30.0, 10.0 + 3 * seed], "radius": 1.0},
            ],
            gaussians=[{"center": [20.0, 20.0], "height": 3.0, "sigma": [6.0, 4.0], "correlation": 0.3}],
        )
        exact = solve_astar(inst, heuristic="euclid")
        paper = solve_astar(inst, heuristic="paper")
        _valid_complete(exact)
        _valid_complete(paper)
        assert exact.h_start <= exact.cost + 1e-12
        # Bucketed duplicate detection makes either search only nearly lattice-optimal.
        assert paper.h_start <= min(exact.cost, paper.cost) + 1e-12
        assert paper.cost == pytest.approx(exact.cost, rel=0.02)


def test_keepouts_are_avoided():
    wall = ((15.0, 5.0), (18.0, 5.0), (16.5, 35.0))
    inst = _inst([{"id": "w1", "center": [30.0, 20.0], "radius": 1.0}], keepouts=[wall])
    res = solve_astar(inst)
    _valid_complete(res)
    path = res.plan.vehicles[0].path
    from wamp_cli.geometry import from_model

    assert not any(segment_hits_triangle(from_model(s), wall, 0.0) for s in path)
    assert sum(s.length for s in path) > 25.0 + 2.0  # it had to go round


def test_heading_range_window_and_relative_constraints():
    inst = _inst(
        [
            {"id": "a", "center": [20.0, 20.0], "radius": 1.0, "heading": [80, 100]},  # fly north through it
            {"id": "b", "center": [20.0, 32.0], "radius": 1.0, "window": [0.0, 0.5]},
        ],
        relative=[{"from": "a", "to": "b", "min": 0.05}],
    )
    res = solve_astar(inst)
    _valid_complete(res)
    times = {v.waypoint: v.time for v in res.plan.vehicles[0].visits}
    assert times["b"] - times["a"] >= 0.05 - 1e-12


def test_forbidden_waypoint_goes_to_the_second_vehicle():
    vehicles = [
        {"id": "uav1", "start": [5.0, 10.0], "heading": 0.0, "speed": 100.0, "turn_radius": 1.0},
        {"id": "uav2", "start": [5.0, 30.0], "heading": 0.0, "speed": 80.0, "turn_radius": 1.5},
    ]
    inst = _inst(
        [
            {"id": "a", "center": [20.0, 10.0], "radius": 1.0},
            {"id": "b", "center": [20.0, 30.0], "radius": 1.0, "forbidden_vehicles": ["uav1"]},
        ],
        vehicles=vehicles,
    )
    res = solve_astar(inst)
    _valid_complete(res)
    assert [v.waypoint for v in res.plan.vehicles[0].visits] == ["a"]
    assert [v.waypoint for v in res.plan.vehicles[1].visits] == ["b"]


def test_node_limit_gives_a_valid_infeasible_plan_and_says_so():
    inst, _ = planted(1, 6, 4, relative=0, heading_ranges=False, forbidden=False)
    res = solve_astar(inst, node_limit=300)
    assert res.status is BaselineStatus.NODE_LIMIT
    assert res.expanded == 300
    assert "gave up after 300 expansions" in res.message and "node limit" in res.message
    assert "of 6 waypoints achieved at best" in res.message
    assert validate_plan(res.plan) == []
    assert res.plan.status == "infeasible"
    assert len(res.plan.unassigned) == 6 and all("node limit" in u.reason for u in res.plan.unassigned)
    assert all(not v.visits and not v.path for v in res.plan.vehicles)


def test_memory_limit_gives_up():
    inst, _ = planted(1, 6, 4, relative=0, heading_ranges=False, forbidden=False)
    res = solve_astar(inst, node_limit=100_000, memory_limit_mb=1.0)
    assert res.status is BaselineStatus.MEMORY_LIMIT, res.message
    assert "memory limit 1 MB" in res.message
    assert res.generated <= 2**20 // STATE_BYTES + 10
    assert validate_plan(res.plan) == []


def test_time_limit_gives_up():
    import time

    from wamp_cli import compiled

    compiled.load()  # the kernels' one-time set-up is not what this test times
    inst, _ = planted(1, 6, 4, relative=0, heading_ranges=False, forbidden=False)
    t0 = time.perf_counter()
    # A second: the heuristic's pre-computation takes a tenth or two of it on a busy machine.
    res = solve_astar(inst, node_limit=10_000_000, time_limit=1.0)
    assert res.status is BaselineStatus.TIME_LIMIT, res.message
    assert "the time limit ran out (1 s for the search)" in res.message
    assert res.expanded < 10_000_000 and res.expanded % 1024 == 0
    assert time.perf_counter() - t0 < 30  # a hang guard only; it stops within an expansion batch
    assert validate_plan(res.plan) == []
    with pytest.raises(ValueError, match="time_limit"):
        solve_astar(inst, time_limit=0.0)


def test_unreachable_waypoint_exhausts_the_search():
    box = [((18.0, 18.0), (22.0, 18.0), (20.0, 24.0))]
    # The circle lies wholly inside the keep-out: no state can achieve it.
    inst = _inst([{"id": "w1", "center": [20.0, 20.0], "radius": 0.5}], size=(30.0, 30.0), start=(5.0, 5.0),
                 keepouts=box)  # fmt: skip
    res = solve_astar(inst, node_limit=200_000)
    assert res.status is BaselineStatus.NO_SOLUTION
    assert "no solution" in res.message
    assert validate_plan(res.plan) == []
    assert res.plan.status == "infeasible"


def test_same_input_same_result():
    inst, _ = planted(1, 2, 0, relative=0, heading_ranges=False, forbidden=False)
    a = solve_astar(inst, node_limit=3000)
    b = solve_astar(inst, node_limit=3000)
    assert (a.status, a.expanded, a.generated, a.message) == (b.status, b.expanded, b.generated, b.message)
    assert a.plan.vehicles == b.plan.vehicles


def test_bad_arguments():
    inst = _inst([{"id": "w1", "center": [25.0, 20.0], "radius": 1.0}])
    with pytest.raises(ValueError):
        solve_astar(inst, heading_step_deg=30)
    with pytest.raises(ValueError):
        solve_astar(inst, node_limit=0)
    with pytest.raises(ValueError):
        solve_astar(inst, heuristic="grid")


def test_no_waypoints_is_trivially_solved():
    res = solve_astar(_inst([]))
    assert res.status is BaselineStatus.SOLVED
    assert validate_plan(res.plan) == [] and res.plan.status == "complete"


def test_waypoint_forbidden_for_every_vehicle_is_unassigned_with_its_reason():
    inst = _inst(
        [
            {"id": "a", "center": [20.0, 20.0], "radius": 1.0},
            {"id": "b", "center": [30.0, 30.0], "radius": 1.0, "forbidden_vehicles": ["uav1"]},
        ]
    )
    res = solve_astar(inst)
    assert res.status is BaselineStatus.NO_SOLUTION
    assert validate_plan(res.plan) == [] and res.plan.status == "partial"
    assert [u.reason for u in res.plan.unassigned] == ["forbidden for every vehicle"]
    assert [v.waypoint for v in res.plan.vehicles[0].visits] == ["a"]
