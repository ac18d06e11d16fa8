"""Turn-dominated missions: the planner's plan against every visiting order flown (issue 15).

One vehicle (speed 1, turn radius 1) and W small waypoint circles (radius 0.25), each placed 2
to 4 turn radii from an earlier one and at least 2 from every other, any heading, no windows,
a uniform cost field: an open route whose cost is its length, where the order matters mostly
through the turns. For each instance the default `wamp solve` plan is compared with the best
of all W! visiting orders, each flown by the planner's own timetable and router with its
feedback and then validated (`peers.fly`, as the m-VRPTW comparison flies a peer's routes), so
"best" is what the router can do with the best order, not an estimate. Brute force is W!
flights: W up to 7 is minutes.

    .venv/bin/python scripts/turns_bench.py [--sizes 4,5,6] [--count 5] [--seed 0] [--out results.json]
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

import peers  # noqa: E402

from wamp_cli.model import Instance  # noqa: E402
from wamp_cli.planner import SolveParams, estimates_for, solve  # noqa: E402
from wamp_cli.validate import validate_plan  # noqa: E402

TIME_LIMIT = 10.0  # the solve's, and the grid the orders are flown on


def instance(n_waypoints: int, seed: int) -> Instance:
    """The turn-dominated instance of the module doc."""
    rng = np.random.default_rng(seed)
    pts = [np.array([0.0, 0.0])]  # the vehicle's start
    while len(pts) < n_waypoints + 1:
        base = pts[int(rng.integers(len(pts)))]
        angle, dist = rng.uniform(0.0, 2.0 * math.pi), rng.uniform(2.0, 4.0)
        p = base + dist * np.array([math.cos(angle), math.sin(angle)])
        if min(float(np.hypot(*(p - q))) for q in pts) >= 2.0:
            pts.append(p)
    xy = np.array(pts)
    lo = xy.min(axis=0) - 6.0
    xy -= lo
    size = float(np.ceil((xy.max(axis=0) + 6.0).max()))
    return Instance.model_validate({
        "name": f"turns-wp{n_waypoints}-s{seed}",
        "size": [size, size],
        "vehicles": [{"id": "uav", "start": [float(xy[0, 0]), float(xy[0, 1])],
                      "heading": float(rng.uniform(0.0, 360.0)), "speed": 1.0, "turn_radius": 1.0}],
        "waypoints": [{"id": f"w{k}", "center": [float(x), float(y)], "radius": 0.25}
                      for k, (x, y) in enumerate(xy[1:])],
        "cost": {"base": 1.0},
    })  # fmt: skip


def flown_cost(inst: Instance, est, order: tuple[int, ...]) -> float:
    """The cost of one visiting order as the planner's stages fly it (inf where they cannot)."""
    plan, _why = peers.fly(inst, [list(order)], TIME_LIMIT, est)
    return math.inf if plan is None else float(plan.cost)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="4,5,6")
    ap.add_argument("--count", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    rows = []
    for n in (int(s) for s in args.sizes.split(",")):
        for k in range(args.count):
            inst = instance(n, args.seed + 1000 * n + k)
            t0 = time.perf_counter()
            params = SolveParams(seed=0, time_limit=TIME_LIMIT)
            plan = solve(inst, params)
            solve_s = time.perf_counter() - t0
            est = estimates_for(inst, params)
            t0 = time.perf_counter()
            best = min(flown_cost(inst, est, order) for order in itertools.permutations(range(n)))
            brute_s = time.perf_counter() - t0
            valid = not validate_plan(plan)
            ratio = plan.cost / best if plan.status == "complete" and valid else math.inf
            rows.append({"instance": inst.name, "waypoints": n, "status": plan.status, "valid": valid, "plan": plan.cost,
                         "best": best, "ratio": ratio, "solve_s": solve_s, "brute_s": brute_s})
            print(f"{inst.name}: plan {plan.cost:.3f} ({plan.status}, {'valid' if valid else 'INVALID'}), best order flown {best:.3f}, "
                  f"ratio {ratio:.4f}  [{solve_s:.2f} s; brute force {brute_s:.1f} s]", flush=True)
    print(f"\nload average {os.getloadavg()[0]:.2f}; {sum(r['valid'] for r in rows)}/{len(rows)} plans valid")
    for n in sorted({r["waypoints"] for r in rows}):
        rs = [r["ratio"] for r in rows if r["waypoints"] == n]
        print(f"{n} waypoints: plan / best order, median {statistics.median(rs):.4f}, worst {max(rs):.4f}, "
              f"within 3 %: {sum(r <= 1.03 for r in rs)}/{len(rs)}")
    if args.out:
        with open(args.out, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
