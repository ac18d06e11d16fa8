"""The bench's tables on the terminal (rich)."""

from __future__ import annotations

import math
import sys
from collections.abc import Sequence
from typing import Any

from rich.console import Console
from rich.table import Table
from rich.text import Text

from .rows import STAGES, BenchRow, GroupSummary


def format_number(x: float | int | None, spec: str = ".4g") -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    return format(x, spec)


def format_mean(mean: float, ci: float, spec: str = ".4g") -> str:
    if not math.isfinite(mean):
        return "-"
    return f"{mean:{spec}} ± {format_number(ci, '.3g')}"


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
        cells += [format_number(r.waypoints, "d"), format_number(r.vehicles, "d")]
        cells.append(Text(r.status, style=_STATUS_STYLE.get(r.status, "")))
        cells.append(Text("yes", style="green") if r.valid else Text("no", style="bold red"))
        cells += [format_number(r.cost, ".6g"), format_number(r.objective, ".6g"), format_number(r.seconds, ".3f")]
        cells += [format_number(getattr(r, f"{s}_s"), ".3f") for s in STAGES]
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
            format_number(s.waypoints, ".3g"),
            format_number(s.vehicles, ".3g"),
            format_mean(s.time_mean, s.time_ci, ".3f"),
            format_mean(s.cost_mean, s.cost_ci, ".6g"),
            format_mean(s.objective_mean, s.objective_ci, ".6g"),
            f"{s.complete}/{s.n}",
            Text(str(s.not_valid), style="bold red" if s.not_valid else ""),
            Text(str(s.errors), style="bold red" if s.errors else ""),
        )
    console.print(g)
    valid = sum(r.valid for r in rows)
    console.print(f"{valid}/{len(rows)} plans valid, {sum(r.valid and r.status == 'complete' for r in rows)} complete")
