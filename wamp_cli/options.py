"""The choices a solve is made of, as enums shared by the command line, the parameters and bench.

Each is a `StrEnum`, so a value compares equal to its name (`Surrogate.GREEDY == "greedy"`) and
typer lists exactly these values in `--help` and in its usage errors.
"""

from __future__ import annotations

from enum import StrEnum


class Surrogate(StrEnum):
    """The sequencer's estimate of a schedule's cost (paper, "Sequencer")."""

    MIN = "min"
    GREEDY = "greedy"
    LP = "lp"


class SequencerMethod(StrEnum):
    """The tabu search of the paper; PyVRP's search on the VRPTW part, refined by the tabu search;
    2-opt and Or-opt on each route of a problem without windows (`sequencer.tour`), refined by
    the tabu search; the nearest-neighbour baseline; or `auto`, whichever of the first three
    suits the instance (`sequencer.choose_method`)."""

    AUTO = "auto"
    TABU = "tabu"
    PYVRP = "pyvrp"
    TOUR = "tour"
    NN = "nn"


class TimetableMethod(StrEnum):
    """How the final timetable is made: the paper's LP (HiGHS), or its greedy technique."""

    LP = "lp"
    GREEDY = "greedy"


class PlannerMethod(StrEnum):
    """The staged planner, or the paper's unified A* baseline."""

    WAMP = "wamp"
    ASTAR = "astar"


class StopRule(StrEnum):
    """When the sequencer stops: on work done (repeatable), or on the paper's clock."""

    WORK = "work"
    CLOCK = "clock"


class Stopped(StrEnum):
    """What ended a search: its work budget, the paper's clock rule (a stall in seconds), the
    time limit, or a signal."""

    WORK = "work"
    STALL = "stall"
    TIME_LIMIT = "time_limit"
    INTERRUPTED = "interrupted"


class FreeRate(StrEnum):
    """What waiting costs: the cheapest cost rate a loop near the leg flies at
    (`Estimates.loiter`), the cost field's base rate on every leg, or nothing (the paper's
    free time)."""

    LOCAL = "local"
    BASE = "base"
    ZERO = "zero"

    def rate(self, base: float) -> float:
        """The free rate the stages multiply by each leg's wait factor."""
        return 0.0 if self is FreeRate.ZERO else float(base)


def one_of(enum: type[StrEnum]) -> str:
    """"min, greedy, lp": the values of `enum`, for messages."""
    return ", ".join(e.value for e in enum)
