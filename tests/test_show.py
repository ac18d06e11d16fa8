"""`wamp show`: itineraries, legs recomputed from the path, the unassigned, the summary and its hint.

The command runs through its public entry point in a fresh interpreter (`python -m wamp_cli`),
on the shipped example plan and on a plan solved here from `tests/data/show/unbalanced.yaml`.
"""

from __future__ import annotations

import csv
import io
import json
import math
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import pytest

from wamp_cli.files import load_plan
from wamp_cli.show import CSV_COLUMNS, balance_of

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE_PLAN = ROOT / "instances" / "example.plan.json"
UNBALANCED = ROOT / "tests" / "data" / "show" / "unbalanced.yaml"


def wamp(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "wamp_cli", *args], input=stdin, capture_output=True, text=True,
                          cwd=ROOT, timeout=180)  # fmt: skip


@pytest.fixture(scope="module")
def unbalanced_plan(tmp_path_factory) -> Path:
    """uav1 flies 7 of the 8 waypoints that can be flown; w9 is unassigned (exit 1: partial)."""
    out = tmp_path_factory.mktemp("show") / "unbalanced.plan.json"
    solved = wamp("solve", str(UNBALANCED), "-o", str(out), "--max-iterations", "50")
    assert solved.returncode == 1, solved.stderr
    plan = json.loads(out.read_text())
    assert [len(v["visits"]) for v in plan["vehicles"]] == [7, 1, 0]
    assert [u["waypoint"] for u in plan["unassigned"]] == ["w9"]
    return out


def csv_rows(path: Path) -> list[dict[str, str]]:
    shown = wamp("show", str(path), "--format", "csv")
    assert shown.returncode == 0, shown.stderr
    reader = csv.DictReader(io.StringIO(shown.stdout))
    assert tuple(reader.fieldnames or ()) == CSV_COLUMNS
    return list(reader)


@pytest.mark.parametrize("which", ["example", "unbalanced"])
def test_csv_rows_are_the_visits_and_their_legs_add_up(which, unbalanced_plan):
    path = EXAMPLE_PLAN if which == "example" else unbalanced_plan
    plan = load_plan(path)
    rows = csv_rows(path)
    assert [(r["vehicle"], r["waypoint"]) for r in rows] == [
        (vp.id, v.waypoint) for vp in plan.vehicles for v in vp.visits
    ]
    windows = {w.id: w.window for w in plan.instance.waypoints}
    speeds = {v.id: v.speed for v in plan.instance.vehicles}
    length, cost = defaultdict(float), defaultdict(float)
    for r, visit in zip(rows, [v for vp in plan.vehicles for v in vp.visits], strict=True):
        start, end = windows[r["waypoint"]]
        assert float(r["time"]) == visit.time
        assert float(r["window_start"]) == start and r["window_end"] == ("" if end is None else repr(float(end)))
        assert math.isclose(float(r["since_start"]), visit.time - start, abs_tol=1e-12)
        assert r["to_end"] == "" if end is None else math.isclose(float(r["to_end"]), end - visit.time, abs_tol=1e-12)
        # The plan repeats the flown pose; the heading shown is the path's, recomputed.
        assert math.isclose(float(r["heading"]), visit.pose[2], abs_tol=1e-6)
        assert float(r["leg_length"]) >= 0 and float(r["leg_cost"]) >= 0
        length[r["vehicle"]] += float(r["leg_length"])
        cost[r["vehicle"]] += float(r["leg_cost"])
    for vp in plan.vehicles:
        assert math.isclose(length[vp.id], speeds[vp.id] * vp.makespan, rel_tol=1e-9, abs_tol=1e-9)
        assert math.isclose(cost[vp.id], vp.cost, rel_tol=1e-3, abs_tol=1e-9)


def test_text_shows_each_itinerary_and_a_summary_without_a_hint_when_balanced():
    shown = wamp("show", str(EXAMPLE_PLAN))
    assert (shown.returncode, shown.stderr) == (0, "")
    lines = shown.stdout.splitlines()
    assert lines[0] == "example: complete, 2 vehicles, 6 waypoints (times in h, lengths in mi)"
    header = lines.index("uav1 (speed 100.2): 3 visits, cost 4.882, makespan 1.265") + 1
    assert lines[header].split() == ["#", "waypoint", "time", "window", "since", "start", "to", "end", "heading",
                                     "leg", "length", "leg", "cost"]  # fmt: skip
    # w2 of the example: window [0.6443, 1.6783], visited at 1.2651 by uav1.
    w2 = next(line for line in lines if line.split()[1:2] == ["w2"])
    assert w2.split()[:6] == ["3", "w2", "1.265", "[0.6443,", "1.678]", "0.6208"]
    total = lines[header + 4].split()
    assert total == ["total", "126.8", "4.882"]  # 100.2 mi/h x 1.2651 h; the plan's 4.8816
    assert "unassigned: none" in lines
    assert "  visits     uav1 3, uav2 3" in lines
    assert "  objective  5.708 (makespan weight 0)" in lines
    assert "hint:" not in shown.stdout and "--makespan-weight" not in shown.stdout
    # Every column of a table starts where its header does.
    body = lines[header + 1]
    assert body.index("w6") == lines[header].index("waypoint")


