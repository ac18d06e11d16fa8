"""Moves: each does what it says, and its vectorised scores match a direct evaluation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.sequencer import stn
from wamp_cli.sequencer.moves import (
    Assign,
    Exchange,
    OrOpt,
    Relocate,
    SwapHolding,
    TwoOpt,
    Unassign,
    default_moves,
)
from wamp_cli.sequencer.neighbourhood import Neighbourhood
from wamp_cli.sequencer.problem import build_problem
from wamp_cli.sequencer.segments import Flags, RouteTable
from wamp_cli.sequencer.state import State
from wamp_cli.sequencer.surrogates import SurrogateObjective

from ._cases import euclid

S = State(((0, 1, 2, 3, 4), (5, 6)), (7, 8))


@pytest.mark.parametrize(
    ("move", "args", "routes", "holding"),
    [
        (Assign(), (7, 1, 1), ((0, 1, 2, 3, 4), (5, 7, 6)), (8,)),
        (Unassign(), (0, 2), ((0, 1, 3, 4), (5, 6)), (2, 7, 8)),
        (Relocate(), (0, 1, 1, 2), ((0, 2, 3, 4), (5, 6, 1)), (7, 8)),
        (Exchange(), (0, 1, 3), ((0, 3, 2, 1, 4), (5, 6)), (7, 8)),
        (SwapHolding(), (8, 1, 0), ((0, 1, 2, 3, 4), (8, 6)), (5, 7)),
        (TwoOpt(), (0, 1, 3), ((0, 3, 2, 1, 4), (5, 6)), (7, 8)),
        # Or-opt: (vehicle, start index, length, gap position, reversed); gap c sits after position c.
        (OrOpt((1,)), (0, 0, 1, 3, 0), ((1, 2, 0, 3, 4), (5, 6)), (7, 8)),
        (OrOpt((1,)), (0, 4, 1, 1, 0), ((0, 4, 1, 2, 3), (5, 6)), (7, 8)),
        (OrOpt((2, 3)), (0, 1, 2, 5, 0), ((0, 3, 4, 1, 2), (5, 6)), (7, 8)),
        (OrOpt((2, 3)), (0, 2, 3, 0, 1), ((4, 3, 2, 0, 1), (5, 6)), (7, 8)),
    ],
)
def test_each_move_does_what_it_says(move, args, routes, holding) -> None:
    got = move.apply(S, args)
    assert got.routes == routes
    assert got.holding == holding
    assert sorted(j for r in got.routes for j in r) + list(got.holding) != []
    assert sorted([*(j for r in got.routes for j in r), *got.holding]) == list(range(9))


def random_problem(rng: np.random.Generator, *, windows: bool, mw: float, free_rate: float, pinned: bool = False):
    V = int(rng.integers(1, 4))
    W = int(rng.integers(4, 11))
    starts = [tuple(rng.uniform(0, 100, 2)) for _ in range(V)]
    points = [tuple(rng.uniform(0, 100, 2)) for _ in range(W)]
    win = {}
    if windows:
        for j in range(W):
            if rng.random() < 0.6:
                a = float(rng.uniform(0, 200))
                win[j] = (a, a + float(rng.uniform(20, 200)))
    forbidden = {int(j): [int(rng.integers(V))] for j in range(W) if V > 1 and rng.random() < 0.2}
    rel = [(j, W - 1, 0.0, None) for j in range(W - 1)] if pinned else []
    inst, est = euclid(starts, points, windows=win, forbidden=forbidden, relative=rel, makespan_weight=mw)
    # Asymmetric, partly unreachable legs exercise the reversed pieces and the masks.
    fl = est.fast_len * rng.uniform(1.0, 1.3, est.fast_len.shape)
    fl[rng.random(fl.shape) < 0.03] = np.inf
    cheap = fl * rng.uniform(1.0, 1.5, fl.shape)
    est = type(est)(**{**est.__dict__, "fast_len": fl, "cheap_len": cheap, "fast_int": fl * 2.0, "cheap_int": fl * 1.5})
    return inst, est, build_problem(inst, est, free_rate=free_rate)


def random_state(rng: np.random.Generator, problem) -> State:
    """A random STN-consistent state, built by appending while the routes stay feasible."""
    V, W = problem.n_vehicles, problem.n_waypoints
    state = State.empty(V, W)
    for j in rng.permutation(W):
        if rng.random() < 0.2:
            continue
        v = int(rng.integers(V))
        r = state.routes[v]
        k = int(rng.integers(len(r) + 1))
        cand = state.with_routes({v: r[:k] + (int(j),) + r[k:]}, state.holding_without(int(j)))
        if problem.allowed[v, j] and stn.consistent(problem, cand):
            state = cand
    return state


def brute_force_neighbours(problem, state: State) -> set[State]:
    """Every neighbour of every move, by plain loops (the paper's five moves, 2-opt, or-opt)."""
    out: set[State] = set()
    R = state.routes
    holding = [h for h in state.holding if problem.possible[h]]
    for v, r in enumerate(R):
        for k in range(len(r)):
            out.add(state.with_routes({v: r[:k] + r[k + 1 :]}, state.holding_with(r[k])))  # unassign
            for h in holding:  # swap with the holding list
                out.add(state.with_routes({v: r[:k] + (h,) + r[k + 1 :]}, tuple(x for x in state.holding if x != h) + (r[k],)))
            for u, ru in enumerate(R):  # relocate to another vehicle
                if u != v:
                    for q in range(len(ru) + 1):
                        out.add(state.with_routes({v: r[:k] + r[k + 1 :], u: ru[:q] + (r[k],) + ru[q:]}))
        for h in holding:  # assign
            for k in range(len(r) + 1):
                out.add(state.with_routes({v: r[:k] + (h,) + r[k:]}, state.holding_without(h)))
        for i in range(len(r)):
            for k in range(i + 1, len(r)):
                x = list(r)
                x[i], x[k] = x[k], x[i]
                out.add(state.with_routes({v: tuple(x)}))  # exchange
                out.add(state.with_routes({v: r[:i] + r[i : k + 1][::-1] + r[k + 1 :]}))  # 2-opt
        for n in (1, 2, 3):  # relocate within the route (n = 1) and or-opt
            for i in range(len(r) - n + 1):
                piece, rest = r[i : i + n], r[:i] + r[i + n :]
                for p_ in (piece, piece[::-1]):
                    for at in range(len(rest) + 1):
                        out.add(state.with_routes({v: rest[:at] + p_ + rest[at:]}))
    out.discard(state)
    return out


def window_feasible(problem, state: State) -> bool:
    """Windows, reachability, forbidden vehicles, and pinned waypoints last on their vehicle."""
    for v, r in enumerate(state.routes):
        if not all(problem.allowed[v, j] for j in r):
            return False
        if any(problem.pinned[j] and k != len(r) - 1 for k, j in enumerate(r)):
            return False
        if stn.route_earliest(problem, v, r)[2] >= 0:
            return False
    return True


@pytest.mark.parametrize("seed", range(12))
def test_vectorised_scores_match_direct_evaluation(seed: int) -> None:
    """The feasible cells of all batches are exactly the feasible neighbours, scored exactly."""
    rng = np.random.default_rng(seed)
    windows = seed % 3 != 0
    mw = 0.5 if seed % 2 else 0.0
    fr = 0.3 if seed % 4 < 2 else 0.0
    pinned = seed % 5 == 4
    _, _, problem = random_problem(rng, windows=windows, mw=mw, free_rate=fr, pinned=pinned)
    flags = Flags.of(problem)
    sur = SurrogateObjective("min", problem)
    for _ in range(4):
        state = random_state(rng, problem)
        nb = Neighbourhood(problem, flags, state, lambda v, r: RouteTable(problem, flags, v, r))
        assert math.isclose(nb.total + (problem.makespan_weight * max(nb.end) if mw else 0.0), sur.value(state), rel_tol=1e-9, abs_tol=1e-9)
        got: set[State] = set()
        for move in [*default_moves(True), OrOpt((2, 3), reverse=True)]:
            for batch in move.candidates(nb):
                for i in np.flatnonzero(batch.ok.ravel()):
                    cand = move.apply(state, batch.arg(int(i)))
                    assert cand != state, (move.name, batch.arg(int(i)))
                    assert window_feasible(problem, cand), (move.name, batch.arg(int(i)))
                    r, c = batch.cell(int(i))
                    want = sur.value(cand)
                    assert math.isclose(batch.value[r, c], want, rel_tol=1e-9, abs_tol=1e-7), (move.name, batch.arg(int(i)))
                    got.add(cand)
        want_set = {s for s in brute_force_neighbours(problem, state) if window_feasible(problem, s)}
        assert got == want_set


def test_pinned_return_never_has_a_waypoint_after_it() -> None:
    pts = [(10, 0), (20, 5), (30, 0), (15, 20), (0, 0)]
    inst, est = euclid([(0, 0)], pts, relative=[(j, 4, 0.0, None) for j in range(4)])
    problem = build_problem(inst, est)
    flags = Flags.of(problem)
    state = State(((1, 0, 3, 2, 4),), ())
    nb = Neighbourhood(problem, flags, state, lambda v, r: RouteTable(problem, flags, v, r))
    n = 0
    for move in [*default_moves(True), OrOpt((2, 3), reverse=True)]:
        for batch in move.candidates(nb):
            for i in np.flatnonzero(batch.ok.ravel()):
                cand = move.apply(state, batch.arg(int(i)))
                assert 4 not in cand.routes[0] or cand.routes[0][-1] == 4
                n += 1
    assert n > 10
