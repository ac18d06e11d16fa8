"""The time budget of a solve."""

from __future__ import annotations

import time

import pytest

from wamp_cli.budget import (
    ASSEMBLE_SECONDS_PER_WAYPOINT,
    MIN_SEQUENCER_SHARE,
    ROUTE_SECONDS_PER_WAYPOINT,
    TimeBudget,
)


def test_shares_of_the_limit():
    b = TimeBudget(started=100.0, limit=10.0, n_waypoints=41)
    assert b.deadline == 110.0
    assert b.reserve == pytest.approx(0.5 + ASSEMBLE_SECONDS_PER_WAYPOINT * 41)
    assert b.routing_time == pytest.approx(1.5)  # 15 % of the limit: more than 0.02 s x 41
    many = TimeBudget(started=0.0, limit=10.0, n_waypoints=200)
    assert many.routing_time == pytest.approx(ROUTE_SECONDS_PER_WAYPOINT * 200)
    assert TimeBudget(0.0, 10.0, 10_000).routing_time == 5.0  # at most half
    assert TimeBudget(0.0, 1.0, 10_000).reserve == 0.25  # at most a quarter


def test_the_sequencer_always_gets_its_least_share():
    now = time.perf_counter()
    late = TimeBudget(started=now - 9.5, limit=10.0, n_waypoints=41)  # 0.5 s left
    stop = late.sequencer_stop_by()
    assert stop >= now + MIN_SEQUENCER_SHARE * 10.0
    assert not late.used_up()
    assert late.out_of_time()  # less than the reserve and the routing time left


def test_without_a_clock_nothing_runs_out():
    b = TimeBudget(started=time.perf_counter() - 1e6, limit=1.0, n_waypoints=5, clocked=False)
    assert not b.used_up() and not b.out_of_time()
    assert b.sequencer_stop_by() is None and b.routing_deadline is None
