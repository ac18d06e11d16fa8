"""`wamp bench`: solve and validate every instance of a folder, in parallel, and summarise.

Paper, "Scaling Behavior" (Figure 3): each glyph is the mean time and cost over a group of
instances, with 95% confidence intervals on both means, and a line joins the groups in order of
size. This module produces those numbers, the tables, a results file and the picture.

Choices where the contract is silent:

- **Which files.** `collect_instances` walks the folder and its subfolders (not following
  symbolic links, skipping hidden files and folders) for `*.yaml`, `*.yml` and `*.json`.
  Plan files are skipped: any `*.plan.json`, and any JSON file whose top level has a `format`
  key (plans, and the bench's own JSON results, which carry `"format": "wamp-bench/1"`).
  A file that cannot be read or parsed is *not* skipped: it becomes an error row, so a typo in
  an instance is reported rather than silently ignored. Order is natural order of the relative
  path (`wp10-v4-s2` before `wp10-v4-s10`).
- **Groups.** An instance in a subfolder belongs to the group named by that subfolder's path
  relative to the benched folder (`sets/wp10/a.yaml` benched from `sets` is group `wp10`).
  An instance at the top level is grouped by its file name less a trailing seed suffix
  `-s<digits>` (or `_s<digits>`, `-seed<digits>`): `wp10-v4-s3.yaml` is group `wp10-v4`,
  `application-s0.yaml` is `application`; a name without that suffix is a group of its own.
- **Rows.** One per instance and surrogate, in instance order and then the order of
  `BenchParams.surrogates`, whatever order the workers finish in, so `--jobs` changes only
  the timings. `seconds` is the wall time of the solve call alone (not reading, not
  validating); the stage columns are the planner's own `stats.stages.*.seconds` (NaN when the
  plan has none). With `jobs > 1` the solves share the machine, so timings are only comparable
  between runs with the same `jobs`.
- **Validity.** A plan is checked as `wamp solve` would write it: serialised to JSON, read
  back, then `validate_plan`, plus a check that it embeds the benched instance
  (`instance_difference`). `valid` is true when there is no violation; `status` is the plan's
  (`complete`, `partial`, `infeasible`), or `error` when reading the instance or solving raised
  (any exception, `WampError` or not; the message is in `error`). One failure never stops the
  bench.
- **Summaries** per (group, surrogate). Time statistics use every row that produced a plan;
  cost and objective statistics use only valid, complete plans (a partial plan's cost is not
  comparable: it skipped waypoints). Each mean has a 95% confidence half-width from Student's
  t, `t(0.975, n-1) * s / sqrt(n)` with the sample standard deviation; with n = 1 the
  half-width is NaN (one sample says nothing about spread: tables show `-`, the plot draws no
  bar), with n = 0 the mean is NaN too. Summaries are ordered by group family (the group name
  with its digit runs replaced, `wp*-v*`), then size (mean waypoints, then vehicles), then name.
- **Exit code.** `bench_exit_code` is 0 only when there is at least one row and every row is
  a valid plan: a valid partial plan counts as valid (the contract: "0 when every plan is
  valid"); the tables show how many were complete.
- **Results file.** `.csv`: the rows, one per line, columns in `BenchRow` field order, NaN and
  missing values empty, booleans `true`/`false`. `.json`: `{"format": "wamp-bench/1", "rows":
  [...], "groups": [...]}` with NaN as `null`. Anything else is a `UsageError`. Written
  atomically.
- **Plot.** One panel per group family with at least two groups (so a folder holding both of
  the paper's scaling sets gives its left and centre plots), plus one panel for all the other
  groups; in each, one glyph and colour per surrogate at (mean time, mean cost) with 95%
  error bars both ways, a line through the groups in size order, and each group's name next
  to its first glyph; the time axis starts at 0. `.png` or `.svg`, drawn without pyplot,
  written atomically. Groups without a valid complete plan have no glyph.
"""

