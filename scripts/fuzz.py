"""Fuzz `solve` and `validate`: thousands of random instances and thousands of mutated plans.

    .venv/bin/python scripts/fuzz.py --examples 2000 --mutations 20000 --jobs 2 --out fuzz-failures/

Solve: random valid instances (tests/strategies.py, the property of tests/test_properties.py),
drawn deterministically from `--seed`, each solved with a fixed iteration budget in one of
`--jobs` worker processes, then checked (validator, status, partition of the waypoints, reasons
for unassigned waypoints, JSON round trip). A solve that raises is a crash; one that takes longer
than `--hang` seconds is a hang.

Validate: mutations of valid plans (tests/test_validate_fuzz.py). Each breaking mutation breaks
one rule of the contract by a clear margin and must be rejected (`PlanError` from the reader or
at least one violation); junk mutations (any node replaced by an odd JSON value) and numeric
noise must never make the reader raise anything but `PlanError`, nor the validator anything.

Prints the counts and every kind of failure, saves each failing instance or plan under --out,
and exits 1 when anything failed.
"""

from __future__ import annotations

import argparse
import collections
import copy
import json
import multiprocessing
import random
import re
import signal
import sys
import time
import traceback
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT))

from hypothesis import HealthCheck, Phase, given, settings  # noqa: E402
from hypothesis import seed as hypothesis_seed  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from strategies import check_plan, instance_dicts, scaled_instance_dicts, to_yaml  # noqa: E402

from wamp_cli.files import instance_from_data  # noqa: E402
from wamp_cli.planner import SolveParams, solve  # noqa: E402

FIXED = {"surrogate": "greedy", "sequencer": "auto", "timetable": "lp", "seed": 0}


class _Hang(Exception):
    pass


def _alarm(_signum: int, _frame: Any) -> None:
    raise _Hang()


# ----------------------------------------------------------------------------- solve


def draw_instances(args: argparse.Namespace) -> list[tuple[dict, dict]]:
    """`args.examples` (instance, solver parameters) pairs, the same for the same seed."""
    make = scaled_instance_dicts if args.scaled else instance_dicts
    kw: dict[str, Any] = {"max_vehicles": args.max_vehicles, "max_waypoints": args.max_waypoints}
    if args.no_starts_in_keepouts and not args.scaled:
        kw["starts_in_keepouts"] = False
    params = st.fixed_dictionaries({
        "surrogate": st.sampled_from(["min", "greedy", "lp"]),
        "sequencer": st.sampled_from(["auto", "tabu", "pyvrp", "nn"]),
        "timetable": st.sampled_from(["lp", "greedy"]),
        "seed": st.integers(0, 1000),
    }) if args.vary_params else st.just(FIXED)
    drawn: list[tuple[dict, dict]] = []

    @settings(max_examples=args.examples, deadline=None, database=None, phases=[Phase.generate],
              suppress_health_check=list(HealthCheck))
    @given(make(**kw), params)
    @hypothesis_seed(args.seed)
    def collect(data: dict, extra: dict) -> None:
        drawn.append((data, extra))

    collect()
    return drawn


def _solve_one(job: tuple[int, dict, dict, int, float]) -> dict[str, Any]:
    """Solve and check one instance (in a worker process)."""
    n, data, extra, max_iterations, hang = job
    inst = instance_from_data(data)
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, hang)
    t0 = time.perf_counter()
    try:
        plan = solve(inst, SolveParams(max_iterations=max_iterations, time_limit=5, **extra))
    except _Hang:
        return {"n": n, "kind": "hang", "text": f"solve took over {hang} s"}
    except Exception as exc:  # noqa: BLE001 - a crash is the finding
        return {"n": n, "kind": "crash", "text": traceback.format_exc(), "key": f"crash {type(exc).__name__}: {str(exc)[:80]}"}
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    dt = time.perf_counter() - t0
    problems = check_plan(inst, plan)
    out = {"n": n, "seconds": dt, "status": plan.status, "waypoints": len(inst.waypoints)}
    if not problems:
        return {**out, "kind": "ok"}
    invalid = [p for p in problems if p.startswith(("violation", "structure", "roundtrip"))]
    return {**out, "kind": "invalid" if invalid else "reason", "text": "\n".join(problems), "problems": problems}


