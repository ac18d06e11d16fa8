"""The application set: mean, median and worst solve time (paper, "Application")."""

from __future__ import annotations

import math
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


def sec_application(cfg: Config) -> Section:
    sec = Section("application", "The application set (paper, \"Application\")")
    all_paths = collect_instances(ROOT / "instances" / "application")
    paths = all_paths[: cfg.app_count]
    folder = copy_instances(paths, cfg.work / "application" / "instances")
    plans = cfg.work / "application" / "plans"
    solved: list[Solved] = []
    for seed in cfg.app_seeds:
        solved += bench(cfg, folder, ("greedy",), seed, plans)
    sec.solved = [("application", s) for s in solved]
    rows = [s.row for s in solved]
    secs = [r.seconds for r in rows if math.isfinite(r.seconds)]
    valid = sum(r.valid for r in rows)
    complete = sum(r.valid and r.status == "complete" for r in rows)
    stage_med = {st: median([getattr(r, f"{st}_s") for r in rows]) for st in STAGES}
    per = []
    for p in paths:
        rs = [s for s in solved if s.path.name == p.name]
        per.append([p.stem, fmt(median([s.row.seconds for s in rs]), ".2f"), fmt(max(s.row.seconds for s in rs), ".2f"),
                    *[fmt(median([getattr(s.row, f"{st}_s") for s in rs]), ".2f") for st in STAGES],
                    fmt(median([s.row.cost for s in rs if s.row.valid and s.row.status == "complete"]), ".2f"),
                    f"{sum(s.row.valid and s.row.status == 'complete' for s in rs)}/{len(rs)}"])
    write_csv(cfg.fig_dir / "application.csv",
              ["instance", "seed", "status", "valid", "cost", "objective", "seconds", *[f"{s}_s" for s in STAGES]],
              [[s.path.stem, s.seed, s.row.status, s.row.valid, s.row.cost, s.row.objective, s.row.seconds,
                *[getattr(s.row, f"{st}_s") for st in STAGES]] for s in solved])
    application_figure(cfg, solved, paths)
    mean, ci = mean_ci(secs)
    sec.headline = {"median": median(secs), "mean": mean, "ci": ci, "worst": max(secs, default=math.nan),
                    "valid": valid, "complete": complete, "n": len(rows), "stages": stage_med}
    seeds = ", ".join(map(str, cfg.app_seeds))
    full = len(paths) == len(all_paths)
    sec.body = f"""
Instances: `instances/application/` ({len(paths)} {"files, all of them" if full else "file(s): " + ", ".join(p.stem for p in paths)};
`wamp generate application -o instances/application --count 10 --seed 0`): 200 x 200 mi,
3 vehicles, 41 waypoints, as the paper's industrial set. Each is solved with the defaults
(greedy surrogate, tabu sequencer, LP timetable, {cfg.time_limit:g} s limit) once per planner seed
{seeds}: `wamp bench instances/application --time-limit {cfg.time_limit:g} --seed SEED --jobs {cfg.jobs}`
for each seed. Rows: {data_link(cfg, "application.csv")}.

Over the {len(rows)} solves: **median {fmt(median(secs), '.2f')} s, mean {pm(mean, ci, '.2f')} s (95%
interval), worst {fmt(max(secs, default=math.nan), '.2f')} s**; {valid}/{len(rows)} plans valid,
{complete}/{len(rows)} complete. Median seconds per stage: {", ".join(f"{k} {fmt(v, '.2f')}" for k, v in stage_med.items())}
(the rest is assembling and validating the plan). The paper reports a mean of 2.5 s on a
3.16 GHz machine (C++), and the partner's system about 7 s.

{md_table(["instance", "median s", "worst s", *[f"{s} s" for s in STAGES], "median cost", "complete"], per)}

{fig_link(cfg, "application.png", "Solve time per application instance, by stage")}

*Figure: median seconds per stage (stacked) for each instance; dots are the individual solves.
Data: `application.csv`.*
"""
    return sec


def application_figure(cfg: Config, solved: list[Solved], paths: list[Path]) -> None:
    fig = new_figure(7.5, 3.6)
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
    ax.set_xticks(x, [p.stem.replace("application-", "") for p in paths])
    ax.set_ylabel("seconds")
    ax.legend(fontsize=7, ncols=5)
    ax.grid(True, axis="y", alpha=0.3)
    ax.set_title("Application set: solve time by stage (bars: medians; dots: solves)", fontsize=10)
    save_figure(fig, cfg.fig_dir / "application.png")