from __future__ import annotations

import csv
import io
import json
import math
import multiprocessing
import os
import re
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from contextlib import nullcontext
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table
from rich.text import Text

from .errors import InputError, UsageError, WampError

SURROGATES = ("min", "greedy", "lp")  # planner.SURROGATES, without importing the planner
INSTANCE_SUFFIXES = (".yaml", ".yml", ".json")
STAGES = ("precompute", "sequencer", "timetable", "router")
RESULTS_FORMAT = "wamp-bench/1"
PLOT_FORMATS = {".png": "png", ".svg": "svg"}
RESULT_FORMATS = (".csv", ".json")

SolveFn = Callable[..., Any]


class BenchParamError(UsageError, ValueError):
    """A bad bench option: a `UsageError` (exit 2, one line) that is also a `ValueError`."""


# ----------------------------------------------------------------------------- data


@dataclass(frozen=True)
class BenchParams:
    """Options of `wamp bench`; each checks itself (raising `BenchParamError`)."""

    jobs: int = 1
    time_limit: float = 10.0
    surrogates: tuple[str, ...] = ("greedy",)
    seed: int = 0
    max_iterations: int | None = None

    def __post_init__(self) -> None:
        if isinstance(self.surrogates, str):
            object.__setattr__(self, "surrogates", (self.surrogates,))
        else:
            object.__setattr__(self, "surrogates", tuple(self.surrogates))
        if not _is_int(self.jobs) or self.jobs < 1:
            raise BenchParamError(f"jobs must be positive (got {self.jobs!r}).")
        if (
            isinstance(self.time_limit, bool)
            or not isinstance(self.time_limit, int | float)
            or not (self.time_limit > 0 and math.isfinite(self.time_limit))
        ):
            raise BenchParamError(f"time_limit must be a positive number of seconds (got {self.time_limit!r}).")
        if not self.surrogates:
            raise BenchParamError("surrogates must name at least one surrogate.")
        for s in self.surrogates:
            if s not in SURROGATES:
                raise BenchParamError(f"surrogate {s!r} is not one of {', '.join(SURROGATES)}.")
        dup = sorted({s for s in self.surrogates if self.surrogates.count(s) > 1})
        if dup:
            raise BenchParamError(f"surrogate {dup[0]!r} is given more than once.")
        if not _is_int(self.seed) or self.seed < 0:
            raise BenchParamError(f"seed must be an integer >= 0 (got {self.seed!r}).")
        if self.max_iterations is not None and (not _is_int(self.max_iterations) or self.max_iterations < 1):
            raise BenchParamError(f"max_iterations must be positive (got {self.max_iterations!r}).")


def _is_int(x: Any) -> bool:
    return isinstance(x, int) and not isinstance(x, bool)


@dataclass(frozen=True)
class BenchRow:
    """One instance solved with one surrogate. Floats are NaN where there is no number."""

    instance: str  # path relative to the benched folder
    group: str
    surrogate: str
    waypoints: int | None  # None when the instance could not be read
    vehicles: int | None
    status: str  # complete | partial | infeasible | error
    valid: bool
    violations: int
    cost: float
    objective: float
    seconds: float
    precompute_s: float
    sequencer_s: float
    timetable_s: float
    router_s: float
    error: str = ""  # why there is no plan ("" if none)
    makespan: float = math.nan
    unassigned: int | None = None
    violation: str = ""  # the first violation, "" if none

    def to_dict(self) -> dict[str, Any]:
        return {k: _jsonable(v) for k, v in asdict(self).items()}


