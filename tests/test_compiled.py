"""The compiled kernels' one-time costs stay out of solves."""

import subprocess
import sys
import textwrap
import time

from wamp_cli import compiled
from wamp_cli.generate.planted import planted
from wamp_cli.planner import SolveParams, solve


def test_after_load_a_solve_compiles_nothing_new():
    # In a fresh process: what `load()` prepared must be exactly the types a solve passes (a
    # kernel called with other types would compile again, inside the solve's time).
    script = textwrap.dedent("""
        from wamp_cli import compiled
        from wamp_cli.generate.planted import planted
        from wamp_cli.planner import SolveParams, solve
        compiled.load()
        before = {k.py_func.__name__: len(k.signatures) for k in compiled.dispatchers()}
        inst, _ = planted(2, 8, 3)
        assert inst.relative and any(w.window[1] is not None for w in inst.waypoints)
        for surrogate in ("min", "greedy", "lp"):
            plan = solve(inst, SolveParams(surrogate=surrogate, max_iterations=60))
            assert plan.status == "complete", plan.status
        after = {k.py_func.__name__: len(k.signatures) for k in compiled.dispatchers()}
        new = {k: after[k] - before[k] for k in after if after[k] != before[k]}
        assert not new, new
        # Each kernel the solver calls from Python has exactly one type signature.
        assert all(before[k] == 1 for k in ("_buckets", "_heap", "_dense", "_words", "_greedy", "_forward", "_check",
                                        "route_legs", "lp_model", "arrivals")), before
        print("ok")
    """)
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr[-2000:]


def test_load_does_its_work_once():
    compiled.load()
    again = compiled.load()
    assert again == compiled.Load(0.0, False)


def test_compiling_does_not_count_against_the_time_limit(monkeypatch):
    inst, _ = planted(1, 5, 2)
    long_ago = time.perf_counter() - 60.0  # "started" a minute ago, with a 10 s limit
    late = solve(inst, SolveParams(), started=long_ago)
    assert late.status != "complete"  # the limit had passed before the solve began
    monkeypatch.setattr(compiled, "load", lambda: compiled.Load(59.0, True))  # as if it compiled
    plan = solve(inst, SolveParams(), started=long_ago)
    assert plan.status == "complete" and plan.stats["seconds"] < 10.0


def test_a_limit_used_up_before_planning_answers_at_once():
    inst, _ = planted(2, 6, 4)
    plan = solve(inst, SolveParams(time_limit=1.0), started=time.perf_counter() - 5.0)
    assert plan.status == "infeasible" and len(plan.unassigned) == 6
    assert all("used up before planning began" in u.reason for u in plan.unassigned)
    assert plan.stats["stages"]["precompute"]["seconds"] == 0.0  # no pre-computation was started
    from wamp_cli.validate import validate_plan

    assert validate_plan(plan) == []
