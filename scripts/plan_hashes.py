"""Hashes of deterministic plans, to show that a change leaves every plan as it was.

Solves each instance of the given sets with an iteration budget (so no clock changes the plan)
for each seed, removes what may differ between two runs of the same code (`stats`, the
timings, and `solver.version`), and prints one SHA-256 per plan. Run it at two commits and
compare the outputs:

    python scripts/plan_hashes.py --out /tmp/before.json          # at the old commit
    python scripts/plan_hashes.py --compare /tmp/before.json      # at the new one

`--compare` exits 1 and lists the plans that differ.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SETS = ("application", "planted", "scaling")


def plan_hash(plan_json: str) -> str:
    doc = json.loads(plan_json)
    doc.pop("stats", None)
    (doc.get("solver") or {}).pop("version", None)
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sets", default=",".join(SETS), help="instance folders under instances/")
    ap.add_argument("--seeds", default="0,1")
    ap.add_argument("--iterations", type=int, default=300)
    ap.add_argument("--out", help="write the hashes here (JSON)")
    ap.add_argument("--compare", help="hashes written by an earlier run; exit 1 when any differs")
    args = ap.parse_args()

    from wamp_cli.files import load_instance, plan_to_json
    from wamp_cli.planner import solve

    hashes: dict[str, str] = {}
    t0 = time.perf_counter()
    for name in args.sets.split(","):
        for path in sorted((ROOT / "instances" / name).glob("*.yaml")):
            inst = load_instance(path)
            for seed in (int(s) for s in args.seeds.split(",")):
                plan = solve(inst, seed=seed, max_iterations=args.iterations)
                key = f"{name}/{path.stem} seed {seed}"
                hashes[key] = plan_hash(plan_to_json(plan))
                print(f"{hashes[key][:16]}  {key}  {plan.status} {plan.objective:.6f}", flush=True)
    print(f"{len(hashes)} plans in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    if args.out:
        Path(args.out).write_text(json.dumps(hashes, indent=1) + "\n")
    if args.compare:
        old = json.loads(Path(args.compare).read_text())
        differ = sorted(k for k in hashes if hashes[k] != old.get(k))
        for k in differ:
            print(f"differs: {k}  {old.get(k, '-')[:16]} -> {hashes[k][:16]}")
        print(f"{len(hashes) - len(differ)} of {len(hashes)} plans identical")
        return 1 if differ else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
