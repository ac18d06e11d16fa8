"""Re-planning against cold solves: the application set with scripted edits (issue 17).

For each instance a cold solve gives the old plan; then each edit (add a waypoint near an
existing one, remove the middle visit of the old plan's busiest vehicle, shift that vehicle's
first waypoint's window by a tenth of the makespan, and in flight at half the makespan: lose
the busiest vehicle) is solved twice in one warm process, cold and with the old plan
(`solve(..., previous=old)` / `solve_in_flight`). Per edit, as medians over the set: re-plan
time, cold time, re-plan objective / cold objective, the share of untouched waypoints (in both
plans, not the edited one) that changed vehicle, and how many plans were complete (in flight
also: complete but for the waypoints only the lost vehicle may take). The cold solve of the
in-flight edit is of the instance itself (nothing lost): its objective ratio says what losing
the vehicle cost, not how good the re-plan is.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from wamp_cli.files import load_instance, plan_to_json
from wamp_cli.inflight import solve_in_flight
from wamp_cli.model import Instance, Plan, Waypoint
from wamp_cli.planner import SolveParams, solve
from wamp_cli.validate import validate_plan

from .common import Config, Section, data_link, fmt, md_table, write_csv

EDITS = ("add", "remove", "shift-window", "lose-vehicle-at-half")


def vehicle_of(plan: Plan) -> dict[str, str]:
    return {x.waypoint: vp.id for vp in plan.vehicles for x in vp.visits}


def edits(inst: Instance, old: Plan) -> Iterator[tuple[str, Instance, str | None, tuple[float, list[str]] | None]]:
    """(name, edited instance, the waypoint the edit touched or None, in-flight (T, lost) or None)."""
    busiest = max(old.vehicles, key=lambda vp: len(vp.visits))
    w0 = inst.waypoints[len(inst.waypoints) // 2]
    x = min(max(w0.center[0] + 4.0, 0.0), inst.size[0])
    added = Waypoint(id="edit-added", center=(x, w0.center[1]), radius=w0.radius)
    yield "add", inst.model_copy(update={"waypoints": (*inst.waypoints, added)}), added.id, None
    if not busiest.visits:  # an old plan with no visit at all (a time limit too short for it)
        return
    gone = busiest.visits[len(busiest.visits) // 2].waypoint
    yield "remove", inst.model_copy(update={
        "waypoints": tuple(w for w in inst.waypoints if w.id != gone),
        "relative": tuple(r for r in inst.relative if gone not in (r.from_, r.to)),
    }), gone, None
    moved = busiest.visits[0].waypoint
    j = inst.waypoint_index()[moved]
    w = inst.waypoints[j]
    shift = 0.1 * old.makespan
    window = (w.window[0] + shift, None if w.window[1] is None else w.window[1] + shift)
    waypoints = list(inst.waypoints)
    waypoints[j] = w.model_copy(update={"window": window})
    yield "shift-window", inst.model_copy(update={"waypoints": tuple(waypoints)}), moved, None
    yield "lose-vehicle-at-half", inst, None, (0.5 * old.makespan, [busiest.id])


def run_edits(files: list[Path], params: SolveParams, progress: bool = True) -> list[dict[str, Any]]:
    """One row per (instance, edit); the first file is solved once first, untimed (warm-up)."""
    solve(load_instance(files[0]), params)
    rows = []
    for f in files:
        inst = load_instance(f)
        old = solve(inst, params)
        for name, edited, touched, in_flight in edits(inst, old):
            t0 = time.perf_counter()
            cold = solve(edited, params)
            t_cold = time.perf_counter() - t0
            t0 = time.perf_counter()
            if in_flight is None:
                new = solve(edited, params, previous=old)
            else:
                new = solve_in_flight(edited, old, in_flight[0], in_flight[1], params)
            t_new = time.perf_counter() - t0
            before, after = vehicle_of(old), vehicle_of(new)
            lost = set(in_flight[1]) if in_flight else set()
            untouched = [w for w in before if w in after and w != touched and before[w] not in lost]
            changed = sum(1 for w in untouched if before[w] != after[w])
            closed = (new.stats or {}).get("in_flight", {}).get("closed", 0)
            rows.append({
                "instance": f.stem, "edit": name, "valid": validate_plan(new) == [],
                "complete": new.status == "complete", "cold_complete": cold.status == "complete",
                "complete_where_possible": len(new.unassigned) == closed,
                "replan_seconds": t_new, "cold_seconds": t_cold,
                "objective_ratio": new.objective / cold.objective if cold.objective else 1.0,
                "changed_vehicle_share": changed / len(untouched) if untouched else 0.0,
            })
            if progress:
                r = rows[-1]
                print(f"{f.stem:22s} {name:22s} replan {t_new:6.3f} s cold {t_cold:6.3f} s  objective ratio "
                      f"{r['objective_ratio']:.4f}  moved {r['changed_vehicle_share']:.3f}  {new.status}", flush=True)
    return rows


WAMP = [sys.executable, "-m", "wamp_cli"]


def spawn(args: list[str]) -> float:
    """Seconds from spawn to exit of `wamp ARGS` (which must succeed)."""
    t0 = time.perf_counter()
    subprocess.run([*WAMP, *args], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def shell_times(files: list[Path], params: SolveParams, progress: bool = True) -> dict[str, dict[str, float]]:
    """Per one-waypoint edit: median seconds, from spawn to exit, of `wamp solve EDITED --from
    OLD` and of a cold `wamp solve EDITED` (fresh processes: nothing kept), after one untimed
    warm-up solve (the one-time compile)."""
    from wamp_cli.generate.common import instance_yaml

    out: dict[str, dict[str, list[float]]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        spawn(["solve", str(files[0]), "-o", f"{tmp}/warm.json"])  # the one-time compile
        for f in files:
            inst = load_instance(f)
            old = solve(inst, params)
            Path(f"{tmp}/old.json").write_text(plan_to_json(old))
            for name, edited, _touched, in_flight in edits(inst, old):
                if in_flight is not None:
                    continue
                Path(f"{tmp}/ed.yaml").write_text(instance_yaml(edited))
                common = ["--seed", str(params.seed), "--time-limit", f"{params.time_limit:g}"]
                cold = spawn(["solve", f"{tmp}/ed.yaml", *common, "-o", f"{tmp}/cold.json"])
                new = spawn(["solve", f"{tmp}/ed.yaml", "--from", f"{tmp}/old.json", *common, "-o", f"{tmp}/new.json"])
                if progress:
                    print(f"shell {f.stem:22s} {name:14s} re-plan {new:6.3f} s cold {cold:6.3f} s", flush=True)
                got = out.setdefault(name, {"replan": [], "cold": []})
                got["replan"].append(new)
                got["cold"].append(cold)
    return {name: {k: statistics.median(v) for k, v in t.items()} for name, t in out.items()}


def summarize(rows: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    out = {}
    for name in dict.fromkeys(r["edit"] for r in rows):
        rs = [r for r in rows if r["edit"] == name]
        out[name] = {
            "instances": len(rs),
            "replan_seconds_median": statistics.median(r["replan_seconds"] for r in rs),
            "cold_seconds_median": statistics.median(r["cold_seconds"] for r in rs),
            "objective_ratio_median": statistics.median(r["objective_ratio"] for r in rs),
            "objective_ratio_max": max(r["objective_ratio"] for r in rs),
            "changed_vehicle_share_median": statistics.median(r["changed_vehicle_share"] for r in rs),
            "changed_vehicle_share_max": max(r["changed_vehicle_share"] for r in rs),
            "complete": sum(r["complete"] for r in rs), "cold_complete": sum(r["cold_complete"] for r in rs),
            "complete_where_possible": sum(r["complete_where_possible"] for r in rs),
            "valid": sum(r["valid"] for r in rs),
        }
    return out


def table(summary: dict[str, dict[str, Any]]) -> str:
    return md_table(
        ["edit", "re-plan s", "cold s", "objective / cold", "(max)", "moved", "(max)", "complete", "where possible", "valid"],
        [[name, fmt(s["replan_seconds_median"], ".3f"), fmt(s["cold_seconds_median"], ".3f"),
          fmt(s["objective_ratio_median"], ".4f"), fmt(s["objective_ratio_max"], ".4f"),
          fmt(s["changed_vehicle_share_median"], ".3f"), fmt(s["changed_vehicle_share_max"], ".3f"),
          f"{s['complete']}/{s['instances']} (cold {s['cold_complete']})", f"{s['complete_where_possible']}/{s['instances']}",
          f"{s['valid']}/{s['instances']}"] for name, s in summary.items()],
    )


def sec_replan(cfg: Config) -> Section:
    from .common import ROOT

    sec = Section("replan", "Re-planning from a plan and in flight (`--from`, `--at`, `--lost`)")
    files = sorted((ROOT / "instances" / "application").glob("*.yaml"))[: cfg.app_count]
    params = SolveParams(seed=0, time_limit=cfg.time_limit)
    rows = run_edits(files, params, progress=cfg.progress)
    summary = summarize(rows)
    write_csv(cfg.fig_dir / "replan.csv", list(rows[0]), [list(r.values()) for r in rows])
    shell = {} if cfg.quick else shell_times(files, params, progress=cfg.progress)  # fresh processes: slow
    sec.headline = {**summary, "shell": shell}
    sec.body = f"""