@dataclass(frozen=True)
class GroupSummary:
    """The rows of one (group, surrogate). `*_ci` are 95% half-widths (NaN with n < 2)."""

    group: str
    surrogate: str
    n: int  # rows
    waypoints: float  # mean over rows whose instance was read
    vehicles: float
    time_n: int  # rows with a plan: the time statistics
    time_mean: float
    time_ci: float
    cost_n: int  # valid complete plans: the cost and objective statistics
    cost_mean: float
    cost_ci: float
    objective_mean: float
    objective_ci: float
    complete: int  # valid and complete
    not_valid: int  # invalid plans and errors
    errors: int

    def to_dict(self) -> dict[str, Any]:
        return {k: _jsonable(v) for k, v in asdict(self).items()}


def _jsonable(v: Any) -> Any:
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v


# ----------------------------------------------------------------------------- files and groups


def natural_key(text: str) -> tuple:
    """Sort key putting digit runs in numeric order: 'wp9' < 'wp10'."""
    parts = re.split(r"(\d+)", text)
    return (tuple(int(p) if i % 2 else p.lower() for i, p in enumerate(parts)), text)


def _is_plan_file(path: Path) -> bool:
    name = path.name.lower()
    if name.endswith(".plan.json"):
        return True
    if path.suffix.lower() != ".json":
        return False
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError, RecursionError):
        return False  # unreadable: kept, so that the bench reports it
    return isinstance(data, dict) and "format" in data


def collect_instances(folder: str | Path) -> list[Path]:
    """Instance files in `folder` and its subfolders, plan files skipped, in natural order."""
    root = Path(folder)
    if not root.exists():
        raise InputError(f"{root}: no such folder")
    if not root.is_dir():
        raise InputError(f"{root}: not a folder")
    found: list[Path] = []
    for dirpath, dirnames, filenames in os.walk(root, followlinks=False):
        dirnames[:] = [d for d in dirnames if not d.startswith(".") and d != "__pycache__"]
        for name in filenames:
            if name.startswith("."):
                continue
            path = Path(dirpath) / name
            if path.suffix.lower() in INSTANCE_SUFFIXES and not _is_plan_file(path):
                found.append(path)
    return sorted(found, key=lambda p: natural_key(_relative(p, root)))


def _relative(path: Path, root: Path) -> str:
    try:
        return path.relative_to(root).as_posix()
    except ValueError:
        return path.name


_SEED_SUFFIX = re.compile(r"[-_]s(?:eed)?\d+$")


def group_of(path: str | Path, root: str | Path) -> str:
    """The group of an instance: its subfolder relative to `root`, else its name less `-s<N>`."""
    path, root = Path(path), Path(root)
    try:
        rel = path.relative_to(root)
    except ValueError:
        rel = Path(path.name)
    if rel.parent != Path("."):
        return rel.parent.as_posix()
    stem = rel.name
    for suffix in INSTANCE_SUFFIXES:
        if stem.lower().endswith(suffix):
            stem = stem[: -len(suffix)]
            break
    return _SEED_SUFFIX.sub("", stem) or stem


def family_of(group: str) -> str:
    """Groups that differ only in their numbers form a family: 'wp10-v4' -> 'wp*-v*'."""
    return re.sub(r"\d+(?:\.\d+)?", "*", group)


# ----------------------------------------------------------------------------- solving


@dataclass(frozen=True)
class _Task:
    path: str
    instance: str
    group: str
    surrogate: str
    seed: int
    time_limit: float
    max_iterations: int | None
    solve_fn: SolveFn


def _message(exc: BaseException) -> str:
    if isinstance(exc, WampError):
        return str(exc)
    text = str(exc)
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _row(task: _Task, **kw: Any) -> BenchRow:
    base: dict[str, Any] = {
        "instance": task.instance,
        "group": task.group,
        "surrogate": task.surrogate,
        "waypoints": None,
        "vehicles": None,
        "status": "error",
        "valid": False,
        "violations": 0,
        "cost": math.nan,
        "objective": math.nan,
        "seconds": math.nan,
        **{f"{s}_s": math.nan for s in STAGES},
    }
    base.update(kw)
    return BenchRow(**base)


