"""Re-planning against cold solves, on the application set with scripted edits (issue 17).

The edits and the measures are those of `scripts/experiments/replan.py` (its module doc), the
`replan` section of `make paper`; this runs them on any folder and prints the table.

    .venv/bin/python scripts/replan_bench.py [--set instances/application] [--out results.json]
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

from experiments.replan import run_edits, summarize, table  # noqa: E402

from wamp_cli.planner import SolveParams  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", default="instances/application")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--out", default=None, help="rows and summary as JSON")
    args = ap.parse_args()
    files = sorted(Path(args.set).glob("*.yaml"))
    rows = run_edits(files, SolveParams(seed=args.seed, time_limit=args.time_limit))
    summary = summarize(rows)
    load = os.getloadavg()[0]
    print(f"\nload average {load:.2f} (1 min), seed {args.seed}, {len(files)} instances\n")
    print(table(summary))
    if args.out:
        Path(args.out).write_text(json.dumps({"load": load, "seed": args.seed, "rows": rows, "summary": summary},
                                             indent=1) + "\n")  # fmt: skip


if __name__ == "__main__":
    main()