def test_the_hint_names_makespan_weight_on_an_unbalanced_plan(unbalanced_plan):
    shown = wamp("show", str(unbalanced_plan))
    assert shown.returncode == 0, shown.stderr
    text = shown.stdout
    assert "uav3 (speed 100): no visits" in text
    assert "unassigned (1):" in text
    w9 = next(line for line in text.splitlines() if line.startswith("  w9 "))
    assert "window closes at 0.01" in w9 and not w9.split(maxsplit=1)[1].startswith("w9:")
    hint = text[text.index("hint: "):]
    flat = " ".join(hint.split())
    assert flat.startswith("hint: uav1 flies 7 of the 8 visits (uav2 1, uav3 none).")
    assert "`wamp solve --makespan-weight W` spreads the work" in flat
    assert all(len(line) <= 100 for line in hint.splitlines())
    doc = json.loads(wamp("show", str(unbalanced_plan), "--format", "json").stdout)
    assert doc["balance"]["unbalanced"] and doc["balance"]["busiest"] == "uav1"
    assert " ".join(doc["balance"]["hint"].split()) in flat
    csv_out = wamp("show", str(unbalanced_plan), "--format", "csv")
    assert "hint:" not in csv_out.stdout and csv_out.stderr.startswith("hint: uav1 flies 7")


def test_json_is_the_whole_itinerary(unbalanced_plan):
    plan = load_plan(unbalanced_plan)
    shown = wamp("show", "-", "--format", "json", stdin=unbalanced_plan.read_text())
    assert shown.returncode == 0, shown.stderr
    doc = json.loads(shown.stdout)
    assert (doc["status"], doc["cost"], doc["makespan"], doc["objective"]) == (
        plan.status, plan.cost, plan.makespan, plan.objective)  # fmt: skip
    assert [v["id"] for v in doc["vehicles"]] == ["uav1", "uav2", "uav3"]
    for v, vp in zip(doc["vehicles"], plan.vehicles, strict=True):
        assert [x["waypoint"] for x in v["itinerary"]] == [x.waypoint for x in vp.visits]
        assert v["visits"] == len(vp.visits) and v["cost"] == vp.cost
        assert math.isclose(v["length"], sum(x["leg_length"] for x in v["itinerary"]), rel_tol=1e-12, abs_tol=1e-12)
        assert math.isclose(v["legs_cost"], vp.cost, rel_tol=1e-3, abs_tol=1e-9)
    assert doc["vehicles"][0]["itinerary"][4]["window_end"] == 2.0  # w5's window [0, 2]
    assert doc["vehicles"][0]["itinerary"][0]["window_end"] is None and doc["notes"] == []
    assert doc["unassigned"][0]["waypoint"] == "w9"


def test_a_reported_cost_the_path_does_not_bear_out_is_noted(tmp_path):
    data = json.loads(EXAMPLE_PLAN.read_text())
    data["vehicles"][0]["cost"] = 9.0
    path = tmp_path / "tampered.plan.json"
    path.write_text(json.dumps(data))
    shown = wamp("show", str(path))
    assert shown.returncode == 0
    assert "note: uav1's legs cost 4.882 along its path, the plan reports 9;" in shown.stdout


@pytest.mark.parametrize("content", [None, "{", '{"size": [10, 10]}', '{"format": "wamp-plan/1"}'],
                         ids=["missing", "bad-json", "instance", "incomplete"])  # fmt: skip
def test_an_unreadable_plan_is_one_line_and_exit_2(tmp_path, content):
    path = tmp_path / "plan.json"
    if content is not None:
        path.write_text(content)
    for fmt in ("text", "csv", "json"):
        shown = wamp("show", str(path), "--format", fmt)
        assert (shown.returncode, shown.stdout) == (2, "")
        assert len(shown.stderr.splitlines()) == 1 and shown.stderr.startswith("error: ")


@pytest.mark.parametrize(("counts", "unbalanced"), [
    ([("a", 7), ("b", 1), ("c", 0)], True),  # the case: one aircraft flies 7 of 8
    ([("a", 4), ("b", 0)], True),
    ([("a", 6), ("b", 2)], True),  # three times the other's, and more than half
    ([("a", 6), ("b", 3)], False),  # only twice the other's
    ([("a", 3), ("b", 3)], False),
    ([("a", 3), ("b", 0)], False),  # too few visits to tell
    ([("a", 12)], False),  # one vehicle has nobody to share with
    ([("a", 9), ("b", 8), ("c", 0), ("d", 0)], False),  # not more than half
    ([("a", 0), ("b", 0)], False),
])  # fmt: skip
def test_the_unbalanced_rule(counts, unbalanced):
    balance = balance_of(counts, 0.0, 10.0, 2.0)
    assert balance.unbalanced is unbalanced
    assert (balance.hint is not None) is unbalanced
    if unbalanced:
        assert "--makespan-weight W" in balance.hint and "try 5" in balance.hint  # cost / makespan


def test_with_a_makespan_weight_the_hint_asks_for_a_larger_one():
    balance = balance_of([("a", 7), ("b", 1)], 2.0, 10.0, 2.0)
    assert balance.unbalanced and "at makespan weight 2; a larger" in balance.hint
