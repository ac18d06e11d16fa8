"""Re-planning against cold solves, on the application set with scripted edits (issue 17).

The edits and the measures are those of `scripts/experiments/replan.py` (its module doc), the
`replan` section of `make paper`; this runs them on any folder and prints the table.
`--shell N` also times, from spawn to exit, `wamp solve EDITED --from OLD` against a cold
`wamp solve EDITED` for the one-waypoint edits of the first N instances (fresh processes: no
kept searches), after one untimed warm-up solve.

    .venv/bin/python scripts/replan_bench.py [--set instances/application] [--out results.json] [--shell 10]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

from experiments.replan import run_edits, shell_times, summarize, table  # noqa: E402

from wamp_cli.planner import SolveParams  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", default="instances/application")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--out", default=None, help="rows and summary as JSON")
    ap.add_argument("--shell", type=int, default=0, help="also time the CLI on this many instances")
    args = ap.parse_args()
    files = sorted(Path(args.set).glob("*.yaml"))
    rows = run_edits(files, SolveParams(seed=args.seed, time_limit=args.time_limit))
    summary = summarize(rows)
    load = os.getloadavg()[0]
    print(f"\nload average {load:.2f} (1 min), seed {args.seed}, {len(files)} instances\n")
    print(table(summary))
    shell = {}
    if args.shell:
        shell = shell_times(files[: args.shell], SolveParams(seed=args.seed, time_limit=args.time_limit))
        print(f"\nfrom the shell (spawn to exit, medians over {min(args.shell, len(files))} instances, "
              f"load {os.getloadavg()[0]:.2f}):")
        for name, t in shell.items():
            print(f"  {name:14s} re-plan {t['replan']:.3f} s, cold {t['cold']:.3f} s")
    if args.out:
        Path(args.out).write_text(json.dumps({"load": load, "seed": args.seed, "rows": rows, "summary": summary,
                                              "shell": shell}, indent=1) + "\n")  # fmt: skip


if __name__ == "__main__":
    main()
