"""Turn-dominated missions: the planner's plan against the best visiting orders flown.

One vehicle (speed 1, turn radius 1) and W small waypoint circles (radius 0.25), each placed 2
to 4 turn radii from an earlier one and at least 2 from every other, any heading, no windows,
a uniform cost field: an open route whose cost is its length, where the order matters mostly
through the turns. For each instance the default `wamp solve` plan is compared with the best
order as the planner's own timetable and router fly it, with their feedback, and validated
(`peers.fly`, as the m-VRPTW comparison flies a peer's routes), so "best" is what the router
can do with the best order, not an estimate:

- up to EXACT_UP_TO waypoints, the best of all W! orders (`best_order`: a branch and bound
  over flown prefixes, checked against brute force on 4 and 5 waypoints);
- beyond, the best order a long search on flown costs finds from the plan's own order
  (`long_search`, `--search-seconds`, 60 by default).

The plan's own order, flown the same way, is a candidate too.

    .venv/bin/python scripts/turns_bench.py [--sizes 4,5,6,7,8] [--count 5] [--seed 0]
        [--search-seconds 60] [--out results.json]
"""

from __future__ import annotations

import argparse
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
EXACT_UP_TO = 8  # up to this many waypoints the reference is the best of every order
PRUNE_SLACK = 0.03  # how far a prefix may be above the best whole order and still be extended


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


def best_order(inst: Instance, est, upper: float) -> tuple[float, tuple[int, ...] | None, int]:
    """The best of all visiting orders as the planner's stages fly them, by branch and bound:
    an order's prefix is flown as a route of its own (the timetable and router, with the
    feedback of `peers.fly`). Without windows its flown cost is nearly that of the same legs in
    any longer order (the router's legs do not look ahead, but the leg cache and feedback make
    them differ by up to a percent or so), so a prefix whose cost plus a lower bound on the rest
    (each waypoint left the shortest gap between circles into it) exceeds the best by more
    than PRUNE_SLACK is not extended; a whole order is flown afresh by `flown_cost`, as the
    plan's own order is. Returns (cost, order, prefixes flown); (upper, None, n) when no order
    is cheaper than `upper`."""
    from wamp_cli.assemble import assemble_plan
    from wamp_cli.feedback import BoundRule, twins_of
    from wamp_cli.fly import fly as fly_round
    from wamp_cli.router import LegCache
    from wamp_cli.stages import Assignment, Bounds, TimetableStatus

    n = len(inst.waypoints)
    veh = inst.vehicles[0]
    xy = np.array([veh.start[:2]] + [w.center for w in inst.waypoints], dtype=float)
    rad = np.array([0.0] + [float(w.radius) for w in inst.waypoints])
    gap = np.maximum(0.0, np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1)) - rad[:, None] - rad[None, :])
    per_length = float(inst.cost.base) / float(veh.speed)
    cache = LegCache()
    flown = [0]

    def prefix_cost(prefix: tuple[int, ...]) -> float:
        flown[0] += 1
        asg = Assignment((prefix,), tuple(j for j in range(n) if j not in prefix))
        rule, bounds = BoundRule(twins_of(inst)), Bounds()
        for _ in range(SolveParams().max_replans + 1):
            flight = fly_round(inst, est, asg, bounds, cache)
            if flight.timetable.status is not TimetableStatus.OPTIMAL or not (flight.flown or flight.failures):
                return math.inf
            if flight.flown:
                return float(assemble_plan(inst, flight.vehicles(inst)).cost)
            bounds = rule.learn(bounds, flight.failures)
        return math.inf

    best: list = [upper, None]

    def extend(prefix: tuple[int, ...], cost: float) -> None:
        if len(prefix) == n:
            whole = flown_cost(inst, est, prefix)
            if whole < best[0] - 1e-9:
                best[:] = [whole, prefix]
            return
        rest = [j for j in range(n) if j not in prefix]
        nodes = [0 if not prefix else prefix[-1] + 1] + [j + 1 for j in rest]
        bound = sum(min(gap[i, j + 1] for i in nodes if i != j + 1) for j in rest) * per_length
        if cost + bound > best[0] * (1.0 + PRUNE_SLACK):
            return
        last = nodes[0]
        for j in sorted(rest, key=lambda j: gap[last, j + 1]):
            c = prefix_cost(prefix + (j,))
            if math.isfinite(c) and c <= best[0] * (1.0 + PRUNE_SLACK):
                extend(prefix + (j,), c)

    extend((), 0.0)
    return best[0], best[1], flown[0]


