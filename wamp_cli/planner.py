"""The planner: precompute, sequence, fly and feed back, assemble (paper, Figure 2).

Paper, "Our Approach" and "When Routing Fails": a leg the router cannot fly in time passes its
true minimum duration back as a new bound; the timetable is solved again with it; if that makes
the timetable infeasible, the sequencer restarts with the new separation. Waypoints that still
cannot be planned end in `unassigned`, each with a reason a person can act on.

The stages are `precompute`, `sequencer`, `fly` (the timetable and the router, one round per
call) and `feedback`; `budget` shares the time limit between them and `parallel.speculation`
routes on a free second core. This module ties them together.
"""

from __future__ import annotations

import math
import re
import signal
import time
from dataclasses import replace
from typing import Any

from . import __version__, compiled, interrupt
from .assemble import FlownVehicle, assemble_plan
from .budget import TimeBudget
from .diagnose import explain_unassigned
from .feedback import BoundRule, every_failure, twins_of
from .fly import Flight, Flyer, flown_vehicles, waiting_priced
from .model import Instance, Objective, Plan, Unassigned
from .options import SequencerMethod, Stopped, StopRule
from .parallel.speculation import SecondCore
from .params import SolveParams
from .precompute import PrecomputeParams, precompute
from .priority import Priorities
from .replan import Previous, buys_enough, differences, moved, reordered
from .router import STOPPED, RouterParams, VehicleRoute
from .sequencer import (
    RunnerUp,
    SequencerParams,
    SequencerResult,
    choose_method,
    is_tour,
    sequence,
    work_budget,
)
from .sequencer.turns import ChainedTurns
from .stages import Assignment, Bounds, Estimates, RouteFailure, TimetableStatus
from .stats import SolveStats
from .validate import validate_plan

CELL_RATE = 5e6  # grid cells one grid search settles per second, conservatively, on one core
MIN_CELLS = 2_500
# A restart (the timetable became infeasible under the router's bounds) starts from the last
# schedule, repaired: it refines rather than searches afresh, so it stalls out sooner than the
# paper's quarter second (and 200 iterations with an iteration budget).
RESTART_STALL_SECONDS = 0.1
RESTART_STALL_ITERATIONS = 80
# A re-plan's searches stop after this share of a restart's stall: they start from the old
# plan's orders, a local optimum but for the edit (docs/design.md, "Re-planning").
REPLAN_STALL = 0.1
PAPER_STALL_SECONDS = 0.25  # paper, "Sequencer": a quarter second without a new incumbent


def solve(instance: Instance, params: SolveParams | None = None, *, started: float | None = None,
          previous: Plan | None = None, **kwargs: Any) -> Plan:
    """Plan `instance`: who visits what, when, and the exact route each vehicle flies.

    Keyword arguments are `SolveParams` fields (`solve(inst, surrogate="min", seed=3)`).
    `started` (a `time.perf_counter()` value, default now) is when the time limit began, so a
    caller can count its own loading against it. `previous`, an earlier plan of this or an
    edited instance, seeds the search and the new plan stays close to it (`replan`).
    """
    params = params or SolveParams(**kwargs)
    return Planner(instance, params, started=started, previous=previous).run()


def precompute_params(instance: Instance, params: SolveParams) -> PrecomputeParams:
    """The pre-computation a solve with `params` makes: its grid may use as many cells as two
    grid searches per waypoint can settle in a tenth of the time limit (at a conservative
    CELL_RATE), so many waypoints on a big map coarsen the grid, with a warning, instead of
    blowing the limit. A formula of the instance and the limit, never of a clock, so the plan
    stays deterministic."""
    n_wp = max(1, len(instance.waypoints))
    budget = 0.1 * params.time_limit * CELL_RATE / (2 * n_wp)
    cap = int(min(PrecomputeParams.max_cells, max(MIN_CELLS, budget)))
    return PrecomputeParams(cell_size=params.cell_size, max_cells=cap, parallel=params.parallel)


def estimates_for(instance: Instance, params: SolveParams = SolveParams()) -> Estimates:
    """The estimates `solve(instance, params)` plans with (the same grid)."""
    est = precompute(_with_weight(instance, params.makespan_weight), precompute_params(instance, params))
    return waiting_priced(est, params.free_rate)


