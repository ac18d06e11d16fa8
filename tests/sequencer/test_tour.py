"""The tours' local search (2-opt, Or-opt, kicks) and the `tour` sequencer built on it."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest

from wamp_cli.generate import tsp
from wamp_cli.planner import SolveParams, estimates_for, solve
from wamp_cli.sequencer import SequencerParams, choose_method, is_tour, sequence
from wamp_cli.sequencer.tour import improve_path
from wamp_cli.stages import Bounds
from wamp_cli.validate import validate_plan

ROOT = Path(__file__).resolve().parents[2]
BERLIN = ROOT / "instances" / "tsplib" / "berlin52.tsp"


def _points(n: int, seed: int) -> np.ndarray:
    pts = np.random.default_rng(seed).uniform(0, 100, (n, 2))
    return np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))


def _length(d: np.ndarray, path: list[int]) -> float:
    return float(sum(d[a, b] for a, b in itertools.pairwise(path)))


@pytest.mark.parametrize("fixed_end", [False, True])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_small_paths_come_out_optimal(seed, fixed_end):
    """Eight nodes after the start: the local search with kicks finds the best of all orders."""
    d = _points(9, seed)
    route = list(range(1, 9))
    got = improve_path(d, 0, route, fixed_end, kicks=200, seed=0)
    assert sorted(got) == route and (not fixed_end or got[-1] == route[-1])
    inner = route[:-1] if fixed_end else route
    tail = [route[-1]] if fixed_end else []
    best = min(_length(d, [0, *p, *tail]) for p in itertools.permutations(inner))
    assert _length(d, [0, *got]) == pytest.approx(best)


def test_a_long_path_gets_shorter_and_the_same_seed_gives_the_same_path():
    d = _points(300, 5)
    route = list(range(1, 300))
    plain = improve_path(d, 0, route, False, kicks=0, seed=0)
    kicked = improve_path(d, 0, route, False, kicks=2000, seed=0)
    assert sorted(kicked) == route
    assert _length(d, [0, *kicked]) < _length(d, [0, *plain]) < _length(d, [0, *route])
    assert improve_path(d, 0, route, False, kicks=2000, seed=0) == kicked


def test_auto_is_tour_for_one_vehicle_without_windows():
    inst = tsp(BERLIN)
    assert is_tour(inst) and choose_method(inst, "auto").value == "tour"
    windowed = inst.model_copy(update={"waypoints": (inst.waypoints[0].model_copy(update={"window": (5.0, None)}),
                                                     *inst.waypoints[1:])})  # fmt: skip
    assert not is_tour(windowed) and choose_method(windowed, "auto").value == "tabu"


def test_the_tour_sequencer_is_repeatable_and_beats_nearest_neighbour():
    inst = tsp(BERLIN)
    est = estimates_for(inst)
    params = SequencerParams(method="tour", max_iterations=5, stall_iterations=5)
    one = sequence(inst, est, Bounds(), params)
    two = sequence(inst, est, Bounds(), params)
    nn = sequence(inst, est, Bounds(), SequencerParams(method="nn"))
    assert one.assignment == two.assignment
    assert one.objective < nn.objective


def test_solve_with_the_tour_sequencer_is_complete_and_valid():
    plan = solve(tsp(BERLIN), SolveParams(max_iterations=5))
    assert plan.solver["sequencer"] == "tour"
    assert plan.status == "complete" and validate_plan(plan) == []


def test_the_tour_sequencer_refuses_an_instance_with_windows():
    from wamp_cli.errors import ParamError

    inst = tsp(BERLIN)
    windowed = inst.model_copy(update={"waypoints": (inst.waypoints[0].model_copy(update={"window": (5.0, None)}),
                                                     *inst.waypoints[1:])})  # fmt: skip
    with pytest.raises(ParamError, match="sequencer"):
        sequence(windowed, estimates_for(windowed), Bounds(), SequencerParams(method="tour"))
