"""Routing on the second core: ahead of the sequencer, and beside the planner in each round.

`route_vehicle` is a pure function of (vehicle, route, times) and of that vehicle's entries in
the leg cache (`LegCache.version`): a result computed by a forked child for the same four
things (`Flyer.key`) is the result this process would compute, and replaying the child's cache
entries leaves the cache as routing here would. So children route

- **ahead**: the sequencer offers each full schedule that has stood a few iterations
  (`SecondCore.offer`); a child solves its timetable and routes its vehicles while the search
  goes on. If the search ends on that schedule, its timetable and routes are ready.
- **beside**: in each routing round (`SecondCore.route_round`), a child and this process share
  the vehicles, ordered by the legs they have left to fly, most first; each side, when free,
  takes the longest vehicle the other has not started (`claim_order`).

and the plan never depends on it (tests/test_parallel.py). Children are only forked when the
other core is free (`fork.can_fork`); without one, everything is routed here, in the same order.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from dataclasses import dataclass

from .. import interrupt
from ..fly import Allowance, Flyer, RouteKey, RouteResult
from ..stages import Assignment, Bounds, Timetable, TimetableStatus
from .fork import Worker, can_fork

# Seconds a routing round waits for a child's vehicle before routing it here instead (a vehicle
# of the 200-waypoint instance takes up to about a second).
CHILD_PATIENCE = 5.0


@dataclass
class Ahead:
    """A child routing a schedule the sequencer offered: its routes, the bounds it was offered
    under, its vehicles longest first, and the child."""

    routes: tuple[tuple[int, ...], ...]
    bounds: Bounds
    order: list[int]
    worker: Worker

    def is_for(self, routes: tuple[tuple[int, ...], ...], bounds: Bounds) -> bool:
        return self.routes == routes and self.bounds is bounds


@dataclass(frozen=True)
class TimetableAhead:
    """The timetable a child solved first for the schedule it was offered, with its allowances."""

    routes: tuple[tuple[int, ...], ...]
    bounds: Bounds
    timetable: Timetable
    allowance: Allowance


@dataclass(frozen=True)
class Routed:
    """A vehicle a child routed: the result and the leg-cache entries it added."""

    result: RouteResult
    journal: list


class SecondCore:
    """The children routing for one `Flyer` (see the module doc).

    `deadline` (a `time.perf_counter()` value, None for no clock) is when a round stops waiting
    for a child; `flyer.should_stop()` says when it stops routing at all.
    """

    def __init__(self, flyer: Flyer, deadline: float | None = None):
        self.flyer = flyer
        self.deadline = deadline
        self.ahead: Ahead | None = None
        self.timetable: TimetableAhead | None = None
        self.routed: dict[RouteKey, Routed] = {}

    # -- ahead of the sequencer -----------------------------------------------------------

    def offer(self, assignment: Assignment, bounds: Bounds) -> None:
        """The sequencer has a full schedule that has stood a few iterations: perhaps it is the
        answer, so a forked child solves its timetable and routes its vehicles now, while the
        search goes on. What an earlier child finished is kept (`collect`); a vehicle whose
        route and times did not change is not routed again. The sequencer offers again every
        few iterations while the schedule stands: a repeat for the running child's schedule
        does nothing, and one that found the machine busy last time forks now if it can."""
        self.collect()
        if self.ahead is not None and self.ahead.is_for(assignment.routes, bounds):
            return
        self.stop_ahead()
        routes = assignment.routes
        order = sorted((v for v, route in enumerate(routes) if route), key=lambda v: -len(routes[v]))
        if len(order) < 2 or not can_fork():
            # Not while the other core is busy (the sequencer offers the schedule again), nor
            # for one route: it cannot be split between processes, and routing it ahead keeps
            # the child busy through the whole stall, slowing the search it competes with.
            return
        flyer = self.flyer
        memo: list[Timetable] = []

        def timetable() -> tuple[Timetable, Allowance]:
            memo.append(flyer.solve_timetable(assignment, bounds))
            return memo[0], flyer.allowances(assignment)

        def task(v: int):
            if memo[0].status is not TimetableStatus.OPTIMAL:
                return None
            key = flyer.key(v, routes[v], memo[0].times[v])
            return key, (None if key in self.routed else flyer.route_journalled(v, routes[v], memo[0].times[v]))

        # The child solves the timetable first and sends it too: the same LP, the same answer.
        self.ahead = Ahead(routes, bounds, order, Worker(order, task, first=timetable))

    def collect(self) -> None:
        """Keep the results the running child has sent so far, by their inputs; forget those
        whose vehicle's cache has moved on (they can never be asked for again)."""
        if self.ahead is None:
            return
        for i, got in self.ahead.worker.drain().items():
            if i == Worker.FIRST:
                self.timetable = TimetableAhead(self.ahead.routes, self.ahead.bounds, *got)
            elif got is not None and got[1] is not None:
                self.routed[got[0]] = Routed(*got[1])
        cache = self.flyer.cache
        for key in [k for k in self.routed if k[3] != cache.version(k[0])]:
            del self.routed[key]

    def stop_ahead(self) -> None:
        if self.ahead is not None:
            self.collect()
            self.ahead.worker.close()
            self.ahead = None

    def close(self) -> None:
        """Stop every child; idempotent."""
        self.stop_ahead()

    # -- what the flyer asks for ----------------------------------------------------------

    def timetable_ahead(self, assignment: Assignment, bounds: Bounds) -> tuple[Timetable, Allowance] | None:
        """The timetable a child solved ahead for this assignment and these bounds (once)."""
        self.collect()
        ahead, self.timetable = self.timetable, None
        if ahead is not None and ahead.routes == assignment.routes and ahead.bounds is bounds:
            return ahead.timetable, ahead.allowance
        return None

    def route_round(self, flyer: Flyer, routes: tuple[tuple[int, ...], ...], times: tuple[tuple[float, ...], ...],
                    bounds: Bounds) -> dict[int, RouteResult | None]:
        """Route every vehicle with a route; None for one not reached before a stop.

        Results a child routed ahead for these inputs are taken as they are. When the running
        child is routing this very assignment and bounds, this process works through its list
        too; otherwise, with a second core free, a new child gets the vehicles ordered by the
        legs they have left to fly, most first. Either way each side, when free, takes the
        longest vehicle the other has not started; without a child, all are routed here,
        longest first.
        """
        results: dict[int, RouteResult | None] = {}
        todo = [v for v, route in enumerate(routes) if route]
        keys = {v: flyer.key(v, routes[v], times[v]) for v in todo}
        self.collect()
        for v in todo:
            hit = self.routed.pop(keys[v], None)
            res = flyer.replay(None if hit is None else (hit.result, hit.journal))
            if res is not None:
                results[v] = res
        ahead, self.ahead = self.ahead, None
        if ahead is not None and ahead.is_for(routes, bounds):
            order, worker = ahead.order, ahead.worker
        else:
            if ahead is not None:
                ahead.worker.close()
            todo = [v for v in todo if v not in results]
            left = {v: flyer.legs_left(v, routes[v], times[v]) for v in todo}
            order = sorted(todo, key=lambda v: -left[v])
            worker = None
            if sum(1 for v in todo if left[v]) >= 2 and can_fork():
                worker = Worker(order, lambda v: (keys[v], flyer.route_journalled(v, routes[v], times[v])))
        try:
            if worker is not None:
                for i, v in enumerate(order):
                    if v in results:
                        worker.claim(i)  # replayed already: the child need not route it
            for i, here in claim_order(order, results, worker):
                v = order[i]
                if not here:
                    # A vehicle the child has not sent within CHILD_PATIENCE seconds of asking
                    # is routed here instead (the same result: a hung child costs only time).
                    deadline = time.perf_counter() + CHILD_PATIENCE
                    if self.deadline is not None:
                        deadline = min(deadline, self.deadline)
                    ok, got = worker.take(i, deadline, stop=lambda: interrupt.requested() is not None)
                    if ok and got is not None and got[0] == keys[v] and got[1] is not None:
                        results[v] = flyer.replay(got[1])
                        continue
                    if not (ok or worker.dead) and flyer.should_stop():
                        results[v] = None  # out of time or interrupted: not reached
                        continue
                if flyer.should_stop():
                    results[v] = None  # not reached: the planner gives its waypoints up
                    continue
                results[v] = flyer.route_vehicle(v, routes[v], times[v])
        finally:
            if worker is not None:
                worker.close()
        return results


def claim_order(order: list[int], results: dict, worker: Worker | None) -> Iterator[tuple[int, bool]]:
    """The tasks of `order` (longest first) not in `results`, in the order this process takes
    them, each with whether it claimed it (True: route it here; False: the child started it,
    take the child's result).

    Each time, the longest task the child has not started: both sides take the longest task
    left when they are free, which finishes a round sooner than taking from opposite ends (when
    the child is busy with the longest vehicle, this process takes the next longest, not the
    shortest, and the child the short ones after). Once the child has started every task left,
    the rest in order, to be taken from the child.
    """
    left = [i for i, v in enumerate(order) if v not in results]
    while left:
        i = next((i for i in left if worker is None or worker.claim(i)), None)
        if i is None:
            yield from ((i, False) for i in left)
            return
        left.remove(i)
        yield i, True
