"""Does `wamp solve --time-limit S` answer within S? Wall-clock overshoot and peak memory.

Each run is a fresh `wamp solve` process, timed from spawn to exit, so the figure includes
Python's start-up, imports and loading: everything a user waits for. Peak memory is the
child's maximum resident set size (`os.wait4`). Medians over `--runs` runs per instance and
limit; the worst run is printed too.

    .venv/bin/python scripts/time_limit.py                       # application set + large instance
    .venv/bin/python scripts/time_limit.py --limits 1,2,5 --runs 3 instances/application/*.yaml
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
DEFAULT = sorted((ROOT / "instances" / "application").glob("*.yaml"))[:5] + sorted(
    (ROOT / "instances" / "large").glob("*.yaml")
)


def run_once(instance: Path, limit: float) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "plan.json"
        cmd = [sys.executable, "-m", "wamp_cli", "solve", str(instance), "-o", str(out),
               "--time-limit", f"{limit:g}"]
        t0 = time.perf_counter()
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=ROOT)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - t0
        err = proc.stderr.read().decode() if proc.stderr else ""
        proc.stderr.close()
        code = os.waitstatus_to_exitcode(status)
        plan = json.loads(out.read_text()) if out.exists() else None
    return {
        "wall": wall,
        "code": code,
        "rss_mb": usage.ru_maxrss / 1024.0,  # Linux: kilobytes
        "status": plan["status"] if plan else None,
        "unassigned": len(plan["unassigned"]) if plan else None,
        "solver_seconds": plan["stats"]["seconds"] if plan else None,
        "error": err.strip().splitlines()[-1] if code not in (0, 1) and err.strip() else "",
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("instances", nargs="*", type=Path, default=DEFAULT)
    ap.add_argument("--limits", default="1,2,10", help="time limits in seconds, comma separated")
    ap.add_argument("--runs", type=int, default=3)
    args = ap.parse_args()
    limits = [float(x) for x in args.limits.split(",")]
    print(f"{'instance':40} {'limit':>5} {'median s':>8} {'worst s':>8} {'over med':>8} "
          f"{'over max':>8} {'peak MB':>8}  status (unassigned)")
    overs: list[float] = []
    for inst in args.instances:
        for limit in limits:
            runs = [run_once(inst, limit) for _ in range(args.runs)]
            walls = [r["wall"] for r in runs]
            over = [w - limit for w in walls]
            overs += over
            states = ", ".join(f"{r['status']} ({r['unassigned']})" if r["status"] else f"exit {r['code']}: {r['error']}"
                               for r in runs)
            print(f"{inst.name:40} {limit:5g} {statistics.median(walls):8.2f} {max(walls):8.2f} "
                  f"{statistics.median(over):+8.2f} {max(over):+8.2f} {max(r['rss_mb'] for r in runs):8.0f}  {states}")
            sys.stdout.flush()
    print(f"\noverall overshoot over the limit: median {statistics.median(overs):+.2f} s, "
          f"worst {max(overs):+.2f} s ({len(overs)} runs, wall clock from spawn to exit)")


if __name__ == "__main__":
    main()
