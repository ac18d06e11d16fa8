"""Stop once a full schedule has stood as the incumbent for some seconds (paper, "Sequencer":
"stopped when no new incumbent arrives for a quarter of a second")."""

from __future__ import annotations

import time

from ...errors import ParamError
from .criteria import Progress


class StallTime:
    def __init__(self, seconds: float):
        if not seconds > 0:
            raise ParamError("stall_seconds", seconds, "must be positive")
        self.seconds = seconds

    def __call__(self, progress: Progress) -> bool:
        return progress.full and time.perf_counter() - progress.improved_time >= self.seconds
