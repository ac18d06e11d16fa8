"""Figure 1c of Kiesel et al. (2012): failure rate of the unified A* baseline by waypoint count.

For N = 1..6 waypoints, K single-vehicle instances without temporal constraints (planted:
feasible by construction; windows opened to [0, inf), no heading ranges, no forbidden vehicles,
no relative constraints) are solved by `wamp_cli.astar_baseline.solve_astar` under a node
(expansion) limit. Failure = the search gave up (node or memory limit) or found no solution.
When the main planner (`wamp_cli.planner.solve`) is importable, it is run on the same instances
for comparison. Prints a markdown table to stdout, progress to stderr.

    .venv/bin/python scripts/astar_failure_rate.py [--k 10] [--node-limit 200000] [--size 200]
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time

from wamp_cli.astar_baseline import BaselineStatus, solve_astar
from wamp_cli.generate import planted
from wamp_cli.model import Instance
from wamp_cli.validate import validate_plan


def instance(n: int, seed: int, size: float) -> Instance:
    inst, _ = planted(1, n, seed, size=(size, size), relative=0, heading_ranges=False, forbidden=False)
    open_windows = tuple(w.model_copy(update={"window": (0.0, None)}) for w in inst.waypoints)
    return inst.model_copy(update={"waypoints": open_windows, "name": f"astar-{n}w-s{seed}"})


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--k", type=int, default=10, help="instances per waypoint count (default 10)")
    ap.add_argument("--max-n", type=int, default=6, help="largest waypoint count (default 6)")
    ap.add_argument("--node-limit", type=int, default=200_000, help="A* expansions before giving up")
    ap.add_argument("--memory-limit-mb", type=float, default=None, help="optional A* memory limit")
    ap.add_argument("--size", type=float, default=200.0, help="square map side (default 200, the paper's)")
    ap.add_argument("--heuristic", choices=("paper", "euclid"), default="paper")
    ap.add_argument("--time-in-state", action="store_true", help="put a time bucket in the A* state key")
    ap.add_argument("--seed-base", type=int, default=0, help="instance seeds are seed_base + 1000 n + i")
    ap.add_argument("--no-planner", action="store_true", help="skip the main planner")
    ap.add_argument("--planner-time-limit", type=float, default=10.0)
    args = ap.parse_args(argv)

    solve = None
    if not args.no_planner:
        try:
            from wamp_cli.planner import solve
        except Exception as exc:  # pragma: no cover - the planner is optional here
            print(f"planner not available: {exc}", file=sys.stderr)

    rows = []
    for n in range(1, args.max_n + 1):
        fails, exp, secs, costs = 0, [], [], []
        p_ok, p_secs, ratio = 0, [], []
        for i in range(args.k):
            seed = args.seed_base + 1000 * n + i
            inst = instance(n, seed, args.size)
            res = solve_astar(
                inst, node_limit=args.node_limit, memory_limit_mb=args.memory_limit_mb,
                heuristic=args.heuristic, time_in_state=True if args.time_in_state else None,
            )  # fmt: skip
            bad = validate_plan(res.plan)
            if bad:
                print(f"  INVALID A* plan for {inst.name}: {bad[0]}", file=sys.stderr)
            solved = res.status is BaselineStatus.SOLVED and not bad
            fails += not solved
            exp.append(res.expanded)
            secs.append(res.seconds)
            line = f"n={n} seed={seed}: A* {res.status.value} {res.expanded} exp {res.seconds:.1f}s"
            if solved:
                costs.append(res.plan.cost)
            if solve is not None:
                t0 = time.perf_counter()
                try:
                    plan = solve(inst, time_limit=args.planner_time_limit)
                    ok = plan.status == "complete" and not validate_plan(plan)
                except Exception as exc:  # pragma: no cover - report, keep going
                    print(f"  planner failed on {inst.name}: {exc!r}", file=sys.stderr)
                    ok, plan = False, None
                p_secs.append(time.perf_counter() - t0)
                p_ok += ok
                if ok and solved and plan.cost > 0:
                    ratio.append(res.plan.cost / plan.cost)
                line += f" | planner {'complete' if ok else 'FAILED'} {p_secs[-1]:.1f}s"
            print(line, file=sys.stderr, flush=True)
        rows.append((n, args.k, fails, exp, secs, costs, p_ok, p_secs, ratio))

    def mean(xs):
        return statistics.fmean(xs) if xs else math.nan

    print(
        f"\nUnified A* (paper, Figure 1c): 1 vehicle, no temporal constraints, {args.size:g} x {args.size:g} map, "
        f"node limit {args.node_limit}, heuristic {args.heuristic}, "
        f"time in state key: {'yes' if args.time_in_state else 'no (auto)'}, {args.k} instances per row.\n"
    )
    head = "| waypoints | A* failure % | A* mean expansions | A* mean s |"
    sep = "|---:|---:|---:|---:|"
    if solve is not None:
        head += " planner success % | planner mean s | A* cost / planner cost (both solved) |"
        sep += "---:|---:|---:|"
    print(head)
    print(sep)
    for n, k, fails, exp, secs, _costs, p_ok, p_secs, ratio in rows:
        line = f"| {n} | {100.0 * fails / k:.0f} | {mean(exp):.0f} | {mean(secs):.1f} |"
        if solve is not None:
            r = f"{mean(ratio):.3f} (n={len(ratio)})" if ratio else "-"
            line += f" {100.0 * p_ok / k:.0f} | {mean(p_secs):.1f} | {r} |"
        print(line)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
