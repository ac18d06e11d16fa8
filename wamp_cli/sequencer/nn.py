"""Nearest-neighbour baseline (`--sequencer nn`).

Paper, "Evaluating the Scheduler": "we also implemented a simple nearest-neighbor TSP solver
which chooses to visit the nearest unvisited city next." With several vehicles the choice is
global: of every vehicle's next feasible waypoint, the one reached earliest (estimated minimum
durations, waiting for windows) is appended to that vehicle's route, until nothing more fits.
A pinned waypoint (a TSP's final `return`) is chosen only when nothing else can be.
"""

from __future__ import annotations

import math

from . import stn
from .problem import TIME_TOL, Problem
from .state import State


def nearest_neighbour(problem: Problem, start: State | None = None) -> tuple[State, int, int]:
    """Build routes greedily; returns (state, steps, candidates considered)."""
    V = problem.n_vehicles
    state = start or State.empty(V, problem.n_waypoints)
    steps = evaluations = 0
    while True:
        times = []
        for v, r in enumerate(state.routes):
            t, _, failed = stn.route_earliest(problem, v, r)
            times.append(t[-1] if r and failed < 0 else 0.0)
        options: list[tuple[bool, float, int, int]] = []
        for v, r in enumerate(state.routes):
            if r and problem.pinned[r[-1]]:
                continue
            here = v if not r else V + r[-1]
            for j in state.holding:
                if not problem.allowed[v, j]:
                    continue
                d = problem.tmin[v, here, V + j]
                if not math.isfinite(d):
                    continue
                arrive = max(times[v] + d, problem.s[V + j])
                if arrive <= problem.e[V + j] + TIME_TOL:
                    options.append((bool(problem.pinned[j]), arrive, j, v))
        options.sort()
        for _, _, j, v in options:
            evaluations += 1
            r = state.routes[v]
            cand = state.with_routes({v: r + (j,)}, state.holding_without(j))
            if problem.relative and not stn.consistent(problem, cand):
                continue
            state = cand
            steps += 1
            break
        else:
            return state, steps, evaluations
