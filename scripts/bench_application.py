"""Benchmark: solve the application-sized sets (200 x 200 mi, 3 vehicles, 41 waypoints) per surrogate.

The sets are `instances/application/` (the paper's generator) and `instances/mission/` (planted
missions: every window closes, tight and loose cost fields). Prints, for each set and surrogate,
the median and worst solve time (each instance's time is the median of --runs runs), the mean
cost and objective, how many plans were complete and valid, the router's cache hit rate and how
often feedback fired; then the process's resident memory before and after (a long-lived process
solving one instance after another must not grow). Run by `make bench`.

    python scripts/bench_application.py [--dir instances/application instances/mission] [--runs 3]
        [--surrogates min greedy lp]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

from wamp_cli import compiled
from wamp_cli.files import load_instance
from wamp_cli.model import Instance
from wamp_cli.planner import SolveParams, solve
from wamp_cli.validate import validate_plan


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dir", nargs="+", default=["instances/application", "instances/mission"])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--surrogates", nargs="+", default=["min", "greedy", "lp"])
    ap.add_argument("--time-limit", type=float, default=10.0)
    args = ap.parse_args()

    sets = [(d, [(p.stem, load_instance(p)) for p in _instance_files(Path(d))]) for d in args.dir]
    # One-time set-up, reported apart from solve times: the compiled kernels (built on the first
    # run on a machine, then loaded from disk), then a first solve.
    t0 = time.perf_counter()
    how = "compiled" if compiled.load().compiled else "loaded from disk"
    print(f"one-time kernel set-up ({how}, {compiled.mode()}): {time.perf_counter() - t0:.2f} s")
    t0 = time.perf_counter()
    solve(sets[0][1][0][1], SolveParams(max_iterations=5))
    print(f"one-time warm-up (first solve): {time.perf_counter() - t0:.2f} s")
    rss_start = _rss_mb()
    for folder, instances in sets:
        print(f"\n{len(instances)} instances from {folder}, {args.runs} runs each, time limit {args.time_limit} s\n")
        _bench_set(instances, args.surrogates, args.runs, args.time_limit)
    print(f"\nmemory of this process (resident): {rss_start:.0f} MB after the warm-up, {_rss_mb():.0f} MB at the end")


def _instance_files(folder: Path) -> list[Path]:
    return sorted(p for p in folder.iterdir() if p.suffix in {".yaml", ".yml", ".json"} and not p.name.endswith(".plan.json"))


def _bench_set(instances: list[tuple[str, Instance]], surrogates: list[str], runs_per: int, time_limit: float) -> None:
    """One table: a row per surrogate over the set's instances."""
    header = f"{'surrogate':9} {'median s':>9} {'worst s':>8} {'mean cost':>10} {'mean obj':>10} {'complete':>8} {'valid':>5} {'cache hit':>9} {'feedback':>8} {'stage medians (pre/seq/tt/route)':>34}"
    print(header)
    for surrogate in surrogates:
        times, costs, objs = [], [], []
        complete = valid = 0
        legs = hits = replans = 0
        stage = {k: [] for k in ("precompute", "sequencer", "timetable", "router")}
        for _, inst in instances:
            runs = []
            for r in range(runs_per):
                t = time.perf_counter()
                plan = solve(inst, SolveParams(surrogate=surrogate, seed=r, time_limit=time_limit))
                runs.append(time.perf_counter() - t)
            times.append(statistics.median(runs))
            costs.append(plan.cost)
            objs.append(plan.objective)
            complete += plan.status == "complete"
            valid += not validate_plan(plan)
            st = plan.stats["stages"]
            legs += st["router"]["legs"]
            hits += st["router"]["cache_hits"]
            replans += st["feedback"]["replans"]
            for k in stage:
                stage[k].append(st[k]["seconds"])
        hit_rate = hits / max(1, legs + hits)
        meds = "/".join(f"{statistics.median(v):.2f}" for v in stage.values())
        print(
            f"{surrogate:9} {statistics.median(times):9.3f} {max(times):8.3f} {statistics.mean(costs):10.2f} "
            f"{statistics.mean(objs):10.2f} {complete:>5}/{len(instances)} {valid:>3}/{len(instances)} "
            f"{hit_rate:9.1%} {replans:8d} {meds:>34}"
        )


def _rss_mb() -> float:
    """Resident memory of this process (Linux), MB; NaN elsewhere."""
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6
    except (OSError, ValueError):
        return float("nan")


if __name__ == "__main__":
    main()
