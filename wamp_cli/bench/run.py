"""`run_bench`: every instance of a folder with every surrogate, each plan validated."""

from __future__ import annotations

import math
from contextlib import nullcontext
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.text import Text

from ..errors import InputError, ParamError
from ..options import Surrogate, one_of
from .discover import INSTANCE_SUFFIXES, collect_instances, group_of, relative
from .pool import run_pool
from .rows import BenchRow
from .task import SolveFn, Task, run_task


@dataclass(frozen=True)
class BenchParams:
    """Options of `wamp bench`; each checks itself (a bad value is a `ParamError`)."""

    jobs: int = 1
    time_limit: float = 10.0
    surrogates: tuple[Surrogate | str, ...] = (Surrogate.GREEDY,)
    seed: int = 0
    max_iterations: int | None = None

    def __post_init__(self) -> None:
        given = self.surrogates
        object.__setattr__(self, "surrogates", (given,) if isinstance(given, str) else tuple(given))
        if not _is_int(self.jobs) or self.jobs < 1:
            raise ParamError("jobs", self.jobs, "must be a whole number >= 1")
        if (
            isinstance(self.time_limit, bool)
            or not isinstance(self.time_limit, int | float)
            or not (self.time_limit > 0 and math.isfinite(self.time_limit))
        ):
            raise ParamError("time_limit", self.time_limit, "must be a positive, finite number of seconds")
        if not self.surrogates:
            raise ParamError("surrogate", self.surrogates, "must name at least one surrogate")
        for s in self.surrogates:
            if s not in tuple(Surrogate):
                raise ParamError("surrogate", s, f"is not one of {one_of(Surrogate)}")
        dup = sorted({s for s in self.surrogates if self.surrogates.count(s) > 1})
        if dup:
            raise ParamError("surrogate", dup[0], "is given more than once")
        object.__setattr__(self, "surrogates", tuple(Surrogate(s) for s in self.surrogates))
        if not _is_int(self.seed) or self.seed < 0:
            raise ParamError("seed", self.seed, "must be a whole number >= 0")
        if self.max_iterations is not None and (not _is_int(self.max_iterations) or self.max_iterations < 1):
            raise ParamError("max_iterations", self.max_iterations, "must be a whole number >= 1")


def _is_int(x: Any) -> bool:
    return isinstance(x, int) and not isinstance(x, bool)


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
        from ..planner import solve as solve_fn  # fails fast if the planner cannot be imported
    tasks = [
        Task(
            path=str(p),
            instance=relative(p, root),
            group=group_of(p, root),
            surrogate=s.value,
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
    bar = progress_bar(console) if progress else nullcontext(None)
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
                done(i, run_task(task))
        else:
            run_pool(tasks, min(params.jobs, len(tasks)), done)
    return [r for r in results if r is not None]


def progress_bar(console: Console):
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