def _stage_seconds(plan: Any) -> dict[str, float]:
    out = {}
    stages = (plan.stats or {}).get("stages", {}) if isinstance(plan.stats, dict) else {}
    for s in STAGES:
        try:
            out[f"{s}_s"] = float(stages[s]["seconds"])
        except (KeyError, TypeError, ValueError):
            out[f"{s}_s"] = math.nan
    return out


def _violations(plan: Any, instance: Any) -> list:
    """Violations of the plan as written to a file and read back, and of the embedded instance."""
    from .files import plan_from_data, plan_to_json
    from .validate import Violation, instance_difference, validate_plan

    try:
        written = plan_from_data(json.loads(plan_to_json(plan)), "plan")
    except WampError as exc:
        return [Violation("unreadable", "plan", f"the plan does not survive writing and reading: {exc}")]
    out = list(validate_plan(written))
    diff = instance_difference(written.instance, instance)
    if diff:
        out.insert(0, Violation("instance", "instance", f"the plan embeds another instance: {diff}"))
    return out


def _run_task(task: _Task) -> BenchRow:
    """Read, solve, validate one (instance, surrogate). Top level, so worker processes can run it."""
    from .files import load_instance
    from .model import Plan

    try:
        inst = load_instance(task.path)
    except (Exception, SystemExit) as exc:
        return _row(task, error=_message(exc))
    sizes = {"waypoints": len(inst.waypoints), "vehicles": len(inst.vehicles)}
    from .compiled import load

    load()  # Numba's one-time set-up in this process, not part of any solve's seconds
    t0 = time.perf_counter()
    try:
        plan = task.solve_fn(
            inst,
            surrogate=task.surrogate,
            seed=task.seed,
            time_limit=task.time_limit,
            max_iterations=task.max_iterations,
        )
    except (Exception, SystemExit) as exc:
        return _row(task, **sizes, seconds=time.perf_counter() - t0, error=_message(exc))
    seconds = time.perf_counter() - t0
    if not isinstance(plan, Plan):
        return _row(task, **sizes, seconds=seconds, error=f"the solver returned {type(plan).__name__}, not a Plan")
    numbers = {
        **sizes,
        "seconds": seconds,
        **_stage_seconds(plan),
        "cost": float(plan.cost),
        "objective": float(plan.objective),
        "makespan": float(plan.makespan),
        "unassigned": len(plan.unassigned),
    }
    try:
        found = _violations(plan, inst)
    except (Exception, SystemExit) as exc:
        return _row(task, **numbers, status=plan.status, error=f"validator: {_message(exc)}")
    return _row(
        task,
        **numbers,
        status=plan.status,
        valid=not found,
        violations=len(found),
        violation=str(found[0]) if found else "",
    )


def run_bench(
    folder: str | Path,
    params: BenchParams | None = None,
    *,
    solve_fn: SolveFn | None = None,
    progress: bool = True,
    console: Console | None = None,
) -> list[BenchRow]:
    """Solve every instance of `folder` with every surrogate and validate each plan.

    `solve_fn(instance, *, surrogate, seed, time_limit, max_iterations) -> Plan` defaults to
    `planner.solve`; with `jobs > 1` it must be a top-level (picklable) function. Runs in
    `params.jobs` worker processes (spawned), in-process when jobs is 1 (or there is one
    task). `console` is where the progress bar goes (default: standard error). Raises
    `InputError` for a missing folder or one without instances; every other failure becomes
    a row.
    """
    params = params or BenchParams()
    root = Path(folder)
    paths = collect_instances(root)
    if not paths:
        raise InputError(f"{root}: no instance files ({', '.join('*' + s for s in INSTANCE_SUFFIXES)})")
    if solve_fn is None:
        from .planner import solve as solve_fn  # fails fast if the planner cannot be imported
    tasks = [
        _Task(
            path=str(p),
            instance=_relative(p, root),
            group=group_of(p, root),
            surrogate=s,
            seed=params.seed,
            time_limit=float(params.time_limit),
            max_iterations=params.max_iterations,
            solve_fn=solve_fn,
        )
        for p in paths
        for s in params.surrogates
    ]
    results: list[BenchRow | None] = [None] * len(tasks)
    console = console or Console(stderr=True)
    bar = _progress(console) if progress else nullcontext(None)
    with bar as prog:
        job = prog.add_task("solving", total=len(tasks)) if prog is not None else None

        def done(i: int, row: BenchRow) -> None:
            results[i] = row
            if prog is None:
                return
            if row.error or not row.valid:
                why = row.error or row.violation
                prog.console.print(Text(f"{row.instance} [{row.surrogate}]: {row.status}: {why}", style="red"))
            prog.update(job, advance=1, description=f"{row.instance} [{row.surrogate}]")

        if params.jobs == 1 or len(tasks) == 1:
            for i, task in enumerate(tasks):
                done(i, _run_task(task))
        else:
            _run_pool(tasks, min(params.jobs, len(tasks)), done)
    return [r for r in results if r is not None]


