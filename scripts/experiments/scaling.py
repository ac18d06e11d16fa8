"""Waypoint and vehicle scaling for the three surrogates (paper, "Scaling Behavior", Figure 3 left and centre)."""

from __future__ import annotations

import math
from pathlib import Path

from wamp_cli.bench import (
    collect_instances,
    plot_results,
    summarize,
    write_results,
)

from .common import (
    ROOT,
    Config,
    Section,
    bench,
    copy_instances,
    data_link,
    fig_link,
    fmt,
    md_table,
    pm,
)


def scaling_paths(cfg: Config) -> list[Path]:
    folder = ROOT / "instances" / "scaling"
    paths = collect_instances(folder)
    if cfg.scaling_names is not None:
        return [p for p in paths if p.stem in cfg.scaling_names]
    keep = []
    for p in paths:
        seed = int(p.stem.rsplit("-s", 1)[1])
        if seed < cfg.scaling_per_point:
            keep.append(p)
    return keep


def sec_scaling(cfg: Config) -> Section:
    sec = Section("scaling", "Scaling: waypoints and vehicles (paper, Figure 3 left and centre)")
    paths = scaling_paths(cfg)
    folder = copy_instances(paths, cfg.work / "scaling" / "instances")
    solved = bench(cfg, folder, cfg.scaling_surrogates, 0, cfg.work / "scaling" / "plans")
    rows = [s.row for s in solved]
    summ = summarize(rows)
    write_results(rows, summ, cfg.fig_dir / "scaling.csv")
    plot_results(summ, cfg.fig_dir / "scaling.png")
    sec.solved = [("scaling", s) for s in solved]

    full = len(paths) == len(collect_instances(ROOT / "instances" / "scaling"))
    surr = " ".join(f"--surrogate {s}" for s in cfg.scaling_surrogates)
    cmd = f"wamp bench instances/scaling {surr} --time-limit {cfg.time_limit:g} --seed 0 --jobs {cfg.jobs}"
    table = []
    for s in summ:
        table.append([s.group, s.surrogate, s.n, pm(s.time_mean, s.time_ci, ".2f"), pm(s.cost_mean, s.cost_ci, ".4g"),
                      f"{s.complete}/{s.n}", s.not_valid])
    times = {}
    for sur in cfg.scaling_surrogates:
        ts = [r.seconds for r in rows if r.surrogate == sur and math.isfinite(r.seconds)]
        times[sur] = (max(ts) if ts else math.nan, sum(t > cfg.time_limit for t in ts))
    complete = sum(r.valid and r.status == "complete" for r in rows)
    sec.headline = {"complete": complete, "rows": len(rows), "worst": times}
    worst = "; ".join(f"{k}: slowest {fmt(v[0], '.2f')} s, {v[1]} over the limit" for k, v in times.items())
    sec.body = f"""
Instances: `instances/scaling/` ({len(paths)} files: {"all of them" if full else ", ".join(p.stem for p in paths)}),
written by `wamp generate scaling -o instances/scaling --count 5 --seed 0` (seeds in
`instances/README.md`): `wpN-v4-sI` has N = 10/20/30/40 waypoints and 4 vehicles, `vN-wp20-sI`
N = 1/2/4/8/16 vehicles and 20 waypoints, {cfg.scaling_per_point if cfg.scaling_names is None else 1} instance(s) per point.
Each instance is solved once per surrogate with planner seed 0 and a {cfg.time_limit:g} s time limit;
every plan is checked by the validator.

Command (the same rows as this section{"" if full else ", on the subset above"}): `{cmd}`.
Rows: {data_link(cfg, "scaling.csv")}.

Means with 95% confidence half-widths (Student's t over the instances of a point; cost over
valid complete plans only). {complete}/{len(rows)} plans are valid and complete. {worst}.

{md_table(["group", "surrogate", "n", "mean time (s)", "mean cost", "complete", "not valid"], table)}

{fig_link(cfg, "scaling.png", "Mean time against mean cost per group, 95% intervals")}

*Figure: mean solve time against mean cost, one glyph per point and surrogate, 95% intervals
both ways, lines through the points in size order (the paper's Figure 3, left and centre).
Made by `plot_results` from the rows above.*
"""
    return sec
