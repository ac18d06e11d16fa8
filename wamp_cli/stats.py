"""The plan's `stats`: seconds per stage and what each stage did (docs/formats.md)."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .fly import FlightLog
from .options import Stopped


@dataclass
class SolveStats:
    """Per-stage seconds and counters of one solve, written under the plan's `stats`."""

    started: float = field(default_factory=time.perf_counter)
    precompute_seconds: float = 0.0
    sequencer_seconds: float = 0.0
    assemble_seconds: float = 0.0
    precompute_info: dict[str, Any] = field(default_factory=dict)
    iterations: int = 0
    evaluations: int = 0
    sequencer_runs: int = 0
    surrogate_objective: float | None = None
    # What the final routes' chained turns add to their cost (`sequencer.turns.ChainedTurns`),
    # which the surrogate leaves out: surrogate_objective + turn_cost estimates the plan.
    turn_cost: float | None = None
    stopped: list[Stopped] = field(default_factory=list)  # what ended each run of the sequencer
    flights: FlightLog = field(default_factory=FlightLog)  # the timetable's and router's counts
    replans: int = 0
    replan: dict[str, Any] | None = None  # what a re-plan from an earlier plan changed (`replan`)
    restarts: int = 0
    dropped: int = 0
    alternatives: int = 0  # the sequencer's runners-up flown besides its answer (`Planner._cheapest`)
    bound_ratios: list[float] = field(default_factory=list)  # each bound over its estimate

    def stopped_by(self) -> Stopped:
        """What ended the sequencer: the time limit or a signal if either cut any run short,
        else its own rule."""
        for cut in (Stopped.TIME_LIMIT, Stopped.INTERRUPTED):
            if cut in self.stopped:
                return cut
        return self.stopped[-1]

    def as_dict(self) -> dict[str, Any]:
        f = self.flights
        ratios = self.bound_ratios
        return {
            "seconds": round(time.perf_counter() - self.started, 6),
            "stages": {
                "precompute": {"seconds": round(self.precompute_seconds, 6), **self.precompute_info},
                "sequencer": {
                    "seconds": round(self.sequencer_seconds, 6),
                    "iterations": self.iterations,
                    "evaluations": self.evaluations,
                    "runs": self.sequencer_runs,
                    "surrogate_objective": self.surrogate_objective,
                    "turn_cost": self.turn_cost,
                    "stopped": self.stopped_by().value if self.stopped else None,
                },
                "timetable": {
                    "seconds": round(f.timetable_seconds, 6),
                    "lp_solves": f.lp_solves,
                    "objective": f.timetable_objective,
                },
                "router": {
                    "seconds": round(f.router_seconds, 6),
                    "legs": f.legs,
                    "cache_hits": f.cache_hits,
                    "failures": f.failures,
                },
                "feedback": {
                    "replans": self.replans,
                    "restarts": self.restarts,
                    "dropped": self.dropped,
                    "alternatives": self.alternatives,
                    "bounds": len(ratios),
                    "bound_over_estimate_median": round(float(np.median(ratios)), 4) if ratios else None,
                },
                "assemble": {"seconds": round(self.assemble_seconds, 6)},
            },
            **({} if self.replan is None else {"replan": self.replan}),
        }
