"""`wamp bench`: collecting a folder, solving in workers, rows, summaries, results and the plot.

The solver is replaced by fakes (top level here, so spawned workers can import them) that
return the planted plan of an instance, regenerated from the numbers in its name.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import re
from dataclasses import asdict, fields, replace
from pathlib import Path

import pytest
from rich.console import Console

from wamp_cli.bench import (
    BenchParams,
    BenchRow,
    GroupSummary,
    bench_exit_code,
    bench_figure,
    check_outputs,
    collect_instances,
    family_of,
    group_of,
    mean_ci,
    plot_results,
    print_table,
    run_bench,
    summarize,
    write_results,
)
from wamp_cli.errors import InputError, InstanceError, ParamError, UsageError
from wamp_cli.files import instance_to_data, plan_to_json
from wamp_cli.generate import planted
from wamp_cli.generate.common import instance_yaml

NAME = re.compile(r"v(\d+)-wp(\d+)-s(\d+)")
TIMING_FIELDS = {"seconds", "precompute_s", "sequencer_s", "timetable_s", "router_s"}
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


# ----------------------------------------------------------------------------- fakes


def _planted_plan(instance):
    v, w, s = (int(x) for x in NAME.search(instance.name).groups())
    return planted(v, w, s, name=instance.name)[1]


def fake_solve(instance, *, surrogate, seed, time_limit, max_iterations):
    """The planted plan, with stats like the planner's; misbehaves when the name says so."""
    if "boom" in instance.name:
        raise RuntimeError("the fake solver exploded")
    if "refuse" in instance.name:
        raise InstanceError("waypoints[0]: the fake solver refuses this one")
    if "die" in instance.name:
        os._exit(3)  # a worker killed mid-solve
    if "notaplan" in instance.name:
        return {"status": "complete"}
    plan = _planted_plan(instance)
    if "bad" in instance.name:
        plan = plan.model_copy(update={"cost": plan.cost * 2 + 1})
    stages = {s: {"seconds": 0.001 * (k + 1)} for k, s in enumerate(("precompute", "sequencer", "timetable", "router"))}
    return plan.model_copy(
        update={
            "stats": {"seconds": 0.01, "stages": stages},
            "solver": {"surrogate": surrogate, "seed": seed, "time_limit": time_limit, "max_iterations": max_iterations},
        }
    )


# ----------------------------------------------------------------------------- folders


def write_instance(folder: Path, name: str, ext: str = ".yaml") -> Path:
    v, w, s = (int(x) for x in NAME.search(name).groups())
    inst, _ = planted(v, w, s, name=name)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}{ext}"
    if ext == ".json":
        path.write_text(json.dumps(instance_to_data(inst)))
    else:
        path.write_text(instance_yaml(inst))
    return path


@pytest.fixture
def bench_dir(tmp_path: Path) -> Path:
    """Two groups in subfolders, one top-level group, and files that must be skipped."""
    root = tmp_path / "sets"
    write_instance(root / "alpha", "a-v1-wp3-s10")
    write_instance(root / "alpha", "a-v1-wp3-s2", ".json")
    write_instance(root / "beta", "b-v2-wp4-s1", ".yml")
    write_instance(root, "top-v1-wp2-s3")
    # Skipped: a plan file, JSON results (a "format" key), other extensions, hidden things.
    _, plan = planted(1, 3, 2, name="a-v1-wp3-s2")
    (root / "alpha" / "a-v1-wp3-s2.plan.json").write_text(plan_to_json(plan))
    (root / "alpha" / "saved-plan.json").write_text(plan_to_json(plan))
    (root / "results.json").write_text(json.dumps({"format": "wamp-bench/1", "rows": [], "groups": []}))
    (root / "notes.txt").write_text("not an instance")
    write_instance(root / ".hidden", "h-v1-wp2-s0")
    (root / ".a-v1-wp3-s0.yaml.tmp").write_text("")
    return root


EXPECTED = ["alpha/a-v1-wp3-s2.json", "alpha/a-v1-wp3-s10.yaml", "beta/b-v2-wp4-s1.yml", "top-v1-wp2-s3.yaml"]


