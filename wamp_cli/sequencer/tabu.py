"""The tabu search over ordered partial assignments (after Lau, Sim and Teo 2003).

Paper, "Sequencer": "The search begins from the initial state where all waypoints are
unassigned. The neighborhood of the initial state is evaluated to find the best neighbor using
an ordering predicate ... neighbors ... are tested for validity in two ways": the STN, and the
tabu list. "Once the best feasible neighbor is found, then the waypoints that were moved to
generate that neighbor are added to the tabu list ... (7 in our experiments) ... The best state
ever encountered by the search is maintained as an incumbent ... The sequencer is stopped when
either a maximum time limit has been reached or, if a full schedule has been found, it is
stopped when no new incumbent arrives for a quarter of a second."

Evaluation is lazy. Every move scores all its candidates at once with the `min` surrogate and
an exact window check (moves.py); candidates are then taken in the ordering of the paper -- not
tabu before tabu, more waypoints scheduled before fewer, then by score -- and only the first
few get the full STN check (when relative constraints are present) and the chosen surrogate.
With the `min` surrogate the score is the surrogate, so the first candidate that passes is the
best neighbour; with `greedy` or `lp` the best of the first `LAZY_CANDIDATES` that pass is.
"""

from __future__ import annotations

import math
import time
from collections import OrderedDict, deque
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from ..options import Surrogate
from . import stn
from .kick import kick
from .neighbourhood import Batch, Move, Neighbourhood
from .problem import Problem
from .segments import Flags, RouteTable
from .state import State
from .stop import Progress, StoppingCriterion
from .surrogates import SurrogateObjective

# How many passing candidates the non-`min` surrogates compare, per iteration.
LAZY_CANDIDATES = {Surrogate.MIN: 1, Surrogate.GREEDY: 4, Surrogate.LP: 3}
# At most this many lazy checks (STN, surrogate) in one class of the ordering per iteration.
MAX_CHECKS = 400
TABLE_CACHE = 64
# Iterations without a new incumbent before a kick (kick.py); 0 disables kicks.
KICK_AFTER = 20


@dataclass
class Outcome:
    state: State
    value: float
    iterations: int
    evaluations: int


def better(n_a: int, val_a: float, n_b: int, val_b: float) -> bool:
    """The paper's hierarchical ordering: more waypoints scheduled (with priorities: the higher
    plan-order score, `priority.Priorities`), then the lower surrogate."""
    if n_a != n_b:
        return n_a > n_b
    return val_a < val_b - 1e-9 * max(1.0, abs(val_b))


