"""The planner loop: precompute, sequence, timetable, route, and feed failures back.

Paper, "Our Approach" (Figure 2) and "When Routing Fails": a leg the router cannot fly in time
passes its true minimum duration back as a new bound; the timetable is solved again with it; if
that makes the timetable infeasible, the sequencer restarts with the new separation. Waypoints
that still cannot be planned end in `unassigned`, each with a reason a person can act on.
"""

from __future__ import annotations

import math
import signal
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import __version__, compiled, interrupt
from .assemble import FlownVehicle, assemble_plan
from .diagnose import explain_unassigned
from .model import MAX_ABS, Instance, Objective, Plan, Unassigned
from .parallel import Worker, can_fork
from .precompute import Estimates, PrecomputeParams, precompute
from .router import LegCache, RouterParams, VehicleRoute, cached_legs, route_vehicle
from .sequencer import SequencerParams, sequence
from .stages import Assignment, Bounds, LPStatus, RouteFailure, Timetable
from .timetable import solve_timetable, turn_allowances
from .validate import validate_plan

SURROGATES = ("min", "greedy", "lp")
CELL_RATE = 5e6  # grid cells one Dijkstra run settles per second, conservatively, on one core
MIN_CELLS = 2_500
ROUTE_SECONDS_PER_WAYPOINT = 0.02  # what a routing round with its replans takes, roughly
ASSEMBLE_SECONDS_PER_WAYPOINT = 0.003  # assembling and self-validating a plan, per waypoint (~2x measured)
# A restart (the timetable became infeasible under the router's bounds) starts from the last
# schedule, repaired: it refines rather than searches afresh, so it stalls out sooner than the
# paper's quarter second (and 200 iterations with an iteration budget).
RESTART_STALL_SECONDS = 0.1
RESTART_STALL_ITERATIONS = 80
# The sequencer's least share of the limit, even when start-up and pre-computation used its own.
MIN_SEQUENCER_SHARE = 0.05
# Seconds the router waits for a forked child's vehicle before routing it here instead (a
# vehicle of the 200-waypoint instance takes up to about a second).
CHILD_PATIENCE = 5.0
# Relative pad on a bound fed back for a leg that failed before, doubling per repeat (`_escalated`).
CREEP_PAD = 0.002


@dataclass(frozen=True)
class SolveParams:
    """Options of `wamp solve`; each checks itself."""

    surrogate: str = "greedy"
    sequencer: str = "tabu"  # "tabu" or the "nn" baseline
    timetable: str = "lp"  # "lp" or "greedy"
    seed: int = 0
    time_limit: float = 10.0
    max_iterations: int | None = None
    makespan_weight: float | None = None
    cell_size: float | None = None
    max_replans: int = 30
    free_rate: str = "base"  # "base": waiting costs the base rate; "zero": the paper's free time
    parallel: bool = True  # use a free second core (pre-computation, routing); never changes the plan

    def __post_init__(self) -> None:
        """Each bad value is a ValueError "field: value rule" (the command line names the option)."""
        def bad(name: str, rule: str) -> ValueError:
            return ValueError(f"{name}: {getattr(self, name)!r} {rule}")

        if self.surrogate not in SURROGATES:
            raise bad("surrogate", f"is not one of {', '.join(SURROGATES)}")
        if self.sequencer not in ("tabu", "nn"):
            raise bad("sequencer", "is not one of tabu, nn")
        if self.timetable not in ("lp", "greedy"):
            raise bad("timetable", "is not one of lp, greedy")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise bad("seed", "must be a whole number >= 0")
        if not (self.time_limit > 0 and math.isfinite(self.time_limit)):
            raise bad("time_limit", "must be a positive, finite number of seconds")
        if self.max_iterations is not None and self.max_iterations < 1:
            raise bad("max_iterations", "must be at least 1")
        if self.makespan_weight is not None and not (0 <= self.makespan_weight <= MAX_ABS):  # as the instance's
            raise bad("makespan_weight", f"must be a number from 0 to {MAX_ABS:g}")
        if self.cell_size is not None and not (self.cell_size > 0 and math.isfinite(self.cell_size)):
            raise bad("cell_size", "must be a positive, finite length")
        if self.max_replans < 0:
            raise bad("max_replans", "must be >= 0")
        if self.free_rate not in ("base", "zero"):
            raise bad("free_rate", "is not one of base, zero")