def quiet(folder, params=None, **kw):
    return run_bench(folder, params or BenchParams(), solve_fn=kw.pop("solve_fn", fake_solve), progress=False, **kw)


def comparable(row: BenchRow) -> dict:
    """The row without timings, NaN made comparable."""
    out = {}
    for k, v in asdict(row).items():
        if k in TIMING_FIELDS:
            continue
        out[k] = "nan" if isinstance(v, float) and math.isnan(v) else v
    return out


# ----------------------------------------------------------------------------- collecting


def test_collect_skips_plans_hidden_and_other_files_in_natural_order(bench_dir):
    found = collect_instances(bench_dir)
    assert [p.relative_to(bench_dir).as_posix() for p in found] == EXPECTED


def test_collect_keeps_unparsable_json_so_that_it_is_reported(tmp_path):
    (tmp_path / "broken.json").write_text("{ not json")
    assert [p.name for p in collect_instances(tmp_path)] == ["broken.json"]


def test_collect_refuses_a_missing_folder_or_a_file(tmp_path):
    with pytest.raises(InputError, match="no such folder"):
        collect_instances(tmp_path / "nope")
    f = tmp_path / "x.yaml"
    f.write_text("a: 1")
    with pytest.raises(InputError, match="not a folder"):
        collect_instances(f)


def test_run_bench_refuses_a_folder_without_instances(tmp_path):
    (tmp_path / "x.plan.json").write_text("{}")
    with pytest.raises(InputError, match="no instance files"):
        quiet(tmp_path)


def test_groups_from_subfolders_else_the_name_without_its_seed(tmp_path):
    assert group_of(tmp_path / "wp10" / "x-s3.yaml", tmp_path) == "wp10"
    assert group_of(tmp_path / "a" / "b" / "x.yaml", tmp_path) == "a/b"
    assert group_of(tmp_path / "wp10-v4-s3.yaml", tmp_path) == "wp10-v4"
    assert group_of(tmp_path / "v16-wp20-s0.yml", tmp_path) == "v16-wp20"
    assert group_of(tmp_path / "application_s12.json", tmp_path) == "application"
    assert group_of(tmp_path / "case-seed7.yaml", tmp_path) == "case"
    assert group_of(tmp_path / "example.yaml", tmp_path) == "example"
    assert group_of(tmp_path / "s3.yaml", tmp_path) == "s3"
    assert family_of("wp10-v4") == family_of("wp40-v4") == "wp*-v*"
    assert family_of("v16-wp20") != family_of("wp20-v16")


# ----------------------------------------------------------------------------- params


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"jobs": 0}, "jobs: 0 must be a whole number >= 1"),
        ({"jobs": 1.5}, "jobs: 1.5 must be a whole number >= 1"),
        ({"time_limit": 0}, "time_limit: 0 must be a positive, finite number of seconds"),
        ({"time_limit": math.inf}, "time_limit: inf must be a positive"),
        ({"surrogates": ()}, "surrogate: () must name at least one surrogate"),
        ({"surrogates": ("greedy", "best")}, "surrogate: 'best' is not one of min, greedy, lp"),
        ({"surrogates": ("lp", "lp")}, "surrogate: 'lp' is given more than once"),
        ({"seed": -1}, "seed: -1 must be a whole number >= 0"),
        ({"max_iterations": 0}, "max_iterations: 0 must be a whole number >= 1"),
    ],
)
def test_params_check_themselves(changes, message):
    with pytest.raises(ParamError, match=re.escape(message)) as info:
        BenchParams(**changes)
    assert isinstance(info.value, UsageError) and isinstance(info.value, ValueError)
    assert info.value.as_option().args[0].startswith(f"--{info.value.field.replace('_', '-')}: ")


def test_params_accept_a_list_or_a_single_surrogate():
    assert BenchParams(surrogates=["min", "lp"]).surrogates == ("min", "lp")
    assert BenchParams(surrogates="min").surrogates == ("min",)


# ----------------------------------------------------------------------------- running


