"""The options of a solve (`wamp solve`'s flags, `planner.solve`'s keywords), checked.

A leaf module: it imports no solver stage, so `wamp solve` can reject a bad option before it
loads NumPy's heavy users, Numba and the compiled kernels.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .errors import ParamError
from .model import MAX_ABS, Instance
from .options import FreeRate, SequencerMethod, StopRule, Surrogate, TimetableMethod, one_of

MAX_EFFORT = 1000.0
# What one waypoint's move to another vehicle must buy in a re-plan, as a fraction of the
# surrogate cost (`replan`).
DEFAULT_SWITCH_GAIN = 0.01


@dataclass(frozen=True)
class SolveParams:
    """Options of `wamp solve`; each checks itself (a bad value is a `ParamError`)."""

    surrogate: Surrogate | str = Surrogate.GREEDY
    sequencer: SequencerMethod | str = SequencerMethod.AUTO
    timetable: TimetableMethod | str = TimetableMethod.LP
    seed: int = 0
    time_limit: float = 10.0
    max_iterations: int | None = None
    makespan_weight: float | None = None
    cell_size: float | None = None
    max_replans: int = 30
    free_rate: FreeRate | str = FreeRate.LOCAL  # what waiting costs: the rate where it loiters, the base rate, or nothing
    parallel: bool = True  # use a free second core (pre-computation, routing); never changes the plan
    effort: float = 1.0  # scales the sequencer's work budget (sequencer.work_budget)
    stop: StopRule | str = StopRule.WORK  # the sequencer stops on work done, or on the paper's clock
    switch_gain: float = DEFAULT_SWITCH_GAIN  # re-planning: what a waypoint's change of vehicle must buy

    def __post_init__(self) -> None:
        def bad(name: str, rule: str) -> ParamError:
            return ParamError(name, getattr(self, name), rule)

        for name, kind in (("surrogate", Surrogate), ("sequencer", SequencerMethod),
                           ("timetable", TimetableMethod), ("free_rate", FreeRate), ("stop", StopRule)):  # fmt: skip
            if getattr(self, name) not in tuple(kind):
                raise bad(name, f"is not one of {one_of(kind)}")
            object.__setattr__(self, name, kind(getattr(self, name)))
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise bad("seed", "must be a whole number >= 0")
        if not (self.time_limit > 0 and math.isfinite(self.time_limit)):
            raise bad("time_limit", "must be a positive, finite number of seconds")
        if self.max_iterations is not None and self.max_iterations < 1:
            raise bad("max_iterations", "must be at least 1")
        if self.makespan_weight is not None and not (0 <= self.makespan_weight <= MAX_ABS):  # as the instance's
            raise bad("makespan_weight", f"must be a number from 0 to {MAX_ABS:g}")
        if self.cell_size is not None and not (self.cell_size > 0 and math.isfinite(self.cell_size)):
            raise bad("cell_size", "must be a positive, finite length")
        if self.max_replans < 0:
            raise bad("max_replans", "must be >= 0")
        if isinstance(self.effort, bool) or not (0 < self.effort <= MAX_EFFORT and math.isfinite(self.effort)):
            raise bad("effort", f"must be a number above 0 and at most {MAX_EFFORT:g}")
        if isinstance(self.switch_gain, bool) or not (0 <= self.switch_gain <= 1):
            raise bad("switch_gain", "must be a number from 0 to 1")


def check_cell_size(instance: Instance, cell_size: float | None) -> None:
    """A cell may be at most as large as the map (one cell covers it all)."""
    side = max(float(instance.size[0]), float(instance.size[1]))
    if cell_size is not None and cell_size > side:
        raise ParamError("cell_size", cell_size, f"is larger than the map ({instance.size[0]:g} x {instance.size[1]:g})")
