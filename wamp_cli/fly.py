"""Flying a given assignment: its timetable under the router's bounds, then every vehicle's route.

Paper, Figure 2: the timetable stage turns the sequencer's order into arrival times, and the
router flies each vehicle through them. `fly` is one such round for any assignment (the
sequencer's, another solver's, an edited plan's): it returns the routes, or the legs that could
not be flown in time (`RouteFailure`s, each with its true minimum duration), which
`feedback.BoundRule` turns into bounds for the next round. The planner repeats rounds as the
paper's feedback loop; `scripts/peers.py` flies other solvers' orders the same way.

A `Flyer` keeps what rounds of one instance share: the router's leg cache (a leg flown once is
re-flown from the cache), the turn allowances of the last assignment, the counters of the
plan's `stats`, and optionally a helper that routes on another core
(`parallel.speculation.SecondCore`); whether it is used never changes a result.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Protocol

from .assemble import FlownVehicle
from .model import Instance
from .options import FreeRate, TimetableMethod
from .router import LegCache, RouterParams, VehicleRoute, cached_legs, route_vehicle
from .stages import Assignment, Bounds, Estimates, RouteFailure, Timetable, TimetableStatus
from .timetable import solve_timetable, turn_allowances

Allowance = tuple[tuple[float, ...], ...]  # per vehicle, per leg: seconds wanted for turning
RouteResult = VehicleRoute | RouteFailure
# What routing a vehicle depends on: (vehicle, route, times, version of its leg-cache entries).
RouteKey = tuple[int, tuple[int, ...], tuple[float, ...], int]
# A result routed elsewhere, with the leg-cache entries it added, to be replayed here.
Journal = list


def never() -> bool:
    return False


@dataclass(frozen=True)
class Flight:
    """One round of flying an assignment.

    `routes[v]` is vehicle v's flown route (empty when it has no waypoints), or None where it
    failed or was not reached before a stop; `failures` holds the first failing leg of each
    vehicle that failed (with the later ones it found, `RouteFailure.later`). When the timetable
    is not optimal, nothing was routed: `routes` and `failures` are empty.
    """

    assignment: Assignment
    timetable: Timetable
    routes: tuple[VehicleRoute | None, ...] = ()
    failures: tuple[RouteFailure, ...] = ()

    @property
    def flown(self) -> bool:
        """Every vehicle flew its whole route."""
        return (self.timetable.status is TimetableStatus.OPTIMAL and not self.failures
                and len(self.routes) == len(self.assignment.routes) and None not in self.routes)  # fmt: skip

    def vehicles(self, instance: Instance) -> list[FlownVehicle]:
        """The flown vehicles of a whole flight (`flown`), as `assemble.assemble_plan` takes them."""
        if not self.flown:
            raise ValueError("only a flight whose every vehicle flew can be assembled")
        return flown_vehicles(instance, self.assignment, self.routes)


def flown_vehicles(instance: Instance, assignment: Assignment, routes: Sequence[VehicleRoute]) -> list[FlownVehicle]:
    """Each vehicle's segments and visits (waypoint id, time) from its flown route."""
    out = []
    for route, vr in zip(assignment.routes, routes, strict=True):
        visits = tuple((instance.waypoints[j].id, float(t)) for j, t in zip(route, vr.visit_times, strict=True))
        out.append(FlownVehicle(tuple(vr.segs), visits))
    return out


@dataclass
class FlightLog:
    """What the rounds of a `Flyer` did, for the plan's `stats`."""

    lp_solves: int = 0
    timetable_seconds: float = 0.0
    timetable_objective: float | None = None  # of the last optimal timetable
    router_seconds: float = 0.0
    legs: int = 0
    cache_hits: int = 0
    failures: int = 0