@dataclass
class _Stats:
    """Per-stage seconds and counters, written under the plan's `stats`."""

    started: float = field(default_factory=time.perf_counter)
    seconds: dict[str, float] = field(default_factory=lambda: dict.fromkeys(("precompute", "sequencer", "timetable", "router", "assemble"), 0.0))
    iterations: int = 0
    evaluations: int = 0
    sequencer_runs: int = 0
    lp_solves: int = 0
    legs: int = 0
    cache_hits: int = 0
    failures: int = 0
    replans: int = 0
    restarts: int = 0
    dropped: int = 0
    bound_ratios: list[float] = field(default_factory=list)
    surrogate_objective: float | None = None
    timetable_objective: float | None = None
    precompute_info: dict[str, Any] = field(default_factory=dict)

    def clock(self, stage: str, t0: float) -> None:
        self.seconds[stage] += time.perf_counter() - t0

    def as_dict(self) -> dict[str, Any]:
        s = self.seconds
        return {
            "seconds": round(time.perf_counter() - self.started, 6),
            "stages": {
                "precompute": {"seconds": round(s["precompute"], 6), **self.precompute_info},
                "sequencer": {
                    "seconds": round(s["sequencer"], 6),
                    "iterations": self.iterations,
                    "evaluations": self.evaluations,
                    "runs": self.sequencer_runs,
                    "surrogate_objective": self.surrogate_objective,
                },
                "timetable": {
                    "seconds": round(s["timetable"], 6),
                    "lp_solves": self.lp_solves,
                    "objective": self.timetable_objective,
                },
                "router": {
                    "seconds": round(s["router"], 6),
                    "legs": self.legs,
                    "cache_hits": self.cache_hits,
                    "failures": self.failures,
                },
                "feedback": {
                    "replans": self.replans,
                    "restarts": self.restarts,
                    "dropped": self.dropped,
                    "bounds": len(self.bound_ratios),
                    "bound_over_estimate_median": round(float(np.median(self.bound_ratios)), 4) if self.bound_ratios else None,
                },
                "assemble": {"seconds": round(s["assemble"], 6)},
            },
        }


def _with_weight(instance: Instance, weight: float | None) -> Instance:
    if weight is None or weight == instance.objective.makespan_weight:
        return instance
    return instance.model_copy(update={"objective": Objective(makespan_weight=weight)})


def solve(instance: Instance, params: SolveParams | None = None, *, started: float | None = None, **kwargs: Any) -> Plan:
    """Plan `instance`: who visits what, when, and the exact route each vehicle flies.

    Keyword arguments are `SolveParams` fields (`solve(inst, surrogate="min", seed=3)`).
    `started` (a `time.perf_counter()` value, default now) is when the time limit began, so a
    caller can count its own loading against it.
    """
    params = params or SolveParams(**kwargs)
    return Planner(instance, params, started=started).run()


