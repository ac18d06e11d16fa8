"""The explanations of unassigned waypoints: contradictory relative constraints."""

from __future__ import annotations

from wamp_cli.diagnose import relative_conflicts
from wamp_cli.model import Instance


def _instance(relative, windows=None):
    windows = windows or {}
    return Instance.model_validate({
        "size": [100, 100],
        "vehicles": [{"id": "v", "start": [0, 0], "heading": 0, "speed": 1, "turn_radius": 1}],
        "waypoints": [{"id": w, "center": [10 * (i + 1), 10], "radius": 1, "window": list(windows.get(w, (0, None)))}
                      for i, w in enumerate("abcd")],
        "relative": [{"from": a, "to": b, "min": lo, "max": hi} for a, b, lo, hi in relative],
        "cost": {"base": 1.0},
    })


def test_a_contradictory_cycle_names_its_waypoints_and_nothing_else():
    inst = _instance([("a", "b", 2.0, None), ("b", "a", 1.0, None), ("c", "d", 0.0, 5.0)])
    got = relative_conflicts(inst, {0, 1, 2, 3})
    assert set(got) == {0, 1}
    assert got[0].startswith("a and b: relative constraints contradict each other")


def test_constraints_that_can_hold_together_give_no_conflict():
    inst = _instance([("a", "b", 2.0, 4.0), ("b", "c", 1.0, None), ("a", "c", 3.0, 10.0), ("c", "d", 0.0, 5.0)])
    assert relative_conflicts(inst, {0, 1, 2, 3}) == {}


def test_windows_join_the_cycle():
    """b must come 5 after a, but b's window ends at 3 and a's starts at 1."""
    inst = _instance([("a", "b", 5.0, None)], windows={"a": (1, None), "b": (0, 3)})
    got = relative_conflicts(inst, {0, 1, 2, 3})
    assert set(got) == {0, 1} and "or their windows" in got[0]
