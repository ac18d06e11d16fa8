"""Stop when a signal asked the solve to stop (`wamp_cli.interrupt`)."""

from __future__ import annotations

from ... import interrupt
from .criteria import Progress


class Interrupted:
    def __call__(self, progress: Progress) -> bool:
        return interrupt.requested() is not None
