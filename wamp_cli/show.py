"""`wamp show`: a plan read as itineraries, one table per vehicle, then what is left and a summary.

Each visit's leg (from the vehicle's previous visit, or from its start) is recomputed from the
plan's path, as the contract defines it: the vehicle is at arc length `speed * t` at time `t`,
so a leg is `speed * (t - t_before)` long, and its cost is the cost rate integrated along the
path between those two arc lengths, divided once by the speed (`geometry.path_integral`, the
validator's integral). The legs of a vehicle therefore add up to its length `speed * makespan`
and to its cost.

A plan is *unbalanced* (`balance_of`) when one vehicle flies most of the work while the others
fly little: the fleet has at least two vehicles, the plan at least `MIN_VISITS` visits, and the
busiest vehicle flies more than half of them and at least `DOMINANCE` times as many as any other
vehicle. With a cost-only objective (makespan weight 0) that is what the cheapest plan often
looks like, since one aircraft flying on costs less than a second one setting out; the summary
then says that `wamp solve --makespan-weight` spreads the work.
"""

from __future__ import annotations

import csv
import io
import json
import math
import textwrap
from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np

from .errors import PlanError
from .geometry import Field, PathGeom, Seg, from_model, path_integral
from .model import Plan

# A plan needs this many visits before its balance means anything.
MIN_VISITS = 4
# The busiest vehicle must fly at least this many times the visits of every other one.
DOMINANCE = 3
# Recomputed costs further than this (relative) from the reported ones are pointed out.
COST_RTOL = 1e-3
# The text report's notes and hints wrap at this width.
WRAP = 100


@dataclass(frozen=True, slots=True)
class VisitRow:
    """One visit and the leg flown to it. `to_end` is None for a window without an end."""

    vehicle: str
    order: int  # 1 for the vehicle's first visit
    waypoint: str
    time: float
    window_start: float | None  # None for a waypoint the instance does not have
    window_end: float | None
    since_start: float | None  # time since the window opened
    to_end: float | None  # time left until it closes
    heading: float  # degrees in [0, 360), from the path at the visit's time
    leg_length: float
    leg_cost: float


@dataclass(frozen=True, slots=True)
class VehicleTotals:
    """A vehicle's visits and totals: `cost` and `makespan` as the plan reports them, `length`
    and `legs_cost` the sums of its recomputed legs."""

    id: str
    speed: float
    visits: int
    cost: float
    makespan: float
    length: float
    legs_cost: float


@dataclass(frozen=True, slots=True)
class Balance:
    """How the visits are spread over the fleet, and the hint the summary gives about it."""

    unbalanced: bool
    busiest: str | None
    busiest_visits: int
    visits: int
    makespan_weight: float
    hint: str | None


@dataclass(frozen=True, slots=True)
class Itinerary:
    """Everything `wamp show` prints, for any of its formats."""

    name: str | None
    status: str
    cost: float
    makespan: float
    objective: float
    makespan_weight: float
    time_unit: str | None
    distance_unit: str | None
    rows: tuple[VisitRow, ...]
    vehicles: tuple[VehicleTotals, ...]
    unassigned: tuple[tuple[str, str], ...]  # (waypoint, reason)
    balance: Balance
    notes: tuple[str, ...]  # recomputed costs that disagree with the reported ones


