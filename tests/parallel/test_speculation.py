"""Routing on the second core: the plans never depend on it."""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path

import pytest

from wamp_cli.files import load_instance
from wamp_cli.fly import Flyer
from wamp_cli.parallel import fork as parallel
from wamp_cli.parallel import speculation
from wamp_cli.parallel.fork import Worker
from wamp_cli.parallel.speculation import SecondCore, claim_order
from wamp_cli.planner import SolveParams, estimates_for, solve
from wamp_cli.sequencer import SequencerParams, sequence
from wamp_cli.stages import Bounds
from wamp_cli.validate import validate_plan

pytestmark = pytest.mark.skipif(
    not sys.platform.startswith("linux") or (os.cpu_count() or 1) < 2, reason="no fork")

APPLICATION = Path(__file__).parents[2] / "instances" / "application" / "application-s2.yaml"



def _plan_text(plan) -> str:
    data = plan.model_dump(mode="json")
    data.pop("stats", None)
    return json.dumps(data, sort_keys=True)


def test_parallel_routing_gives_the_same_plan(monkeypatch):
    """Speculative routing during the sequencer's stall and the forked half of each routing
    round change only who computes what: the plan is the one a single process writes."""
    monkeypatch.setattr(parallel, "busy", lambda: False)  # fork even on a loaded machine
    forks = []

    class Counting(Worker):
        def __init__(self, tasks, fn, first=None):
            forks.append(len(tasks))
            super().__init__(tasks, fn, first=first)

    monkeypatch.setattr(speculation, "Worker", Counting)
    inst = load_instance(APPLICATION)
    one = solve(inst, SolveParams(seed=1, max_iterations=300, parallel=False))
    assert forks == []
    two = solve(inst, SolveParams(seed=1, max_iterations=300, parallel=True))
    assert len(forks) >= 2  # at least the speculation and one routing round
    assert validate_plan(two) == []
    assert _plan_text(one) == _plan_text(two)


def test_speculated_timetable_is_taken_and_equal(monkeypatch):
    """A child offered a schedule solves its timetable first; the flyer takes it for exactly
    that assignment and those bounds, once, and it is the timetable this process solves."""
    monkeypatch.setattr(parallel, "busy", lambda: False)
    inst = load_instance(APPLICATION)
    est = estimates_for(inst)
    asg = sequence(inst, est, Bounds(), SequencerParams(max_iterations=100)).assignment
    assert sum(1 for r in asg.routes if r) >= 2  # a child is forked for two routes or more
    flyer = Flyer(inst, est)
    core = flyer.helper = SecondCore(flyer)
    bounds = Bounds()
    try:
        core.offer(asg, bounds)
        give_up = time.perf_counter() + 60.0
        while core.timetable is None and time.perf_counter() < give_up:
            core.collect()
            time.sleep(0.01)
        assert core.timetable is not None, "the child sent no timetable"
        assert core.timetable_ahead(asg, Bounds()) is None  # other bounds (an equal but other value)
        core.offer(asg, bounds)  # the running child is for these: nothing new is forked
        core.stop_ahead()
        core.timetable = None
        core.offer(asg, bounds)  # a new child, after the last one was stopped
        while core.timetable is None and time.perf_counter() < give_up:
            core.collect()
            time.sleep(0.01)
        ahead = flyer.timetable(asg, bounds)
        assert flyer.log.lp_solves == 1 and flyer.log.timetable_seconds == 0.0  # taken, not solved here
        assert core.timetable_ahead(asg, bounds) is None  # taken once
    finally:
        core.close()
    assert ahead == flyer.solve_timetable(asg, bounds)


class _Started:
    """A stand-in for a Worker: `claim` fails for the tasks its 'child' has started."""

    def __init__(self, started):
        self.started, self.claimed = set(started), set()

    def claim(self, i):
        if i in self.started:
            return False
        self.claimed.add(i)
        return True


def test_the_parent_takes_the_longest_task_the_child_has_not_started():
    order = [7, 3, 5, 1]  # vehicles, longest route first
    # The child is on the longest vehicle: the parent takes the next longest, then the next...
    w = _Started({0})
    assert list(claim_order(order, {}, w)) == [(1, True), (2, True), (3, True), (0, False)]
    assert w.claimed == {1, 2, 3}
    # ...unless the child started it meanwhile: then the rest is the child's, in order.
    w = _Started({0})
    got = []
    for i, here in claim_order(order, {}, w):
        got.append((i, here))
        w.started.update({2, 3})  # the child moved on while the parent flew task 1
    assert got == [(1, True), (0, False), (2, False), (3, False)] and w.claimed == {1}
    # Vehicles already in hand are skipped; without a child, longest first, all here.
    assert list(claim_order(order, {3: object()}, None)) == [(0, True), (2, True), (3, True)]