class Planner:
    """One solve: the stages tied together with their feedback."""

    def __init__(self, instance: Instance, params: SolveParams, *, started: float | None = None):
        self.params = params
        self.instance = _with_weight(instance, params.makespan_weight)
        loaded = compiled.load()  # Numba's kernels, before anything forks
        self.stats = _Stats()
        if started is not None:
            self.stats.started = started
        if loaded.compiled:  # the first run on this machine: compiling is not the solve's time
            self.stats.started = max(self.stats.started, time.perf_counter())
        self.deterministic = params.max_iterations is not None
        self.deadline = self.stats.started + params.time_limit
        self.cache = LegCache()
        self.free_rate = self.instance.cost.base if params.free_rate == "base" else 0.0
        self.dropped: dict[int, str] = {}  # waypoint -> why the router gave it up
        self.waiting: dict[int, str] = {}  # waypoint -> why the sequencer left it unassigned
        self.router_params = RouterParams()
        # The last routing round that reached every vehicle: (assignment, timetable, routes, failures).
        self._last: tuple[Assignment, Timetable, list[VehicleRoute | None], list[RouteFailure]] | None = None
        self._failed_before: dict[tuple[int, int, int], int] = {}  # leg -> times it failed (`_escalated`)
        self._allowance_key: tuple | None = None
        self._allowance: tuple[tuple[float, ...], ...] = ()
        # A forked child routing a likely answer of the running sequencer: (routes, bounds,
        # vehicle order, worker); see `_speculate`.
        self._spec: tuple[tuple[tuple[int, ...], ...], Bounds, list[int], Worker] | None = None
        # The timetable the running child solved first: (routes, bounds, (timetable, the
        # turn allowances it was solved with)).
        self._spec_tt: tuple[tuple[tuple[int, ...], ...], Bounds, tuple[Timetable, tuple]] | None = None
        # Vehicles routed by children, by their inputs (`_key`): (result, cache entries added).
        self._routed: dict[tuple, tuple[VehicleRoute | RouteFailure, list]] = {}
        # Time kept back at the end for routing prefixes, assembling the plan (its exact cost
        # integrals) and validating it: ASSEMBLE_SECONDS_PER_WAYPOINT each (twice what this
        # 2-core machine measures), plus min(0.5 s, 10%), at most a quarter of the limit. The
        # sequencer stops in time to leave the router `_routing_time()` before the reserve.
        T = params.time_limit
        self.reserve = min(0.25 * T, min(0.5, 0.1 * T) + ASSEMBLE_SECONDS_PER_WAYPOINT * len(instance.waypoints))

    # -- stages ---------------------------------------------------------------------------

    def _cell_cap(self) -> int:
        """Grid cells the pre-computation may use: two Dijkstra runs per waypoint must fit in a
        tenth of the time limit (at a conservative CELL_RATE), so many waypoints on a big map
        coarsen the grid, with a warning, instead of blowing the time limit. A formula of the
        instance and the limit, never of a clock, so the plan stays deterministic."""
        n_wp = max(1, len(self.instance.waypoints))
        budget = 0.1 * self.params.time_limit * CELL_RATE / (2 * n_wp)
        return int(min(PrecomputeParams.max_cells, max(MIN_CELLS, budget)))

    def _precompute(self) -> Estimates:
        t0 = time.perf_counter()
        est = precompute(self.instance, PrecomputeParams(cell_size=self.params.cell_size, max_cells=self._cell_cap(),
                                                       parallel=self.params.parallel))
        self.stats.clock("precompute", t0)
        g = est.grid
        self.stats.precompute_info = {"cells": g.n_cells, "cell_size": g.cell, "warnings": list(est.warnings)}
        return est

    def _sequence(self, est: Estimates, bounds: Bounds, initial: Assignment | None) -> Assignment:
        p = self.params
        remaining = max(0.05, self.deadline - time.perf_counter())
        sp = SequencerParams(
            surrogate=p.surrogate,
            method=p.sequencer,
            seed=p.seed + self.stats.sequencer_runs,
            time_limit=min(remaining, p.time_limit),
            max_iterations=p.max_iterations,
            free_rate=self.free_rate,
            **({} if initial is None else {"stall_seconds": RESTART_STALL_SECONDS,
                                           "stall_iterations": RESTART_STALL_ITERATIONS}),
        )
        t0 = time.perf_counter()
        stop_by = None
        if not self.deterministic:
            # A short limit can be spent on start-up and pre-computation before the sequencer's
            # share begins: it still gets MIN_SEQUENCER_SHARE of the limit, enough for a first
            # full schedule of a few dozen waypoints, so that the router has something to fly.
            stop_by = max(self.deadline - self.reserve - self._routing_time(),
                          time.perf_counter() + MIN_SEQUENCER_SHARE * p.time_limit)
        steady = (lambda a: self._speculate(est, bounds, a)) if self.params.parallel else None
        res = sequence(self.instance, est, bounds, sp, initial=initial, deadline=stop_by, on_steady=steady)
        self.stats.clock("sequencer", t0)
        if stop_by is not None and time.perf_counter() >= stop_by:
            # Stopped by the clock, not by the stall rule: what it left waiting may have fitted.
            for j in res.assignment.unassigned:
                self.waiting[j] = "time ran out before the sequencer could schedule it"
        self.stats.sequencer_runs += 1
        self.stats.iterations += res.iterations
        self.stats.evaluations += res.evaluations
        self.stats.surrogate_objective = res.objective if math.isfinite(res.objective) else None
        return self._without_dropped(res.assignment)

    def _routing_time(self) -> float:
        """Seconds kept from the sequencer for routing (besides the reserve): 15% of the limit,
        more with many waypoints (ROUTE_SECONDS_PER_WAYPOINT each), at most half."""
        T = self.params.time_limit
        return min(0.5 * T, max(0.15 * T, ROUTE_SECONDS_PER_WAYPOINT * len(self.instance.waypoints)))

    def _without_dropped(self, asg: Assignment) -> Assignment:
        if not self.dropped:
            return asg
        routes = tuple(tuple(j for j in r if j not in self.dropped) for r in asg.routes)
        un = tuple(sorted(set(asg.unassigned) | set(self.dropped)))
        return Assignment(routes, un)

    def _allowances(self, est: Estimates, asg: Assignment) -> tuple[tuple[float, ...], ...]:
        # Replans keep the assignment and change only bounds: compute once per assignment.
        if self._allowance_key != asg.routes:
            self._allowance_key = asg.routes
            self._allowance = turn_allowances(self.instance, est, asg)
        return self._allowance

    def _timetable_here_or_ahead(self, est: Estimates, asg: Assignment, bounds: Bounds) -> Timetable:
        """The timetable a child solved ahead for this assignment and these bounds, or solved now."""
        self._collect()
        ahead, self._spec_tt = self._spec_tt, None
        if ahead is not None and ahead[0] == asg.routes and ahead[1] is bounds:
            tt, allowance = ahead[2]
            # The allowances are a function of the assignment alone: the replans reuse them.
            self._allowance_key, self._allowance = asg.routes, allowance
            return self._counted(tt)
        return self._timetable(est, asg, bounds)

    def _counted(self, tt: Timetable) -> Timetable:
        self.stats.lp_solves += 1
        if tt.status is LPStatus.OPTIMAL:
            self.stats.timetable_objective = tt.objective
        return tt

    def _timetable(self, est: Estimates, asg: Assignment, bounds: Bounds) -> Timetable:
        t0 = time.perf_counter()
        tt = solve_timetable(
            self.instance, est, asg, bounds, method=self.params.timetable, free_rate=self.free_rate,
            allowance=self._allowances(est, asg),
        )
        self.stats.clock("timetable", t0)
        return self._counted(tt)

    # -- routing on the second core -------------------------------------------------------
    #
    # `route_vehicle` is a pure function of (vehicle, route, times) and of that vehicle's
    # entries in the leg cache (`LegCache.version`): a result computed by a forked child for
    # the same four things is the result this process would compute, and replaying the child's
    # cache entries leaves the cache as routing here would. So children route ahead (during the
    # sequencer) and beside (during a routing round), and the plan never depends on it.

    def _key(self, v: int, route: tuple[int, ...], times: tuple[float, ...]) -> tuple:
        return (v, tuple(route), tuple(times), self.cache.version(v))

    def _speculate(self, est: Estimates, bounds: Bounds, asg: Assignment) -> None:
        """The sequencer has a full schedule that has stood a few iterations: perhaps it is the
        answer (the stall rule waits a quarter second after the last incumbent), so a forked
        child solves its timetable and routes its vehicles now, while the search goes on. What
        an earlier child finished is kept (`_collect`); a vehicle whose route and times did not
        change is not routed again. The sequencer calls again every few iterations while the
        schedule stands: a repeat for the running child's schedule does nothing, and one that
        found the machine busy (`can_fork`) last time forks now if it can."""
        self._collect()
        if self._spec is not None and self._spec[0] == asg.routes and self._spec[1] is bounds:
            return
        self._drop_speculation()
        routes = asg.routes
        order = sorted((v for v, route in enumerate(routes) if route), key=lambda v: -len(routes[v]))
        if len(order) < 2 or not can_fork():
            # Not while the other core is busy (the sequencer offers the schedule again), nor
            # for one route: it cannot be split between processes, and routing it ahead keeps
            # the child busy through the whole stall, slowing the search it competes with for
            # memory: kroA100 (one vehicle, 100 waypoints), 300 iterations sequenced in
            # 0.82-1.53 s with it against 0.46-0.58 s without.
            return
        memo: list[Timetable] = []

        def timetable() -> tuple[Timetable, tuple[tuple[float, ...], ...]]:
            memo.append(self._timetable(est, asg, bounds))
            return memo[0], self._allowances(est, asg)

        def task(v: int):
            if memo[0].status is not LPStatus.OPTIMAL:
                return None
            key = self._key(v, routes[v], memo[0].times[v])
            return key, (None if key in self._routed else self._route_one(est, v, *key[1:3], journal=True))

        # The child solves the timetable first and sends it too: the same LP, the same answer.
        self._spec = (routes, bounds, order, Worker(order, task, first=timetable))

    def _collect(self) -> None:
        """Keep the results the running child has sent so far, by their inputs; forget those
        whose vehicle's cache has moved on (they can never be asked for again)."""
        if self._spec is None:
            return
        for i, got in self._spec[3].drain().items():
            if i == Worker.FIRST:
                self._spec_tt = (self._spec[0], self._spec[1], got)
            elif got is not None and got[1] is not None:
                self._routed[got[0]] = got[1]
        for key in [k for k in self._routed if k[3] != self.cache.version(k[0])]:
            del self._routed[key]

    def _drop_speculation(self) -> None:
        if self._spec is not None:
            self._collect()
            self._spec[3].close()
            self._spec = None

    def _replay(self, hit: tuple[VehicleRoute | RouteFailure, list] | None) -> VehicleRoute | RouteFailure | None:
        """A result routed elsewhere for exactly these inputs, its cache entries replayed."""
        if hit is None:
            return None
        res, journal = hit
        for k, leg in journal:
            self.cache.put(k, leg)
        return res

    def _route(self, est: Estimates, asg: Assignment, tt: Timetable, bounds: Bounds) -> tuple[list[VehicleRoute | None], list[RouteFailure]]:
        """Route every vehicle; failures are collected (the first of each vehicle), not fatal.

        Results a child routed ahead for these inputs are taken as they are. When the running
        child is routing this very assignment and bounds, this process works through its list
        too; otherwise, with a second core free, a new child (a `parallel.Worker`) gets the
        vehicles ordered by the legs they have left to fly (legs not in the cache), most first.
        Either way each side, when free, takes the longest vehicle the other has not started
        (`_claim_order`); without a child this process routes them longest first.
        """
        t0 = time.perf_counter()
        routes = asg.routes
        results: dict[int, VehicleRoute | RouteFailure | None] = {}
        todo = [v for v, route in enumerate(routes) if route]
        keys = {v: self._key(v, routes[v], tt.times[v]) for v in todo}
        self._collect()
        for v in todo:
            res = self._replay(self._routed.pop(keys[v], None))
            if res is not None:
                results[v] = res
        spec, self._spec = self._spec, None
        if spec is not None and spec[0] == routes and spec[1] is bounds:
            order, worker = spec[2], spec[3]
        else:
            if spec is not None:
                spec[3].close()
            todo = [v for v in todo if v not in results]
            left = {v: len(routes[v]) - cached_legs(self.instance, v, routes[v], tt.times[v], self.cache) for v in todo}
            order = sorted(todo, key=lambda v: -left[v])
            worker = None
            if self.params.parallel and sum(1 for v in todo if left[v]) >= 2 and can_fork():
                worker = Worker(order, lambda v: (keys[v], self._route_one(est, v, routes[v], tt.times[v], journal=True)))
        try:
            if worker is not None:
                for i, v in enumerate(order):
                    if v in results:
                        worker.claim(i)  # replayed already: the child need not route it
            for i, here in self._claim_order(order, results, worker):
                v = order[i]
                if not here:
                    # A vehicle the child has not sent within CHILD_PATIENCE seconds of asking
                    # is routed here instead (the same result: a hung child costs only time).
                    deadline = time.perf_counter() + CHILD_PATIENCE
                    if not self.deterministic:
                        deadline = min(deadline, self.deadline - self.reserve)
                    ok, got = worker.take(i, deadline, stop=lambda: interrupt.requested() is not None)
                    if ok and got is not None and got[0] == keys[v] and got[1] is not None:
                        results[v] = self._replay(got[1])
                        continue
                    if not (ok or worker.dead) and (interrupt.requested() is not None or self._out_of_time()):
                        results[v] = None  # out of time or interrupted: not reached
                        continue
                if interrupt.requested() is not None or self._out_of_time():
                    results[v] = None  # not reached: `_prefixes` gives its waypoints up
                    continue
                results[v] = self._route_one(est, v, routes[v], tt.times[v])
        finally:
            if worker is not None:
                worker.close()
            self.stats.clock("router", t0)
        out: list[VehicleRoute | None] = []
        failures: list[RouteFailure] = []
        for v, route in enumerate(routes):
            res = results.get(v) if route else VehicleRoute(segs=(), visit_times=(), legs_routed=0, cache_hits=0)
            if isinstance(res, RouteFailure):
                self.stats.failures += 1
                failures.append(res)
                res = None
            elif res is not None and route:
                self.stats.legs += res.legs_routed
                self.stats.cache_hits += res.cache_hits
            out.append(res)
        return out, failures

    @staticmethod
    def _claim_order(order: list[int], results: dict, worker: Worker | None) -> Iterator[tuple[int, bool]]:
        """The tasks of `order` (longest first) not in `results`, in the order this process
        takes them, each with whether it claimed it (True: route it here; False: the child
        started it, take the child's result).

        Each time, the longest task the child has not started (both sides take the longest
        task left when they are free, which finishes a round sooner than taking from opposite
        ends: when the speculating child is busy with the longest vehicle, this process takes
        the next longest, not the shortest, and the child the short ones after); once the child
        has started every task left, the rest in order, to be taken from the child.
        """
        left = [i for i, v in enumerate(order) if v not in results]
        while left:
            i = next((i for i in left if worker is None or worker.claim(i)), None)
            if i is None:
                yield from ((i, False) for i in left)
                return
            left.remove(i)
            yield i, True

    def _route_one(self, est: Estimates, v: int, route: tuple[int, ...], times: tuple[float, ...],
                   journal: bool = False):
        """One vehicle through the router; with `journal`, also the cache entries it added."""
        if journal:
            self.cache.journal = []
        res = route_vehicle(self.instance, est, v, route, times, params=self.router_params, cache=self.cache)
        return (res, self.cache.journal) if journal else res

    def _out_of_time(self) -> bool:
        if interrupt.requested() is not None:
            return True
        return not self.deterministic and time.perf_counter() > self.deadline - self.reserve

    def _stop_reason(self) -> str:
        sig = interrupt.requested()
        if sig is not None:
            return f"interrupted ({signal.Signals(sig).name}) before the router could fly this leg"
        return "time ran out before the router could fly this leg"

    def _check_interrupt(self, stage: str) -> None:
        """Before any vehicle was routed there is no plan to give: say so."""
        sig = interrupt.requested()
        if sig is not None:
            raise interrupt.Interrupted(sig, stage)

    # -- the loop -------------------------------------------------------------------------

    def run(self) -> Plan:
        try:
            return self._run()
        finally:
            self._drop_speculation()

    def _run(self) -> Plan:
        if not self.deterministic and time.perf_counter() >= self.deadline:
            return self._too_late()
        est = self._precompute()
        self._check_interrupt("pre-computation")
        bounds = Bounds()
        asg = self._sequence(est, bounds, None)
        self._check_interrupt("sequencing")
        for _ in range(self.params.max_replans + 1):
            tt = self._timetable_here_or_ahead(est, asg, bounds)
            if tt.status is not LPStatus.OPTIMAL:
                # Paper: the updated LP is infeasible, so the ordering is invalid: restart the sequencer.
                if self._out_of_time():
                    if self._last is not None:
                        return self._assemble(est, *self._anytime(est, *self._last))
                    break
                self.stats.restarts += 1
                asg = self._sequence(est, bounds, asg)
                continue
            routed, failures = self._route(est, asg, tt, bounds)
            if not failures and None not in routed:
                return self._assemble(est, asg, routed)
            if self._out_of_time():
                # Anytime answer: keep each failed vehicle's routed prefix, on the same timetable.
                return self._assemble(est, *self._anytime(est, asg, tt, routed, failures))
            self._last = (asg, tt, routed, failures)
            # Paper, "When Routing Fails": the true minimum durations become new bounds.
            self.stats.replans += 1
            for f in (g for first in failures for g in (first, *first.later)):
                self.stats.bound_ratios.append(f.min_duration / max(est.leg(f.vehicle, f.node, f.waypoint).t_min, 1e-12))
                bounds = bounds.with_bound(f.vehicle, f.node, f.waypoint, self._escalated(f))
        routed, asg = self._route_dropping(est, asg, bounds)
        return self._assemble(est, asg, routed)

    def _escalated(self, f: RouteFailure) -> float:
        """The bound fed back for a failed leg: its reported minimum, padded when the same leg
        (vehicle, from-node, waypoint) has failed before, by CREEP_PAD doubling each time.

        A leg's minimum depends on its start pose, which moves when the legs before it are
        routed again on the next timetable; two neighbouring legs can then each fail by a
        fraction of a percent, round after round, until `max_replans` runs out and waypoints
        are dropped (seen on a 4-vehicle, 40-waypoint scaling instance: 29 replans, two
        waypoints dropped, each bound 0.2% above the last). Doubling the pad ends such a creep
        in a few rounds, at the price of that much idle time on legs that failed repeatedly.
        """
        key = (f.vehicle, f.node, f.waypoint)
        again = self._failed_before.get(key, 0)
        self._failed_before[key] = again + 1
        if not again or not math.isfinite(f.min_duration):
            return f.min_duration
        return f.min_duration * (1.0 + CREEP_PAD * 2.0 ** (again - 1))

    def _anytime(
        self, est: Estimates, asg: Assignment, tt: Timetable, routed: list[VehicleRoute | None], failures: list[RouteFailure]
    ) -> tuple[Assignment, list[VehicleRoute]]:
        """The answer at the deadline: routed prefixes of this round, or of the last round that
        reached every vehicle when this one was cut short before some (its legs are cached)."""
        cut_short = any(r is None for r in routed) and len(failures) < sum(r is None for r in routed)
        if cut_short and self._last is not None:
            asg, tt, routed, failures = self._last
        return self._prefixes(est, asg, tt, routed, failures)

    def _prefixes(
        self, est: Estimates, asg: Assignment, tt: Timetable, routed: list[VehicleRoute | None], failures: list[RouteFailure]
    ) -> tuple[Assignment, list[VehicleRoute]]:
        """Cut each failed vehicle's route before its failing leg; the legs before it are cached."""
        routes = list(asg.routes)
        out: list[VehicleRoute] = []
        for v, vr in enumerate(routed):
            if vr is not None:
                out.append(vr)
                continue
            f = next((x for x in failures if x.vehicle == v), None)
            k = f.leg if f is not None else 0  # None: interrupted before this vehicle
            for j in routes[v][k:]:
                self.dropped.setdefault(j, self._stop_reason())
            routes[v] = routes[v][:k]
            res = route_vehicle(self.instance, est, v, routes[v], tt.times[v][:k], params=self.router_params, cache=self.cache) if k else None
            if res is None or isinstance(res, RouteFailure):
                for j in routes[v]:
                    self.dropped.setdefault(j, self._stop_reason())
                routes[v] = ()
                res = VehicleRoute(segs=(), visit_times=(), legs_routed=0, cache_hits=0)
            out.append(res)
        un = tuple(sorted(set(asg.unassigned) | set(self.dropped)))
        return Assignment(tuple(routes), un), out

    def _route_dropping(self, est: Estimates, asg: Assignment, bounds: Bounds) -> tuple[list[VehicleRoute], Assignment]:
        """Last resort once feedback is exhausted: give up failing waypoints one at a time."""
        while True:
            tt = self._timetable(est, asg, bounds)
            if tt.status is not LPStatus.OPTIMAL:
                # Drop the last waypoint of the longest route until the timetable is feasible.
                v = max(range(len(asg.routes)), key=lambda i: len(asg.routes[i]))
                self.dropped[asg.routes[v][-1]] = "no timetable meets every constraint with the router's leg durations"
            else:
                routed, failures = self._route(est, asg, tt, bounds)
                if not failures and None not in routed:
                    return routed, asg
                if self._out_of_time():
                    asg, routed = self._anytime(est, asg, tt, routed, failures)
                    return routed, asg
                for f in failures:
                    self.dropped[f.waypoint] = f.reason or "the router could not fly this leg in time"
            self.stats.dropped += 1
            asg = self._without_dropped(asg)

    def _too_late(self) -> Plan:
        """The time limit was used up before planning began (by start-up, in `wamp solve`):
        answer at once, every waypoint unassigned, rather than overrun the limit by a whole
        pre-computation that could not lead to a plan anyway."""
        t0 = time.perf_counter()
        inst = self.instance
        why = (f"the time limit ({self.params.time_limit:g} s) was used up before planning began "
               f"({t0 - self.stats.started:.2f} s had passed: start-up and loading)")
        plan = assemble_plan(inst, [FlownVehicle() for _ in inst.vehicles],
                             [Unassigned(waypoint=w.id, reason=f"{w.id}: {why}") for w in inst.waypoints], solver=self._solver_info())
        self.stats.clock("assemble", t0)
        return plan.model_copy(update={"stats": self.stats.as_dict()})

    def _assemble(self, est: Estimates, asg: Assignment, routed: list[VehicleRoute]) -> Plan:
        t0 = time.perf_counter()
        inst = self.instance
        flown = []
        for route, vr in zip(asg.routes, routed, strict=True):
            visits = tuple((inst.waypoints[j].id, float(t)) for j, t in zip(route, vr.visit_times, strict=True))
            flown.append(FlownVehicle(tuple(vr.segs), visits))
        unassigned_idx = sorted(set(range(len(inst.waypoints))) - {j for r in asg.routes for j in r})
        reasons = explain_unassigned(inst, est, unassigned_idx, {**self.waiting, **self.dropped})
        unassigned = [Unassigned(waypoint=inst.waypoints[j].id, reason=reasons[j]) for j in unassigned_idx]
        plan = assemble_plan(inst, flown, unassigned, stats=None, solver=self._solver_info())
        violations = validate_plan(plan)
        if violations:
            # Never write an invalid plan: give up the offending vehicles' waypoints, say why.
            bad = {int(v.where.split("[")[1].split("]")[0]) for v in violations if v.where.startswith("vehicles[")}
            extra = []
            for vi in sorted(bad):
                for j in asg.routes[vi]:
                    extra.append(Unassigned(waypoint=inst.waypoints[j].id, reason=f"internal: the routed path failed validation ({violations[0]})"))
                flown[vi] = FlownVehicle()
            plan = assemble_plan(inst, flown, unassigned + extra, solver=self._solver_info())
            self.stats.dropped += len(extra)
        self.stats.clock("assemble", t0)
        return plan.model_copy(update={"stats": self.stats.as_dict()})

    def _solver_info(self) -> dict[str, Any]:
        p = self.params
        return {
            "version": __version__,
            "surrogate": p.surrogate,
            "sequencer": p.sequencer,
            "timetable": p.timetable,
            "seed": p.seed,
            "time_limit": p.time_limit,
            "max_iterations": p.max_iterations,
        }
