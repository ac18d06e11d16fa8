"""Suite-wide settings."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def pytest_configure(config):
    """Make the compiled kernels ready before any test starts (in the xdist controller, or in a
    run without workers): on a fresh clone this builds their extension (about a minute), once,
    instead of each worker and each solving subprocess started before it exists building it
    again; where it is there this only loads it."""
    if hasattr(config, "workerinput"):
        return
    proc = subprocess.run([sys.executable, "-c", "from wamp_cli import compiled; compiled.load()"], cwd=ROOT)
    if proc.returncode != 0:
        raise RuntimeError(f"making the compiled kernels ready failed (exit {proc.returncode})")


def pytest_collection_modifyitems(config, items):
    """The tests marked slow first (keeping the order otherwise): with `-n 2`, a long test that
    starts last keeps one worker busy after the other has run out of work."""
    items.sort(key=lambda item: item.get_closest_marker("slow") is None)
