"""Stop after a number of iterations: work done, the same on any machine."""

from __future__ import annotations

from ...errors import ParamError
from .criteria import Progress


class MaxIterations:
    def __init__(self, max_iterations: int):
        if max_iterations < 0:
            raise ParamError("max_iterations", max_iterations, "must be >= 0")
        self.max_iterations = max_iterations

    def __call__(self, progress: Progress) -> bool:
        return progress.iteration >= self.max_iterations
