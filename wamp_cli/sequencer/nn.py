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

    times = np.array([finish(v, r) for v, r in enumerate(state.routes)])
    vehicles = np.arange(V)
    while True:
        held = np.asarray(state.holding, dtype=np.int64)
        if held.size == 0:
            return state, steps, evaluations
        # Every vehicle's next options at once: (vehicle, held waypoint) grids.
        open_ = np.array([not (r and pinned[r[-1]]) for r in state.routes])
        here = np.array([v if not r else V + r[-1] for v, r in enumerate(state.routes)], dtype=np.int64)
        s_h, e_h = problem.window_start[V + held], problem.window_end[V + held]
        d = problem.t_min[vehicles[:, None], here[:, None], (V + held)[None, :]]
        with np.errstate(invalid="ignore"):
            arrive = np.maximum(times[:, None] + d, s_h[None, :])
            ok = (problem.allowed[:, held] & np.isfinite(d) & (arrive <= e_h[None, :] + TIME_TOL)
                  & open_[:, None])  # fmt: skip
        kv, col = np.nonzero(ok)
        if kv.size == 0:
            return state, steps, evaluations
        kj = held[col]
        kp, kt = pinned[kj], arrive[kv, col]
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