def long_search(inst: Instance, est, start: tuple[int, ...], seconds: float, seed: int) -> tuple[float, tuple[int, ...], int]:
    """The reference for larger instances: an iterated search on flown costs for `seconds`,
    from `start`: a random 2-opt, Or-opt or double bridge of the best order so far, flown
    (`flown_cost`), kept when cheaper. Returns (cost, order, orders flown). Stops on the clock:
    a benchmark's reference, not a planner's answer."""
    rng = np.random.default_rng(seed)
    best, best_cost = list(start), flown_cost(inst, est, tuple(start))
    n, tried = len(start), 1
    stop = time.perf_counter() + seconds
    while time.perf_counter() < stop:
        o = list(best)
        kind = int(rng.integers(3))
        if kind == 0:  # reverse a stretch
            i, j = sorted(int(x) for x in rng.choice(n, 2, replace=False))
            o[i : j + 1] = o[i : j + 1][::-1]
        elif kind == 1:  # move a stretch of one to three
            span = int(rng.integers(1, 4))
            i = int(rng.integers(n - span + 1))
            piece, o = o[i : i + span], o[:i] + o[i + span :]
            at = int(rng.integers(len(o) + 1))
            o = o[:at] + (piece[::-1] if rng.random() < 0.5 else piece) + o[at:]
        else:  # double bridge
            a, b, c = sorted(int(x) for x in rng.choice(range(1, n), 3, replace=False))
            o = o[:a] + o[b:c] + o[a:b] + o[c:]
        cost = flown_cost(inst, est, tuple(o))
        tried += 1
        if cost < best_cost - 1e-9:
            best, best_cost = o, cost
    return best_cost, tuple(best), tried


def measure(n: int, seed: int, search_seconds: float = 60.0, search_seed: int = 0) -> dict:
    """One instance: the default plan (seed 0, TIME_LIMIT), validated, against the best order
    (`best_order` up to EXACT_UP_TO waypoints, else `long_search` from the plan's order)."""
    inst = instance(n, seed)
    t0 = time.perf_counter()
    params = SolveParams(seed=0, time_limit=TIME_LIMIT)
    plan = solve(inst, params)
    solve_s = time.perf_counter() - t0
    est = estimates_for(inst, params)
    index = {w.id: j for j, w in enumerate(inst.waypoints)}
    order = tuple(index[v.waypoint] for v in plan.vehicles[0].visits)
    t0 = time.perf_counter()
    own = flown_cost(inst, est, order) if len(order) == n else math.inf  # the plan's order, flown alike
    if n <= EXACT_UP_TO:
        found, _, tried = best_order(inst, est, own)
        how = "every order"
    else:
        found, _, tried = long_search(inst, est, order, search_seconds, search_seed)
        how = f"{search_seconds:g} s search"
    best = min(own, found, plan.cost)
    valid = not validate_plan(plan)
    ratio = plan.cost / best if plan.status == "complete" and valid else math.inf
    feedback = plan.stats["stages"]["feedback"]
    return {"instance": inst.name, "waypoints": n, "status": plan.status, "valid": valid, "plan": plan.cost,
            "best": best, "ratio": ratio, "solve_s": solve_s, "alternatives": feedback.get("alternatives", 0),
            "reference": how, "flown": tried, "reference_s": time.perf_counter() - t0}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="4,5,6,7,8")
    ap.add_argument("--count", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--search-seconds", type=float, default=60.0, help="the long search's, beyond EXACT_UP_TO waypoints")
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    rows = []
    for n in (int(s) for s in args.sizes.split(",")):
        for k in range(args.count):
            r = measure(n, args.seed + 1000 * n + k, args.search_seconds, args.seed + k)
            rows.append(r)
            print(f"{r['instance']}: plan {r['plan']:.3f} ({r['status']}, {'valid' if r['valid'] else 'INVALID'}), best order "
                  f"flown {r['best']:.3f}, ratio {r['ratio']:.4f}  [{r['solve_s']:.2f} s, {r['alternatives']} runners-up "
                  f"flown; {r['reference']}: {r['flown']} flown, {r['reference_s']:.1f} s]", flush=True)
    print(f"\nload average {os.getloadavg()[0]:.2f}; {sum(r['valid'] for r in rows)}/{len(rows)} plans valid")
    for n in sorted({r["waypoints"] for r in rows}):
        rs = [r["ratio"] for r in rows if r["waypoints"] == n]
        target = 1.03 if n <= EXACT_UP_TO else 1.05
        print(f"{n} waypoints: plan / best order, median {statistics.median(rs):.4f}, worst {max(rs):.4f}, "
              f"within {100 * (target - 1):.0f} %: {sum(r <= target for r in rs)}/{len(rs)}; "
              f"median solve {statistics.median(r['solve_s'] for r in rows if r['waypoints'] == n):.2f} s")
    if args.out:
        with open(args.out, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
