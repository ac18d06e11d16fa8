"""The bench's values: one row per solve, one summary per (group, surrogate)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

STAGES = ("precompute", "sequencer", "timetable", "router")


@dataclass(frozen=True)
class BenchRow:
    """One instance solved with one surrogate. Floats are NaN where there is no number."""

    instance: str  # path relative to the benched folder
    group: str
    surrogate: str
    waypoints: int | None  # None when the instance could not be read
    vehicles: int | None
    status: str  # complete | partial | infeasible | error
    valid: bool
    violations: int
    cost: float
    objective: float
    seconds: float
    precompute_s: float
    sequencer_s: float
    timetable_s: float
    router_s: float
    error: str = ""  # why there is no plan ("" if none)
    makespan: float = math.nan
    unassigned: int | None = None
    violation: str = ""  # the first violation, "" if none

    def to_dict(self) -> dict[str, Any]:
        return {k: jsonable(v) for k, v in asdict(self).items()}


@dataclass(frozen=True)
class GroupSummary:
    """The rows of one (group, surrogate). `*_ci` are 95% half-widths (NaN with n < 2)."""

    group: str
    surrogate: str
    n: int  # rows
    waypoints: float  # mean over rows whose instance was read
    vehicles: float
    time_n: int  # rows with a plan: the time statistics
    time_mean: float
    time_ci: float
    cost_n: int  # valid complete plans: the cost and objective statistics
    cost_mean: float
    cost_ci: float
    objective_mean: float
    objective_ci: float
    complete: int  # valid and complete
    not_valid: int  # invalid plans and errors
    errors: int

    def to_dict(self) -> dict[str, Any]:
        return {k: jsonable(v) for k, v in asdict(self).items()}


def jsonable(v: Any) -> Any:
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v
