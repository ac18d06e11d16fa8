"""Benchmark: what a user waits for, from spawn to exit of fresh `wamp` processes.

Times the command line as a shell or a script runs it (Python's start-up, imports, loading the
compiled kernels, the solve, writing the plan), after one untimed warm-up solve (the one-time
compile). Prints medians and worst runs for:

- `wamp --version` (`--runs` runs);
- `wamp solve` of a one-waypoint instance (`--runs` runs);
- `wamp solve` of every instance of each `--set` folder, once per instance;
- `wamp solve` of the 16-vehicle, 200-waypoint instance of `instances/large/` (`--large-runs`).

Every solve is `--seed 0` with the default 10 s limit; each plan is checked by `wamp validate`'s
rules afterwards (untimed). The load average before and after is printed: on a busy machine
every figure is pessimistic.

    .venv/bin/python scripts/spawn_bench.py [--set instances/mission instances/application]
        [--runs 10] [--large-runs 3]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

ONE_WAYPOINT = """\
name: one-waypoint
size: [100.0, 100.0]
vehicles:
- {id: v1, start: [10.0, 10.0], heading: 0.0, speed: 1.0, turn_radius: 2.0}
waypoints:
- {id: w1, center: [60.0, 40.0], radius: 1.0}
cost: {base: 1.0, gaussians: []}
"""

def timed(args: list[str]) -> float:
    """Seconds from spawn to exit of `python -m wamp_cli ARGS`; raises if it fails."""
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "wamp_cli", *args], cwd=ROOT, capture_output=True, text=True)
    seconds = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"wamp {' '.join(args)} exited {proc.returncode}: {proc.stderr.strip()[-400:]}")
    return seconds


def solve_timed(instance: Path, tmp: Path) -> tuple[float, str, bool]:
    """Spawn-to-exit seconds of one solve, the plan's status, and whether `wamp validate` passed it."""
    out = tmp / (instance.stem + ".plan.json")
    seconds = timed(["solve", str(instance), "-o", str(out), "--seed", "0"])
    status = json.loads(out.read_text())["status"]
    check = subprocess.run([sys.executable, "-m", "wamp_cli", "validate", str(out), "--instance", str(instance)],
                           cwd=ROOT, capture_output=True)
    return seconds, status, check.returncode == 0


def summary(label: str, seconds: list[float], extra: str = "") -> None:
    print(f"{label:48} median {statistics.median(seconds):6.3f} s  worst {max(seconds):6.3f} s"
          f"  ({len(seconds)} runs){extra}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", nargs="*", default=["instances/mission", "instances/application"])
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--large-runs", type=int, default=3)
    args = ap.parse_args()

    print(f"load average at the start: {os.getloadavg()[0]:.2f}")
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        one = tmp / "one-waypoint.yaml"
        one.write_text(ONE_WAYPOINT)
        timed(["solve", str(one), "-o", str(tmp / "warm.plan.json")])  # the one-time compile
        summary("wamp --version", [timed(["--version"]) for _ in range(args.runs)])
        summary("wamp solve, one waypoint", [solve_timed(one, tmp)[0] for _ in range(args.runs)])
        for folder in args.set:
            files = sorted(p for p in (ROOT / folder).iterdir() if p.suffix in {".yaml", ".yml"})
            runs = [solve_timed(p, tmp) for p in files]
            complete = sum(status == "complete" for _, status, _ in runs)
            invalid = sum(not valid for _, _, valid in runs)
            summary(f"wamp solve, {folder}/ (each once)", [s for s, _, _ in runs],
                    f"  {complete}/{len(runs)} complete, {invalid} not valid")
        large = sorted((ROOT / "instances" / "large").glob("*.yaml"))
        if large and args.large_runs > 0:
            runs = [solve_timed(large[0], tmp) for _ in range(args.large_runs)]
            summary(f"wamp solve, {large[0].name}", [s for s, _, _ in runs],
                    f"  {sum(st == 'complete' for _, st, _ in runs)}/{len(runs)} complete")
    print(f"load average at the end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
