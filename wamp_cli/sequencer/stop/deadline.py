"""Stop at a moment of the clock (the stage's share of the time limit)."""

from __future__ import annotations

import time

from .criteria import Progress


class Deadline:
    def __init__(self, end_time: float):
        self.end_time = end_time  # a `time.perf_counter()` value

    def __call__(self, progress: Progress) -> bool:
        return time.perf_counter() >= self.end_time
