"""The application-sized sets: mean, median and worst solve time (paper, "Application").

Two sets of the same size (200 x 200 mi, 3 vehicles, 41 waypoints): `instances/application/`,
the paper's industrial set as its generator makes it, and `instances/mission/`, planted missions
in which every waypoint has a window that closes, with relative constraints, heading ranges,
forbidden vehicles and tight or loose cost fields.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wamp_cli.bench import (
    collect_instances,
    mean_ci,
)

from .common import (
    ROOT,
    STAGES,
    Config,
    Section,
    Solved,
    bench,
    copy_instances,
    data_link,
    fig_link,
    fmt,
    md_table,
    median,
    new_figure,
    pm,
    save_figure,
    write_csv,
)


@dataclass(frozen=True)
class AppSet:
    """One application-sized set: its folder under instances/, how it was made, what it is."""

    key: str  # folder under instances/, and the name of its CSV and figure
    command: str  # the command that writes the folder
    what: str  # a sentence for the document
    count: int | None  # how many of its files to solve (None: all)


def app_sets(cfg: Config) -> tuple[AppSet, ...]:
    return (
        AppSet("application", "wamp generate application -o instances/application --count 10 --seed 0",
               "200 x 200 mi, 3 vehicles, 41 waypoints, as the paper's industrial set", cfg.app_count),
        AppSet("mission", "the commands in `instances/README.md` (`wamp generate planted ... --no-open-windows`)",
               "planted missions of the same size: every window closes (slack 10, 25 and 50 % of the "
               "planted makespan), relative constraints (some exact), heading ranges, forbidden vehicles, "
               "4 keep-outs and 10 Gaussians, narrow and high (tight field) or broad and low (loose)",
               cfg.mission_count),
    )


def sec_application(cfg: Config) -> Section:
    sec = Section("application", "The application-sized sets (paper, \"Application\")")
    bodies = []
    for s in app_sets(cfg):
        solved, headline, body = bench_set(cfg, s)
        sec.solved += [(s.key, x) for x in solved]
        sec.headline[s.key] = headline
        bodies.append(body)
    sec.body = "\n".join(bodies)
    return sec


def bench_set(cfg: Config, s: AppSet) -> tuple[list[Solved], dict, str]:
    """Solve one set once per planner seed; its rows, headline numbers and part of the document."""
    all_paths = collect_instances(ROOT / "instances" / s.key)
    paths = all_paths if s.count is None else all_paths[: s.count]
    folder = copy_instances(paths, cfg.work / s.key / "instances")
    plans = cfg.work / s.key / "plans"
    solved: list[Solved] = []
    for seed in cfg.app_seeds:
        solved += bench(cfg, folder, ("greedy",), seed, plans)
    rows = [x.row for x in solved]
    secs = [r.seconds for r in rows if math.isfinite(r.seconds)]
    valid = sum(r.valid for r in rows)
    complete = sum(r.valid and r.status == "complete" for r in rows)
    stage_med = {st: median([getattr(r, f"{st}_s") for r in rows]) for st in STAGES}
    per = []
    for p in paths:
        rs = [x for x in solved if x.path.name == p.name]
        per.append([p.stem, fmt(median([x.row.seconds for x in rs]), ".2f"), fmt(max(x.row.seconds for x in rs), ".2f"),
                    *[fmt(median([getattr(x.row, f"{st}_s") for x in rs]), ".2f") for st in STAGES],
                    fmt(median([x.row.cost for x in rs if x.row.valid and x.row.status == "complete"]), ".2f"),
                    f"{sum(x.row.valid and x.row.status == 'complete' for x in rs)}/{len(rs)}"])
    write_csv(cfg.fig_dir / f"{s.key}.csv",
              ["instance", "seed", "status", "valid", "cost", "objective", "seconds", *[f"{st}_s" for st in STAGES]],
              [[x.path.stem, x.seed, x.row.status, x.row.valid, x.row.cost, x.row.objective, x.row.seconds,
                *[getattr(x.row, f"{st}_s") for st in STAGES]] for x in solved])
    set_figure(cfg, s.key, solved, paths)
    mean, ci = mean_ci(secs)
    headline = {"median": median(secs), "mean": mean, "ci": ci, "worst": max(secs, default=math.nan),
                "valid": valid, "complete": complete, "n": len(rows), "stages": stage_med}
    seeds = ", ".join(map(str, cfg.app_seeds))
    full = len(paths) == len(all_paths)
    paper_note = (" The paper reports a mean of 2.5 s on a 3.16 GHz machine (C++), and the partner's "
                  "system about 7 s." if s.key == "application" else "")
    body = f"""
### `instances/{s.key}/`

Instances: `instances/{s.key}/` ({len(paths)} {"files, all of them" if full else "file(s): " + ", ".join(p.stem for p in paths)};
{s.command}): {s.what}. Each is solved with the defaults
(greedy surrogate, {cfg.time_limit:g} s limit) once per planner seed
{seeds}: `wamp bench instances/{s.key} --time-limit {cfg.time_limit:g} --seed SEED --jobs {cfg.jobs}`
for each seed. Rows: {data_link(cfg, f"{s.key}.csv")}.

Over the {len(rows)} solves: **median {fmt(median(secs), '.2f')} s, mean {pm(mean, ci, '.2f')} s (95%
interval), worst {fmt(max(secs, default=math.nan), '.2f')} s**; {valid}/{len(rows)} plans valid,
{complete}/{len(rows)} complete. Median seconds per stage: {", ".join(f"{k} {fmt(v, '.2f')}" for k, v in stage_med.items())}
(the rest is assembling and validating the plan).{paper_note}

{md_table(["instance", "median s", "worst s", *[f"{st} s" for st in STAGES], "median cost", "complete"], per)}

{fig_link(cfg, f"{s.key}.png", f"Solve time per instance of instances/{s.key}, by stage")}

*Figure: median seconds per stage (stacked) for each instance of `instances/{s.key}/`; dots are
the individual solves. Data: `{s.key}.csv`.*
"""
    return solved, headline, body


def set_figure(cfg: Config, key: str, solved: list[Solved], paths: list[Path]) -> None:
    fig = new_figure(max(7.5, 0.3 * len(paths) + 1.5), 3.6)
    ax = fig.add_subplot(1, 1, 1)
    x = np.arange(len(paths))
    bottom = np.zeros(len(paths))
    for st, colour in zip(STAGES, ("tab:gray", "tab:blue", "tab:green", "tab:orange"), strict=True):
        vals = np.array([median([getattr(s.row, f"{st}_s") for s in solved if s.path.name == p.name]) for p in paths])
        vals = np.nan_to_num(vals)
        ax.bar(x, vals, 0.6, bottom=bottom, label=st, color=colour)
        bottom += vals
    for k, p in enumerate(paths):
        ts = [s.row.seconds for s in solved if s.path.name == p.name]
        ax.plot([k] * len(ts), ts, "k.", ms=4)
    ax.axhline(cfg.time_limit, color="tab:red", lw=0.8, ls="--", label="time limit")
    ax.set_xticks(x, [p.stem.removeprefix(f"{key}-") for p in paths], rotation=90 if len(paths) > 12 else 0, fontsize=7)
    ax.set_ylabel("seconds")
    ax.legend(fontsize=7, ncols=5)
    ax.grid(True, axis="y", alpha=0.3)
    ax.set_title(f"instances/{key}: solve time by stage (bars: medians; dots: solves)", fontsize=10)
    save_figure(fig, cfg.fig_dir / f"{key}.png")
