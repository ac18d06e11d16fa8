"""Time the router on application-size planted instances (3 vehicles x 41 waypoints, 200 x 200).

Routes each vehicle on the planted plan's schedule (a feasible one), granting failures their
reported minimum duration as the planner would, and validates the result.

    .venv/bin/python scripts/bench_router.py [--seeds 0 1 2] [--profile]
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import time
import warnings

from wamp_cli.assemble import FlownVehicle, assemble_plan
from wamp_cli.generate.planted import planted
from wamp_cli.precompute import precompute
from wamp_cli.router import LegCache, VehicleRoute, route_vehicle
from wamp_cli.stages import RouteFailure
from wamp_cli.validate import validate_plan


def run(seed: int) -> tuple[float, float, float, int, int, int]:
    inst, plan = planted(3, 41, seed)
    est = precompute(inst)
    widx = inst.waypoint_index()
    cache = LegCache()
    flown, failures, t_first, cpu_first = [], 0, 0.0, 0.0
    t0 = time.perf_counter()
    for v, vp in enumerate(plan.vehicles):
        route = [widx[x.waypoint] for x in vp.visits]
        times = [x.time for x in vp.visits]
        for _round in range(50):
            t1, c1 = time.perf_counter(), time.process_time()
            res = route_vehicle(inst, est, v, route, times, cache=cache)
            if _round == 0:
                t_first += time.perf_counter() - t1
                cpu_first += time.process_time() - c1
            if isinstance(res, VehicleRoute):
                break
            assert isinstance(res, RouteFailure)
            failures += 1
            k = res.leg
            prev = times[k - 1] if k else 0.0
            shift = prev + res.min_duration - times[k]
            times = times[:k] + [t + shift for t in times[k:]]
        flown.append(FlownVehicle(res.segs, tuple((inst.waypoints[j].id, t)
                                                  for j, t in zip(route, times, strict=True))))
    total = time.perf_counter() - t0
    viol = [str(x) for x in validate_plan(assemble_plan(inst, flown))
            if x.rule not in ("window", "relative")]
    return t_first, cpu_first, total, failures, len(viol), sum(len(v.visits) for v in plan.vehicles)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, nargs="*", default=[0, 1, 2, 3, 4])
    ap.add_argument("--profile", action="store_true")
    a = ap.parse_args()
    warnings.simplefilter("ignore")
    prof = cProfile.Profile() if a.profile else None
    print("seed  first-pass wall(s)  cpu(s)  with-grants(s)  failures  violations  legs")
    for seed in a.seeds:
        if prof:
            prof.enable()
        first, cpu, total, fails, nviol, legs = run(seed)
        if prof:
            prof.disable()
        print(f"{seed:4d}  {first:18.3f}  {cpu:6.3f}  {total:14.3f}  {fails:8d}  {nviol:10d}  {legs:4d}")
    if prof:
        pstats.Stats(prof).sort_stats("cumulative").print_stats(35)


if __name__ == "__main__":
    main()