def _progress(console: Console):
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        SpinnerColumn,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    return Progress(
        SpinnerColumn(),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        TextColumn("{task.description}", markup=False),
        console=console,
    )


def _run_pool(tasks: Sequence[_Task], workers: int, done: Callable[[int, BenchRow], None]) -> None:
    """Run the tasks in worker processes. A worker that dies (killed, out of memory, a crash in
    native code) breaks the whole pool and every unfinished task with it; those tasks are then
    run again one at a time in a single worker, so that only the culprit gets the error."""
    lost = _pool_round(tasks, range(len(tasks)), workers, done)
    while lost:
        lost = _pool_round(tasks, lost, 1, done, one_by_one=True)
        if lost:  # one by one, the first lost task is the one that broke the pool
            culprit, *lost = lost
            done(culprit, _row(tasks[culprit], error="worker: the worker process died while solving (killed, out of memory, or a crash)"))


def _pool_round(
    tasks: Sequence[_Task],
    which: Iterable[int],
    workers: int,
    done: Callable[[int, BenchRow], None],
    *,
    one_by_one: bool = False,
) -> list[int]:
    """Run tasks `which`, reporting each row to `done`; return those lost to a broken pool
    (in the given order). `one_by_one` submits a task only when the one before has finished,
    and on a break returns the task that broke it first, with every one not yet run."""
    from concurrent.futures.process import BrokenProcessPool

    which = list(which)
    # Spawned, not forked: the parent may hold threads (rich's refresh, HiGHS) that fork would copy.
    ex = ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"))
    lost: list[int] = []
    try:
        batches = [[i] for i in which] if one_by_one else [which]
        for b, batch in enumerate(batches):
            futures = {ex.submit(_run_task, tasks[i]): i for i in batch}
            for fut in as_completed(futures):
                i = futures[fut]
                try:
                    row = fut.result()
                except BrokenProcessPool:
                    lost.append(i)
                    continue
                except Exception as exc:  # e.g. the task or its row could not be pickled
                    row = _row(tasks[i], error=f"worker: {_message(exc)}")
                done(i, row)
            if lost and one_by_one:
                lost += [i for later in batches[b + 1 :] for i in later]
                break
    except BaseException:
        # Interrupted: stop the workers now rather than let them finish their solves.
        # (There is no public way to do this before Python 3.14's terminate_workers.)
        for proc in list((getattr(ex, "_processes", None) or {}).values()):
            proc.terminate()
        ex.shutdown(wait=False, cancel_futures=True)
        raise
    ex.shutdown(wait=True)
    order = {i: k for k, i in enumerate(which)}
    return sorted(lost, key=order.__getitem__)


# ----------------------------------------------------------------------------- summaries