def test_rows_in_instance_then_surrogate_order_with_groups_and_stage_times(bench_dir):
    rows = quiet(bench_dir, BenchParams(surrogates=("lp", "min"), seed=4, max_iterations=7))
    assert [(r.instance, r.surrogate) for r in rows] == [(i, s) for i in EXPECTED for s in ("lp", "min")]
    assert [r.group for r in rows[::2]] == ["alpha", "alpha", "beta", "top-v1-wp2"]
    for r in rows:
        assert r.valid and r.status == "complete" and r.violations == 0 and r.error == "" and r.violation == ""
        assert r.cost > 0 and r.objective == pytest.approx(r.cost) and r.unassigned == 0
        assert r.seconds >= 0
        assert (r.precompute_s, r.sequencer_s, r.timetable_s, r.router_s) == (0.001, 0.002, 0.003, 0.004)
    assert [(r.waypoints, r.vehicles) for r in rows[::2]] == [(3, 1), (3, 1), (4, 2), (2, 1)]
    assert bench_exit_code(rows) == 0


def test_the_solver_gets_the_bench_options(tmp_path):
    seen = []

    def spy(instance, **kw):
        seen.append(kw)
        return fake_solve(instance, **kw)

    write_instance(tmp_path, "s-v1-wp2-s0")
    quiet(tmp_path, BenchParams(surrogates=("min",), seed=3, time_limit=2.5, max_iterations=9), solve_fn=spy)
    assert seen == [{"surrogate": "min", "seed": 3, "time_limit": 2.5, "max_iterations": 9}]


def test_an_invalid_plan_is_flagged_and_the_exit_code_is_1(tmp_path):
    write_instance(tmp_path, "good-v1-wp3-s0")
    write_instance(tmp_path, "bad-v1-wp3-s1")
    rows = quiet(tmp_path)
    bad, good = rows  # natural order: "bad..." before "good..."
    assert good.valid and good.instance == "good-v1-wp3-s0.yaml"
    assert not bad.valid and bad.violations >= 1 and bad.status == "complete"
    assert "[cost]" in bad.violation and bad.error == ""
    assert bench_exit_code(rows) == 1
    assert bench_exit_code([good]) == 0
    assert bench_exit_code([]) == 1


def test_a_plan_for_another_instance_is_not_valid(tmp_path):
    # The fake returns the planted plan, whose instance is 200 wide; the file says 201.
    data = instance_to_data(planted(1, 3, 0, name="x-v1-wp3-s0")[0])
    data["size"] = [data["size"][0] + 1, data["size"][1]]
    (tmp_path / "x-v1-wp3-s0.json").write_text(json.dumps(data))
    (row,) = quiet(tmp_path)
    assert not row.valid and "[instance]" in row.violation and "size" in row.violation


def test_failures_become_error_rows_and_never_stop_the_bench(tmp_path):
    write_instance(tmp_path, "boom-v1-wp2-s0")
    write_instance(tmp_path, "fine-v1-wp2-s1")
    write_instance(tmp_path, "notaplan-v1-wp2-s2")
    write_instance(tmp_path, "refuse-v1-wp2-s3")
    (tmp_path / "typo.yaml").write_text("size: [10, 10]\nvehicles: []\nwaypointz: []\n")
    (tmp_path / "zbroken.json").write_text("{ nope")
    rows = {r.instance: r for r in quiet(tmp_path)}
    assert list(rows) == [
        "boom-v1-wp2-s0.yaml", "fine-v1-wp2-s1.yaml", "notaplan-v1-wp2-s2.yaml",
        "refuse-v1-wp2-s3.yaml", "typo.yaml", "zbroken.json",
    ]
    assert rows["fine-v1-wp2-s1.yaml"].valid
    boom = rows["boom-v1-wp2-s0.yaml"]
    assert boom.status == "error" and not boom.valid
    assert boom.error == "RuntimeError: the fake solver exploded"
    assert boom.waypoints == 2 and boom.seconds >= 0 and math.isnan(boom.cost)
    assert rows["refuse-v1-wp2-s3.yaml"].error == "waypoints[0]: the fake solver refuses this one"
    assert "not a Plan" in rows["notaplan-v1-wp2-s2.yaml"].error
    typo = rows["typo.yaml"]
    assert typo.status == "error" and "waypointz" in typo.error and typo.waypoints is None
    assert "invalid JSON" in rows["zbroken.json"].error
    assert bench_exit_code(list(rows.values())) == 1


