"""Summaries per (group, surrogate): counts, and means with 95% confidence half-widths."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

from .discover import family_of, natural_key
from .rows import BenchRow, GroupSummary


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


def size_key(s: GroupSummary) -> tuple:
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
    out.sort(key=lambda s: (natural_key(family_of(s.group)), size_key(s), order.index(s.surrogate)))
    return out


def bench_exit_code(rows: Sequence[BenchRow]) -> int:
    """0 only when there are rows and every one is a valid plan (no errors); else 1."""
    return 0 if rows and all(r.valid and r.status != "error" and not r.error for r in rows) else 1
