"""The m-VRPTW reduction of Solomon instances beside OR-Tools and PyVRP (paper, "Relations to Other Problems")."""

from __future__ import annotations

import math
import shutil
import time
from pathlib import Path
from typing import Any

import numpy as np

from .common import (
    SOLOMON,
    Config,
    Section,
    bench,
    data_link,
    fig_link,
    fmt,
    fresh_dir,
    md_table,
    median,
    new_figure,
    pmap,
    run_wamp,
    save_figure,
    write_csv,
)


def shifted_vrptw(inst: Any) -> Any:
    """The instance moved by the generator's margin (5% of the larger extent) in x and y, the map
    grown by it on each side: no customer on the map's edge (see docs/results.md, the m-VRPTW
    section). Distances, windows and the objective are unchanged."""
    from wamp_cli.model import Instance

    xs = [w.center[0] for w in inst.waypoints] + [inst.vehicles[0].start[0]]
    ys = [w.center[1] for w in inst.waypoints] + [inst.vehicles[0].start[1]]
    m = float(math.ceil(0.05 * max(max(xs) - min(xs), max(ys) - min(ys), 1.0)))
    vs = tuple(v.model_copy(update={"start": (v.start[0] + m, v.start[1] + m)}) for v in inst.vehicles)
    ws = tuple(w.model_copy(update={"center": (w.center[0] + m, w.center[1] + m)}) for w in inst.waypoints)
    name = (inst.name or "").rstrip(")") + f"; shifted by [{m:g}, {m:g}] so that no customer is on the map's edge)"
    data = inst.model_copy(update={"vehicles": vs, "waypoints": ws, "size": (inst.size[0] + 2 * m, inst.size[1] + 2 * m),
                                   "name": name}).model_dump(mode="json", by_alias=True)
    return Instance.model_validate(data)


def peer_task(args: tuple[str, str, float, int, str]) -> dict[str, Any]:
    """Run one peer on one instance, score its routes (point to point) and fly them with WAMP."""
    import peers

    from wamp_cli.files import load_instance, plan_to_json, write_text_atomic

    path, solver, time_limit, seed, plans = args
    inst = load_instance(path)
    prob = peers.from_instance(inst)
    fn = peers.solve_ortools if solver == "ortools" else peers.solve_pyvrp
    try:
        res = fn(prob, time_limit, seed)
    except Exception as exc:  # report, never fake
        return {"solver": solver, "version": "-", "status": "error", "message": f"{type(exc).__name__}: {exc}"}
    out: dict[str, Any] = {"solver": res.solver, "version": res.version, "status": res.status, "message": res.message,
                           "seconds": res.seconds}
    if res.status != "solved":
        return out
    ev = peers.evaluate(prob, res.routes)
    out.update(point=ev.objective if ev.feasible else math.nan, distance=ev.distance, used=ev.used_vehicles,
               feasible=ev.feasible, late=len(ev.late), missing=len(ev.missing))
    t0 = time.perf_counter()
    plan, why = peers.fly(inst, res.routes, time_limit)
    out["fly_seconds"] = time.perf_counter() - t0
    out["flown"] = plan.objective if plan is not None else math.nan
    out["fly_note"] = why
    if plan is not None:
        write_text_atomic(Path(plans) / f"{Path(path).stem}-{solver}-flown.plan.json", plan_to_json(plan))
    return out