def test_two_jobs_give_the_same_rows_as_one(bench_dir):
    write_instance(bench_dir, "bad-v1-wp2-s5")
    write_instance(bench_dir, "boom-v1-wp2-s6")
    params = BenchParams(surrogates=("greedy", "min"))
    one = quiet(bench_dir, params)
    two = quiet(bench_dir, replace(params, jobs=2))
    assert len(one) == 2 * (len(EXPECTED) + 2)
    assert [comparable(r) for r in two] == [comparable(r) for r in one]
    assert bench_exit_code(two) == bench_exit_code(one) == 1


def test_a_dying_worker_costs_only_its_own_row(tmp_path):
    # Both start together; the pool breaks; both are rerun one by one: "a" passes, "die" breaks
    # a pool of its own and is named.
    for name in ("a-v1-wp2-s0", "die-v1-wp2-s1"):
        write_instance(tmp_path, name)
    rows = quiet(tmp_path, BenchParams(jobs=2))
    assert [(r.instance, r.status) for r in rows] == [("a-v1-wp2-s0.yaml", "complete"), ("die-v1-wp2-s1.yaml", "error")]
    assert rows[0].valid and "worker process died" in rows[1].error


def test_progress_goes_to_the_given_console(tmp_path):
    write_instance(tmp_path, "p-v1-wp2-s0")
    write_instance(tmp_path, "bad-v1-wp2-s1")
    buf = io.StringIO()
    console = Console(file=buf, width=160, force_terminal=False)
    rows = run_bench(tmp_path, BenchParams(), solve_fn=fake_solve, console=console)
    assert len(rows) == 2
    assert "bad-v1-wp2-s1.yaml [greedy]: complete:" in buf.getvalue()  # invalid plans are named


# ----------------------------------------------------------------------------- summaries


def row(group="g", surrogate="greedy", seconds=1.0, cost=10.0, status="complete", valid=True, waypoints=10, vehicles=4):
    return BenchRow(
        instance=f"{group}-{seconds}", group=group, surrogate=surrogate, waypoints=waypoints, vehicles=vehicles,
        status=status, valid=valid, violations=0 if valid else 1, cost=cost, objective=cost + 1,
        seconds=seconds, precompute_s=0.0, sequencer_s=0.0, timetable_s=0.0, router_s=0.0,
        error="boom" if status == "error" else "",
    )


def test_mean_ci_uses_student_t():
    from scipy.stats import t as student_t  # here, not at the top: workers import this module

    mean, ci = mean_ci([1.0, 2.0, 3.0])
    assert mean == 2.0
    assert ci == pytest.approx(student_t.ppf(0.975, 2) * 1.0 / math.sqrt(3))
    assert ci == pytest.approx(2.4841, abs=1e-4)
    assert mean_ci([5.0, 5.0]) == (5.0, 0.0)
    m1, c1 = mean_ci([4.0])
    assert m1 == 4.0 and math.isnan(c1)  # one sample: no spread, no interval
    assert all(math.isnan(x) for x in mean_ci([]))


def test_summaries_per_group_and_surrogate():
    from scipy.stats import t as student_t

    rows = [
        row("wp20-v4", seconds=1.0, cost=10.0),
        row("wp20-v4", seconds=2.0, cost=20.0),
        row("wp20-v4", seconds=3.0, cost=99.0, status="partial"),  # timed, not costed
        row("wp20-v4", seconds=4.0, cost=99.0, valid=False),  # timed, not costed, not valid
        row("wp20-v4", seconds=math.nan, cost=math.nan, status="error", valid=False, waypoints=None, vehicles=None),
        row("wp10-v4", seconds=0.5, cost=5.0, waypoints=10),
        row("wp10-v4", "min", seconds=0.25, cost=4.0, waypoints=10),
        row("v2-wp20", seconds=0.5, cost=5.0, waypoints=20, vehicles=2),
    ]
    rows[0:4] = [replace(r, waypoints=20) for r in rows[0:4]]
    sums = summarize(rows)
    assert [(s.group, s.surrogate) for s in sums] == [
        ("v2-wp20", "greedy"), ("wp10-v4", "greedy"), ("wp10-v4", "min"), ("wp20-v4", "greedy"),
    ]
    s = sums[-1]
    assert (s.n, s.time_n, s.cost_n, s.complete, s.not_valid, s.errors) == (5, 4, 2, 2, 2, 1)
    assert (s.waypoints, s.vehicles) == (20.0, 4.0)
    assert s.time_mean == 2.5
    assert s.time_ci == pytest.approx(student_t.ppf(0.975, 3) * math.sqrt(5 / 3) / 2)
    assert s.cost_mean == 15.0 and s.cost_ci == pytest.approx(student_t.ppf(0.975, 1) * math.sqrt(50) / math.sqrt(2))
    assert s.objective_mean == 16.0
    one = sums[1]
    assert one.n == 1 and one.time_mean == 0.5 and math.isnan(one.time_ci) and math.isnan(one.cost_ci)


