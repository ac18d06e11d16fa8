"""Nearest-neighbour baseline (`--sequencer nn`).

Paper, "Evaluating the Scheduler": "we also implemented a simple nearest-neighbor TSP solver
which chooses to visit the nearest unvisited city next." With several vehicles the choice is
global: of every vehicle's next feasible waypoint, the one reached earliest (estimated minimum
durations, waiting for windows) is appended to that vehicle's route, until nothing more fits.
A pinned waypoint (a TSP's final `return`) is chosen only when nothing else can be.
"""

from __future__ import annotations

import numpy as np

from . import stn
from .problem import TIME_TOL, Problem
from .state import State


def nearest_neighbour(problem: Problem, start: State | None = None) -> tuple[State, int, int]:
    """Build routes greedily; returns (state, steps, candidates considered).

    Options are (pinned, arrival, waypoint, vehicle) in that lexicographic order, scored for
    every vehicle and held waypoint at once; only the vehicle that grew is re-timed.
    """
    V = problem.n_vehicles
    state = start or State.empty(V, problem.n_waypoints)
    steps = evaluations = 0
    pinned = np.asarray(problem.pinned, dtype=bool)

    def finish(v: int, r: tuple[int, ...]) -> float:
        if not r:
            return 0.0
        t, _, failed = stn.route_earliest(problem, v, r)
        return float(t[-1]) if failed < 0 else 0.0

    times = [finish(v, r) for v, r in enumerate(state.routes)]
    while True:
        held = np.asarray(state.holding, dtype=np.int64)
        if held.size == 0:
            return state, steps, evaluations
        keys_p, keys_t, keys_j, keys_v = [], [], [], []
        s_h, e_h = problem.window_start[V + held], problem.window_end[V + held]
        for v, r in enumerate(state.routes):
            if r and pinned[r[-1]]:
                continue
            here = v if not r else V + r[-1]
            d = problem.t_min[v, here, V + held]
            with np.errstate(invalid="ignore"):
                arrive = np.maximum(times[v] + d, s_h)
                ok = problem.allowed[v, held] & np.isfinite(d) & (arrive <= e_h + TIME_TOL)
            keys_p.append(pinned[held[ok]])
            keys_t.append(arrive[ok])
            keys_j.append(held[ok])
            keys_v.append(np.full(int(ok.sum()), v))
        if not keys_t:
            return state, steps, evaluations
        kp, kt, kj, kv = (np.concatenate(k) for k in (keys_p, keys_t, keys_j, keys_v))
        order = np.lexsort((kv, kj, kt, kp))
        for i in order:
            j, v = int(kj[i]), int(kv[i])
            evaluations += 1
            r = state.routes[v]
            cand = state.with_routes({v: r + (j,)}, state.holding_without(j))
            if problem.relative and not stn.consistent(problem, cand):
                continue
            state = cand
            times[v] = finish(v, state.routes[v])
            steps += 1
            break
        else:
            return state, steps, evaluations
