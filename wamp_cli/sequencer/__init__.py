"""The sequencer: who visits which waypoints, in what order (paper, "Sequencer").

A tabu search after Lau, Sim and Teo (2003) over ordered partial assignments, each neighbour
checked with a simple temporal network and ranked by a surrogate objective (`min`, `greedy` or
`lp`); or the nearest-neighbour baseline. Modules: `state` (the search state), `problem` (the
numeric view of the instance), `stn` (feasibility), `segments` (route-piece summaries that score
whole neighbourhoods with array operations), `moves` (the neighbourhood), `surrogates`, `tabu`
(the loop), `kick` (diversification when the walk stagnates), `nn` (the baseline).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

from ..errors import ParamError
from ..model import Instance
from ..options import SequencerMethod, Stopped, Surrogate, one_of
from ..stages import Assignment, Bounds, Estimates
from .moves import default_moves
from .nn import nearest_neighbour
from .problem import Problem, build_problem
from .state import State
from .stop import Deadline, FirstOf, Interrupted, MaxIterations, NoImprovement, StallTime
from .surrogates import SurrogateObjective
from .tabu import Outcome, TabuSearch, repair
from .tour import KICKS_PER_WAYPOINT as TOUR_KICKS_PER_WAYPOINT
from .tour import improve_tours
from .turn_polish import MIN_TURN_SHARE, polish_turns, turn_share

__all__ = ["RunnerUp", "SequencerParams", "SequencerResult", "choose_method", "sequence", "work_budget"]

WARM_START_WAYPOINTS = 100
VRP_ITERATIONS = 1000
# PyVRP's iterations at effort 1 are VRP_ITERATIONS_PER_WAYPOINT per waypoint, between
# VRP_MIN_ITERATIONS and VRP_ITERATIONS: a few dozen clients settle in fewer (docs/design.md).
VRP_ITERATIONS_PER_WAYPOINT = 10
VRP_MIN_ITERATIONS = 500
# The share of the stage's time PyVRP's iterations may use at the most (method PYVRP); the
# tabu search has the rest.
VRP_TIME_SHARE = 0.5
# Beyond this many waypoints the tours' local search (method TOUR) is not refined by the tabu
# search: one of its iterations scores every move with the whole surrogate (seconds at a
# thousand waypoints) and finds little the local search left.
TOUR_REFINE_WAYPOINTS = 150
# The default work budget at effort 1 (`work_budget`): a search stops once a full schedule has
# stood STALL_ITERATIONS iterations (fewer beyond STALL_WAYPOINTS waypoints, where an iteration
# costs more; a restart, which refines the last schedule, RESTART_STALL of that), or after
# MAX_ITERATIONS; PyVRP, before it (method PYVRP), runs its iterations (a restart, a share).
STALL_ITERATIONS = 60
STALL_WAYPOINTS = 100
MIN_STALL = 20
RESTART_STALL = 0.4
MAX_ITERATIONS = 5000
# Iterations an incumbent must stand before `on_steady` hears of it: long enough that it is
# likely the answer, short against the stall rule's quarter second, which is then spent
# routing it on the other core.
STEADY_ITERATIONS = 10
# Turn radii added to every leg without a router bound in the sequencer's STN (docs/design.md,
# "Ruin and recreate ..."): the median router failure on the mission set needed 1.3 turn radii
# more than its estimate, and 1 took its restarts from 29 to 6, but cost 8.8 % of the
# application set's objective; off until it is given per leg rather than to every leg alike.
TURN_PAD = 0.0
# The share of each leg's forced turn (`sequencer.turns`) added to its minimum duration in the
# STN: off, because it buys fewer restarts but neither faster solves nor better plans; a
# search it leaves short of a full schedule goes on under the bare estimates (docs/design.md,
# "Turns the legs force, measured but off").
TURN_SHARE = 0.0
# Whether the `greedy` and `lp` surrogates rank by what the routes' chained turns add to their
# cost (`turns.ChainedTurns`): off, because the plans it chose flew dearer; the plan reports
# that cost beside the surrogate instead (`stats.stages.sequencer.turn_cost`; docs/design.md,
# "The turns in the estimate").
SURROGATE_TURNS = False


@dataclass(frozen=True)
class SequencerParams:
    """Tunables of the sequencer; each value is checked on construction."""

    surrogate: Surrogate | str = Surrogate.GREEDY
    method: SequencerMethod | str = SequencerMethod.TABU
    seed: int = 0
    time_limit: float = 5.0  # seconds for this stage at the most (math.inf: no clock at all)
    max_iterations: int | None = None  # at most this many iterations (work)
    stall_iterations: int = 200  # stop once a full schedule has stood this many iterations (work)
    # The paper's rule instead: stop a quarter second after the last new incumbent (the clock).
    stall_seconds: float | None = None
    tabu_tenure: int = 7  # paper: "7 in our experiments"
    free_rate: float = 0.0  # cost per unit of time beyond a leg's cheapest path (waiting)
    strong_moves: bool = True  # 2-opt besides the paper's five moves (moves.default_moves)
    # Start from the nearest-neighbour routes instead of the paper's empty schedule: True, False,
    # or None (auto: from WARM_START_WAYPOINTS waypoints on, where a cold start spends its
    # budget just filling the schedule, one waypoint per iteration).
    warm_start: bool | None = None
    # PyVRP's iterations before the tabu search (method PYVRP); None: VRP_ITERATIONS.
    vrp_iterations: int | None = None
    # PyVRP's fleet descent (method PYVRP, `vrp.solve_vrptw`): after its first answer, solve
    # again with a vehicle fewer, as many iterations as the first, while that is cheaper.
    vrp_descent: bool = True
    # Kicks of the tours' local search per waypoint (methods TOUR, and PYVRP without windows);
    # None: TOUR_KICKS_PER_WAYPOINT.
    tour_kicks: float | None = None
    # Turn radii of flying added to each leg's minimum duration in the STN, for the turn the
    # straight-line estimates leave out (0: the paper's bare estimates); not on legs with a
    # router bound, which include it.
    turn_pad: float = TURN_PAD
    # Share of the turn each leg forces (sequencer.turns: leaving a start's heading, out of and
    # into heading ranges) added to its minimum duration in the STN; not on legs with a bound.
    turn_share: float = TURN_SHARE
    # Whether the surrogate counts the cost of the routes' chained turns (SURROGATE_TURNS).
    surrogate_turns: bool = SURROGATE_TURNS
    # Work of the turn-aware polish of each route after the search (`turn_polish`, on
    # `is_tour` instances whose turns matter), as a multiple of its default; 0: off.
    turn_polish: float = 1.0

    def __post_init__(self) -> None:
        def bad(name: str, rule: str) -> ParamError:
            return ParamError(name, getattr(self, name), rule)

        for name, kind in (("surrogate", Surrogate), ("method", SequencerMethod)):
            if getattr(self, name) not in tuple(kind):
                raise bad(name, f"is not one of {one_of(kind)}")
            object.__setattr__(self, name, kind(getattr(self, name)))
        if isinstance(self.seed, bool) or not isinstance(self.seed, int):
            raise bad("seed", "must be a whole number")
        if not (self.time_limit > 0):
            raise bad("time_limit", "must be a positive number of seconds")
        if self.max_iterations is not None and (isinstance(self.max_iterations, bool) or self.max_iterations < 0):
            raise bad("max_iterations", "must be a whole number >= 0")
        if self.stall_seconds is not None and not (self.stall_seconds > 0):
            raise bad("stall_seconds", "must be positive")
        if self.stall_iterations < 1:
            raise bad("stall_iterations", "must be at least 1")
        if self.tabu_tenure < 1:
            raise bad("tabu_tenure", "must be at least 1")
        if not (self.free_rate >= 0 and math.isfinite(self.free_rate)):
            raise bad("free_rate", "must be a finite number >= 0")
        if not (self.turn_pad >= 0 and math.isfinite(self.turn_pad)):
            raise bad("turn_pad", "must be a finite number >= 0")
        if not (self.turn_share >= 0 and math.isfinite(self.turn_share)):
            raise bad("turn_share", "must be a finite number >= 0")
        if not (self.turn_polish >= 0 and math.isfinite(self.turn_polish)):
            raise bad("turn_polish", "must be a finite number >= 0")


def choose_method(instance: Instance, method: SequencerMethod | str) -> SequencerMethod:
    """The method `auto` stands for: the tours' local search, refined by the tabu search, for
    one vehicle on a tour (`is_tour`); PyVRP's search, refined by the tabu search, when the
    instance is a VRPTW as PyVRP sees it (no relative constraints, no makespan weight); else
    the tabu search, which is better where those decide (docs/design.md). Other methods are
    themselves."""
    method = SequencerMethod(method)
    if method is not SequencerMethod.AUTO:
        return method
    if len(instance.vehicles) == 1 and is_tour(instance):
        return SequencerMethod.TOUR
    vrptw = not instance.relative and instance.objective.makespan_weight == 0.0
    return SequencerMethod.PYVRP if vrptw else SequencerMethod.TABU


def is_tour(instance: Instance) -> bool:
    """Each route's cost is the sum of its legs' cheapest costs, whatever their order: no
    window binds, the makespan has no weight, and any relative constraints only make one
    waypoint (a final `return`) come after every other, on a single vehicle."""
    if instance.objective.makespan_weight != 0.0:
        return False
    if any(w.t_start > 0.0 or math.isfinite(w.t_end) for w in instance.waypoints):
        return False
    if not instance.relative:
        return True
    last = {r.to for r in instance.relative}
    if len(instance.vehicles) != 1 or len(last) != 1:
        return False
    (end,) = last
    before = {r.from_ for r in instance.relative if (r.min or 0.0) >= 0.0 and r.max is None}
    return len(before) == len(instance.relative) and before == {w.id for w in instance.waypoints} - {end}


def _kicks(params: SequencerParams) -> float:
    return TOUR_KICKS_PER_WAYPOINT if params.tour_kicks is None else params.tour_kicks


def work_budget(n_waypoints: int, effort: float = 1.0, restart: bool = False) -> tuple[int, int, int]:
    """(max_iterations, stall_iterations, vrp_iterations) of the default, repeatable stop at
    `effort`: the tabu search's cap and stall, and PyVRP's iterations (method PYVRP)."""
    stall = max(MIN_STALL, STALL_ITERATIONS * min(1.0, STALL_WAYPOINTS / max(1, n_waypoints)))
    share = RESTART_STALL if restart else 1.0
    vrp = min(VRP_ITERATIONS, max(VRP_MIN_ITERATIONS, VRP_ITERATIONS_PER_WAYPOINT * n_waypoints))
    return (max(1, round(effort * MAX_ITERATIONS)), max(1, round(effort * share * stall)),
            max(1, round(effort * share * vrp)))  # fmt: skip


@dataclass(frozen=True)
class SequencerResult:
    assignment: Assignment
    objective: float  # surrogate value of the incumbent
    iterations: int
    evaluations: int  # neighbours evaluated (by the vectorised moves) and orders the turn polish scored
    seconds: float
    stopped: Stopped = Stopped.WORK  # what ended the search
    # Runners-up worth flying too (by vehicle, then estimate): where the routes were reordered
    # by their turns (`turn_polish`), whose estimate misjudges some orders; empty elsewhere.
    alternatives: tuple[RunnerUp, ...] = ()


@dataclass(frozen=True)
class RunnerUp:
    """Another assignment worth flying, and its surrogate value."""

    assignment: Assignment
    objective: float


def sequence(
    instance: Instance,
    estimates: Estimates,
    bounds: Bounds = Bounds(),
    params: SequencerParams = SequencerParams(),
    *,
    initial: Assignment | None = None,
    deadline: float | None = None,
    on_steady: Callable[[Assignment], None] | None = None,
) -> SequencerResult:
    """Assign and order the waypoints (paper, "Sequencer").

    `initial` seeds the search (repaired to be STN-consistent under `bounds`); otherwise the
    search starts, as in the paper, with every waypoint in the holding list. `deadline` is an
    absolute `time.perf_counter()` value; the stage stops by `min(start + time_limit, deadline)`
    at the latest (a `time_limit` of `math.inf` and no deadline: no clock is read at all), and
    otherwise on work done (`max_iterations`, `stall_iterations`), or, with `stall_seconds`, on
    the paper's clock. `on_steady` (tabu
    only) hears of each full schedule that has stood as the incumbent for STEADY_ITERATIONS
    iterations, and again every STEADY_ITERATIONS iterations while it stands: the likely
    answer, which the planner starts routing on the other core (and retries, when the core
    was busy the first time).
    """
    t0 = time.perf_counter()
    params = replace(params, method=choose_method(instance, params.method))
    problem = build_problem(instance, estimates, bounds, free_rate=params.free_rate, turn_pad=params.turn_pad,
                            turn_share=params.turn_share)
    surrogate = SurrogateObjective(params.surrogate, problem, instance=instance, estimates=estimates, bounds=bounds,
                                   turns=params.surrogate_turns)
    V, W = problem.n_vehicles, problem.n_waypoints
    if W == 0:  # nothing to search (PyVRP would stop at once, which reads as cut short)
        empty = State.empty(V, 0)
        return SequencerResult(empty.to_assignment(), surrogate.value(empty), 0, 0, time.perf_counter() - t0)
    start = State.empty(V, W) if initial is None else repair(problem, State.from_assignment(initial, W))
    if params.method is SequencerMethod.NN:
        state, steps, evals = nearest_neighbour(problem, start if initial is not None else None)
        return SequencerResult(state.to_assignment(), surrogate.value(state), steps, evals, time.perf_counter() - t0)
    warm = params.warm_start if params.warm_start is not None else W >= WARM_START_WAYPOINTS
    end_time = t0 + params.time_limit
    if deadline is not None:
        end_time = min(end_time, deadline)
    vrp_cut = False
    if params.method is SequencerMethod.PYVRP:
        from .vrp import solve_vrptw

        iterations = params.vrp_iterations if params.vrp_iterations is not None else VRP_ITERATIONS
        # PyVRP may use VRP_TIME_SHARE of the stage's time, leaving the rest to the tabu search.
        seconds = VRP_TIME_SHARE * (end_time - time.perf_counter()) if math.isfinite(end_time) else math.inf
        vrp_state, vrp_cut = solve_vrptw(instance, problem, iterations, params.seed,
                                         start if initial is not None else None, seconds,
                                         iterations if params.vrp_descent else 0)  # fmt: skip
        start = repair(problem, vrp_state)
        if is_tour(instance):
            start, tour_cut = improve_tours(problem, start, _kicks(params), params.seed, end_time)
            vrp_cut = vrp_cut or tour_cut
    elif params.method is SequencerMethod.TOUR:
        if not is_tour(instance):
            raise ParamError("sequencer", params.method.value, "needs an instance without windows, makespan weight "
                             "or relative constraints but a final return (sequencer.is_tour)")
        begin = start if initial is not None else nearest_neighbour(problem)[0]
        start, vrp_cut = improve_tours(problem, begin, _kicks(params), params.seed, end_time)
        if W > TOUR_REFINE_WAYPOINTS:  # the tabu search's iterations cost seconds here, for little
            start, others, scored, cut = _polished(instance, problem, surrogate, start, params, end_time) if not vrp_cut \
                else (start, (), 0, False)  # fmt: skip
            stopped = Stopped.TIME_LIMIT if vrp_cut or cut else Stopped.WORK
            return SequencerResult(start.to_assignment(), surrogate(start), 0, scored, time.perf_counter() - t0, stopped,
                                   others)  # fmt: skip
    elif initial is None and warm:
        start = nearest_neighbour(problem)[0]
    clock = Deadline(end_time) if math.isfinite(end_time) else None
    steady = None if on_steady is None else (lambda st: on_steady(st.to_assignment()))
    out, fired, search = _search(problem, surrogate, start, params, clock, steady)
    if (params.turn_share > 0.0 and search.score(out.state) < problem.full_score
            and not isinstance(fired, Interrupted) and fired is not clock):  # fmt: skip
        # The turns the legs force made the durations longer than the bare estimates: where the
        # search then ends short of a full schedule, the bare estimates get their own search
        # from its incumbent (every schedule consistent with the turns is consistent without).
        bare = build_problem(instance, estimates, bounds, free_rate=params.free_rate, turn_pad=params.turn_pad)
        bare_surrogate = SurrogateObjective(params.surrogate, bare, instance=instance, estimates=estimates, bounds=bounds,
                                            turns=params.surrogate_turns)
        again, fired, search = _search(bare, bare_surrogate, out.state, params, clock, steady)
        problem, surrogate = bare, bare_surrogate
        out = replace(again, iterations=out.iterations + again.iterations, evaluations=out.evaluations + again.evaluations)
    if (params.free_rate > 0.0 and search.score(out.state) < problem.full_score
            and not isinstance(fired, Interrupted) and fired is not clock):  # fmt: skip
        # Priced waiting steers the search away from the insertions that wait, and on some
        # missions it then ends short of a full schedule that exists: a search with free
        # waiting from its incumbent, and where that schedules more, the priced search again
        # from its answer.
        free = build_problem(instance, estimates, bounds, free_rate=0.0, turn_pad=params.turn_pad,
                             turn_share=problem.turn_share)  # fmt: skip
        free_surrogate = SurrogateObjective(params.surrogate, free, instance=instance, estimates=estimates, bounds=bounds)
        found, fired, free_search = _search(free, free_surrogate, out.state, params, clock, None)
        done = (out.iterations + found.iterations, out.evaluations + found.evaluations)
        if free_search.score(found.state) > search.score(out.state):
            if fired is clock or isinstance(fired, Interrupted):  # more scheduled, no time to price it
                out = replace(found, value=surrogate.value(found.state))
            else:
                again, fired, search = _search(problem, surrogate, found.state, params, clock, steady)
                done = (done[0] + again.iterations, done[1] + again.evaluations)
                out = again
        out = replace(out, iterations=done[0], evaluations=done[1])
    stopped = (Stopped.INTERRUPTED if isinstance(fired, Interrupted) else Stopped.TIME_LIMIT if fired is clock or vrp_cut
               else Stopped.STALL if isinstance(fired, StallTime) else Stopped.WORK)  # fmt: skip
    state, value, others, scored = out.state, out.value, (), 0
    if stopped in (Stopped.WORK, Stopped.STALL):  # not once the clock or a signal cut the search
        state, others, scored, cut = _polished(instance, problem, surrogate, state, params, end_time)
        value = out.value if state is out.state else surrogate(state)
        stopped = Stopped.TIME_LIMIT if cut else stopped
    return SequencerResult(state.to_assignment(), value, out.iterations, out.evaluations + scored,
                           time.perf_counter() - t0, stopped, others)  # fmt: skip


def _search(problem: Problem, surrogate: SurrogateObjective, start: State, params: SequencerParams,
            clock: Deadline | None, steady: Callable[[State], None] | None) -> tuple[Outcome, object, TabuSearch]:
    """One tabu search from `start` under the stop of `params` (and `clock`): its outcome, the
    criterion that stopped it, and the search."""
    work = [MaxIterations(params.max_iterations)] if params.max_iterations is not None else []
    stall = NoImprovement(params.stall_iterations) if params.stall_seconds is None else StallTime(params.stall_seconds)
    stop = FirstOf(Interrupted(), *([clock] if clock is not None else []), *work, stall)
    search = TabuSearch(problem, surrogate, default_moves(params.strong_moves), tenure=params.tabu_tenure, seed=params.seed)
    out = search.run(start, stop, steady, STEADY_ITERATIONS)
    return out, stop.fired, search


def _polished(instance: Instance, problem: Problem, surrogate: SurrogateObjective, state: State,
              params: SequencerParams, end_time: float) -> tuple[State, tuple[RunnerUp, ...], int, bool]:  # fmt: skip
    """`state` with its routes reordered by their turns (`turn_polish`) where that applies (an
    `is_tour` instance whose turns are at least MIN_TURN_SHARE of the estimate), the
    runners-up, the candidate orders scored, and whether the clock cut the polish short."""
    if params.turn_polish == 0.0 or not is_tour(instance) or turn_share(instance, problem, state) < MIN_TURN_SHARE:
        return state, (), 0, False
    polished, others, scored, cut = polish_turns(instance, problem, state, params.turn_polish, params.seed, end_time)
    runners_up = tuple(RunnerUp(o.to_assignment(), surrogate(o)) for o in others)
    return (polished if polished.routes != state.routes else state), runners_up, scored, cut