def test_print_table_shows_rows_problems_and_groups(bench_dir):
    write_instance(bench_dir, "bad-v1-wp2-s5")
    rows = quiet(bench_dir, BenchParams(surrogates=("greedy", "lp")))
    buf = io.StringIO()
    print_table(rows, summarize(rows), Console(file=buf, width=250, force_terminal=False))
    out = buf.getvalue()
    for name in EXPECTED + ["alpha", "beta", "top-v1-wp2", "precompute", "router", "± -"]:
        assert name in out
    assert "bad-v1-wp2-s5.yaml [lp]: 1 violation, first:" in out
    assert "8/10 plans valid" in out


# ----------------------------------------------------------------------------- results


def test_csv_results_have_one_row_per_result_and_every_column(bench_dir, tmp_path):
    rows = quiet(bench_dir)
    rows.append(row("err", status="error", valid=False, seconds=math.nan, cost=math.nan, waypoints=None))
    out = tmp_path / "out" / "results.csv"
    write_results(rows, summarize(rows), out)
    with out.open(newline="") as fh:
        reader = csv.DictReader(fh)
        got = list(reader)
    assert reader.fieldnames == [f.name for f in fields(BenchRow)]
    assert [g["instance"] for g in got[:-1]] == EXPECTED
    assert got[0]["valid"] == "true" and got[-1]["valid"] == "false"
    assert float(got[0]["cost"]) == rows[0].cost  # full precision
    assert got[-1]["cost"] == "" and got[-1]["waypoints"] == "" and got[-1]["error"] == "boom"


def test_json_results_have_rows_and_groups_and_no_nan(bench_dir, tmp_path):
    rows = quiet(bench_dir)
    sums = summarize(rows)
    out = tmp_path / "results.JSON"
    write_results(rows, sums, out)
    doc = json.loads(out.read_text(), parse_constant=lambda c: pytest.fail(f"{c} in JSON"))
    assert doc["format"] == "wamp-bench/1"
    assert [r["instance"] for r in doc["rows"]] == EXPECTED
    assert set(doc["rows"][0]) == {f.name for f in fields(BenchRow)}
    assert set(doc["groups"][0]) == {f.name for f in fields(GroupSummary)}
    alpha = next(g for g in doc["groups"] if g["group"] == "alpha")
    assert alpha["n"] == 2 and alpha["time_ci"] is not None
    top = next(g for g in doc["groups"] if g["group"] == "top-v1-wp2")
    assert top["n"] == 1 and top["time_ci"] is None  # n = 1: no interval
    # A results file written into the benched folder is skipped by the next bench.
    write_results(rows, sums, bench_dir / "again.json")
    assert [p.relative_to(bench_dir).as_posix() for p in collect_instances(bench_dir)] == EXPECTED


def test_results_need_a_known_extension(tmp_path):
    for name in ("results.txt", "results"):
        with pytest.raises(UsageError, match=r"^--out: '.*results(\.txt)?' must end in \.csv or \.json$"):
            write_results([], [], tmp_path / name)
    with pytest.raises(UsageError, match=r"^--plot: '.*fig\.pdf' must end in \.png or \.svg$"):
        check_outputs(None, tmp_path / "fig.pdf")
    assert not list(tmp_path.iterdir())


# ----------------------------------------------------------------------------- plot