def _with_weight(instance: Instance, weight: float | None) -> Instance:
    if weight is None or weight == instance.objective.makespan_weight:
        return instance
    return instance.model_copy(update={"objective": Objective(makespan_weight=weight)})


class Planner:
    """One solve: the stages tied together with their feedback (see the module doc)."""

    def __init__(self, instance: Instance, params: SolveParams, *, started: float | None = None,
                 previous: Plan | None = None):
        self.params = params
        self.instance = _with_weight(instance, params.makespan_weight)
        self.previous = None if previous is None else Previous.of(previous, self.instance)
        loaded = compiled.load()  # Numba's kernels, before anything forks
        began = time.perf_counter() if started is None else started
        if loaded.compiled:  # the first run on this machine: compiling is not the solve's time
            began = max(began, time.perf_counter())
        self.budget = TimeBudget(began, params.time_limit, len(instance.waypoints),
                                 clocked=params.max_iterations is None)  # fmt: skip
        self.stats = SolveStats(started=began)
        self.dropped: dict[int, str] = {}  # waypoint -> why the router gave it up
        self.waiting: dict[int, str] = {}  # waypoint -> why the sequencer left it unassigned
        self.bound_rule = BoundRule(twins_of(instance))
        self.tour = is_tour(instance)
        self.last: Flight | None = None  # the last routing round that reached every vehicle
        self.alternatives: tuple[RunnerUp, ...] = ()  # the last sequencer run's runners-up
        self.second_core: SecondCore | None = None
        self.flyer: Flyer | None = None

    def run(self) -> Plan:
        try:
            return self._run()
        finally:
            if self.second_core is not None:
                self.second_core.close()
            # The flyer, its helper and this planner refer to each other (should_stop, helper):
            # cut the ring, so that a long-lived process frees a solve's grids and caches as
            # soon as it returns, not at the next cyclic garbage collection.
            if self.flyer is not None:
                self.flyer.helper = None
            self.flyer = self.second_core = self.last = None

    def _run(self) -> Plan:
        if self.budget.used_up():
            return self._too_late()
        est = self._precompute()
        self._check_interrupt("pre-computation")
        flyer = self._flyer(est)
        bounds = Bounds()
        if self.previous is not None:  # the old plan's legs: flown already, and how long they take
            self.previous.seed(flyer.cache)
            bounds = self.previous.bounds()
        asg = self._sequence(est, bounds, None) if self.previous is None else self._resequence(est, bounds)
        self._check_interrupt("sequencing")
        for _ in range(self.params.max_replans + 1):
            flight = flyer.fly(asg, bounds)
            if flight.timetable.status is not TimetableStatus.OPTIMAL:
                # Paper: the updated LP is infeasible, so the ordering is invalid: restart the sequencer.
                if self._out_of_time():
                    if self.last is not None:
                        return self._assemble(est, *self._anytime(flyer, self.last))
                    break
                self.stats.restarts += 1
                asg = self._sequence(est, bounds, asg)
                continue
            if flight.flown:
                return self._assemble(est, *self._cheapest(flyer, asg, list(flight.routes), bounds))
            late = self._flown_late(flight)
            if late is not None:
                return self._assemble(est, *self._cheapest(flyer, asg, late, bounds))
            if self._out_of_time():
                # Anytime answer: keep each failed vehicle's routed prefix, on the same timetable.
                return self._assemble(est, *self._anytime(flyer, flight))
            self.last = flight
            # Paper, "When Routing Fails": the true minimum durations become new bounds.
            self.stats.replans += 1
            bounds = self._feed_back(est, bounds, flight.failures)
        routed, asg = self._route_dropping(flyer, asg, bounds)
        return self._assemble(est, asg, routed)

    # -- the stages -----------------------------------------------------------------------

    def _precompute(self) -> Estimates:
        t0 = time.perf_counter()
        est = waiting_priced(precompute(self.instance, precompute_params(self.instance, self.params)), self.params.free_rate)
        self.stats.precompute_seconds += time.perf_counter() - t0
        g = est.grid
        self.stats.precompute_info = {"cells": g.n_cells, "cell_size": g.cell, "warnings": list(est.warnings)}
        return est

    def _flyer(self, est: Estimates) -> Flyer:
        flyer = Flyer(self.instance, est, router=RouterParams(), timetable=self.params.timetable,
                      free_rate=self.params.free_rate, should_stop=self._out_of_time)  # fmt: skip
        self.stats.flights = flyer.log
        self.flyer = flyer
        if self.params.parallel:
            self.second_core = flyer.helper = SecondCore(flyer, self.budget.routing_deadline)
        return flyer

    def _sequence(self, est: Estimates, bounds: Bounds, initial: Assignment | None) -> Assignment:
        res = self._run_sequencer(self.instance, est, bounds, self._sequencer_params(initial is not None), initial)
        pr = Priorities.of(self.instance)
        score = lambda a: pr.score(j for r in a.routes for j in r)  # noqa: E731
        if (initial is not None and self.previous is None and res.stopped is Stopped.WORK
                and score(res.assignment) < score(initial)):  # fmt: skip
            # A restart repairs the last schedule under the new bounds; where that search ends
            # below the plan-order score of the schedule it started from, a search from nothing
            # (a restart's budget) may not, and the plan order keeps the better. (Not in a
            # re-plan, whose searches stay close to the old plan.)
            waiting, stopped = dict(self.waiting), list(self.stats.stopped)
            cold = self._run_sequencer(self.instance, est, bounds, self._sequencer_params(True), None)
            if score(cold.assignment) > score(res.assignment):
                res = cold
            else:  # the cold search's reasons and stop are not the answer's
                self.waiting, self.stats.stopped = waiting, stopped
                self.stats.surrogate_objective = res.objective if math.isfinite(res.objective) else None
        self.alternatives = tuple(replace(a, assignment=self._without_dropped(a.assignment)) for a in res.alternatives)
        return self._without_dropped(res.assignment)

    def _cheapest(self, flyer: Flyer, asg: Assignment, routes: list[VehicleRoute],
                  bounds: Bounds) -> tuple[Assignment, list[VehicleRoute]]:  # fmt: skip
        """The flown assignment, or the cheapest of the sequencer's runners-up
        (`SequencerResult.alternatives`, where it reordered routes by their turns) once each is
        flown as well, through rounds of feedback like the first (their failures are not
        counted as replans or bounds in `stats`), while time remains. A runner-up whose flown
        plan the validator rejects is passed over; the first of equally cheap ones wins."""
        best = asg
        if not self.alternatives:
            return best, routes
        log = flyer.log
        best_objective, best_timetable = self._objective(asg, routes), log.timetable_objective
        for alt in self.alternatives:
            if self._out_of_time():
                break
            flown = self._fly_through(flyer, alt.assignment, bounds)
            self.stats.alternatives += 1
            objective = math.inf if flown is None else self._objective(alt.assignment, flown)
            if objective < best_objective - 1e-9 * max(1.0, abs(best_objective)):
                best, routes, best_objective, best_timetable = alt.assignment, flown, objective, log.timetable_objective
                self.stats.surrogate_objective = alt.objective if math.isfinite(alt.objective) else None
        self.alternatives = ()
        log.timetable_objective = best_timetable  # the winner's timetable, in `stats`
        return best, routes

    def _fly_through(self, flyer: Flyer, asg: Assignment, bounds: Bounds) -> list[VehicleRoute] | None:
        """`asg` flown with the planner's feedback (from `bounds`), or None when its timetable
        turns infeasible, the router cannot fly it or time runs out."""
        for _ in range(self.params.max_replans + 1):
            flight = flyer.fly(asg, bounds)
            if flight.timetable.status is not TimetableStatus.OPTIMAL or not (flight.flown or flight.failures):
                return None
            if flight.flown:
                return list(flight.routes)
            late = self._flown_late(flight)
            if late is not None:
                return late
            if self._out_of_time():
                return None
            bounds = self.bound_rule.learn(bounds, flight.failures)
        return None

    def _objective(self, asg: Assignment, routes: list[VehicleRoute]) -> float:
        """The plan's objective of these flown routes, as `assemble_plan` computes it; inf when
        the validator rejects the plan."""
        plan = assemble_plan(self.instance, flown_vehicles(self.instance, asg, routes))
        return math.inf if validate_plan(plan) else float(plan.objective)

    def _resequence(self, est: Estimates, bounds: Bounds) -> Assignment:
        """The first schedule of a re-plan (`replan`): the old orders with the waypoints that
        wait inserted (a search of as many iterations as they are); then the search from the
        old orders with each old waypoint held to its old vehicle; then freely from that
        answer. Each later answer is kept only when it buys what `replan.buys_enough` asks of
        it for the waypoints it reorders or moves to another vehicle."""
        prev = self.previous
        sp = self._sequencer_params(restart=True)
        if sp.method is not SequencerMethod.TOUR:  # PyVRP's search would start afresh
            sp = replace(sp, method=SequencerMethod.TABU)
        held_instance = prev.held(self.instance)
        waiting = len(self.instance.waypoints) - sum(len(r) for r in prev.routes)
        few = replace(sp, method=SequencerMethod.TABU, max_iterations=waiting)
        chosen = self._run_sequencer(held_instance, est, bounds, few, prev.initial())
        pr = Priorities.of(self.instance)
        score = lambda a: pr.score(j for r in a.routes for j in r)  # noqa: E731
        gain = self.params.switch_gain
        held = self._run_sequencer(held_instance, est, bounds, sp, chosen.assignment)
        if buys_enough(score(chosen.assignment), chosen.objective, score(held.assignment), held.objective,
                       reordered(chosen.assignment, held.assignment), gain):  # fmt: skip
            chosen = held
        if len(self.instance.vehicles) > 1:
            free = self._run_sequencer(self.instance, est, bounds, replace(sp, seed=sp.seed + 1), chosen.assignment)
            if buys_enough(score(chosen.assignment), chosen.objective, score(free.assignment), free.objective,
                           moved(prev, free.assignment), gain):  # fmt: skip
                chosen = free
        self.stats.surrogate_objective = chosen.objective if math.isfinite(chosen.objective) else None
        return self._without_dropped(chosen.assignment)

    def _sequencer_params(self, restart: bool) -> SequencerParams:
        p = self.params
        if p.max_iterations is not None:  # an explicit budget and no clock: the same plan anywhere
            stop = {"max_iterations": p.max_iterations, "time_limit": math.inf,
                    **({"stall_iterations": RESTART_STALL_ITERATIONS} if restart else {})}
        elif p.stop is StopRule.CLOCK:  # the paper's rule
            stop = {"time_limit": min(self.budget.remaining(), p.time_limit),
                    "stall_seconds": RESTART_STALL_SECONDS if restart else PAPER_STALL_SECONDS}
        else:  # work done, with the time limit as a ceiling
            max_iterations, stall, vrp = work_budget(len(self.instance.waypoints), p.effort, restart)
            stop = {"time_limit": min(self.budget.remaining(), p.time_limit), "max_iterations": max_iterations,
                    "stall_iterations": stall, "vrp_iterations": vrp}
        if self.previous is not None and "stall_iterations" in stop:
            # A re-plan's searches start from the old plan's orders (a local optimum but for the
            # edit), its restarts from the last schedule: repairs, not searches afresh. (So
            # short a search rarely stands STEADY_ITERATIONS long enough for the second core to
            # route ahead; the re-plan's legs are mostly in the cache anyway.)
            stop["stall_iterations"] = max(1, round(REPLAN_STALL * stop["stall_iterations"]))
        return SequencerParams(
            surrogate=p.surrogate,
            method=choose_method(self.instance, p.sequencer),
            seed=p.seed + self.stats.sequencer_runs,
            free_rate=p.free_rate.rate(self.instance.cost.base),
            turn_polish=p.effort,
            **stop,
        )

    def _run_sequencer(self, instance: Instance, est: Estimates, bounds: Bounds, sp: SequencerParams,
                       initial: Assignment | None) -> SequencerResult:
        t0 = time.perf_counter()
        core = self.second_core
        # The second core routes likely answers of the instance itself, not of a held copy.
        steady = (lambda a: core.offer(a, bounds)) if core is not None and instance is self.instance else None
        res = sequence(instance, est, bounds, sp, initial=initial, deadline=self.budget.sequencer_stop_by(),
                       on_steady=steady)  # fmt: skip
        self.stats.sequencer_seconds += time.perf_counter() - t0
        if res.stopped is Stopped.TIME_LIMIT:
            # Stopped by the clock, not by its own rule: what it left waiting may have fitted.
            for j in res.assignment.unassigned:
                self.waiting[j] = "time ran out before the sequencer could schedule it"
        self.stats.sequencer_runs += 1
        self.stats.iterations += res.iterations
        self.stats.evaluations += res.evaluations
        self.stats.surrogate_objective = res.objective if math.isfinite(res.objective) else None
        self.stats.stopped.append(res.stopped)
        return res

    def _flown_late(self, flight: Flight) -> list[VehicleRoute] | None:
        """Where a route's cost does not depend on when it flies (`sequencer.is_tour`), a round
        whose every failed vehicle the look-ahead flew whole, later but meeting every window,
        is flown: a new timetable would only move the same paths in time."""
        if not self.tour or not flight.failures:
            return None
        out = []
        for v, vr in enumerate(flight.routes):
            if vr is None:
                f = next((x for x in flight.failures if x.vehicle == v), None)
                late = late_route(self.instance, flight.assignment.routes[v], f) if f is not None else None
                if late is None or late[0] != flight.assignment.routes[v]:
                    return None
                vr = late[1]
            out.append(vr)
        return out

    def _feed_back(self, est: Estimates, bounds: Bounds, failures: tuple[RouteFailure, ...]) -> Bounds:
        for f in every_failure(failures):
            self.stats.bound_ratios.append(f.min_duration / max(est.leg(f.vehicle, f.node, f.waypoint).t_min, 1e-12))
        return self.bound_rule.learn(bounds, failures)

    def _without_dropped(self, asg: Assignment) -> Assignment:
        if not self.dropped:
            return asg
        routes = tuple(tuple(j for j in r if j not in self.dropped) for r in asg.routes)
        un = tuple(sorted(set(asg.unassigned) | set(self.dropped)))
        return Assignment(routes, un)

    # -- when time runs out or feedback is exhausted --------------------------------------

    def _out_of_time(self) -> bool:
        return interrupt.requested() is not None or self.budget.out_of_time()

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

    def _anytime(self, flyer: Flyer, flight: Flight) -> tuple[Assignment, list[VehicleRoute]]:
        """The answer at the deadline: what this round or the last round that reached every
        vehicle can keep (`_kept`), whichever keeps more waypoints (this one on a tie)."""
        if self.last is not None and _kept(self.instance, self.last) > _kept(self.instance, flight):
            flight = self.last
        return self._prefixes(flyer, flight)

    def _prefixes(self, flyer: Flyer, flight: Flight) -> tuple[Assignment, list[VehicleRoute]]:
        """Each failed vehicle keeps the look-ahead's whole route without the visits it made too
        late (`late_route`), or else its route cut before the failing leg (those legs are
        cached); a vehicle not reached keeps nothing."""
        inst, asg, times = self.instance, flight.assignment, flight.timetable.times
        routes = list(asg.routes)
        out: list[VehicleRoute] = []
        for v, vr in enumerate(flight.routes):
            if vr is not None:
                out.append(vr)
                continue
            f = next((x for x in flight.failures if x.vehicle == v), None)
            late = late_route(inst, routes[v], f) if f is not None else None
            if late is not None:
                routes[v], res = late
                why = (f"{inst.waypoints[f.waypoint].id}'s leg took longer than the schedule allowed "
                       f"and time ran out before a new timetable: this visit came too late")
                for j in asg.routes[v]:
                    if j not in routes[v]:
                        self.dropped.setdefault(j, why)
                out.append(res)
                continue
            k = f.leg if f is not None else 0  # None: interrupted before this vehicle
            for j in routes[v][k:]:
                self.dropped.setdefault(j, self._stop_reason())
            routes[v] = routes[v][:k]
            if f is not None and f.reason == STOPPED and len(f.late_times) == k:  # flown up to the stop
                res = VehicleRoute(segs=f.late_segs, visit_times=f.late_times, legs_routed=k, cache_hits=0)
            else:
                res = flyer.route_vehicle(v, routes[v], times[v][:k], stoppable=False) if k else None
            if res is None or isinstance(res, RouteFailure):
                for j in routes[v]:
                    self.dropped.setdefault(j, self._stop_reason())
                routes[v] = ()
                res = VehicleRoute(segs=(), visit_times=(), legs_routed=0, cache_hits=0)
            out.append(res)
        un = tuple(sorted(set(asg.unassigned) | set(self.dropped)))
        return Assignment(tuple(routes), un), out

    def _route_dropping(self, flyer: Flyer, asg: Assignment, bounds: Bounds) -> tuple[list[VehicleRoute], Assignment]:
        """Last resort once feedback is exhausted: give up failing waypoints one at a time."""
        while True:
            flight = flyer.fly(asg, bounds)
            if flight.timetable.status is not TimetableStatus.OPTIMAL:
                # Drop from the longest route until the timetable is feasible: its last
                # waypoint of the lowest priority.
                v = max(range(len(asg.routes)), key=lambda i: len(asg.routes[i]))
                j = Priorities.of(self.instance).first_to_drop(asg.routes[v])
                self.dropped[j] = "no timetable meets every constraint with the router's leg durations"
            else:
                if flight.flown:
                    return list(flight.routes), asg
                if self._out_of_time():
                    asg, routed = self._anytime(flyer, flight)
                    return routed, asg
                for f in flight.failures:
                    self.dropped[f.waypoint] = f.reason or "the router could not fly this leg in time"
            self.stats.dropped += 1
            asg = self._without_dropped(asg)

    # -- the plan -------------------------------------------------------------------------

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
        self.stats.assemble_seconds += time.perf_counter() - t0
        return plan.model_copy(update={"stats": self.stats.as_dict()})

    def _assemble(self, est: Estimates, asg: Assignment, routed: list[VehicleRoute]) -> Plan:
        t0 = time.perf_counter()
        inst = self.instance
        flown = flown_vehicles(inst, asg, routed)
        unassigned_idx = sorted(set(range(len(inst.waypoints))) - {j for r in asg.routes for j in r})
        reasons = explain_unassigned(inst, est, unassigned_idx, {**self.waiting, **self.dropped})
        unassigned = [Unassigned(waypoint=inst.waypoints[j].id, reason=reasons[j]) for j in unassigned_idx]
        plan = assemble_plan(inst, flown, unassigned, stats=None, solver=self._solver_info())
        if self.previous is not None:
            self.stats.replan = differences(self.previous, asg.routes)
        violations = validate_plan(plan)
        if _broken_relatives(violations):
            plan, violations, gone = without_broken_relatives(inst, flown, unassigned, solver=self._solver_info())
            self.stats.dropped += gone
        if violations:
            # Never write an invalid plan: give up the offending vehicles' waypoints, say why.
            bad = {v.vehicle for v in violations if v.vehicle is not None}
            extra = []
            given_up = {u.waypoint for u in unassigned}
            for vi in sorted(bad):
                for j in asg.routes[vi]:
                    if inst.waypoints[j].id in given_up:
                        continue
                    extra.append(Unassigned(waypoint=inst.waypoints[j].id, reason=f"internal: the routed path failed validation ({violations[0]})"))
                flown[vi] = FlownVehicle()
            plan = assemble_plan(inst, flown, unassigned + extra, solver=self._solver_info())
            self.stats.dropped += len(extra)
        index = {w.id: k for k, w in enumerate(inst.waypoints)}
        self.stats.turn_cost = ChainedTurns(inst, est).total([[index[x.waypoint] for x in vp.visits] for vp in plan.vehicles])
        self.stats.assemble_seconds += time.perf_counter() - t0
        return plan.model_copy(update={"stats": self.stats.as_dict()})

    def _solver_info(self) -> dict[str, Any]:
        p = self.params
        return {
            "version": __version__,
            "surrogate": p.surrogate.value,
            "sequencer": choose_method(self.instance, p.sequencer).value,
            "timetable": p.timetable.value,
            "seed": p.seed,
            "time_limit": p.time_limit,
            "max_iterations": p.max_iterations,
            **({} if p.effort == 1.0 else {"effort": p.effort}),
            **({} if p.stop is StopRule.WORK else {"stop": p.stop.value}),
        }