def itinerary(plan: Plan) -> Itinerary:
    """The rows, totals, unassigned waypoints and balance of `plan`.

    Raises `PlanError` for a plan vehicle the embedded instance does not have (its speed, and so
    its legs, are unknown); anything else a plan gets wrong is shown as it is (`wamp validate`
    judges it).
    """
    inst = plan.instance
    field = Field(inst.cost)
    vehicles = {v.id: v for v in inst.vehicles}
    waypoints = {w.id: w for w in inst.waypoints}
    rows: list[VisitRow] = []
    totals: list[VehicleTotals] = []
    notes: list[str] = []
    for k, vp in enumerate(plan.vehicles):
        vehicle = vehicles.get(vp.id)
        if vehicle is None:
            raise PlanError(f"vehicles[{k}].id: {vp.id!r} is not a vehicle of the plan's instance")
        speed = float(vehicle.speed)
        segs = [from_model(s) for s in vp.path]
        # An empty path still has a pose: the start, as the validator reads it.
        start = Seg(vehicle.start[0], vehicle.start[1], math.radians(vehicle.heading), 0.0)
        geom = PathGeom(segs or [start])
        times = [float(v.time) for v in vp.visits]
        arc = np.array([speed * max(t, 0.0) for t in times], dtype=float)
        headings = np.degrees(geom.at(arc)[2]) % 360.0 if times else np.empty(0)
        flown = [float(path_integral(field, segs, float(s))) / speed if segs else 0.0 for s in arc]
        before_t, before_cost = 0.0, 0.0
        for i, visit in enumerate(vp.visits):
            t = times[i]
            w = waypoints.get(visit.waypoint)
            start_t = None if w is None else float(w.window[0])
            end_t = None if w is None or w.window[1] is None else float(w.window[1])
            rows.append(
                VisitRow(
                    vehicle=vp.id,
                    order=i + 1,
                    waypoint=visit.waypoint,
                    time=t,
                    window_start=start_t,
                    window_end=end_t,
                    since_start=None if start_t is None else t - start_t,
                    to_end=None if end_t is None else end_t - t,
                    heading=float(headings[i]) % 360.0,
                    leg_length=speed * (t - before_t),
                    leg_cost=flown[i] - before_cost,
                )
            )
            before_t, before_cost = t, flown[i]
        legs_cost = flown[-1] if flown else 0.0
        totals.append(VehicleTotals(
            id=vp.id, speed=speed, visits=len(vp.visits), cost=float(vp.cost), makespan=float(vp.makespan),
            length=speed * before_t, legs_cost=legs_cost,
        ))  # fmt: skip
        if not math.isclose(legs_cost, vp.cost, rel_tol=COST_RTOL, abs_tol=1e-9):
            notes.append(f"{vp.id}'s legs cost {num(legs_cost)} along its path, the plan reports {num(vp.cost)}; "
                         "`wamp validate` checks the plan")  # fmt: skip
    weight = float(inst.objective.makespan_weight)
    counts = [(t.id, t.visits) for t in totals]
    units = inst.units
    return Itinerary(
        name=inst.name,
        status=plan.status,
        cost=float(plan.cost),
        makespan=float(plan.makespan),
        objective=float(plan.objective),
        makespan_weight=weight,
        time_unit=units.time if units else None,
        distance_unit=units.distance if units else None,
        rows=tuple(rows),
        vehicles=tuple(totals),
        unassigned=tuple((u.waypoint, reason_of(u.waypoint, u.reason)) for u in plan.unassigned),
        balance=balance_of(counts, weight, float(plan.cost), float(plan.makespan)),
        notes=tuple(notes),
    )


def reason_of(waypoint: str, reason: str) -> str:
    """The reason without its leading `w7: ` (wamp's own reasons name their waypoint first)."""
    reason = reason or "no reason given"
    prefix = f"{waypoint}: "
    return reason[len(prefix):] if reason.startswith(prefix) else reason