class RoutingHelper(Protocol):
    """Work done elsewhere for a `Flyer` (`parallel.speculation.SecondCore`)."""

    def timetable_ahead(self, assignment: Assignment, bounds: Bounds) -> tuple[Timetable, Allowance] | None:
        """A timetable solved ahead for exactly these, with the allowances it used, or None."""

    def route_round(self, flyer: Flyer, routes: tuple[tuple[int, ...], ...], times: tuple[tuple[float, ...], ...],
                    bounds: Bounds) -> dict[int, RouteResult | None]:
        """Every vehicle with a route, routed (None: not reached before a stop)."""


def waiting_priced(estimates: Estimates, free_rate: FreeRate | str) -> Estimates:
    """The estimates as `free_rate` prices waiting: with their `loiter` factors for
    `FreeRate.LOCAL`, without them (every leg at the free rate itself) otherwise."""
    if FreeRate(free_rate) is FreeRate.LOCAL or estimates.loiter is None:
        return estimates
    return replace(estimates, loiter=None)


class Flyer:
    """Flies assignments of one instance (see the module doc).

    `free_rate` prices waiting in the timetable (`FreeRate.LOCAL`: the cheapest rate a loop near
    each leg flies at, `Estimates.loiter`; `BASE`: the cost field's base rate on every leg);
    `should_stop()` is asked before each vehicle is routed (a vehicle not routed is None in the
    flight) and before each leg (a route stopped there fails that leg, `router.STOPPED`); `timetable` is the timetable method.
    """

    def __init__(
        self,
        instance: Instance,
        estimates: Estimates,
        *,
        cache: LegCache | None = None,
        router: RouterParams = RouterParams(),
        timetable: TimetableMethod | str = TimetableMethod.LP,
        free_rate: FreeRate | str = FreeRate.LOCAL,
        should_stop: Callable[[], bool] = never,
        helper: RoutingHelper | None = None,
    ):
        self.instance, self.estimates = instance, waiting_priced(estimates, free_rate)
        self.cache = LegCache() if cache is None else cache
        self.router = router
        self.method = TimetableMethod(timetable)
        self.free_rate = FreeRate(free_rate).rate(instance.cost.base)
        self.should_stop = should_stop
        self.helper = helper
        self.log = FlightLog()
        self._allowance_of: tuple[tuple[tuple[int, ...], ...], Allowance] | None = None

    # -- the timetable --------------------------------------------------------------------

    def allowances(self, assignment: Assignment) -> Allowance:
        """The turn allowances of `assignment` (a function of its routes alone: the rounds of
        one assignment share them)."""
        if self._allowance_of is None or self._allowance_of[0] != assignment.routes:
            allowance = turn_allowances(self.instance, self.estimates, assignment, self.cache.arrivals)
            self._allowance_of = (assignment.routes, allowance)
        return self._allowance_of[1]

    def use_allowances(self, assignment: Assignment, allowance: Allowance) -> None:
        """Keep allowances computed elsewhere for `assignment` (they are the same)."""
        self._allowance_of = (assignment.routes, allowance)

    def solve_timetable(self, assignment: Assignment, bounds: Bounds) -> Timetable:
        """The timetable of `assignment` under `bounds`, solved here."""
        t0 = time.perf_counter()
        tt = solve_timetable(self.instance, self.estimates, assignment, bounds, method=self.method,
                             free_rate=self.free_rate, allowance=self.allowances(assignment))  # fmt: skip
        self.log.timetable_seconds += time.perf_counter() - t0
        return self._counted(tt)

    def timetable(self, assignment: Assignment, bounds: Bounds) -> Timetable:
        """The timetable of `assignment` under `bounds`: the helper's, when it solved exactly
        this one ahead, else solved here."""
        ahead = self.helper.timetable_ahead(assignment, bounds) if self.helper is not None else None
        if ahead is None:
            return self.solve_timetable(assignment, bounds)
        tt, allowance = ahead
        self.use_allowances(assignment, allowance)
        return self._counted(tt)

    def _counted(self, tt: Timetable) -> Timetable:
        self.log.lp_solves += 1
        if tt.status is TimetableStatus.OPTIMAL:
            self.log.timetable_objective = tt.objective
        return tt

    # -- the router -----------------------------------------------------------------------

    def route_vehicle(self, v: int, route: Sequence[int], times: Sequence[float], *,
                      stoppable: bool = True) -> RouteResult:
        """One vehicle through the router, with this flyer's leg cache; when `stoppable`,
        `should_stop()` is also asked before each leg (`router.route_vehicle`)."""
        return route_vehicle(self.instance, self.estimates, v, route, times, params=self.router, cache=self.cache,
                             should_stop=self.should_stop if stoppable else None)  # fmt: skip

    def route_journalled(self, v: int, route: Sequence[int], times: Sequence[float]) -> tuple[RouteResult, Journal]:
        """`route_vehicle`, and the cache entries it added (a forked child sends both home)."""
        self.cache.journal = []
        return self.route_vehicle(v, route, times), self.cache.journal

    def replay(self, routed: tuple[RouteResult, Journal] | None) -> RouteResult | None:
        """A result routed elsewhere for exactly these inputs, its cache entries replayed."""
        if routed is None:
            return None
        res, journal = routed
        for k, leg in journal:
            self.cache.put(k, leg)
        return res

    def key(self, v: int, route: Sequence[int], times: Sequence[float]) -> RouteKey:
        """What `route_vehicle` depends on: equal keys, equal results (docs/design.md)."""
        return (v, tuple(route), tuple(times), self.cache.version(v))

    def legs_left(self, v: int, route: Sequence[int], times: Sequence[float]) -> int:
        """The legs of the route the cache does not hold yet: the work routing it will take."""
        return len(route) - cached_legs(self.instance, v, route, times, self.cache)

    def route(self, assignment: Assignment, timetable: Timetable, bounds: Bounds = Bounds()) -> Flight:
        """Route every vehicle on `timetable` (an optimal one), the longest first."""
        t0 = time.perf_counter()
        routes, times = assignment.routes, timetable.times
        try:
            if self.helper is not None:
                results = self.helper.route_round(self, routes, times, bounds)
            else:
                todo = [v for v, route in enumerate(routes) if route]
                left = {v: self.legs_left(v, routes[v], times[v]) for v in todo}
                results = {v: None if self.should_stop() else self.route_vehicle(v, routes[v], times[v])
                           for v in sorted(todo, key=lambda v: -left[v])}  # fmt: skip
        finally:
            self.log.router_seconds += time.perf_counter() - t0
        out: list[VehicleRoute | None] = []
        failures: list[RouteFailure] = []
        for v, route in enumerate(routes):
            res = results.get(v) if route else VehicleRoute(segs=(), visit_times=(), legs_routed=0, cache_hits=0)
            if isinstance(res, RouteFailure):
                self.log.failures += 1
                self.log.legs += res.legs_routed
                failures.append(res)
                res = None
            elif res is not None and route:
                self.log.legs += res.legs_routed
                self.log.cache_hits += res.cache_hits
            out.append(res)
        return Flight(assignment, timetable, tuple(out), tuple(failures))

    # -- both -----------------------------------------------------------------------------

    def fly(self, assignment: Assignment, bounds: Bounds = Bounds()) -> Flight:
        """One round: the timetable under `bounds`, then, when it is optimal, every vehicle."""
        tt = self.timetable(assignment, bounds)
        if tt.status is not TimetableStatus.OPTIMAL:
            return Flight(assignment, tt)
        return self.route(assignment, tt, bounds)


def fly(
    instance: Instance,
    estimates: Estimates,
    assignment: Assignment,
    bounds: Bounds = Bounds(),
    cache: LegCache | None = None,
    **options,
) -> Flight:
    """Fly `assignment` once: its timetable under `bounds` and every vehicle through the router.

    `options` are those of `Flyer` (`router`, `timetable`, `free_rate`, `should_stop`). Pass
    the same `cache` to every round of one instance, so that legs flown once are not routed
    again; the `Flight` says whether every leg flew, and if not, which failed and how long each
    really needs (`feedback.BoundRule` makes the next round's bounds of them).
    """
    return Flyer(instance, estimates, cache=cache, **options).fly(assignment, bounds)