Command: `.venv/bin/python scripts/paper.py --sections replan`, or on any folder
`.venv/bin/python scripts/replan_bench.py --set FOLDER` (the same code). Instances:
the first {len(files)} of `instances/application/`, seed 0, {cfg.time_limit:g} s limit, one warm
process (the Python API; the first instance solved once untimed first). Edits: add a waypoint 4
mi beside the middle one; remove the middle visit of the old plan's busiest vehicle; shift that
vehicle's first waypoint's window by a tenth of the makespan; in flight at half the makespan,
lose the busiest vehicle (`--at`, `--lost`). "moved": share of the untouched waypoints (in both
plans, not the edited one, not the lost vehicle's) that changed vehicle. The in-flight cold
solve is of the unedited instance, so its objective ratio is what losing the vehicle cost.
Rows: {data_link(cfg, "replan.csv")}.

{table(summary)}

From the shell, spawn to exit, fresh processes (nothing kept from an earlier solve; the old
plan solved in this process and written to a file), after one untimed warm-up solve: medians
over the same instances.

{md_table(["edit", "`wamp solve EDITED --from OLD` s", "`wamp solve EDITED` s"],
          [[name, fmt(t["replan"], ".3f"), fmt(t["cold"], ".3f")] for name, t in shell.items()])
 if shell else "(Not run in quick mode.)"}
"""
    return sec
