"""Cooperative stop on SIGINT / SIGTERM: the solve finishes its current step and answers.

`wamp solve` installs `handle_signals()`; a signal then only sets a flag. The sequencer's
stopping rule, the planner loop (between stages and between vehicles) read `requested()`, so an
interrupted solve keeps the incumbent it has and returns the best plan it can assemble at once
(routed prefixes, as at the time limit), or raises `Interrupted` when no plan exists yet. The
command line then writes what it got and exits 128 + the signal number (130 for SIGINT, 143
for SIGTERM). A second signal is not caught: it ends the process at once.
"""

from __future__ import annotations

import signal
from collections.abc import Iterator
from contextlib import contextmanager

_signal: int | None = None


class Interrupted(Exception):
    """A signal arrived before any plan existed."""

    def __init__(self, signum: int, stage: str):
        super().__init__(f"interrupted by {signal.Signals(signum).name} during {stage}: no plan had been found yet")
        self.signum = signum


def requested() -> int | None:
    """The signal number that asked the solve to stop, or None."""
    return _signal


def request(signum: int) -> None:
    """Ask the running solve to stop (what the signal handler does; tests call it directly)."""
    global _signal
    _signal = signum


def reset() -> None:
    global _signal
    _signal = None


def _handler(signum: int, _frame: object) -> None:
    request(signum)
    # The next signal of either kind is not caught: a user pressing Ctrl-C twice means it.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


@contextmanager
def handle_signals() -> Iterator[None]:
    """Within the block, SIGINT and SIGTERM request a stop instead of killing the process."""
    reset()
    old = {s: signal.signal(s, _handler) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)
