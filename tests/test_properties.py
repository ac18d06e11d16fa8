"""Property tests: on any valid instance `solve` returns a valid plan and explains what it leaves out.

Random valid instances (tests/strategies.py) full of corner cases. For every example:
`solve` returns without an exception; the plan passes the validator (a partial plan with the
rest in `unassigned` is valid); its structure and status agree with the instance; it survives a
JSON round trip; every unassigned waypoint has a reason that starts with its id, speaks of
"forbidden" when every vehicle is forbidden, of a "keep-out" when its circle lies inside one, of
the "window" when it ends before anyone can arrive, and of "relative" constraints when it sits
on contradictory ones (among waypoints that could each be achieved on their own: constraints
bind achieved waypoints only). No reason may be the planner's "internal:" fallback.

Each kind of failure is asserted on its own line, so hypothesis reports (and shrinks) each
distinct bug separately. The `@example`s are minimal instances of bugs found so far; they run
first, every time.

CI budget: a fixed number of examples, drawn deterministically (`derandomize=True`, no example
database), each solved with a 30-iteration sequencer budget. WAMP_PROPERTY_EXAMPLES sets the
number for the main property (default 120; the small-instance variant gets two thirds as
many, the rescaled one a third: 240 random instances in all, plus the explicit examples; about
a minute and a half on one core). `scripts/fuzz.py` (`make fuzz`) runs the same
property for thousands.

"""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, example, given, note, settings
from hypothesis.control import currently_in_test_context

from wamp_cli.files import instance_from_data
from wamp_cli.planner import SolveParams, solve

from .strategies import (
    by_category,
    check_plan,
    instance_dicts,
    on_contradictory_cycle,
    scaled_instance_dicts,
    to_yaml,
)

# 80 keeps the suite inside CI's 10 minutes on 2 cores (this file was 4 of its 8-9.5 minutes at
# 120); `make fuzz` runs thousands of random instances, and WAMP_PROPERTY_EXAMPLES raises it.
EXAMPLES = int(os.environ.get("WAMP_PROPERTY_EXAMPLES", "80"))

_V = {"id": "uav1", "start": [10, 10], "heading": 0, "speed": 10, "turn_radius": 1}

# A vehicle starting inside a keep-out, at a radius-0 waypoint on its start.
START_IN_KEEPOUT = {
    "size": [20, 20],
    "vehicles": [{"id": "uav1", "start": [0, 0], "heading": 0, "speed": 1, "turn_radius": 0.5}],
    "waypoints": [{"id": "w1", "center": [0, 0], "radius": 0}],
    "cost": {"base": 1},
    "keepouts": [[[1.0, 0.0], [-0.5, 0.866], [-0.5, -0.866]]],
}
# The same vehicle with its waypoint elsewhere, and a second vehicle that is free to fly.
START_IN_KEEPOUT_FAR = {**START_IN_KEEPOUT, "waypoints": [{"id": "w1", "center": [10, 10], "radius": 1}]}
ONE_TRAPPED = {
    **START_IN_KEEPOUT,
    "vehicles": [*START_IN_KEEPOUT["vehicles"],
                 {"id": "uav2", "start": [15, 5], "heading": 90, "speed": 1, "turn_radius": 0.5}],
    "waypoints": [{"id": "w1", "center": [10, 10], "radius": 1},
                  {"id": "w2", "center": [5, 15], "radius": 1, "forbidden_vehicles": ["uav2"]}],
}
# Contradictory relative constraints with open windows.
CONTRADICTORY_OPEN = {
    "size": [100, 100],
    "vehicles": [_V],
    "waypoints": [{"id": "a", "center": [50, 50], "radius": 1}, {"id": "b", "center": [60, 50], "radius": 1}],
    "relative": [{"from": "a", "to": "b", "min": 1}, {"from": "b", "to": "a", "min": 1}],
    "cost": {"base": 1},
}
# The same with closed windows (found, but the reason for b once started with "a and b:").
CONTRADICTORY_CLOSED = {
    **CONTRADICTORY_OPEN,
    "waypoints": [{"id": "a", "center": [50, 50], "radius": 1, "window": [0, 100]},
                  {"id": "b", "center": [60, 50], "radius": 1, "window": [0, 100]}],
}

SETTINGS = {
    "deadline": None,
    "derandomize": True,
    "database": None,
    "suppress_health_check": [HealthCheck.too_slow, HealthCheck.filter_too_much, HealthCheck.data_too_large],
}


def _note(text: str) -> None:
    if currently_in_test_context():  # hypothesis notes exist only inside a @given test
        note(text)


def solve_and_check(data: dict) -> dict[str, list[str]]:
    _note("instance:\n" + to_yaml(data))
    inst = instance_from_data(data)
    plan = solve(inst, SolveParams(max_iterations=30, time_limit=5))
    _note(f"status {plan.status}; unassigned: {[u.reason for u in plan.unassigned]}")
    return by_category(check_plan(inst, plan))


def assert_all_properties(data: dict) -> None:
    got = solve_and_check(data)
    # One line per kind of failure: hypothesis keeps distinct failures apart.
    assert got["violation"] == [], "solve returned an invalid plan"
    assert got["structure"] == [], "plan structure or status is wrong"
    assert got["roundtrip"] == [], "the written plan does not read back valid"
    assert got["reason-internal"] == [], "the planner dropped waypoints for an invalid route of its own"
    assert got["reason-prefix"] == [], "a reason does not start with its waypoint's id"
    assert got["reason-forbidden"] == [], "an all-forbidden waypoint is not explained as forbidden"
    assert got["reason-window"] == [], "an impossible window is not explained as such"
    assert got["reason-keepout"] == [], "a waypoint inside a keep-out is not explained as such"
    assert got["reason-relative"] == [], "contradictory relative constraints are not explained"