def test_plot_png_and_svg(tmp_path):
    rows = []
    for sur in ("min", "greedy"):
        for n in (10, 20, 30):
            rows += [row(f"wp{n}-v4", sur, seconds=n / 10 + k / 20, cost=n * 10 + k, waypoints=n) for k in range(3)]
        for v in (2, 4):
            rows += [row(f"v{v}-wp20", sur, seconds=v / 3, cost=100 + v, waypoints=20, vehicles=v)]
    rows.append(row("solo", "lp", seconds=1.0, cost=50.0))
    sums = summarize(rows)
    png = tmp_path / "fig.png"
    svg = tmp_path / "fig.svg"
    plot_results(sums, png)
    plot_results(sums, svg)
    assert png.read_bytes().startswith(PNG_SIGNATURE)
    text = svg.read_text()
    assert text.lstrip().startswith("<?xml") and "<svg" in text
    with pytest.raises(UsageError, match="must end in .png or .svg"):
        plot_results(sums, tmp_path / "fig.pdf")
    # Nothing plottable still gives a picture.
    plot_results(summarize([row(status="error", valid=False, seconds=math.nan)]), tmp_path / "empty.png")
    assert (tmp_path / "empty.png").read_bytes().startswith(PNG_SIGNATURE)



def test_plot_joins_no_two_groups():
    """Markers per group and surrogate; a line only joins one group's markers across surrogates."""
    rows = []
    for sur in ("min", "greedy", "lp"):
        for n in (10, 20, 30):
            rows += [row(f"wp{n}-v4", sur, seconds=n / 10 + k / 20 + len(sur), cost=n * 10 + k + len(sur),
                         waypoints=n) for k in range(2)]  # fmt: skip
    rows.append(row("wp40-v4", "min", seconds=9.0, cost=400.0, waypoints=40))  # one surrogate: no line
    sums = summarize(rows)
    point_group = {(s.time_mean, s.cost_mean): s.group for s in sums}
    (ax,) = bench_figure(sums).axes
    joined = []
    for line in ax.get_lines():
        xs, ys = line.get_xdata(), line.get_ydata()
        if line.get_linestyle() in ("None", "none", "", " ") or len(xs) < 2:
            continue  # markers only (or an error bar's caps)
        groups = {point_group.get((x, y)) for x, y in zip(xs, ys, strict=True)}
        assert None not in groups, "a line through something that is not a group's point"
        assert len(groups) == 1, f"a line joins different groups: {sorted(groups)}"
        joined.append(groups.pop())
    assert sorted(joined) == ["wp10-v4", "wp20-v4", "wp30-v4"]
    markers = {(x, y) for line in ax.get_lines() if line.get_marker() not in ("None", "", None)
               for x, y in zip(line.get_xdata(), line.get_ydata(), strict=True)}  # fmt: skip
    assert set(point_group) <= markers  # every group and surrogate has its marker



# ----------------------------------------------------------------------------- the real solver


@pytest.mark.slow
def test_real_solver_end_to_end(tmp_path):
    write_instance(tmp_path / "tiny", "r-v1-wp3-s0")
    write_instance(tmp_path / "tiny", "r-v2-wp3-s1")
    rows = run_bench(tmp_path, BenchParams(time_limit=5.0, max_iterations=50), progress=False)
    assert [r.instance for r in rows] == ["tiny/r-v1-wp3-s0.yaml", "tiny/r-v2-wp3-s1.yaml"]
    for r in rows:
        assert r.error == "" and r.valid, (r.error, r.violation)
        assert r.status in ("complete", "partial") and r.seconds > 0
        assert math.isfinite(r.precompute_s) and math.isfinite(r.router_s)
    assert bench_exit_code(rows) == 0


def test_real_solves_with_an_iteration_budget_match_across_jobs(tmp_path):
    # Issue 5, determinism: the real planner, a budget instead of clocks, one or two workers.
    for name in ("p-v1-wp4-s1", "p-v2-wp5-s2", "p-v2-wp6-s3"):
        write_instance(tmp_path, name)
    params = BenchParams(surrogates=("greedy",), max_iterations=40)
    one = run_bench(tmp_path, params, progress=False)
    two = run_bench(tmp_path, replace(params, jobs=2), progress=False)
    assert [comparable(r) for r in two] == [comparable(r) for r in one]
    assert all(r.valid for r in one)
