"""Solomon VRPTW files as WAMP instances: the paper's m-VRPTW reduction.

M vehicles (`v1`..`vM`) start at the depot (customer 0) with heading 0, speed 1, a tiny turn
radius (1e-3 x the map's larger side) and a uniform cost rate 1, so cost = distance flown. Every
customer is a waypoint of radius 0 (id `c<number>`) whose window is [READY TIME, DUE DATE]: in
WAMP the window bounds the *arrival*, which matches Solomon's due dates for the start of service.
Capacities, demands and service times are dropped (the reduction assumes infinite capacity), and
routes end at their last customer (no return to the depot). The map is
[0, max x + margin] x [0, max y + margin] with a margin of 5 % of the larger extent; a file with
a coordinate closer than the margin to 0 (Solomon's C and RC files have customers at x = 0 or
y = 0) is shifted so that every customer lies at least a margin inside, and the shift is
recorded in `name` (distances, and so every tour length, are unchanged).
"""

from __future__ import annotations

import math
from pathlib import Path

from ..errors import InputError
from ..model import CostField, Instance, Vehicle, Waypoint
from .common import check


def read_solomon(path: str | Path) -> tuple[str, int, float, list[tuple[int, float, float, float, float, float, float]]]:
    """(name, vehicle number, capacity, rows) with rows (cust, x, y, demand, ready, due, service)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror or exc})") from None
    lines = [ln.strip() for ln in text.splitlines()]
    nonempty = [ln for ln in lines if ln]
    if not nonempty:
        raise InputError(f"{path}: empty file")
    name = nonempty[0]
    vehicles, capacity = 0, 0.0
    rows = []
    mode = ""
    for lineno, line in enumerate(lines, 1):
        if not line:
            continue
        up = line.upper()
        if up.startswith("NUMBER"):
            mode = "fleet"
            continue
        if up.startswith("CUST"):
            mode = "customers"
            continue
        parts = line.split()
        if mode == "fleet" and len(parts) == 2:
            try:
                vehicles, capacity = int(parts[0]), float(parts[1])
            except ValueError:
                raise InputError(f"{path}: line {lineno}: expected 'number capacity'") from None
            mode = ""
        elif mode == "customers":
            if len(parts) != 7:
                raise InputError(f"{path}: line {lineno}: expected 7 numbers, got {line!r}")
            try:
                vals = [float(p) for p in parts]
            except ValueError:
                raise InputError(f"{path}: line {lineno}: expected 7 numbers, got {line!r}") from None
            if not all(math.isfinite(v) for v in vals):
                raise InputError(f"{path}: line {lineno}: numbers must be finite")
            rows.append((int(vals[0]), *vals[1:]))
    if not rows:
        raise InputError(f"{path}: no CUSTOMER table found")
    if rows[0][0] != 0:
        raise InputError(f"{path}: the first customer row must be the depot (number 0)")
    seen = set()
    for r in rows:
        if r[0] in seen:
            raise InputError(f"{path}: customer {r[0]} repeats")
        seen.add(r[0])
        if r[4] > r[5]:
            raise InputError(f"{path}: customer {r[0]}: ready time {r[4]:g} after due date {r[5]:g}")
    return name, vehicles, capacity, rows


def vrptw(path: str | Path, vehicles: int, *, turn_radius: float | None = None) -> Instance:
    """The m-VRPTW reduction of a Solomon file with `vehicles` vehicles (see the module doc)."""
    check(isinstance(vehicles, int) and vehicles >= 1, f"vehicles: {vehicles} must be at least 1")
    name, fleet, _, rows = read_solomon(path)
    xs = [r[1] for r in rows]
    ys = [r[2] for r in rows]
    extent = max(max(xs) - min(min(xs), 0.0), max(ys) - min(min(ys), 0.0), 1.0)
    margin = 0.05 * extent
    # Every customer at least a margin inside the map: one on the edge (Solomon's C1/C2 files
    # have customers at x = 0, RC1/RC2 at y = 0) can only be passed tangentially.
    dx = margin - min(xs) if min(xs) < margin else 0.0
    dy = margin - min(ys) if min(ys) < margin else 0.0
    size = (math.ceil(max(xs) + dx + margin), math.ceil(max(ys) + dy + margin))
    size = (float(size[0]), float(size[1]))
    r = turn_radius if turn_radius is not None else 1e-3 * max(size)
    depot = rows[0]
    start = (depot[1] + dx, depot[2] + dy)
    vs = tuple(
        Vehicle(id=f"v{i + 1}", start=start, heading=0.0, speed=1.0, turn_radius=r)
        for i in range(vehicles)
    )
    wps = tuple(
        Waypoint(id=f"c{c}", center=(x + dx, y + dy), radius=0.0, window=(ready, due))
        for c, x, y, _demand, ready, due, _service in rows[1:]
    )
    label = f"{name} (Solomon VRPTW as m-VRPTW, {vehicles} vehicles; file fleet {fleet}"
    if dx or dy:
        label += f"; coordinates shifted by [{dx:g}, {dy:g}]"
    return Instance(name=label + ")", size=size, vehicles=vs, waypoints=wps,
                    cost=CostField(base=1.0))


def read_best_known(csv_path: str | Path) -> dict[str, tuple[int, float]]:
    """name -> (vehicles, distance) from a `best_known.csv` (name,vehicles,distance)."""
    out: dict[str, tuple[int, float]] = {}
    for line in Path(csv_path).read_text(encoding="utf-8").splitlines()[1:]:
        if line.strip():
            name, v, d = line.split(",")[:3]
            out[name.strip()] = (int(v), float(d))
    return out
