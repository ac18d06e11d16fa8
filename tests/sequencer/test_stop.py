"""The tabu search's stopping criteria."""

from __future__ import annotations

import signal
import time

import pytest

from wamp_cli import interrupt
from wamp_cli.errors import ParamError
from wamp_cli.sequencer.stop import (
    PARTIAL_FACTOR,
    Deadline,
    FirstOf,
    Interrupted,
    MaxIterations,
    NoImprovement,
    Progress,
    StallTime,
)


def progress(iteration=0, full=False, improved_at=0, improved_time=None):
    return Progress(iteration, full, improved_at, time.perf_counter() if improved_time is None else improved_time)


def test_work_budgets_count_iterations_only():
    assert not MaxIterations(10)(progress(9)) and MaxIterations(10)(progress(10))
    stall = NoImprovement(5)
    # While waypoints wait, PARTIAL_FACTOR times as long: the kicks get the last ones in.
    assert not stall(progress(5 * PARTIAL_FACTOR - 1, full=False, improved_at=0))
    assert stall(progress(5 * PARTIAL_FACTOR, full=False, improved_at=0))
    assert not stall(progress(14, full=True, improved_at=10))
    assert stall(progress(15, full=True, improved_at=10))
    with pytest.raises(ParamError):
        NoImprovement(0)
    with pytest.raises(ParamError):
        MaxIterations(-1)


def test_clock_criteria():
    now = time.perf_counter()
    assert Deadline(now - 1.0)(progress()) and not Deadline(now + 60.0)(progress())
    stall = StallTime(0.25)
    assert stall(progress(full=True, improved_time=now - 1.0))
    assert not stall(progress(full=False, improved_time=now - 1.0))
    assert not stall(progress(full=True, improved_time=now + 10.0))
    with pytest.raises(ParamError):
        StallTime(0.0)


def test_first_of_stops_at_the_first_that_says_so():
    asked = []

    def says(answer):
        def criterion(p):
            asked.append(answer)
            return answer
        return criterion

    assert FirstOf(says(False), says(True), says(True))(progress())
    assert asked == [False, True]
    assert not FirstOf()(progress())


def test_an_interrupt_stops_the_search():
    interrupt.reset()
    try:
        assert not Interrupted()(progress())
        interrupt.request(signal.SIGINT)
        assert Interrupted()(progress())
    finally:
        interrupt.reset()
