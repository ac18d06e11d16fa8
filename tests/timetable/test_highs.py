"""The HiGHS wrapper."""

from __future__ import annotations


def test_highs_prints_nothing_on_standard_output():
    """HiGHS prints a banner when a solver is made; `wamp solve -o -` writes the plan to
    standard output, so a fresh process solving an LP timetable must print nothing there."""
    import subprocess
    import sys

    code = (
        "from wamp_cli.timetable.highs import run_highs\n"
        "import numpy as np\n"
        "i4 = np.int32\n"
        "st, x, msg = run_highs(np.array([1.0, -1.0]), np.zeros(2), np.array([np.inf, 2.0]), np.array([3.0]),"
        " np.array([0, 1, 2], i4), np.array([0, 0], i4), np.array([1.0, 1.0]), 1e-9)\n"
        "import sys; sys.stderr.write(f'{st.name} {x.tolist()}')\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout == ""
    assert out.stderr.startswith("OPTIMAL [0.0, 2.0]")
