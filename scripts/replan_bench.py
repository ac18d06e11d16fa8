"""Re-planning against cold solves, on the application set with scripted edits (issue 17).

For each instance: a cold solve gives the old plan; then each edit (add a waypoint near an
existing one, remove the old plan's middle visit of its busiest vehicle, shift a waypoint's
window by a tenth of the makespan where the plan still fits, and in flight at half the
makespan: lose the busiest vehicle) is solved twice in this warm process, cold and with the
old plan (`previous=` / `solve_in_flight`). Reported per edit, as medians over the set:
re-plan time, cold time, re-plan objective / cold objective, the share of untouched waypoints
(in both plans, not the edited one) that changed vehicle, and how many plans were complete
(in flight also: complete but for the waypoints only the lost vehicle may take). The cold
solve of the in-flight edit is of the instance itself (nothing lost): its objective ratio
says what losing the vehicle cost, not how good the re-plan is.

    .venv/bin/python scripts/replan_bench.py [--set instances/application] [--out docs/results/replan.json]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from pathlib import Path

from wamp_cli.files import load_instance
from wamp_cli.inflight import solve_in_flight
from wamp_cli.model import Waypoint
from wamp_cli.planner import SolveParams, solve
from wamp_cli.validate import validate_plan


def vehicle_of(plan) -> dict[str, str]:
    return {x.waypoint: vp.id for vp in plan.vehicles for x in vp.visits}


def edits(inst, old):
    """(name, edited instance, the waypoint the edit touched or None, in-flight args or None)."""
    busiest = max(old.vehicles, key=lambda vp: len(vp.visits))
    w0 = inst.waypoints[len(inst.waypoints) // 2]
    x = min(max(w0.center[0] + 4.0, 0.0), inst.size[0])
    added = Waypoint(id="edit-added", center=(x, w0.center[1]), radius=w0.radius)
    yield "add", inst.model_copy(update={"waypoints": (*inst.waypoints, added)}), added.id, None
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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", default="instances/application")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    params = SolveParams(seed=args.seed)
    files = sorted(Path(args.set).glob("*.yaml"))
    solve(load_instance(files[0]), params)  # warm-up: kernels loaded, caches filled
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
            rows.append({
                "instance": f.stem, "edit": name, "valid": validate_plan(new) == [],
                "complete": new.status == "complete", "cold_complete": cold.status == "complete",
                # In flight, waypoints only a lost vehicle may take cannot be achieved: complete
                # where possible means nothing else is unassigned.
                "complete_where_possible": len(new.unassigned) == (new.stats or {}).get("in_flight", {}).get("closed", 0),
                "replan_seconds": round(t_new, 4), "cold_seconds": round(t_cold, 4),
                "objective_ratio": new.objective / cold.objective if cold.objective else 1.0,
                "changed_vehicle_share": changed / len(untouched) if untouched else 0.0,
            })
            r = rows[-1]
            print(f"{f.stem:22s} {name:22s} replan {t_new:6.3f} s cold {t_cold:6.3f} s  obj ratio "
                  f"{r['objective_ratio']:.4f}  moved {r['changed_vehicle_share']:.3f}  {new.status}", flush=True)
    load = os.getloadavg()[0]
    summary = {}
    for name in dict.fromkeys(r["edit"] for r in rows):
        rs = [r for r in rows if r["edit"] == name]
        summary[name] = {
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
    print(f"\nload average {load:.2f} (1 min), seed {args.seed}, {len(files)} instances")
    print(f"{'edit':22s} {'replan s':>9s} {'cold s':>8s} {'obj ratio':>10s} {'(max)':>7s} {'moved':>6s} {'(max)':>6s} complete")
    for name, s in summary.items():
        print(f"{name:22s} {s['replan_seconds_median']:9.3f} {s['cold_seconds_median']:8.3f} "
              f"{s['objective_ratio_median']:10.4f} {s['objective_ratio_max']:7.4f} "
              f"{s['changed_vehicle_share_median']:6.3f} {s['changed_vehicle_share_max']:6.3f} "
              f"{s['complete']}/{s['instances']} (cold {s['cold_complete']}, where possible "
              f"{s['complete_where_possible']}), valid {s['valid']}")
    if args.out:
        Path(args.out).write_text(json.dumps({"load": load, "seed": args.seed, "rows": rows, "summary": summary},
                                             indent=1) + "\n")  # fmt: skip


if __name__ == "__main__":
    main()
