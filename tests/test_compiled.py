"""The compiled kernels' one-time costs stay out of solves."""

import os
import subprocess
import sys
import textwrap
import time

import numpy as np

from wamp_cli import compiled
from wamp_cli.generate.planted import planted
from wamp_cli.planner import SolveParams, solve


def test_after_load_a_solve_runs_without_numba():
    # In a fresh process: the extension built ahead of time holds exactly the types a solve passes
    # (a kernel called with other types would go to Numba's JIT, and compile inside the solve's
    # time), so a solve never imports Numba.
    script = textwrap.dedent("""
        import sys
        from wamp_cli import compiled
        from wamp_cli.generate.planted import planted
        from wamp_cli.planner import SolveParams, solve
        compiled.load()
        assert compiled.mode() == "aot", compiled.mode()
        inst, _ = planted(2, 8, 3)
        assert inst.relative and any(w.window[1] is not None for w in inst.waypoints)
        for surrogate in ("min", "greedy", "lp"):
            plan = solve(inst, SolveParams(surrogate=surrogate, max_iterations=60))
            assert plan.status == "complete", plan.status
        assert not compiled.fallbacks, dict(compiled.fallbacks)
        assert "numba" not in sys.modules and "llvmlite" not in sys.modules
        # Each kernel the solver calls from Python was built for exactly one type signature.
        built = {k.__name__: len(k.signatures) for k in compiled.kernels()}
        assert all(built[k] == 1 for k in ("_buckets", "_heap", "_dense", "_words", "_greedy", "_forward", "_check",
                                           "route_legs", "lp_model", "arrivals", "_chain_all")), built
        print("ok")
    """)
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr[-2000:]


def test_other_types_go_to_numbas_jit():
    # The extension would misread arguments of other types: the call is checked and handed to
    # Numba's JIT, which compiles the kernel and those it calls (`_turn`) for those types.
    compiled.load()
    words = next(k for k in compiled.kernels() if k.__module__ == "wamp_cli.geometry.dubins" and k.__name__ == "_words")
    before = compiled.fallbacks[words.name]
    heading0, heading1 = np.array([0.3, 2.0]), np.array([1.0, -2.5])
    args = [np.array([4.0, -1.0]), np.array([1.5, 3.0]), heading0, heading1, np.sin(heading0), np.cos(heading0),
            np.sin(heading1), np.cos(heading1)]  # fmt: skip
    out64 = np.empty((2, 6, 3))
    words(*args, out64)
    assert compiled.fallbacks[words.name] == before  # the types the extension was built for
    out32 = np.empty((2, 6, 3), np.float32)
    words(*[a.astype(np.float32) for a in args], out32)
    if compiled.mode() == "aot":
        assert compiled.fallbacks[words.name] == before + 1
    finite = np.isfinite(out64)
    assert np.array_equal(finite, np.isfinite(out32)) and finite.any()
    assert np.allclose(out32[finite], out64[finite], atol=1e-4)
    # A strided view (what the extension would read as contiguous): the JIT too, the same numbers.
    strided = np.empty((2, 2))
    strided[:, 0] = args[0]
    out = np.empty((2, 6, 3))
    words(strided[:, 0], *args[1:], out)
    if compiled.mode() == "aot":
        assert compiled.fallbacks[words.name] == before + 2
    assert np.array_equal(np.isfinite(out), finite) and np.array_equal(out[finite], out64[finite])


def test_wamp_kernels_jit_runs_numbas_jit():
    # WAMP_KERNELS=jit: no extension is opened; the first call decides, and compiles with Numba.
    script = textwrap.dedent("""
        import sys
        import numpy as np
        from wamp_cli import compiled
        words = next(k for k in compiled.kernels() if k.__name__ == "_words")
        out = np.empty((1, 6, 3))
        h = np.array([0.5])
        words(np.array([3.0]), np.array([1.0]), h, h, np.sin(h), np.cos(h), np.sin(h), np.cos(h), out)
        assert compiled.mode() == "jit" and "numba" in sys.modules
        print(round(float(np.nanmin(out[0, :, 1])), 6))
    """)
    env = {**os.environ, "WAMP_KERNELS": "jit"}
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300, env=env)
    assert out.returncode == 0, out.stderr[-2000:]
    assert float(out.stdout.strip()) > 0.0  # a straight piece of some word between the two poses


def test_without_a_compiler_numbas_jit_runs_and_says_so_once(tmp_path):
    # No compiler: the kernels run under Numba's JIT; one line on standard error says so, the
    # first time only (the reason is kept beside where the extension would be).
    script = textwrap.dedent("""
        import numpy as np
        from wamp_cli import compiled
        words = next(k for k in compiled.kernels() if k.__name__ == "_words")
        out = np.empty((1, 6, 3))
        h = np.array([0.5])
        words(np.array([3.0]), np.array([1.0]), h, h, np.sin(h), np.cos(h), np.sin(h), np.cos(h), out)
        print(compiled.mode())
    """)
    env = {**os.environ, "WAMP_KERNELS_DIR": str(tmp_path), "CC": "/nonexistent/cc", "CXX": "/nonexistent/c++",
           "PATH": str(tmp_path)}  # fmt: skip
    env.pop("WAMP_KERNELS", None)
    first = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300, env=env)
    assert first.returncode == 0 and first.stdout.strip() == "jit", first.stderr[-2000:]
    lines = first.stderr.strip().splitlines()
    assert len(lines) == 1 and "Numba's JIT runs them instead" in lines[0] and "compiler" in lines[0], lines
    assert list(tmp_path.glob("kernels_*.failed"))
    again = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300, env=env)
    assert again.returncode == 0 and again.stdout.strip() == "jit" and again.stderr.strip() == "", again.stderr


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