def mean_ci(values: Iterable[float], level: float = 0.95) -> tuple[float, float]:
    """(mean, half-width of the `level` confidence interval from Student's t).

    n = 0 gives (nan, nan); n = 1 gives (x, nan): one sample says nothing about spread.
    """
    xs = [float(v) for v in values]
    n = len(xs)
    if n == 0:
        return math.nan, math.nan
    mean = math.fsum(xs) / n
    if n == 1:
        return mean, math.nan
    from scipy.stats import t

    var = math.fsum((x - mean) ** 2 for x in xs) / (n - 1)
    return mean, float(t.ppf(0.5 + level / 2, n - 1)) * math.sqrt(var / n)


def _size_key(s: GroupSummary) -> tuple:
    inf = math.inf
    return (
        s.waypoints if math.isfinite(s.waypoints) else inf,
        s.vehicles if math.isfinite(s.vehicles) else inf,
        natural_key(s.group),
    )


def summarize(rows: Sequence[BenchRow]) -> list[GroupSummary]:
    """Per (group, surrogate): counts, and means with 95% confidence half-widths."""
    order: list[str] = []
    buckets: dict[tuple[str, str], list[BenchRow]] = {}
    for r in rows:
        if r.surrogate not in order:
            order.append(r.surrogate)
        buckets.setdefault((r.group, r.surrogate), []).append(r)
    out = []
    for (group, surrogate), rs in buckets.items():
        sized = [r for r in rs if r.waypoints is not None and r.vehicles is not None]
        timed = [r for r in rs if r.status != "error" and math.isfinite(r.seconds)]
        good = [r for r in rs if r.valid and r.status == "complete"]
        t_mean, t_ci = mean_ci(r.seconds for r in timed)
        c_mean, c_ci = mean_ci(r.cost for r in good)
        o_mean, o_ci = mean_ci(r.objective for r in good)
        out.append(
            GroupSummary(
                group=group,
                surrogate=surrogate,
                n=len(rs),
                waypoints=mean_ci(r.waypoints for r in sized)[0],
                vehicles=mean_ci(r.vehicles for r in sized)[0],
                time_n=len(timed),
                time_mean=t_mean,
                time_ci=t_ci,
                cost_n=len(good),
                cost_mean=c_mean,
                cost_ci=c_ci,
                objective_mean=o_mean,
                objective_ci=o_ci,
                complete=len(good),
                not_valid=sum(not r.valid for r in rs),
                errors=sum(r.status == "error" for r in rs),
            )
        )
    out.sort(key=lambda s: (natural_key(family_of(s.group)), _size_key(s), order.index(s.surrogate)))
    return out


def bench_exit_code(rows: Sequence[BenchRow]) -> int:
    """0 only when there are rows and every one is a valid plan (no errors); else 1."""
    return 0 if rows and all(r.valid and r.status != "error" and not r.error for r in rows) else 1


# ----------------------------------------------------------------------------- tables


def _fmt(x: float | int | None, spec: str = ".4g") -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    return format(x, spec)


def _pm(mean: float, ci: float, spec: str = ".4g") -> str:
    if not math.isfinite(mean):
        return "-"
    return f"{mean:{spec}} ± {_fmt(ci, '.3g')}"


_STATUS_STYLE = {"complete": "green", "partial": "yellow", "infeasible": "red", "error": "bold red"}


