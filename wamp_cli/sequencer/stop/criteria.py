"""What a stopping criterion sees, what it is, and how criteria combine."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol


@dataclass(frozen=True)
class Progress:
    """The search so far, as a criterion sees it before each iteration."""

    iteration: int  # iterations done
    full: bool  # the incumbent schedules every waypoint some vehicle may take
    improved_at: int  # the iteration of the last new incumbent (0: the start)
    improved_time: float  # `time.perf_counter()` then


class StoppingCriterion(Protocol):
    def __call__(self, progress: Progress) -> bool:
        """True to stop before another iteration."""


class FirstOf:
    """Stops when any of its criteria does (asked in order, until one says so); `fired` is the
    criterion that stopped it (None while none has)."""

    def __init__(self, *criteria: StoppingCriterion):
        self.criteria = criteria
        self.fired: StoppingCriterion | None = None

    def __call__(self, progress: Progress) -> bool:
        for criterion in self.criteria:
            if criterion(progress):
                self.fired = criterion
                return True
        return False