def sec_vrptw(cfg: Config) -> Section:
    import peers

    from wamp_cli.files import load_instance
    from wamp_cli.generate import read_best_known
    from wamp_cli.generate.common import instance_yaml

    sec = Section("vrptw", "m-VRPTW: Solomon instances beside OR-Tools and PyVRP")
    best = read_best_known(SOLOMON / "best_known.csv")
    raw = fresh_dir(cfg.work / "vrptw" / "generated")
    folder = fresh_dir(cfg.work / "vrptw" / "instances")
    plans = cfg.work / "vrptw" / "plans"
    fresh_dir(plans)
    gen_cmds, files = [], []
    edge: dict[str, list[str]] = {}
    for name in cfg.vrptw_names:
        m = best[name][0]
        run_wamp(["generate", "vrptw", f"instances/solomon/{name}.txt", "-o", str(raw), "--vehicles", str(m)])
        gen_cmds.append(f"wamp generate vrptw instances/solomon/{name}.txt -o DIR --vehicles {m}")
        inst = load_instance(raw / f"{name}-m{m}.yaml")
        edge[name] = [w.id for w in inst.waypoints
                      if min(w.center[0], w.center[1]) <= 0.0 or w.center[0] >= inst.size[0] or w.center[1] >= inst.size[1]]
        if edge[name]:  # a generator that leaves customers on the map's edge: move them inside
            (folder / f"{name}-m{m}.yaml").write_text(instance_yaml(shifted_vrptw(inst)), encoding="utf-8")
        else:  # as written by `wamp generate vrptw`
            shutil.copyfile(raw / f"{name}-m{m}.yaml", folder / f"{name}-m{m}.yaml")
        files.append(folder / f"{name}-m{m}.yaml")
    solved = bench(cfg, folder, ("greedy",), 0, plans)
    sec.solved = [("vrptw", s) for s in solved]
    by_name = {s.path.stem: s for s in solved}

    peer_rows: dict[tuple[str, str], dict[str, Any]] = {}
    have = {"ortools": peers.ortools_version(), "pyvrp": peers.pyvrp_version()}
    if cfg.peers:
        tasks = [(str(f), s, cfg.time_limit, 0, str(plans)) for f in files for s in ("ortools", "pyvrp") if have[s]]
        for t, r in zip(tasks, pmap(peer_task, tasks, cfg.jobs), strict=True):
            peer_rows[(Path(t[0]).stem, t[1])] = r

    records, table = [], []
    ratios: dict[str, list[float]] = {"ortools": [], "pyvrp": []}  # WAMP / peer, both flown
    point_ratios: dict[str, list[float]] = {"ortools": [], "pyvrp": []}  # WAMP flown / peer point
    for f in files:
        stem = f.stem
        name = stem.split("-m")[0]
        s = by_name[stem]
        inst = load_instance(f)
        prob = peers.from_instance(inst)
        wamp_point = math.nan
        if s.plan is not None:
            idx = {w.id: k for k, w in enumerate(inst.waypoints)}
            routes = [[idx[v.waypoint] for v in vp.visits] for vp in s.plan.vehicles]
            ev = peers.evaluate(prob, routes)
            wamp_point = ev.objective if not ev.late and not ev.repeated else math.nan
        ok = s.row.valid and s.row.status == "complete"
        wamp_cell = f"{s.row.objective:.1f}" if ok else f"{s.row.status}, {s.row.unassigned} unassigned ({fmt(s.row.objective, '.1f')})"
        used = sum(1 for vp in s.plan.vehicles if vp.visits) if s.plan is not None else 0
        line = [name, prob.vehicles, wamp_cell, f"{used}", fmt(wamp_point, ".1f"), f"{s.row.seconds:.1f}"]
        rec = [name, prob.vehicles, s.row.status, s.row.valid, s.row.objective, wamp_point, s.row.seconds]
        for solver in ("ortools", "pyvrp"):
            r = peer_rows.get((stem, solver))
            if r is None:
                line += ["not run" if have[solver] else "not installed", "-"]
                rec += [None, None, None]
                continue
            if r["status"] != "solved":
                line += [f"{r['status']}: {r.get('message', '')}", "-"]
                rec += [None, None, r.get("seconds")]
                continue
            flown = fmt(r["flown"], ".1f") if math.isfinite(r["flown"]) else ("not flyable †" if "infeasible" in r["fly_note"] else r["fly_note"])
            line += [f"{fmt(r['point'], '.1f')} ({r['used']} veh.)", flown]
            rec += [r["point"], r["flown"], r["seconds"]]
            if ok and math.isfinite(r["flown"]):
                ratios[solver].append(s.row.objective / r["flown"])
            if ok and math.isfinite(r["point"]):
                point_ratios[solver].append(s.row.objective / r["point"])
        line.append(f"{best[name][0]} / {best[name][1]:.1f}")
        table.append(line)
        records.append(rec)
    write_csv(cfg.fig_dir / "vrptw.csv", ["instance", "vehicles", "wamp_status", "wamp_valid", "wamp_objective",
                                          "wamp_order_point_objective", "wamp_seconds", "ortools_point", "ortools_flown",
                                          "ortools_seconds", "pyvrp_point", "pyvrp_flown", "pyvrp_seconds"], records)
    vrptw_figure(cfg, records)
    sec.headline = {"ratios": ratios, "point_ratios": point_ratios, "records": records, "have": have, "peers": cfg.peers}

    versions = ", ".join(f"{'OR-Tools' if k == 'ortools' else 'PyVRP'} {v}" for k, v in have.items() if v)
    missing = [k for k, v in have.items() if not v]
    peer_note = ""
    if not cfg.peers:
        peer_note = "\n**The peers were not run (`--no-peers`).**\n"
    elif missing:
        peer_note = f"\n**Not installed, so not run: {', '.join(missing)}** (`pip install -e '.[bench]'`).\n"
    edge_note = "; ".join(f"{n}: {', '.join(ids)}" for n, ids in edge.items() if ids)
    if edge_note:
        shift_text = f"""Then, in the files where the generator left customers on the map's edge ({edge_note}),
every point is moved by the generator's margin (5% of the larger extent, rounded up) in x and y
and the map grown by it on each side (`shifted_vrptw` in `scripts/paper.py`): a radius-0
waypoint on the edge can only be passed tangentially, and the router finds no flyable leg to
it. The shift changes no distance, window or objective."""
    else:
        shift_text = """The files are used as written (no customer lies on the map's edge; the
generator keeps every customer a margin inside)."""
    rsum = []
    for k in ("ortools", "pyvrp"):
        peer = "OR-Tools" if k == "ortools" else "PyVRP"
        for what, v in (("the peer's own point-to-point objective", point_ratios[k]), ("the peer's routes flown by WAMP", ratios[k])):
            if v:
                rsum.append(f"- WAMP / {peer}, against {what} ({len(v)} instances where WAMP is complete): "
                            f"median {median(v):.3f}, range {min(v):.3f}-{max(v):.3f}")
    if cfg.peers and not any(point_ratios.values()):
        rsum.append("- No instance where both WAMP's plan is complete and a peer solved it.")
    sec.body = f"""
Instances: {", ".join(cfg.vrptw_names)} from `instances/solomon/`, each converted with the
fleet size M of its best-known solution (`instances/solomon/best_known.csv`):
{"; ".join(f"`{c}`" for c in gen_cmds)}.
{shift_text}

The problem (identical for all three, read from the WAMP instance by `scripts/peers.py`):
M vehicles leave the depot at time 0, speed 1; open routes (no return); no capacities, no
service times; each window bounds the arrival, waiting is allowed; the objective is the
instance's, cost + 0 x makespan with cost rate 1, i.e. **the length flown up to each vehicle's
last visit, loitering included = the sum over vehicles of the last visit's time** (not the
travelled distance of the classic VRPTW). OR-Tools minimises the span of a time dimension whose
start is fixed at 0 (guided local search from parallel cheapest insertion); PyVRP minimises route
duration with the start window [0, 0] (unit duration cost 1, distance cost 0). Both get the same
{cfg.time_limit:g} s time limit as WAMP (`wamp solve FILE --time-limit {cfg.time_limit:g} --seed 0`,
greedy surrogate) and seed 0; {versions or "no peer installed"}.
{peer_note}
Columns: *WAMP* is the validated plan's objective (flown with the turn radius); *WAMP order,
point* the same visiting order scored point to point (straight lines, instant turns), as the
peers score theirs; *point* is a peer's own solution scored that way (a lower bound on what can
be flown); *flown* is that solution's routes flown by WAMP's own timetable and router without
reordering (`peers.fly`, validated): the peer's objective under WAMP's definition. The
best-known column (vehicles / distance, with capacities, service times and the return to the
depot) is context only, not a bound. Rows: {data_link(cfg, "vrptw.csv")}.

{md_table(["instance", "M", "WAMP", "WAMP vehicles used", "WAMP order, point", "WAMP s",
           "OR-Tools point", "OR-Tools flown", "PyVRP point", "PyVRP flown", "best known"], table)}

† WAMP's timetable finds no times for that visiting order once the legs' flyable durations
(turns at the customers with the instance's turn radius, learnt from the router) replace the
straight-line ones: the peer's solution misses a window by the few hundredths that turning
costs, so it is not a solution of the WAMP instance as it stands.

WAMP stopped after {fmt(median([by_name[f.stem].row.seconds for f in files]), '.1f')} s (median) of its {cfg.time_limit:g} s: its sequencer
stops on its work budget (PyVRP's iterations and fleet descent, then the tabu search's stall), or on
its share of the limit where the machine is too slow for that budget (each plan's
`stats.stages.sequencer.stopped` says which); the peers use the whole limit.

Ratios (> 1: WAMP's plan costs more; against the point objective the ratio favours the peer,
whose routes would cost at least that much when flown):

{chr(10).join(rsum) or "No peer comparison (peers not run)."}

{fig_link(cfg, "vrptw.png", "Objectives relative to the best peer")}

*Figure: each objective over the best peer's point-to-point objective on that instance (lower
is better; a missing bar: no such number, e.g. an incomplete WAMP plan or routes WAMP could not
fly). Data: `vrptw.csv`.*
"""
    return sec


