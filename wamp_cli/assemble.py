"""Build a contract-exact `Plan` from flown segments and visit times.

Poses, costs and makespans are computed here from the geometry, the same way the validator
recomputes them, so a plan assembled from a flyable path is consistent by construction.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .geometry import Field, PathGeom, Seg, from_model, path_cost, to_model
from .geometry.angles import norm_deg
from .model import PLAN_FORMAT, Instance, Plan, Unassigned, VehiclePlan, Visit, status_for


@dataclass(frozen=True)
class FlownVehicle:
    """One vehicle's flown path and its visits as (waypoint id, time), in time order."""

    segs: tuple[Seg, ...] = ()
    visits: tuple[tuple[str, float], ...] = ()


def assemble_plan(
    instance: Instance,
    flown: Sequence[FlownVehicle],
    unassigned: Sequence[Unassigned] = (),
    *,
    stats: dict[str, Any] | None = None,
    solver: dict[str, Any] | None = None,
) -> Plan:
    field = Field(instance.cost)
    tiny = 1e-12 * max(1.0, float(max(instance.size)))
    vehicles: list[VehiclePlan] = []
    for vehicle, fv in zip(instance.vehicles, flown, strict=True):
        if not fv.visits:
            vehicles.append(VehiclePlan(id=vehicle.id, visits=(), path=(), cost=0.0, makespan=0.0))
            continue
        # Pieces of no length (a router's joint between two words) say nothing: left out.
        segs = tuple(s for s in fv.segs if s.length > tiny) or (
            Seg(vehicle.start[0], vehicle.start[1], math.radians(vehicle.heading), 0.0),)
        geom = PathGeom(segs)
        times = np.array([t for _, t in fv.visits])
        x, y, th = geom.at(vehicle.speed * times)
        visits = tuple(
            Visit(waypoint=wid, time=float(t), pose=(float(px), float(py), norm_deg(math.degrees(float(h)))))
            for (wid, t), px, py, h in zip(fv.visits, x, y, th, strict=True)
        )
        makespan = float(times.max())
        path = tuple(to_model(s) for s in segs)
        # The cost of the path as written (headings in degrees), as the validator reads it.
        cost = path_cost(field, [from_model(s) for s in path], vehicle.speed, vehicle.speed * makespan)
        vehicles.append(
            VehiclePlan(
                id=vehicle.id,
                visits=visits,
                path=path,
                cost=cost,
                makespan=makespan,
            )
        )
    cost = sum(v.cost for v in vehicles)
    makespan = max((v.makespan for v in vehicles), default=0.0)
    n_visits = sum(len(v.visits) for v in vehicles)
    return Plan(
        format=PLAN_FORMAT,
        instance=instance,
        status=status_for(len(unassigned), n_visits),
        objective=cost + instance.objective.makespan_weight * makespan,
        cost=cost,
        makespan=makespan,
        unassigned=tuple(unassigned),
        vehicles=tuple(vehicles),
        stats=stats,
        solver=solver,
    )