# A three-waypoint cycle (a before b before c before a) beside a waypoint that is fine alone.
CYCLE_OF_THREE = {
    **CONTRADICTORY_OPEN,
    "waypoints": [*CONTRADICTORY_OPEN["waypoints"], {"id": "c", "center": [70, 60], "radius": 1},
                  {"id": "d", "center": [20, 70], "radius": 1}],
    "relative": [{"from": "a", "to": "b", "min": 0.5}, {"from": "b", "to": "c", "min": 0.5},
                 {"from": "c", "to": "a", "min": 0.5}, {"from": "d", "to": "a", "min": 0.1}],
}
# A relative constraint that contradicts the windows it links; and one to a waypoint that is
# forbidden to everyone, which binds nothing (only achieved waypoints are constrained).
AGAINST_WINDOWS = {
    **CONTRADICTORY_OPEN,
    "waypoints": [{"id": "a", "center": [50, 50], "radius": 1, "window": [0, 10]},
                  {"id": "b", "center": [60, 50], "radius": 1, "window": [20, 30]},
                  {"id": "c", "center": [60, 60], "radius": 1, "forbidden_vehicles": ["uav1"]}],
    "relative": [{"from": "a", "to": "b", "max": 5}, {"from": "a", "to": "c", "min": 1}, {"from": "c", "to": "a", "min": 1}],
}


@pytest.mark.slow
@settings(max_examples=EXAMPLES, **SETTINGS)
@given(instance_dicts())
@example(START_IN_KEEPOUT)
@example(START_IN_KEEPOUT_FAR)
@example(ONE_TRAPPED)
@example(CONTRADICTORY_OPEN)
@example(CONTRADICTORY_CLOSED)
@example(CYCLE_OF_THREE)
@example(AGAINST_WINDOWS)
def test_solve_returns_a_valid_plan_with_reasons(data: dict) -> None:
    assert_all_properties(data)


def _reasons(data: dict) -> dict[str, str]:
    plan = solve(instance_from_data(data), SolveParams(max_iterations=30, time_limit=5))
    return {u.waypoint: u.reason for u in plan.unassigned}


def test_reasons_name_the_cause() -> None:
    """The explicit examples above, with the words each reason must use."""
    assert "keep-out" in _reasons(START_IN_KEEPOUT_FAR)["w1"]
    trapped = _reasons(ONE_TRAPPED)
    assert "w1" not in trapped  # uav2 flies it
    assert trapped["w2"].startswith("w2: every allowed vehicle starts inside a keep-out (uav1 in keepouts[0])")
    for data, ids in ((CONTRADICTORY_OPEN, {"a", "b"}), (CONTRADICTORY_CLOSED, {"a", "b"})):
        (wid, why), = _reasons(data).items()
        assert wid in ids and why.startswith(f"{wid} and ") and "relative constraints contradict" in why
    cycle = _reasons(CYCLE_OF_THREE)
    assert "d" not in cycle and len(cycle) == 1
    (wid, why), = cycle.items()
    assert why.startswith(f"{wid}, ") and all(x in why.split(":")[0] for x in "abc"), why
    windows = _reasons(AGAINST_WINDOWS)
    assert windows["c"].startswith("c: every vehicle is forbidden")
    (wid, why), = ((k, v) for k, v in windows.items() if k != "c")
    assert "relative constraints contradict each other or their windows" in why, why


def test_contradiction_oracle_counts_simple_cycles_only() -> None:
    """The check's own oracle: a and b contradict; c, tied exactly to a, is not in contradiction
    (dropping a frees it) although a closed walk c -> a -> b -> a -> c is negative. make fuzz
    found six plans that the first, Floyd-Warshall oracle wrongly failed this way."""
    tied = {**CONTRADICTORY_OPEN,
            "waypoints": [*CONTRADICTORY_OPEN["waypoints"], {"id": "c", "center": [20, 20], "radius": 1}],
            "relative": [*CONTRADICTORY_OPEN["relative"], {"from": "c", "to": "a", "min": -2, "max": -2}]}
    assert on_contradictory_cycle(instance_from_data(tied)) == {"a", "b"}
    assert on_contradictory_cycle(instance_from_data(CYCLE_OF_THREE)) == {"a", "b", "c"}
    assert on_contradictory_cycle(instance_from_data(tied), excused={"b"}) == set()


def test_start_inside_keepout_waypoint_at_start() -> None:
    """Once 'visited' by a zero-length path inside the keep-out, which the planner's own
    validation dropped with an 'internal:' reason; now the vehicle takes no waypoints."""
    assert_all_properties(START_IN_KEEPOUT)
    assert _reasons(START_IN_KEEPOUT)["w1"].startswith("w1: every allowed vehicle starts inside a keep-out")


@pytest.mark.slow
@settings(max_examples=max(10, 2 * EXAMPLES // 3), **SETTINGS)
@given(instance_dicts(max_vehicles=2, max_waypoints=4))
def test_small_instances(data: dict) -> None:
    """Small instances reach the corners (all forbidden, starts in keep-outs) often and shrink fast."""
    assert_all_properties(data)


@pytest.mark.slow
@settings(max_examples=max(10, EXAMPLES // 3), **SETTINGS)
@given(scaled_instance_dicts())
def test_rescaled_instances(data: dict) -> None:
    """Distances x 1e-3 .. 1e5, times x 1e-3 .. 1e3, costs x 1e-3 .. 1e3: the same problems."""
    assert_all_properties(data)