def balance_of(counts: Sequence[tuple[str, int]], makespan_weight: float, cost: float, makespan: float) -> Balance:
    """Whether the visits `counts` (vehicle id, visits) are unbalanced, and the hint for it.

    Unbalanced: two vehicles or more, at least `MIN_VISITS` visits, and the busiest vehicle
    (the first of equals) flies more than half of them and at least `DOMINANCE` times as many
    as each other vehicle. The hint names `--makespan-weight` with a first value to try, the
    plan's cost / makespan (at which the makespan term weighs as much as the cost).
    """
    total = sum(n for _, n in counts)
    if not counts:
        return Balance(False, None, 0, 0, makespan_weight, None)
    busiest, most = max(counts, key=lambda c: c[1])
    others = [n for vid, n in counts if vid != busiest]
    unbalanced = (
        len(counts) >= 2
        and total >= MIN_VISITS
        and 2 * most > total
        and all(most >= DOMINANCE * n for n in others)
    )
    hint = None
    if unbalanced:
        rest = [(vid, n) for vid, n in counts if vid != busiest]
        spread = ", ".join(f"{vid} {n if n else 'none'}" for vid, n in rest[:4])
        if len(rest) > 4:
            spread += f", the {len(rest) - 4} others {total - most - sum(n for _, n in rest[:4])} together"
        share = f"{busiest} flies {most} of the {total} visits ({spread})"
        if makespan_weight == 0:
            try_weight = f"; try {num(cost / makespan)}, the plan's cost / makespan" if makespan > 0 and cost > 0 else ""
            hint = (f"{share}. The objective is cost only (makespan weight 0), and one aircraft flying on costs "
                    f"less than another setting out: `wamp solve --makespan-weight W` spreads the work "
                    f"(objective = cost + W x makespan{try_weight}).")  # fmt: skip
        else:
            hint = (f"{share}, at makespan weight {num(makespan_weight)}; a larger `wamp solve "
                    "--makespan-weight` spreads the work further.")  # fmt: skip
    return Balance(unbalanced, busiest, most, total, makespan_weight, hint)


# ----------------------------------------------------------------------------- formats


def num(x: float | None) -> str:
    """Four significant digits, without exponents from 1e-3 up; '-' for None."""
    if x is None:
        return "-"
    x = float(x)
    if not math.isfinite(x):
        return str(x)
    if abs(x) >= 1e4:
        return f"{x:.0f}"
    text = f"{x:.4g}" if abs(x) >= 1e-3 or x == 0 else f"{x:.2e}"
    return "0" if text in ("-0", "0") else text


def window_text(start: float | None, end: float | None, known: bool = True) -> str:
    if not known:
        return "?"
    return f"[{num(start)}, {'open' if end is None else num(end)}]"


COLUMNS = ("#", "waypoint", "time", "window", "since start", "to end", "heading", "leg length", "leg cost")
RIGHT = {"#", "time", "since start", "to end", "heading", "leg length", "leg cost"}


def table(header: Sequence[str], body: Sequence[Sequence[str]], right: set[str], indent: str = "  ") -> list[str]:
    """Columns aligned on their widest cell: numbers to the right, words to the left."""
    widths = [max(len(h), *(len(r[i]) for r in body)) if body else len(h) for i, h in enumerate(header)]

    def line(cells: Sequence[str]) -> str:
        parts = [c.rjust(w) if h in right else c.ljust(w) for c, w, h in zip(cells, widths, header, strict=True)]
        return (indent + "  ".join(parts)).rstrip()

    return [line(header), *(line(r) for r in body)]


def visit_cells(r: VisitRow) -> list[str]:
    """A visit's cells in the text table, in the order of `COLUMNS`."""
    known = r.window_start is not None  # False for a waypoint the instance does not have
    to_end = "open" if known and r.to_end is None else num(r.to_end)
    return [str(r.order), r.waypoint, num(r.time), window_text(r.window_start, r.window_end, known),
            num(r.since_start), to_end, num(r.heading), num(r.leg_length), num(r.leg_cost)]  # fmt: skip


