"""How often routing failed and fed back; the final objective against the surrogate (paper, "When Routing Fails")."""

from __future__ import annotations

import math
import statistics

import numpy as np

from .common import (
    Config,
    Section,
    Solved,
    data_link,
    fig_link,
    fmt,
    md_table,
    median,
    new_figure,
    quantiles,
    rel,
    save_figure,
    stage,
    write_csv,
)


def sec_feedback(cfg: Config, done: list[Section]) -> Section:
    sec = Section("feedback", "Routing failures, feedback, and the surrogate's accuracy")
    solved = [(name, s) for d in done for name, s in d.solved]
    if not solved:
        sec.body = "\nNo planner runs in this invocation (run it with the other sections).\n"
        return sec
    groups: dict[tuple[str, str], list[Solved]] = {}
    for name, s in solved:
        groups.setdefault((name, s.label), []).append(s)
    table, records, pts = [], [], []
    all_fail = []
    for (name, label), ss in groups.items():
        plans = [s.plan for s in ss if s.plan is not None]
        fails = [stage(p, "router", "failures") or 0 for p in plans]
        replans = [stage(p, "feedback", "replans") or 0 for p in plans]
        restarts = [stage(p, "feedback", "restarts") or 0 for p in plans]
        dropped = [stage(p, "feedback", "dropped") or 0 for p in plans]
        acc, acc_tt, acc_turns = [], [], []
        for s in ss:
            p = s.plan
            if p is None or not (s.row.valid and p.status == "complete"):
                continue
            est = stage(p, "sequencer", "surrogate_objective")
            tt = stage(p, "timetable", "objective")
            turns = stage(p, "sequencer", "turn_cost")
            if est and est > 0:
                acc.append(p.objective / est)
                pts.append((name, label, est, p.objective))
                if turns is not None:
                    acc_turns.append(p.objective / (est + turns))
            if tt and tt > 0:
                acc_tt.append(p.objective / tt)
            records.append([name, label, s.path.stem, s.seed, stage(p, "router", "failures"), stage(p, "feedback", "replans"),
                            stage(p, "feedback", "restarts"), stage(p, "feedback", "dropped"), est, turns, tt, p.objective])
        all_fail += fails
        q1, q3 = quantiles(acc)
        table.append([name, label, len(ss), f"{sum(f > 0 for f in fails)}/{len(plans)}", fmt(statistics.fmean(fails) if fails else math.nan, ".2f"),
                      sum(replans), sum(restarts), sum(dropped),
                      f"{fmt(median(acc), '.3f')} ({fmt(q1, '.3f')}-{fmt(q3, '.3f')})", fmt(median(acc_turns), ".3f"),
                      fmt(median(acc_tt), ".3f")])
    write_csv(cfg.fig_dir / "feedback.csv", ["set", "method", "instance", "seed", "router_failures", "replans", "restarts",
                                             "dropped", "surrogate_estimate", "turn_cost", "timetable_estimate",
                                             "final_objective"], records)
    feedback_figure(cfg, pts)
    all_acc = [o / e for _, _, e, o in pts]
    sec.headline = {"with_failure": sum(f > 0 for f in all_fail), "plans": len(all_fail), "acc_median": median(all_acc),
                    "acc_q": quantiles(all_acc)}
    sec.body = f"""
From the plans of the sections above (same runs, nothing solved again; made by
`{cfg.command}`, which reads every plan it wrote in `{rel(cfg.work)}/`): the planner records,
per solve, the router's failed legs (`stats.stages.router.failures`), the replans that fed the
router's true minimum durations back into the timetable (`feedback.replans`), the sequencer
restarts when that timetable became infeasible (`feedback.restarts`), the waypoints given up
(`feedback.dropped`), the sequencer's surrogate estimate of the objective of its final
assignment (`sequencer.surrogate_objective`, from its last run), what the final routes'
turns add to it as the timetable chains them (`sequencer.turn_cost`) and the LP timetable's
estimate (`timetable.objective`). Accuracy is the final plan's objective (flown, validated)
over those estimates, on valid complete plans. Rows: {data_link(cfg, "feedback.csv")}.

{md_table(["set", "method", "solves", "with a router failure", "mean failures", "replans", "restarts", "dropped",
           "final / surrogate: median (IQR)", "final / (surrogate + turns): median", "final / LP timetable: median"],
          table)}

Overall: {sec.headline['with_failure']}/{sec.headline['plans']} solves had at least one router
failure; final objective / surrogate estimate: median {fmt(median(all_acc), '.3f')} (IQR
{fmt(sec.headline['acc_q'][0], '.3f')}-{fmt(sec.headline['acc_q'][1], '.3f')}).

{fig_link(cfg, "feedback.png", "Final objective against the surrogate estimate")}

*Figure: final flown objective over the sequencer's surrogate estimate, per set and method
(boxes: quartiles and median, whiskers: min and max, dots: plans; log scale). Data:
`feedback.csv`.*
"""
    return sec


def feedback_figure(cfg: Config, pts: list[tuple[str, str, float, float]]) -> None:
    fig = new_figure(7.5, 4.0)
    ax = fig.add_subplot(1, 1, 1)
    keys: list[tuple[str, str]] = []
    for name, label, _, _ in pts:
        if (name, label) not in keys:
            keys.append((name, label))
    data = [[o / e for n, m, e, o in pts if (n, m) == key] for key in keys]
    if keys:
        ax.boxplot(data, whis=(0, 100), showfliers=False)
        rng = np.random.default_rng(0)
        for k, vals in enumerate(data):
            ax.plot(k + 1 + rng.uniform(-0.15, 0.15, len(vals)), vals, ".", color="tab:blue", ms=4, alpha=0.6)
        ax.set_xticks(range(1, len(keys) + 1), [f"{n}\n{m}" for n, m in keys], fontsize=8)
        ax.set_yscale("log")
    else:
        ax.text(0.5, 0.5, "no valid complete plans", ha="center", va="center", transform=ax.transAxes)
    ax.axhline(1.0, color="0.4", lw=0.8)
    ax.set_ylabel("final objective / surrogate estimate")
    ax.grid(True, axis="y", alpha=0.3, which="both")
    ax.set_title("Surrogate accuracy (1 = the sequencer's estimate was exact)", fontsize=10)
    save_figure(fig, cfg.fig_dir / "feedback.png")