def without_broken_relatives(instance: Instance, flown: list[FlownVehicle], unassigned: list[Unassigned], *,
                             solver: dict[str, Any] | None = None) -> tuple[Plan, list, int]:
    """The plan of `flown` and `unassigned` less one waypoint of each relative constraint its
    visits break; the plan's remaining violations; how many waypoints were given up.

    A route cut short by the clock (`Planner._prefixes`) keeps its other visits at the times
    they were flown, which may break a relative constraint that the timetable held. Giving up
    one of its two waypoints frees the constraint (only achieved waypoints are bound): the one
    the plan order gives up first (`Priorities.first_to_drop`; of equals, the later visit). Its
    vehicle still flies the same path. `flown` and `unassigned` are updated in place.
    """
    index = {w.id: k for k, w in enumerate(instance.waypoints)}
    priorities = Priorities.of(instance)
    plan = assemble_plan(instance, flown, unassigned, solver=solver)
    violations = validate_plan(plan)
    gone: set[str] = set()
    while broken := _broken_relatives(violations):
        times = {wid: (vi, t) for vi, fv in enumerate(flown) for wid, t in fv.visits}
        for i, message in broken:
            rel = instance.relative[i]
            if rel.from_ in gone or rel.to in gone:
                continue
            ends = sorted((rel.from_, rel.to), key=lambda wid: times[wid][1])
            wid = instance.waypoints[priorities.first_to_drop(index[e] for e in ends)].id
            other = ends[0] if ends[1] == wid else ends[1]
            vi = times[wid][0]
            flown[vi] = replace(flown[vi], visits=tuple(x for x in flown[vi].visits if x[0] != wid))
            unassigned.append(Unassigned(waypoint=wid, reason=(
                f"{wid}: its flown visit breaks the relative constraint with {other} ({message}) once the "
                "routes were cut short (by the time limit or a signal)")))
            gone.add(wid)
        unassigned.sort(key=lambda u: index[u.waypoint])
        plan = assemble_plan(instance, flown, unassigned, solver=solver)
        violations = validate_plan(plan)
    return plan, violations, len(gone)