def print_table(rows: Sequence[BenchRow], summaries: Sequence[GroupSummary], console: Console | None = None) -> None:
    """A table of every row, the problems (errors and first violations), then one of the groups."""
    # Not a terminal (a pipe, a CI log): rich would squeeze the tables into 80 columns.
    tty = sys.stdout is not None and sys.stdout.isatty()
    console = console or Console(width=None if tty else 200)
    several = len({r.surrogate for r in rows}) > 1
    t = Table(title="instances", title_justify="left")
    t.add_column("instance", overflow="fold")
    if several:
        t.add_column("surrogate")
    for name in ("waypoints", "vehicles"):
        t.add_column(name, justify="right")
    t.add_column("status")
    t.add_column("valid")
    for name in ("cost", "objective", "seconds", "precompute", "sequencer", "timetable", "router"):
        t.add_column(name, justify="right")
    for r in rows:
        cells: list[Any] = [Text(r.instance)]
        if several:
            cells.append(r.surrogate)
        cells += [_fmt(r.waypoints, "d"), _fmt(r.vehicles, "d")]
        cells.append(Text(r.status, style=_STATUS_STYLE.get(r.status, "")))
        cells.append(Text("yes", style="green") if r.valid else Text("no", style="bold red"))
        cells += [_fmt(r.cost, ".6g"), _fmt(r.objective, ".6g"), _fmt(r.seconds, ".3f")]
        cells += [_fmt(getattr(r, f"{s}_s"), ".3f") for s in STAGES]
        t.add_row(*cells)
    console.print(t)
    for r in rows:
        if r.error or r.violation:
            what = r.error or f"{r.violations} violation{'s' if r.violations != 1 else ''}, first: {r.violation}"
            console.print(Text(f"{r.instance} [{r.surrogate}]: {what}", style="red"))

    g = Table(title="groups (means ± 95% CI; cost over valid complete plans)", title_justify="left")
    g.add_column("group", overflow="fold")
    g.add_column("surrogate")
    for name in ("n", "waypoints", "vehicles", "seconds", "cost", "objective", "complete", "not valid", "errors"):
        g.add_column(name, justify="right")
    for s in summaries:
        g.add_row(
            Text(s.group),
            s.surrogate,
            str(s.n),
            _fmt(s.waypoints, ".3g"),
            _fmt(s.vehicles, ".3g"),
            _pm(s.time_mean, s.time_ci, ".3f"),
            _pm(s.cost_mean, s.cost_ci, ".6g"),
            _pm(s.objective_mean, s.objective_ci, ".6g"),
            f"{s.complete}/{s.n}",
            Text(str(s.not_valid), style="bold red" if s.not_valid else ""),
            Text(str(s.errors), style="bold red" if s.errors else ""),
        )
    console.print(g)
    valid = sum(r.valid for r in rows)
    console.print(f"{valid}/{len(rows)} plans valid, {sum(r.valid and r.status == 'complete' for r in rows)} complete")


# ----------------------------------------------------------------------------- results file