class TabuSearch:
    """One run of the search; `run` returns the incumbent."""

    def __init__(self, problem: Problem, surrogate: SurrogateObjective, moves: list[Move], *, tenure: int, seed: int, kick_after: int | None = None):
        self.problem, self.surrogate, self.moves = problem, surrogate, moves
        self.flags = Flags.of(problem)
        self.tenure = tenure
        self.kick_after = KICK_AFTER if kick_after is None else kick_after
        self.rng = np.random.default_rng(seed)
        self.lazy = 1 if surrogate.exact_score else LAZY_CANDIDATES[surrogate.kind]
        self.check_stn = bool(problem.relative)
        self.related = frozenset(j for j, r in enumerate(problem.rel_of) if r)  # in some relative constraint
        self._tables: OrderedDict[tuple[int, tuple[int, ...]], RouteTable] = OrderedDict()
        self.evaluations = 0
        self.priorities = problem.priorities

    def score(self, state: State) -> int:
        """The plan-order score of a state: the number assigned, without priorities."""
        if self.priorities.uniform:
            return state.n_assigned
        return self.priorities.score(j for r in state.routes for j in r)

    def table(self, v: int, route: tuple[int, ...]) -> RouteTable:
        key = (v, route)
        t = self._tables.get(key)
        if t is None:
            t = RouteTable(self.problem, self.flags, v, route)
            self._tables[key] = t
            if len(self._tables) > TABLE_CACHE:
                self._tables.popitem(last=False)
        else:
            self._tables.move_to_end(key)
        return t

    def needs_stn(self, state: State, cand: State) -> bool:
        """Whether the full STN could reject `cand`, a neighbour of the consistent `state`.

        The window check of the moves is exact; only relative constraints remain, and a route
        the move left alone, or one without a waypoint in any relative constraint, cannot break
        one (the network falls apart into independent pieces).
        """
        if not self.check_stn:
            return False
        for old, new in zip(state.routes, cand.routes, strict=True):
            if new is not old and new and not self.related.isdisjoint(new):
                return True
        return False

    def run(self, start: State, stop: StoppingCriterion, on_steady: Callable[[State], None] | None = None,
            steady_after: int = 10) -> Outcome:
        """The search from `start` until `stop` says so; the incumbent.

        `on_steady(best)` is called when a full-schedule incumbent has stood for
        `steady_after` iterations, and again every `steady_after` iterations while it stands:
        a likely final answer that the planner may start routing (a caller that could not act
        the first time, say because the other core was busy, gets another chance; repeats
        with the same incumbent are the caller's to ignore).
        """
        if steady_after < 1:
            raise ValueError("steady_after must be at least 1 iteration.")
        state, value = start, self.surrogate.value(start)
        best, best_value = state, value
        best_score = self.score(best)
        full = self.problem.full_score
        tabu: deque[int] = deque(maxlen=self.tenure)
        it = last_it = last_kick = 0
        last_time = time.perf_counter()
        while not stop(Progress(it, best_score >= full, last_it, last_time)):
            # A search still short of a full schedule is kicked twice as often: the ejection
            # kicks are what gets the last waypoints in.
            patience = self.kick_after if best_score >= full else max(1, self.kick_after // 2)
            if self.kick_after and it - max(last_it, last_kick) >= patience:
                last_kick = it
                jump = kick(self.problem, best, self.rng)
                if jump is not None:
                    state, value = jump[0], self.surrogate.value(jump[0])
                    tabu.clear()
                    tabu.extend(jump[1])
            step = self.step(state, tabu, best_score, best_value)
            if step is None:
                break  # no feasible neighbour at all
            it += 1
            state, value, moved = step
            # Paper: the moved waypoints enter the tabu list, first in, first out.
            tabu.extend(moved)
            score = self.score(state)
            if better(score, value, best_score, best_value):
                best, best_value, best_score = state, value, score
                last_it = it
                last_time = time.perf_counter()
            elif (on_steady is not None and best_score >= full and it > last_it
                  and (it - last_it) % steady_after == 0):
                on_steady(best)
        return Outcome(best, best_value, it, self.evaluations)

    def step(self, state: State, tabu: deque[int], best_n: int = -1, best_value: float = math.inf) -> tuple[State, float, list[int]] | None:
        """The best neighbour of `state` in the paper's ordering, or None if none is feasible.

        Aspiration (standard in tabu search, not spelled out in the paper): a tabu neighbour
        that would be a new incumbent counts as not tabu.
        """
        nb = Neighbourhood(self.problem, self.flags, state, self.table)
        # Lookup of tabu waypoints; index -1 (the padding of `Batch.moved_*`) is never tabu.
        is_tabu_wp = np.zeros(self.problem.n_waypoints + 1, dtype=bool)
        is_tabu_wp[list(tabu)] = True
        if not self.priorities.uniform:
            return self._step_by_score(state, nb, is_tabu_wp, best_n, best_value)
        groups: dict[int, list[tuple[Batch, np.ndarray]]] = {}
        # Paper: a neighbour that moves a tabu waypoint is a candidate only when no other
        # feasible neighbour exists; among the rest, more waypoints scheduled first.
        for is_tabu in (False, True):
            for gain in (1, 0, -1):
                if gain not in groups:
                    groups[gain] = []
                    for move in self.moves:
                        if move.gain == gain:
                            for b in move.candidates(nb):
                                if len(b):
                                    self.evaluations += len(b)
                                    hit = b.tabu(is_tabu_wp)
                                    n_after = state.n_assigned + gain
                                    if n_after > best_n:
                                        hit = np.zeros_like(hit)
                                    elif n_after == best_n and self.surrogate.exact_score:
                                        hit = hit & ~(b.value < best_value - 1e-9 * max(1.0, abs(best_value)))
                                    groups[gain].append((b, hit))
                pick = self._best_of_class(state, groups[gain], is_tabu)
                if pick is not None:
                    return pick
        return None

    def _step_by_score(self, state: State, nb: Neighbourhood, is_tabu_wp: np.ndarray, best_score: int,
                       best_value: float) -> tuple[State, float, list[int]] | None:
        """`step` with priorities: the classes of the paper's ordering are the changes of the
        plan-order score a move makes, best first (a swap that brings a waypoint of a higher
        priority in for one of a lower is a gain, as an assignment is), in place of the
        number of waypoints it schedules."""
        weights = self.priorities.weights_array
        score = float(self.score(state))
        top = float(best_score)
        cells: list[tuple[Batch, np.ndarray, np.ndarray]] = []
        for move in self.moves:
            for b in move.candidates(nb):
                if len(b):
                    self.evaluations += len(b)
                    change = np.broadcast_to(move.score_change(b, weights), b.value.shape)
                    hit = np.broadcast_to(b.tabu(is_tabu_wp), b.value.shape)
                    after = score + change
                    # Aspiration: a tabu neighbour that would be a new incumbent is not tabu.
                    hit = hit & ~(after > top)
                    if self.surrogate.exact_score:
                        hit = hit & ~((after == top) & (b.value < best_value - 1e-9 * max(1.0, abs(best_value))))
                    cells.append((b, hit, change))
        classes = sorted({float(c) for b, _h, change in cells for c in np.unique(change[b.ok])}, reverse=True)
        for is_tabu in (False, True):
            for c in classes:
                group = [(replace(b, ok=b.ok & (change == c)), hit) for b, hit, change in cells]
                pick = self._best_of_class(state, group, is_tabu)
                if pick is not None:
                    return pick
        return None

    def _best_of_class(self, state: State, group: list[tuple[Batch, np.ndarray]], is_tabu: bool) -> tuple[State, float, list[int]] | None:
        """Lazy feasibility: candidates in order of score until enough pass the STN."""
        if not group:
            return None
        vals = np.concatenate([np.where(b.ok & (hit == is_tabu), b.value, np.inf).ravel() for b, hit in group])
        starts = np.cumsum([0] + [len(b) for b, _ in group])
        found: list[tuple[float, int, State, list[int]]] = []
        for _ in range(MAX_CHECKS):
            i = int(np.argmin(vals))
            best = vals[i]
            if not math.isfinite(best):
                break
            ties = np.flatnonzero(vals == best)
            if len(ties) > 1:  # seeded tie-breaking among equal scores
                i = int(ties[self.rng.integers(len(ties))])
            vals[i] = np.inf
            g = int(np.searchsorted(starts, i, side="right") - 1)
            b = group[g][0]
            cell = i - int(starts[g])
            cand = b.move.apply(state, b.arg(cell))
            if self.needs_stn(state, cand) and not stn.consistent(self.problem, cand):
                continue
            exact = self.surrogate.value(cand)
            if not math.isfinite(exact):
                continue
            found.append((exact, len(found), cand, b.moved(cell)))
            if len(found) >= self.lazy:
                break
        if not found:
            return None
        exact, _, cand, moved = min(found, key=lambda f: (f[0], f[1]))
        return cand, exact, moved


def repair(problem: Problem, state: State) -> State:
    """Make a given start state consistent: drop waypoints a vehicle may not take, then the
    culprits the STN reports, one at a time."""
    routes = []
    dropped = list(state.holding)
    for v, r in enumerate(state.routes):
        keep = tuple(j for j in r if problem.allowed[v, j])
        dropped += [j for j in r if not problem.allowed[v, j]]
        routes.append(keep)
    state = State(tuple(routes), tuple(sorted(dropped)))
    while True:
        res = stn.check(problem, state)
        if res.consistent:
            return state
        j = res.culprit
        v, k = state.where[j]
        r = state.routes[v]
        state = state.with_routes({v: r[:k] + r[k + 1 :]}, state.holding_with(j))
