"""The unified A* baseline's failure rate beside the planner (paper, "A Single Unified A* Search")."""

from __future__ import annotations

import math
import statistics
import time
from typing import Any

import numpy as np

from .common import (
    Config,
    Section,
    data_link,
    fig_link,
    md_table,
    median,
    new_figure,
    pmap,
    save_figure,
    write_csv,
)


def astar_task(args: tuple[int, int, int, float]) -> dict[str, Any]:
    """One Figure 1c instance: the unified A* and the planner, both validated."""
    from astar_failure_rate import instance

    from wamp_cli.astar_baseline import BaselineStatus, solve_astar
    from wamp_cli.planner import SolveParams, solve
    from wamp_cli.validate import validate_plan

    n, seed, node_limit, time_limit = args
    inst = instance(n, seed, 200.0)
    res = solve_astar(inst, node_limit=node_limit)
    bad = validate_plan(res.plan)
    a_ok = res.status is BaselineStatus.SOLVED and not bad and res.plan.status == "complete"
    t0 = time.perf_counter()
    plan = solve(inst, SolveParams(time_limit=time_limit, seed=0))
    p_secs = time.perf_counter() - t0
    p_ok = plan.status == "complete" and not validate_plan(plan)
    return {"n": n, "seed": seed, "astar_status": res.status.value, "astar_valid": not bad, "astar_ok": a_ok,
            "expanded": res.expanded, "astar_seconds": res.seconds, "astar_cost": res.plan.cost if a_ok else math.nan,
            "planner_ok": p_ok, "planner_status": plan.status, "planner_seconds": p_secs,
            "planner_cost": plan.cost if p_ok else math.nan}


def sec_astar(cfg: Config) -> Section:
    sec = Section("astar", "The unified A* baseline (paper, Figure 1c)")
    tasks = [(n, 1000 * n + i, cfg.astar_node_limit, cfg.time_limit) for n in range(1, cfg.astar_max_n + 1) for i in range(cfg.astar_k)]
    res = pmap(astar_task, tasks, cfg.jobs)
    write_csv(cfg.fig_dir / "astar.csv", list(res[0].keys()), [list(r.values()) for r in res])
    table, fail = [], {}
    for n in range(1, cfg.astar_max_n + 1):
        rs = [r for r in res if r["n"] == n]
        a_fail = 100.0 * sum(not r["astar_ok"] for r in rs) / len(rs)
        p_fail = 100.0 * sum(not r["planner_ok"] for r in rs) / len(rs)
        fail[n] = (a_fail, p_fail)
        ratio = [r["astar_cost"] / r["planner_cost"] for r in rs if r["astar_ok"] and r["planner_ok"] and r["planner_cost"] > 0]
        statuses = {}
        for r in rs:
            statuses[r["astar_status"]] = statuses.get(r["astar_status"], 0) + 1
        table.append([n, len(rs), f"{a_fail:.0f}", ", ".join(f"{k} {v}" for k, v in sorted(statuses.items())),
                      f"{statistics.fmean(r['expanded'] for r in rs):.0f}", f"{statistics.fmean(r['astar_seconds'] for r in rs):.1f}",
                      f"{p_fail:.0f}", f"{statistics.fmean(r['planner_seconds'] for r in rs):.2f}",
                      f"{median(ratio):.3f} (n={len(ratio)})" if ratio else "-"])
    astar_figure(cfg, fail)
    sec.headline = {"fail": fail, "k": cfg.astar_k}
    sec.body = f"""
Instances: for N = 1..{cfg.astar_max_n} waypoints, {cfg.astar_k} single-vehicle planted instances
each on the paper's 200 x 200 map, without temporal constraints (windows opened to [0, inf), no
heading ranges, no forbidden vehicles, no relative constraints): `instance(N, seed)` of
`scripts/astar_failure_rate.py`, seeds 1000 N + i, i = 0..{cfg.astar_k - 1}. The A* is
`wamp_cli/astar_baseline/` (state: pose, heading in 45° steps, time, waypoints achieved;
moves: left 45°, right 45°, straight; heuristic: MST of grid path costs plus the distance to the
nearest waypoint) with a limit of {cfg.astar_node_limit:,} expansions (the paper's limit was a
7 GB Java heap). Failure = no valid complete plan (node limit, or no solution). The planner runs
on the same instances with the defaults ({cfg.time_limit:g} s, seed 0). Equivalent command:
`.venv/bin/python scripts/astar_failure_rate.py --k {cfg.astar_k} --max-n {cfg.astar_max_n} --node-limit {cfg.astar_node_limit}
--planner-time-limit {cfg.time_limit:g}` (the same search as `wamp solve FILE --method astar --node-limit {cfg.astar_node_limit}`).
Rows: {data_link(cfg, "astar.csv")}.

{md_table(["waypoints", "instances", "A* failure %", "A* outcomes", "A* mean expansions", "A* mean s",
           "planner failure %", "planner mean s", "A* cost / planner cost (median, both solved)"], table)}

The paper's A* failed on part of the instances already at one waypoint and did worse with more.

{fig_link(cfg, "astar.png", "Failure rate of the unified A* and of the planner")}

*Figure: failure percentage by number of waypoints. Data: `astar.csv`.*
"""
    return sec


def astar_figure(cfg: Config, fail: dict[int, tuple[float, float]]) -> None:
    fig = new_figure(6.0, 3.4)
    ax = fig.add_subplot(1, 1, 1)
    ns = sorted(fail)
    x = np.arange(len(ns))
    ax.bar(x - 0.2, [fail[n][0] for n in ns], 0.4, label="unified A*", color="tab:red")
    ax.bar(x + 0.2, [fail[n][1] for n in ns], 0.4, label="wamp planner", color="tab:blue")
    ax.set_xticks(x, [str(n) for n in ns])
    ax.set_xlabel("waypoints (1 vehicle, no temporal constraints)")
    ax.set_ylabel("failure %")
    ax.set_ylim(0, 105)
    ax.legend(fontsize=8)
    ax.grid(True, axis="y", alpha=0.3)
    save_figure(fig, cfg.fig_dir / "astar.png")
