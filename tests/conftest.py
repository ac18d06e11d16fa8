"""Suite-wide settings."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Warms every other module of `compiled.modules()` from the k-th: two processes share the
# one-time compile of a fresh clone, the longest step of its first solve, instead of each
# worker, and each solving subprocess started before the disk cache is written, compiling it
# all again.
WARM = """
import sys
from wamp_cli import compiled
compiled.skip_blas_check()
for module in compiled.modules()[int(sys.argv[1])::2]:
    module.warm()
"""


def pytest_configure(config):
    """Compile the Numba kernels into their disk cache before any test starts (in the xdist
    controller, or in a run without workers); where the cache is already there this only loads
    it, in about two seconds."""
    if hasattr(config, "workerinput"):
        return
    procs = [subprocess.Popen([sys.executable, "-c", WARM, str(k)], cwd=ROOT) for k in range(2)]
    for proc in procs:
        if proc.wait() != 0:
            raise RuntimeError(f"warming the compiled kernels failed (exit {proc.returncode})")


def pytest_collection_modifyitems(config, items):
    """The tests marked slow first (keeping the order otherwise): with `-n 2`, a long test that
    starts last keeps one worker busy after the other has run out of work."""
    items.sort(key=lambda item: item.get_closest_marker("slow") is None)