def _broken_relatives(violations: list) -> list[tuple[int, str]]:
    """(index into `instance.relative`, message) of each broken relative constraint among a
    plan's violations (`validate.validate_plan` names them `instance.relative[i]`)."""
    out = []
    for v in violations:
        found = re.fullmatch(r"instance\.relative\[(\d+)\]", v.where) if v.rule == "relative" else None
        if found:
            out.append((int(found.group(1)), v.message))
    return out


def late_route(instance: Instance, route: tuple[int, ...], failure: RouteFailure) -> tuple[tuple[int, ...], VehicleRoute] | None:
    """A failed vehicle's route flown whole by the router's look-ahead (`RouteFailure.late_times`),
    without the visits it made outside their windows, or None when the look-ahead stopped early.
    The path still flies through the circles of the visits left out."""
    if len(failure.late_times) != len(route):
        return None
    tol = instance.time_tol
    kept = [(j, t) for j, t in zip(route, failure.late_times, strict=True)
            if instance.waypoints[j].t_start - tol <= t <= instance.waypoints[j].t_end + tol]  # fmt: skip
    res = VehicleRoute(segs=failure.late_segs, visit_times=tuple(t for _j, t in kept), legs_routed=len(route),
                       cache_hits=0)  # fmt: skip
    return tuple(j for j, _t in kept), res


def _kept(instance: Instance, flight: Flight) -> int:
    """The plan-order score (`priority.Priorities`) of the waypoints a round's answer at the
    deadline keeps (`Planner._prefixes`): every routed vehicle's, and each failed vehicle's
    late route's or those before its failing leg."""
    failed = {f.vehicle: f for f in flight.failures}
    kept: list[int] = []
    for v, route in enumerate(flight.assignment.routes):
        if flight.routes[v] is not None:
            kept += route
        elif v in failed:
            late = late_route(instance, route, failed[v])
            kept += late[0] if late is not None else route[: failed[v].leg]
    return Priorities.of(instance).score(kept)
