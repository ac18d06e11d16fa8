"""`solve_astar`: the vehicles one after another, each by its own search; the plan."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from .. import __version__
from ..assemble import FlownVehicle, assemble_plan
from ..geometry.costfield import Field
from ..model import Instance, Plan, Unassigned
from .heuristic import pair_costs
from .primitives import CostRate
from .search import STATE_BYTES, BaselineStatus, SearchOutcome, search_vehicle


@dataclass(frozen=True)
class AStarResult:
    status: BaselineStatus
    plan: Plan
    expanded: int
    generated: int
    seconds: float
    message: str
    cost: float = math.inf  # A*'s own cost of the solution (sum over vehicles), inf unless SOLVED
    h_start: float = math.nan  # heuristic at the first vehicle's start state
    best_achieved: int = 0  # most waypoints achieved by any generated state


# ----------------------------------------------------------------------------- helpers


def is_temporal(instance: Instance) -> bool:
    if instance.relative:
        return True
    return any(w.t_start > 0.0 or math.isfinite(w.t_end) for w in instance.waypoints)


def solve_astar(
    instance: Instance,
    *,
    node_limit: int = 200_000,
    memory_limit_mb: float | None = None,
    heading_step_deg: float = 45,
    step_length: float | None = None,
    resolution: float | None = None,
    time_in_state: bool | None = None,
    heuristic: str = "paper",
    time_limit: float | None = None,
) -> AStarResult:
    """Solve `instance` with the paper's unified A* (see the module docstring).

    node_limit: expansions (over all vehicles) before giving up. memory_limit_mb: give up when
    one vehicle's search's memory, estimated as STATE_BYTES per stored state (deterministic,
    unlike the process's resident size), would exceed this. heading_step_deg: the turn of one operator; only 45 (the paper's) is
    supported. step_length: the straight operator's length (default: the smallest turn
    radius). resolution: position bucket of the duplicate key (default step / 2).
    time_in_state: put a time bucket in the key (default: only with temporal constraints).
    heuristic: "paper" (grid-cost MST) or "euclid" (admissible straight-line MST). time_limit:
    seconds from the call after which the search gives up (checked every 1,024 expansions;
    None: no limit). Without it the result depends on the node and memory limits alone.
    """
    t0 = time.perf_counter()
    if time_limit is not None and not (time_limit > 0 and math.isfinite(time_limit)):
        raise ValueError(f"time_limit: {time_limit!r} must be a positive, finite number of seconds")
    deadline = None if time_limit is None else t0 + time_limit
    if heading_step_deg != 45:
        raise ValueError("heading_step_deg: only the paper's 45 degree operators are supported.")
    if not (isinstance(node_limit, int) and node_limit >= 1):
        raise ValueError("node_limit must be a positive integer.")
    if memory_limit_mb is not None and not (memory_limit_mb > 0):
        raise ValueError("memory_limit_mb must be positive.")
    if heuristic not in ("paper", "euclid"):
        raise ValueError("heuristic must be paper or euclid.")
    step = float(step_length) if step_length is not None else min(v.turn_radius for v in instance.vehicles)
    if not (step > 0 and math.isfinite(step)):
        raise ValueError("step_length must be a positive number.")
    res = float(resolution) if resolution is not None else step / 2.0
    if not (res > 0 and math.isfinite(res)):
        raise ValueError("resolution must be a positive number.")
    use_time = is_temporal(instance) if time_in_state is None else bool(time_in_state)

    n_w = len(instance.waypoints)
    pair = pair_costs(instance, heuristic)  # (W, W) integrals, divide by speed per vehicle
    setup = time.perf_counter() - t0  # the heuristic's pre-computation, which no limit cuts short
    field = Field(instance.cost)
    rate = CostRate(field)
    state_limit = None if memory_limit_mb is None else int(memory_limit_mb * 2**20 / STATE_BYTES)

    remaining = list(range(n_w))
    fixed_times: dict[int, float] = {}
    flown: list[FlownVehicle] = []
    expanded = generated = 0
    best_total = 0
    status = BaselineStatus.SOLVED
    total_cost = 0.0
    h_start = math.nan
    failure: SearchOutcome | None = None
    forbidden_all = [
        j for j, w in enumerate(instance.waypoints) if not any(w.allows(v.id) for v in instance.vehicles)
    ]
    for vi, vehicle in enumerate(instance.vehicles):
        targets = [j for j in remaining if instance.waypoints[j].allows(vehicle.id)]
        stop = failure is not None and failure.status in (BaselineStatus.NODE_LIMIT, BaselineStatus.MEMORY_LIMIT,
                                                          BaselineStatus.TIME_LIMIT)  # fmt: skip
        if not targets or stop:
            flown.append(FlownVehicle())
            continue
        out = search_vehicle(
            instance, vi, targets, fixed_times, pair, rate, field, step, res, use_time,
            node_limit - expanded, state_limit, deadline,
        )  # fmt: skip
        expanded += out.expanded
        generated += out.generated
        best_total = max(best_total, len(fixed_times) + out.best)
        if math.isnan(h_start):
            h_start = out.h_start
        if out.status is BaselineStatus.SOLVED:
            ids = instance.waypoints
            flown.append(FlownVehicle(out.segs, tuple((ids[j].id, t) for j, t in out.visits)))
            for j, t in out.visits:
                fixed_times[j] = t
            remaining = [j for j in remaining if j not in fixed_times]
            total_cost += out.cost
        else:
            flown.append(FlownVehicle())
            if failure is None or out.status is not BaselineStatus.NO_SOLUTION:
                failure = out
    if remaining:
        status = failure.status if failure is not None else BaselineStatus.NO_SOLUTION
    best_total = max(best_total, len(fixed_times))

    seconds = time.perf_counter() - t0
    message, reasons = _explain(instance, status, failure, expanded, node_limit, memory_limit_mb,
                                best_total, remaining, forbidden_all, time_limit, setup)  # fmt: skip
    unassigned = [Unassigned(waypoint=instance.waypoints[j].id, reason=reasons[j]) for j in remaining]
    stats = {
        "seconds": round(seconds, 6),
        "stages": {
            "astar": {
                "seconds": round(seconds, 6),
                "status": status.value,
                "expanded": expanded,
                "generated": generated,
                "best_achieved": best_total,
            }
        },
    }
    solver = {
        "version": __version__,
        "method": "astar",
        "node_limit": node_limit,
        "memory_limit_mb": memory_limit_mb,
        "time_limit": time_limit,
        "step": step,
        "resolution": res,
        "heuristic": heuristic,
        "time_in_state": use_time,
    }
    plan = assemble_plan(instance, flown, unassigned, stats=stats, solver=solver)
    return AStarResult(
        status=status,
        plan=plan,
        expanded=expanded,
        generated=generated,
        seconds=seconds,
        message=message,
        cost=total_cost if status is BaselineStatus.SOLVED else math.inf,
        h_start=h_start,
        best_achieved=best_total,
    )


def _explain(instance, status, failure, expanded, node_limit, memory_limit_mb, best, remaining, forbidden_all,
             time_limit=None, setup=0.0):  # fmt: skip
    n_w = len(instance.waypoints)
    tail = f"{best} of {n_w} waypoints achieved at best"
    if status is BaselineStatus.SOLVED:
        msg = f"solved after {expanded} expansions; all {n_w} waypoints achieved"
    elif status is BaselineStatus.NODE_LIMIT:
        msg = f"gave up after {expanded} expansions (node limit {node_limit}); {tail}"
    elif status is BaselineStatus.MEMORY_LIMIT:
        mem = failure.mem_mb if failure is not None else 0.0
        msg = (f"gave up after {expanded} expansions: the search's memory reached an estimated "
               f"{mem:.1f} MB (memory limit {memory_limit_mb:g} MB); {tail}")  # fmt: skip
    elif status is BaselineStatus.TIME_LIMIT and expanded == 0:
        msg = (f"the time limit ({time_limit:.3g} s) ran out before the search began: the heuristic's "
               f"pre-computation took {setup:.3g} s")  # fmt: skip
    elif status is BaselineStatus.TIME_LIMIT:
        msg = f"gave up after {expanded} expansions: the time limit ran out ({time_limit:.3g} s for the search); {tail}"
    elif failure is None:
        msg = f"no solution: {len(remaining)} waypoint(s) cannot be achieved by any vehicle; {tail}"
    else:
        msg = (f"no solution: the search space of the 45-degree lattice was exhausted after "
               f"{expanded} expansions; {tail}")  # fmt: skip
    reasons = {}
    for j in remaining:
        if j in forbidden_all:
            reasons[j] = "forbidden for every vehicle"
        else:
            reasons[j] = f"unified A* baseline: {msg}"
    return msg, reasons
