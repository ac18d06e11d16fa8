"""One solve of a bench: read, solve, validate, and the row that says how it went.

Top level, so that spawned worker processes can run it; every failure becomes a row.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from ..errors import WampError
from .rows import STAGES, BenchRow

SolveFn = Callable[..., Any]


@dataclass(frozen=True)
class Task:
    path: str
    instance: str
    group: str
    surrogate: str
    seed: int
    time_limit: float
    max_iterations: int | None
    solve_fn: SolveFn


def message(exc: BaseException) -> str:
    if isinstance(exc, WampError):
        return str(exc)
    text = str(exc)
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def row_for(task: Task, **kw: Any) -> BenchRow:
    base: dict[str, Any] = {
        "instance": task.instance,
        "group": task.group,
        "surrogate": task.surrogate,
        "waypoints": None,
        "vehicles": None,
        "status": "error",
        "valid": False,
        "violations": 0,
        "cost": math.nan,
        "objective": math.nan,
        "seconds": math.nan,
        **{f"{s}_s": math.nan for s in STAGES},
    }
    base.update(kw)
    return BenchRow(**base)


def stage_seconds(plan: Any) -> dict[str, float]:
    out = {}
    stages = (plan.stats or {}).get("stages", {}) if isinstance(plan.stats, dict) else {}
    for s in STAGES:
        try:
            out[f"{s}_s"] = float(stages[s]["seconds"])
        except (KeyError, TypeError, ValueError):
            out[f"{s}_s"] = math.nan
    return out


def violations_of(plan: Any, instance: Any) -> list:
    """Violations of the plan as written to a file and read back, and of the embedded instance."""
    from ..files import plan_from_data, plan_to_json
    from ..validate import Violation, instance_difference, validate_plan

    try:
        written = plan_from_data(json.loads(plan_to_json(plan)), "plan")
    except WampError as exc:
        return [Violation("unreadable", "plan", f"the plan does not survive writing and reading: {exc}")]
    out = list(validate_plan(written))
    diff = instance_difference(written.instance, instance)
    if diff:
        out.insert(0, Violation("instance", "instance", f"the plan embeds another instance: {diff}"))
    return out


def run_task(task: Task) -> BenchRow:
    """Read, solve, validate one (instance, surrogate). Top level, so worker processes can run it."""
    from ..files import load_instance
    from ..model import Plan

    try:
        inst = load_instance(task.path)
    except (Exception, SystemExit) as exc:
        return row_for(task, error=message(exc))
    sizes = {"waypoints": len(inst.waypoints), "vehicles": len(inst.vehicles)}
    from ..compiled import load

    load()  # Numba's one-time set-up in this process, not part of any solve's seconds
    t0 = time.perf_counter()
    try:
        plan = task.solve_fn(
            inst,
            surrogate=task.surrogate,
            seed=task.seed,
            time_limit=task.time_limit,
            max_iterations=task.max_iterations,
        )
    except (Exception, SystemExit) as exc:
        return row_for(task, **sizes, seconds=time.perf_counter() - t0, error=message(exc))
    seconds = time.perf_counter() - t0
    if not isinstance(plan, Plan):
        return row_for(task, **sizes, seconds=seconds, error=f"the solver returned {type(plan).__name__}, not a Plan")
    numbers = {
        **sizes,
        "seconds": seconds,
        **stage_seconds(plan),
        "cost": float(plan.cost),
        "objective": float(plan.objective),
        "makespan": float(plan.makespan),
        "unassigned": len(plan.unassigned),
    }
    try:
        found = violations_of(plan, inst)
    except (Exception, SystemExit) as exc:
        return row_for(task, **numbers, status=plan.status, error=f"validator: {message(exc)}")
    return row_for(
        task,
        **numbers,
        status=plan.status,
        valid=not found,
        violations=len(found),
        violation=str(found[0]) if found else "",
    )