def fuzz_solve(args: argparse.Namespace, save) -> int:
    t_start = time.perf_counter()
    drawn = draw_instances(args)
    jobs = [(n, data, extra, args.max_iterations, args.hang) for n, (data, extra) in enumerate(drawn)]
    counts: collections.Counter[str] = collections.Counter()
    kinds: collections.Counter[str] = collections.Counter()
    statuses: collections.Counter[str] = collections.Counter()
    slowest = (0.0, -1)
    ctx = multiprocessing.get_context("fork")
    with ctx.Pool(args.jobs, maxtasksperchild=200) as pool:
        for res in pool.imap_unordered(_solve_one, jobs, chunksize=4):
            counts["examples"] += 1
            counts[res["kind"]] += 1
            if counts["examples"] % 100 == 0:
                print(f"  ... {counts['examples']}/{len(jobs)} solved, {counts['examples'] - counts['ok']} failed",
                      file=sys.stderr, flush=True)
            if "status" in res:
                statuses[res["status"]] += 1
                if res["seconds"] > slowest[0]:
                    slowest = (res["seconds"], res["n"])
            if res["kind"] == "ok":
                continue
            data, extra = drawn[res["n"]]
            save(f"solve-{res['kind']}", to_yaml(data), f"solve params: {extra}\n{res['text']}")
            if res["kind"] in ("crash", "hang"):
                kinds[res.get("key", res["kind"])] += 1
            for p in res.get("problems", []):
                m = re.search(r"\[([a-z-]+)\]$", p)
                kinds[f"violation [{m.group(1)}]" if (p.startswith("violation") and m) else _kind(p)] += 1
    total = time.perf_counter() - t_start
    print("solve fuzz")
    print(f"  examples:      {counts['examples']}  (drawn with seed {args.seed}; max_iterations {args.max_iterations})")
    print(f"  ok:            {counts['ok']}")
    print(f"  crashes:       {counts['crash']}")
    print(f"  hangs:         {counts['hang']}  (over {args.hang:g} s)")
    print(f"  invalid plans: {counts['invalid']}")
    print(f"  bad reasons:   {counts['reason']}  (valid plans whose unassigned reasons are missing or wrong)")
    print(f"  seconds:       {total:.1f} on {args.jobs} jobs  (slowest solve {slowest[0]:.2f} s)")
    print("  statuses:      " + ", ".join(f"{k} {n}" for k, n in statuses.most_common()))
    if kinds:
        print("  failure kinds:")
        for k, n in kinds.most_common():
            print(f"    {n:5d}  {k}")
    return counts["crash"] + counts["hang"] + counts["invalid"] + counts["reason"]


