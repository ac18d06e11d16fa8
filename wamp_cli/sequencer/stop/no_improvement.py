"""Stop once a full schedule has stood as the incumbent for a number of iterations, or a
schedule short of full for PARTIAL_FACTOR times as many.

A search that cannot schedule everything (windows that exclude each other, say) would otherwise
run to its iteration cap or the time limit; the longer wait leaves the ejection kicks, which
are what gets the last waypoints in, time to work where a full schedule exists.
"""

from __future__ import annotations

from ...errors import ParamError
from .criteria import Progress

PARTIAL_FACTOR = 10


class NoImprovement:
    def __init__(self, iterations: int):
        if iterations < 1:
            raise ParamError("stall_iterations", iterations, "must be at least 1")
        self.iterations = iterations

    def __call__(self, progress: Progress) -> bool:
        stalled = progress.iteration - progress.improved_at
        return stalled >= (self.iterations if progress.full else PARTIAL_FACTOR * self.iterations)
