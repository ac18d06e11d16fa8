"""Instance and plan types: frozen pydantic models that check every rule of the contract.

An `Instance` that exists is valid: field rules (positive speeds, windows in order, ...) are
checked by pydantic, and the rules that span fields (unique ids, references, points inside the
map, keep-out area) by `Instance._cross_checks`. Defaults are filled on parsing, so a dumped
instance is the "instance as parsed, every default filled in" that a plan embeds.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    StringConstraints,
    WithJsonSchema,
    field_validator,
    model_serializer,
    model_validator,
)

PLAN_FORMAT = "wamp-plan/1"

# Numbers larger than this are rejected: they are typos, and they would break tolerances.
MAX_ABS = 1e9
# Priorities are small whole numbers (levels of importance, not weights).
MAX_PRIORITY = 1_000_000

Num = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=-MAX_ABS, le=MAX_ABS)]
PosNum = Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0, le=MAX_ABS)]
NonNegNum = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0, le=MAX_ABS)]
# What a plan computes (costs, times, lengths) can outgrow the input cap: finite is the rule.
Real = Annotated[float, Field(strict=True, allow_inf_nan=False)]
NonNegReal = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0)]
Id = Annotated[str, StringConstraints(strict=True, min_length=1)]
Point = tuple[Num, Num]


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", populate_by_name=True)


class Units(_Frozen):
    """Informational only; wamp never converts units."""

    distance: str | None = None
    time: str | None = None


class Vehicle(_Frozen):
    id: Id
    start: Point
    heading: Num
    speed: PosNum
    turn_radius: PosNum


class Waypoint(_Frozen):
    id: Id
    center: Point
    radius: NonNegNum
    window: tuple[Num, Num | None] = (0.0, None)
    heading: tuple[Num, Num] = (0.0, 360.0)
    forbidden_vehicles: tuple[Id, ...] = ()
    # A pin: only this vehicle may visit the waypoint (None: any not forbidden). Written into a
    # plan's embedded instance only when set, so that plans of older instances do not change.
    vehicle: Id | None = None
    # Higher is kept first: plans are ranked by their unassigned counts per priority, highest
    # priority first (docs/formats.md, "Objective"). Written only when above the default 0.
    priority: Annotated[int, Field(strict=True, ge=0, le=MAX_PRIORITY)] = 0

    @model_serializer(mode="wrap")
    def _without_unset_options(self, handler: Any) -> dict[str, Any]:
        data = handler(self)
        if data.get("vehicle") is None:
            data.pop("vehicle", None)
        if data.get("priority") == 0:
            data.pop("priority", None)
        return data

    def allows(self, vehicle_id: str) -> bool:
        """Whether the vehicle may visit this waypoint: not forbidden, and the pinned one if pinned."""
        return vehicle_id not in self.forbidden_vehicles and (self.vehicle is None or self.vehicle == vehicle_id)

    @field_validator("window")
    @classmethod
    def _window_in_order(cls, w: tuple[float, float | None]) -> tuple[float, float | None]:
        if w[1] is not None and w[0] > w[1]:
            raise ValueError(f"start {w[0]:g} is after end {w[1]:g}")
        return w

    @property
    def t_start(self) -> float:
        return self.window[0]

    @property
    def t_end(self) -> float:
        """Window end, +inf when open."""
        return math.inf if self.window[1] is None else self.window[1]


class Relative(_Frozen):
    """min <= t(to) - t(from) <= max; an omitted bound is -inf / +inf."""

    from_: Id = Field(alias="from")
    to: Id
    min: Num | None = None
    max: Num | None = None

    @model_validator(mode="after")
    def _check(self) -> Relative:
        if self.from_ == self.to:
            raise ValueError(f"from and to are both {self.from_!r}; they must differ")
        if self.min is not None and self.max is not None and self.min > self.max:
            raise ValueError(f"min {self.min:g} is above max {self.max:g}; need min <= max")
        return self

    @property
    def lo(self) -> float:
        return -math.inf if self.min is None else self.min

    @property
    def hi(self) -> float:
        return math.inf if self.max is None else self.max


# A sigma is one positive number (both axes) or a pair; the model keeps a pair. The schema says
# both, as the contract does (the generated one would say only the pair).
_POSITIVE = {"type": "number", "exclusiveMinimum": 0, "maximum": MAX_ABS}
Sigma = Annotated[
    tuple[PosNum, PosNum],
    WithJsonSchema({
        "anyOf": [_POSITIVE, {"type": "array", "prefixItems": [_POSITIVE, _POSITIVE], "minItems": 2, "maxItems": 2}],
        "title": "Sigma",
        "description": "standard deviation: one number for both axes, or [sigma_x, sigma_y]",
    }),
]


class Gaussian(_Frozen):
    center: Point
    height: NonNegNum
    sigma: Sigma
    correlation: Annotated[float, Field(strict=True, allow_inf_nan=False, gt=-1, lt=1)] = 0.0

    @field_validator("sigma", mode="before")
    @classmethod
    def _sigma_pair(cls, v: Any) -> Any:
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            return (v, v)
        return v


class CostField(_Frozen):
    base: PosNum
    gaussians: tuple[Gaussian, ...] = ()


class Objective(_Frozen):
    makespan_weight: NonNegNum = 0.0


Triangle = tuple[Point, Point, Point]


class Instance(_Frozen):
    name: str | None = None
    size: tuple[PosNum, PosNum]
    units: Units | None = None
    vehicles: Annotated[tuple[Vehicle, ...], Field(min_length=1)]
    waypoints: tuple[Waypoint, ...] = ()
    relative: tuple[Relative, ...] = ()
    cost: CostField
    keepouts: tuple[Triangle, ...] = ()
    objective: Objective = Objective()

    @model_validator(mode="after")
    def _cross_checks(self) -> Instance:
        xmax, ymax = self.size
        _unique("vehicles", [v.id for v in self.vehicles])
        _unique("waypoints", [w.id for w in self.waypoints])
        vids = {v.id for v in self.vehicles}
        wids = {w.id for w in self.waypoints}
        for i, v in enumerate(self.vehicles):
            if not (0 <= v.start[0] <= xmax and 0 <= v.start[1] <= ymax):
                raise ValueError(
                    f"vehicles[{i}].start: {list(v.start)} lies outside the map "
                    f"[0, {xmax:g}] x [0, {ymax:g}]"
                )
        for i, w in enumerate(self.waypoints):
            if not (0 <= w.center[0] <= xmax and 0 <= w.center[1] <= ymax):
                raise ValueError(
                    f"waypoints[{i}].center: {list(w.center)} lies outside the map "
                    f"[0, {xmax:g}] x [0, {ymax:g}]"
                )
            for j, f in enumerate(w.forbidden_vehicles):
                if f not in vids:
                    raise ValueError(
                        f"waypoints[{i}].forbidden_vehicles[{j}]: {f!r} is not a vehicle id"
                    )
            if w.vehicle is not None and w.vehicle not in vids:
                raise ValueError(f"waypoints[{i}].vehicle: {w.vehicle!r} is not a vehicle id")
            if w.vehicle is not None and w.vehicle in w.forbidden_vehicles:
                raise ValueError(
                    f"waypoints[{i}].vehicle: {w.vehicle!r} is also in its forbidden_vehicles; a waypoint "
                    "cannot be pinned to a vehicle it forbids"
                )
        for i, r in enumerate(self.relative):
            for key, ref in (("from", r.from_), ("to", r.to)):
                if ref not in wids:
                    raise ValueError(f"relative[{i}].{key}: {ref!r} is not a waypoint id")
        min_area = 1e-12 * max(self.size) ** 2
        for i, tri in enumerate(self.keepouts):
            area = abs(triangle_signed_area(tri))
            if area <= min_area:
                raise ValueError(
                    f"keepouts[{i}]: area {area:g} is not above {min_area:g} "
                    "(1e-12 x max(size)^2); the triangle is degenerate"
                )
        return self

    # Convenience look-ups used by every stage.
    def vehicle_index(self) -> dict[str, int]:
        return {v.id: i for i, v in enumerate(self.vehicles)}

    def waypoint_index(self) -> dict[str, int]:
        return {w.id: i for i, w in enumerate(self.waypoints)}

    @property
    def pos_tol(self) -> float:
        """Position tolerance of the contract: 1e-6 x max(size)."""
        return 1e-6 * max(self.size)

    @property
    def time_tol(self) -> float:
        """Time tolerance: 1e-9 x the larger of 1 and the largest finite window bound."""
        bounds = [1.0]
        for w in self.waypoints:
            bounds.append(abs(w.window[0]))
            if w.window[1] is not None:
                bounds.append(abs(w.window[1]))
        return 1e-9 * max(bounds)


def triangle_signed_area(tri: Triangle) -> float:
    (x0, y0), (x1, y1), (x2, y2) = tri
    return 0.5 * ((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0))


def _unique(field: str, ids: list[str]) -> None:
    seen: dict[str, int] = {}
    for i, x in enumerate(ids):
        if x in seen:
            raise ValueError(f"{field}[{i}].id: {x!r} repeats {field}[{seen[x]}].id; ids must be unique")
        seen[x] = i


# ----------------------------------------------------------------------------- plan

# Poses in a plan are computed too: a valid path may touch a 1e9 map's edge within tolerance.
Pose = tuple[Real, Real, Real]


class LineSegment(_Frozen):
    type: Literal["line"]
    start: Pose
    length: NonNegReal


class ArcSegment(_Frozen):
    type: Literal["arc"]
    start: Pose
    turn: Literal["left", "right"]
    radius: PosNum
    length: NonNegReal


Segment = Annotated[LineSegment | ArcSegment, Field(discriminator="type")]


class Visit(_Frozen):
    waypoint: Id
    time: Real
    pose: Pose


class Unassigned(_Frozen):
    """A waypoint the plan does not achieve, with a reason a person can act on."""

    waypoint: Id
    reason: str = ""

    @model_validator(mode="before")
    @classmethod
    def _from_bare_id(cls, v: Any) -> Any:
        # Readers accept a bare id too; wamp itself always writes the object form.
        return {"waypoint": v} if isinstance(v, str) else v


class VehiclePlan(_Frozen):
    id: Id
    visits: tuple[Visit, ...]
    path: tuple[Segment, ...]
    cost: Real
    makespan: Real


Status = Literal["complete", "partial", "infeasible"]


class Plan(_Frozen):
    format: Literal["wamp-plan/1"]
    instance: Instance
    status: Status
    objective: Real
    cost: Real
    makespan: Real
    unassigned: tuple[Unassigned, ...]
    vehicles: tuple[VehiclePlan, ...]
    stats: dict[str, Any] | None = None
    solver: dict[str, Any] | None = None


def status_for(unassigned: int, visits: int) -> Status:
    """The status the contract requires for these counts."""
    if unassigned == 0:
        return "complete"
    return "partial" if visits > 0 else "infeasible"