def as_text(it: Itinerary) -> str:
    """The readable report: a table per vehicle, the unassigned waypoints, the summary."""
    units = []
    if it.time_unit:
        units.append(f"times in {it.time_unit}")
    if it.distance_unit:
        units.append(f"lengths in {it.distance_unit}")
    head = it.name or "plan"
    n_wp = len(it.rows) + len(it.unassigned)
    lines = [f"{head}: {it.status}, {plural(len(it.vehicles), 'vehicle')}, {plural(n_wp, 'waypoint')}"
             + (f" ({', '.join(units)})" if units else "")]  # fmt: skip
    by_vehicle: dict[str, list[VisitRow]] = {}
    for row in it.rows:
        by_vehicle.setdefault(row.vehicle, []).append(row)
    for v in it.vehicles:
        lines.append("")
        rows = by_vehicle.get(v.id, [])
        if not rows:
            lines.append(f"{v.id} (speed {num(v.speed)}): no visits")
            continue
        lines.append(f"{v.id} (speed {num(v.speed)}): {plural(v.visits, 'visit')}, cost {num(v.cost)}, "
                     f"makespan {num(v.makespan)}")  # fmt: skip
        body = [visit_cells(r) for r in rows]
        body.append(["", "total", "", "", "", "", "", num(v.length), num(v.legs_cost)])
        lines.extend(table(COLUMNS, body, RIGHT))
    lines.append("")
    if it.unassigned:
        lines.append(f"unassigned ({len(it.unassigned)}):")
        lines.extend(table(("waypoint", "reason"), [[w, r] for w, r in it.unassigned], set()))
    else:
        lines.append("unassigned: none")
    lines.append("")
    lines.append("summary:")
    weight = f" (makespan weight {num(it.makespan_weight)})"
    summary = [
        ["status", it.status],
        ["cost", num(it.cost)],
        ["makespan", num(it.makespan)],
        ["objective", num(it.objective) + weight],
        ["visits", ", ".join(f"{v.id} {v.visits}" for v in it.vehicles)],
    ]
    lines.extend(table(("", ""), summary, set())[1:])
    for note in it.notes:
        lines.extend(wrap(f"note: {note}"))
    if it.balance.hint:
        lines.extend(wrap(f"hint: {it.balance.hint}"))
    return "\n".join(lines) + "\n"


CSV_COLUMNS = ("vehicle", "order", "waypoint", "time", "window_start", "window_end", "since_start", "to_end",
               "heading", "leg_length", "leg_cost")  # fmt: skip


def as_csv(it: Itinerary) -> str:
    """One row per visit, with a header; full precision, an open window's end left empty."""
    buf = io.StringIO()
    out = csv.writer(buf, lineterminator="\n")
    out.writerow(CSV_COLUMNS)
    for r in it.rows:
        cells = (getattr(r, c) for c in CSV_COLUMNS)
        out.writerow(["" if x is None else repr(x) if isinstance(x, float) else x for x in cells])
    return buf.getvalue()


def as_json(it: Itinerary) -> str:
    """The whole itinerary as one JSON document: visits grouped by vehicle, `null` for an open
    window end."""
    by_vehicle: dict[str, list[dict]] = {v.id: [] for v in it.vehicles}
    for r in it.rows:
        row = asdict(r)
        del row["vehicle"]
        by_vehicle[r.vehicle].append(row)
    doc = {
        "name": it.name,
        "status": it.status,
        "cost": it.cost,
        "makespan": it.makespan,
        "objective": it.objective,
        "makespan_weight": it.makespan_weight,
        "units": {"time": it.time_unit, "distance": it.distance_unit},
        "vehicles": [{**asdict(v), "itinerary": by_vehicle[v.id]} for v in it.vehicles],
        "unassigned": [{"waypoint": w, "reason": r} for w, r in it.unassigned],
        "balance": asdict(it.balance),
        "notes": list(it.notes),
    }
    return json.dumps(doc, indent=1) + "\n"


def wrap(text: str) -> list[str]:
    """`text` wrapped at `WRAP` columns, never inside a `quoted command`."""
    parts = text.split("`")
    kept = "`".join(p.replace(" ", "\N{NO-BREAK SPACE}") if i % 2 else p for i, p in enumerate(parts))
    lines = textwrap.wrap(kept, width=WRAP, subsequent_indent="      ", break_on_hyphens=False, break_long_words=False)
    return [line.replace("\N{NO-BREAK SPACE}", " ") for line in lines]


def plural(n: int, word: str) -> str:
    return f"{n} {word}{'s' if n != 1 else ''}"
