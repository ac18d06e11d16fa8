"""Stop once a full schedule has stood as the incumbent for a number of iterations."""

from __future__ import annotations

from ...errors import ParamError
from .criteria import Progress


class NoImprovement:
    def __init__(self, iterations: int):
        if iterations < 1:
            raise ParamError("stall_iterations", iterations, "must be at least 1")
        self.iterations = iterations

    def __call__(self, progress: Progress) -> bool:
        return progress.full and progress.iteration - progress.improved_at >= self.iterations