def _csv_cell(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ""
    return str(v)


def check_outputs(out: str | Path | None, plot: str | Path | None) -> None:
    """UsageError/OutputError for a results file or picture that `write_results` or
    `plot_results` would refuse; `wamp bench` asks before its solves, not after them."""
    from .files import check_output_path

    for path, formats, what in ((out, RESULT_FORMATS, "results"), (plot, PLOT_FORMATS, "picture")):
        if path is None:
            continue
        ext = Path(path).suffix.lower()
        if ext not in formats:
            shown = repr(ext) if ext else "none"
            raise UsageError(f"{Path(path)}: unsupported {what} extension {shown}; use one of {', '.join(formats)}")
        check_output_path(path)


def write_results(rows: Sequence[BenchRow], summaries: Sequence[GroupSummary], out: str | Path) -> None:
    """Rows as `.csv`, or rows and groups as `.json`; atomically. Other extensions: UsageError."""
    from .files import write_text_atomic

    check_outputs(out, None)
    path = Path(out)
    ext = path.suffix.lower()
    if ext == ".csv":
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        names = [f.name for f in fields(BenchRow)]
        w.writerow(names)
        for r in rows:
            w.writerow([_csv_cell(getattr(r, n)) for n in names])
        text = buf.getvalue()
    else:
        doc = {
            "format": RESULTS_FORMAT,
            "rows": [r.to_dict() for r in rows],
            "groups": [s.to_dict() for s in summaries],
        }
        text = json.dumps(doc, indent=1, allow_nan=False) + "\n"
    write_text_atomic(path, text)


# ----------------------------------------------------------------------------- plot

_GLYPHS = {"min": ("tab:blue", "o"), "greedy": ("tab:orange", "s"), "lp": ("tab:green", "^")}
_MORE = [("tab:red", "D"), ("tab:purple", "v"), ("tab:brown", "P"), ("tab:pink", "X")]


def _panels(summaries: Sequence[GroupSummary]) -> list[tuple[str, list[GroupSummary]]]:
    by_family: dict[str, list[GroupSummary]] = {}
    for s in summaries:
        by_family.setdefault(family_of(s.group), []).append(s)
    panels, others = [], []
    for fam in sorted(by_family, key=natural_key):
        items = by_family[fam]
        if len({s.group for s in items}) >= 2:
            panels.append((f"groups {fam}", items))
        else:
            others.extend(items)
    if others:
        panels.append(("other groups" if panels else "", others))
    return panels


def plot_results(summaries: Sequence[GroupSummary], out: str | Path) -> None:
    """Figure 3 of the paper: mean time vs mean cost per group, 95% error bars, size-ordered lines."""
    check_outputs(None, out)
    path = Path(out)
    ext = path.suffix.lower()
    import matplotlib
    from matplotlib.figure import Figure

    from .files import write_bytes_atomic

    panels = _panels(summaries) or [("", [])]
    cols = min(3, len(panels))
    nrows = math.ceil(len(panels) / cols)
    fig = Figure(figsize=(5.2 * cols, 4.2 * nrows), dpi=120, layout="constrained")
    surrogates: list[str] = []
    for s in summaries:
        if s.surrogate not in surrogates:
            surrogates.append(s.surrogate)
    spare = iter(_MORE * (1 + len(surrogates)))
    glyph = {s: _GLYPHS.get(s) or next(spare) for s in surrogates}
    for k, (title, items) in enumerate(panels):
        ax = fig.add_subplot(nrows, cols, k + 1)
        drawn = False
        labelled: set[str] = set()
        for sur in surrogates:
            pts = sorted(
                (s for s in items if s.surrogate == sur and math.isfinite(s.time_mean) and math.isfinite(s.cost_mean)),
                key=_size_key,
            )
            if not pts:
                continue
            colour, marker = glyph[sur]
            ax.errorbar(
                [s.time_mean for s in pts],
                [s.cost_mean for s in pts],
                xerr=[_bar(s.time_ci) for s in pts],
                yerr=[_bar(s.cost_ci) for s in pts],
                fmt="-" + marker,
                color=colour,
                markersize=6,
                capsize=3,
                linewidth=1.2,
                elinewidth=0.9,
                label=sur,
            )
            for s in pts:
                if s.group not in labelled:  # once per group: the glyphs of one group sit together
                    labelled.add(s.group)
                    ax.annotate(s.group, (s.time_mean, s.cost_mean), xytext=(5, 5), textcoords="offset points", fontsize=7, color="0.25")
            drawn = True
        if drawn:
            ax.legend(title="surrogate", fontsize=8, title_fontsize=8)
            ax.set_xlim(left=0)  # a time is never negative, whatever the interval says
        else:
            ax.text(0.5, 0.5, "no valid complete plans", ha="center", va="center", transform=ax.transAxes)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("mean solve time (s)")
        ax.set_ylabel("mean cost (valid complete plans)")
        ax.grid(True, alpha=0.3)
    fig.suptitle("wamp bench: mean time and cost per group, 95% confidence intervals", fontsize=11)
    fmt = PLOT_FORMATS[ext]
    buf = io.BytesIO()
    try:
        with matplotlib.rc_context({"svg.hashsalt": "wamp"}):
            fig.savefig(buf, format=fmt, metadata={"Date": None} if fmt == "svg" else None)
    finally:
        fig.clear()
    write_bytes_atomic(path, buf.getvalue())


def _bar(ci: float) -> float:
    return ci if math.isfinite(ci) else 0.0