def vrptw_figure(cfg: Config, records: list[list[Any]]) -> None:
    fig = new_figure(7.5, 3.8)
    ax = fig.add_subplot(1, 1, 1)
    names = [r[0] for r in records]
    series = [("WAMP (flown)", 4, "tab:blue"), ("OR-Tools point", 7, "tab:orange"), ("OR-Tools flown", 8, "tab:red"),
              ("PyVRP point", 10, "tab:green"), ("PyVRP flown", 11, "tab:olive")]
    width = 0.16
    for k, (label, col, colour) in enumerate(series):
        vals = []
        for r in records:
            ref = min((x for x in (r[7], r[10]) if x is not None and math.isfinite(x)), default=math.nan)
            v = r[col]
            ok = v is not None and math.isfinite(v) and (col != 4 or (r[2] == "complete" and r[3]))
            vals.append(v / ref if ok and math.isfinite(ref) else 0.0)
        ax.bar(np.arange(len(names)) + (k - 2) * width, vals, width, label=label, color=colour)
    ax.axhline(1.0, color="0.4", lw=0.8)
    ax.set_xticks(range(len(names)), names)
    ax.set_ylabel("objective / best peer (point)")
    ax.legend(fontsize=7, ncols=3)
    ax.grid(True, axis="y", alpha=0.3)
    ax.set_title("m-VRPTW (open, uncapacitated, no service): lower is better; 0 = none", fontsize=10)
    save_figure(fig, cfg.fig_dir / "vrptw.png")