def _kind(problem: str) -> str:
    """A failure message with ids and numbers blanked, to count failures by kind."""
    text = re.sub(r"\b(?:uav|w)\d+\b", "ID", problem)
    return re.sub(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?", "N", text)[:140]


# ----------------------------------------------------------------------------- validate


def fuzz_validate(args: argparse.Namespace, save) -> int:
    import test_validate_fuzz as vf  # the mutations, shared with the CI test

    t_start = time.perf_counter()
    bases = vf.make_bases()
    names = sorted(bases)
    kinds = sorted(vf.BREAKING)
    rng = random.Random(f"fuzz-validate-{args.seed}")
    applied: collections.Counter[str] = collections.Counter()
    accepted: collections.Counter[str] = collections.Counter()
    crashes: collections.Counter[str] = collections.Counter()
    n_breaking = args.mutations * 3 // 4
    attempts = 0
    while sum(applied.values()) < n_breaking and attempts < 20 * n_breaking:
        kind = kinds[attempts % len(kinds)]
        name = names[(attempts // len(kinds)) % len(names)]
        attempts += 1
        d = copy.deepcopy(bases[name])
        try:
            vf.BREAKING[kind](rng, d)
        except vf.Skip:
            continue
        applied[kind] += 1
        try:
            ok, _how = vf.rejected(d)
        except Exception as exc:  # noqa: BLE001 - the validator must never raise
            crashes[f"{kind}: {type(exc).__name__}: {str(exc)[:80]}"] += 1
            save(f"validate-crash-{kind}", json.dumps(d, indent=1), traceback.format_exc())
            continue
        if not ok:
            accepted[kind] += 1
            save(f"validate-accepted-{kind}", json.dumps(d, indent=1), f"{name}: mutation {kind} was accepted")
    # Junk and noise: any outcome but a crash.
    n_junk = args.mutations - sum(applied.values())
    junk_crashes = 0
    for i in range(n_junk):
        name = names[i % len(names)]
        d = copy.deepcopy(bases[name])
        if i % 2:
            paths = [p for p in vf._leaves(d) if p and p[0] not in ("stats", "solver")]
            p = rng.choice(paths)
            vf._set(d, p, copy.deepcopy(rng.choice(vf.JUNK)))
            what = f"junk {'.'.join(map(str, p))}"
        else:
            nums = [p for p in vf._leaves(d) if p and isinstance(vf._get(d, p), (int, float))
                    and not isinstance(vf._get(d, p), bool)]
            for p in rng.sample(nums, min(len(nums), rng.randint(1, 3))):
                vf._set(d, p, vf._get(d, p) * (1 + vf._sign(rng) * 10.0 ** rng.uniform(-9, -1)))
            what = "noise"
        why = vf._never_crashes(d)
        if why:
            junk_crashes += 1
            crashes[f"{what.split(' ')[0]}: {why[:100]}"] += 1
            save("validate-crash-junk", json.dumps(d, indent=1), f"{what}: {why}")
    total = time.perf_counter() - t_start
    print("validate fuzz")
    print(f"  mutated plans: {sum(applied.values()) + n_junk}  ({len(bases)} valid bases)")
    print(f"  breaking:      {sum(applied.values())} over {len(kinds)} kinds, {sum(accepted.values())} accepted "
          f"(must be 0), {sum(applied.values()) - sum(accepted.values())} rejected")
    print(f"  junk/noise:    {n_junk}, {junk_crashes} crashes (must be 0)")
    print(f"  crashes:       {sum(crashes.values())}")
    print(f"  seconds:       {total:.1f}")
    thin = [k for k in kinds if applied[k] < 5]
    if thin:
        print(f"  kinds applied fewer than 5 times: {', '.join(thin)}")
    for k, n in accepted.most_common():
        print(f"    {n:5d}  accepted: {k}")
    for k, n in crashes.most_common():
        print(f"    {n:5d}  crash: {k}")
    return sum(accepted.values()) + sum(crashes.values())


# ----------------------------------------------------------------------------- main


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--examples", type=int, default=2000, help="random instances to solve (0: none)")
    ap.add_argument("--mutations", type=int, default=20000, help="mutated plans to validate (0: none)")
    ap.add_argument("--jobs", type=int, default=2, help="worker processes for the solves")
    ap.add_argument("--out", type=Path, default=Path("fuzz-failures"))
    ap.add_argument("--seed", type=int, default=0, help="seed for drawing instances and mutations")
    ap.add_argument("--max-iterations", type=int, default=30)
    ap.add_argument("--hang", type=float, default=60.0, help="seconds after which a solve counts as hung")
    ap.add_argument("--max-vehicles", type=int, default=4)
    ap.add_argument("--max-waypoints", type=int, default=15)
    ap.add_argument("--scaled", action="store_true", help="rescale distances, times and costs (1e-3 .. 1e5)")
    ap.add_argument("--no-starts-in-keepouts", action="store_true",
                    help="draw no keep-outs over vehicle starts (vehicles that cannot fly at all)")
    ap.add_argument("--vary-params", action="store_true",
                    help="also draw surrogate, sequencer, timetable and seed (default: the test's fixed parameters)")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error("--jobs must be positive")

    saved = collections.Counter()

    def save(kind: str, text: str, comment: str) -> None:
        args.out.mkdir(parents=True, exist_ok=True)
        saved[kind] += 1
        if saved[kind] > 50:
            return  # enough examples of one kind
        stem = args.out / f"{kind}-{saved[kind]:04d}"
        if kind.startswith("solve"):  # the instance, with the failure as a comment
            head = "\n".join(f"# {line}" for line in comment.splitlines())
            stem.with_suffix(".yaml").write_text(head + "\n" + text, encoding="utf-8")
        else:  # the plan as it was fed to the reader, and what went wrong beside it
            stem.with_suffix(".json").write_text(text, encoding="utf-8")
            stem.with_suffix(".txt").write_text(comment + "\n", encoding="utf-8")

    t0 = time.perf_counter()
    failed = 0
    if args.mutations > 0:
        failed += fuzz_validate(args, save)
    if args.examples > 0:
        failed += fuzz_solve(args, save)
    print(f"total: {failed} failures in {time.perf_counter() - t0:.1f} s" + (f"; saved under {args.out}/" if saved else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
