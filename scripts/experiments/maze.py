"""The router on mazes: pictures, and each leg against the cheapest grid path (paper, "Evaluating the Router")."""

from __future__ import annotations

import math
from typing import Any

from wamp_cli.bench import collect_instances
from wamp_cli.files import plan_to_json, write_text_atomic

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
    write_csv,
)


def leg_costs(plan: Any, time_limit: float) -> list[dict[str, Any]]:
    """Each flown leg's cost against the cheapest and the shortest grid path of the planner's grid."""
    from wamp_cli.geometry import Field, path_cost
    from wamp_cli.geometry.segments import from_model
    from wamp_cli.planner import SolveParams, estimates_for

    inst = plan.instance
    est = estimates_for(inst, SolveParams(time_limit=time_limit))  # the same grid as the solve
    fld = Field(inst.cost)
    idx = {w.id: k for k, w in enumerate(inst.waypoints)}
    V = len(inst.vehicles)
    out = []
    for v, (vp, veh) in enumerate(zip(plan.vehicles, inst.vehicles, strict=True)):
        segs = [from_model(s) for s in vp.path]
        prev_cost, prev_t, node = 0.0, 0.0, v
        for k, visit in enumerate(vp.visits):
            j = idx[visit.waypoint]
            c = path_cost(fld, segs, veh.speed, veh.speed * visit.time)
            le = est.leg(v, node, j)
            out.append({"vehicle": veh.id, "leg": k + 1, "to": visit.waypoint, "flown_cost": c - prev_cost,
                        "flown_time": visit.time - prev_t, "cheap_cost": le.c_cheap, "cheap_time": le.t_cheap,
                        "fast_cost": le.c_fast, "fast_time": le.t_min})
            prev_cost, prev_t, node = c, visit.time, V + j
    return out


def maze_note(ratios: list[float]) -> str:
    bad = [r for r in ratios if r > 1.5]
    if not bad:
        return ""
    return f"""
**{len(bad)} of {len(ratios)} legs cost more than 1.5 x the cheapest grid path**: look at the
pictures for those legs; a path straight through a wall followed by a loiter loop means the
router preferred a direct curve to the grid path. (Before commit 5d38d58 every maze leg did
that: the router scored direct candidates from the cost rate at three points of the chord.)
"""


def sec_maze(cfg: Config) -> Section:
    from wamp_cli.render import render

    sec = Section("maze", "The router on mazes (paper, Figure 1d)")
    all_paths = collect_instances(ROOT / "instances" / "maze")
    paths = all_paths[: cfg.maze_count]
    folder = copy_instances(paths, cfg.work / "maze" / "instances")
    solved = bench(cfg, folder, ("greedy",), 0, cfg.work / "maze" / "plans")
    sec.solved = [("maze", s) for s in solved]
    table, records, pics = [], [], []
    for s in solved:
        stem = s.path.stem
        if s.plan is None:
            table.append([stem, "-", "no plan: " + s.row.error, "", "", "", ""])
            continue
        plan_out = cfg.work / "maze" / f"{stem}.plan.json"
        write_text_atomic(plan_out, plan_to_json(s.plan))
        pic = f"maze-{stem}.png"
        render(s.plan, cfg.fig_dir / pic)
        pics.append((stem, pic, s))
        for leg in leg_costs(s.plan, cfg.time_limit):
            ratio = leg["flown_cost"] / leg["cheap_cost"] if leg["cheap_cost"] > 0 else math.nan
            table.append([stem, f"{leg['vehicle']} #{leg['leg']} -> {leg['to']}", f"{leg['flown_cost']:.1f}",
                          f"{leg['cheap_cost']:.1f}", fmt(ratio, ".3f"), f"{leg['fast_cost']:.1f}",
                          f"{leg['flown_time']:.1f} / {leg['cheap_time']:.1f} / {leg['fast_time']:.1f}"])
            records.append([stem, leg["vehicle"], leg["leg"], leg["to"], leg["flown_cost"], leg["cheap_cost"],
                            leg["fast_cost"], leg["flown_time"], leg["cheap_time"], leg["fast_time"]])
    write_csv(cfg.fig_dir / "maze.csv", ["instance", "vehicle", "leg", "to", "flown_cost", "cheapest_grid_cost",
                                         "shortest_path_cost", "flown_time", "cheapest_grid_time", "shortest_time"], records)
    ratios = [r[4] / r[5] for r in records if r[5] > 0]
    sec.headline = {"ratios": ratios, "valid": sum(s.row.valid for s in solved), "n": len(solved)}
    pictures = "\n\n".join(
        f"{fig_link(cfg, pic, stem)}\n\n*{stem}: `wamp solve instances/maze/{stem}.yaml --seed 0 --time-limit {cfg.time_limit:g} -o P` "
        f"then `wamp render P -o {pic}`; {s.row.status}, {'valid' if s.row.valid else 'NOT valid'}, cost {s.row.cost:.1f}.*"
        for stem, pic, s in pics)
    sec.body = f"""
Instances: `instances/maze/` ({", ".join(p.stem for p in paths)}; `wamp generate maze -o instances/maze --count 3 --seed 0`):
four walls of Gaussians 50 x the base rate, each with one cheap gap, the gaps alternating up
and down; one vehicle, one or two waypoints with wide windows. Solved with the defaults and seed 0
(`wamp bench instances/maze --time-limit {cfg.time_limit:g} --seed 0`); {sec.headline['valid']}/{len(solved)} plans valid.

Each leg's flown cost (the plan's path integral between the two visits) beside the cheapest
8-connected grid path between the same places on the planner's own grid (the pre-computation's
`cheap_int`: a curvature-free reference from cell-mean costs, so an estimate rather than a strict
lower bound), and the shortest path's cost (the straight line, through the walls). Times:
flown / cheapest grid path / shortest. Rows: {data_link(cfg, "maze.csv")}.

{md_table(["maze", "leg", "flown cost", "cheapest grid path", "flown / cheapest", "straight line", "time flown / cheapest / straight"], table)}

Flown over cheapest grid path, all legs: {", ".join(f"{r:.3f}" for r in ratios) or "-"}.
{maze_note(ratios)}

{pictures}
"""
    return sec
