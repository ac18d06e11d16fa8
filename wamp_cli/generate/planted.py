"""Planted instances: feasible by construction, with the plan that proves it.

For every vehicle we first fly a random flyable path from its start pose (turn on a circle of
radius >= turn_radius towards a random target, then fly straight to it, repeat), keeping the path
inside the map and a clearance away from every keep-out. Waypoints are then dropped at random arc
lengths along these paths, and every constraint is drawn so that the true pass (time, heading,
vehicle) satisfies it: windows contain the pass time, heading ranges contain the pass heading,
forbidden vehicles exclude the true one, relative constraints hold for the true times.

The planted `Plan` (visits, segments, costs) is returned alongside the instance. It is a witness
of feasibility, not a good solution: a solver should usually find something much cheaper.

Construction, in this order (all draws from one `numpy.random.default_rng(seed)`):
vehicles (speed, turn radius, start pose), keep-outs (rejected near starts), the number of
waypoints per vehicle, each vehicle's path and drop points, waypoint attributes, relative
constraints, Gaussians. Published numbers are rounded to tidy decimals before use (the path is
flown from the rounded start pose), or rounded outward (windows, ranges) so truth stays inside.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..geometry.angles import heading_in_range_deg, norm_deg, norm_rad
from ..geometry.costfield import Field
from ..geometry.keepout import point_in_triangle, segment_hits_triangle, segment_in_map
from ..geometry.path_cost import path_cost
from ..geometry.segments import Seg, to_model
from ..model import (
    PLAN_FORMAT,
    CostField,
    Gaussian,
    Instance,
    Objective,
    Plan,
    Relative,
    Units,
    Vehicle,
    VehiclePlan,
    Visit,
    Waypoint,
    triangle_signed_area,
)
from .common import (
    ceil_to,
    check,
    check_fraction,
    check_range,
    check_size,
    floor_to,
    quantum,
    round_to,
)

# How much wider than the turn radius the planted arcs may be (radius drawn in [1, ARC_SPREAD] x r).
ARC_SPREAD = 4.0
MAX_TRIES = 5000


@dataclass
class _Drop:
    vehicle: int
    s: float
    time: float
    x: float
    y: float
    heading: float  # degrees, [0, 360)


def planted(
    vehicles: int,
    waypoints: int,
    seed: int,
    *,
    size: Sequence[float] = (200.0, 200.0),
    slack: float = 0.25,
    exact_fraction: float = 0.3,
    keepouts: int = 2,
    gaussians: int = 6,
    heading_ranges: bool = True,
    forbidden: bool = True,
    relative: int = 4,
    speed: Sequence[float] = (100.0, 150.0),
    turn_radius: Sequence[float] = (1.0, 1.5),
    radius: Sequence[float] = (0.5, 3.0),
    tight_fraction: float = 0.2,
    heading_fraction: float = 0.6,
    heading_width: Sequence[float] = (30.0, 180.0),
    forbidden_fraction: float = 0.2,
    open_windows: bool = True,
    gaussian_height: Sequence[float] = (2.0, 20.0),
    gaussian_sigma: Sequence[float] = (0.03, 0.15),
    leg: float | None = None,
    makespan_weight: float = 0.0,
    name: str | None = None,
    units: tuple[str, str] | None = ("mi", "h"),
) -> tuple[Instance, Plan]:
    """A feasible instance and a complete plan that proves it.

    vehicles, waypoints: counts. seed: numpy seed (same seed, same output).
    size: map (x_max, y_max). slack: window widths scale with slack x the planted makespan.
    exact_fraction: share of relative constraints with min == max. keepouts, gaussians,
    relative: how many of each (a keep-out that finds no room away from the starts in 200
    draws is left out, which only happens on small crowded maps). heading_ranges / forbidden: switch those features on or off;
    heading_fraction / forbidden_fraction: share of waypoints that get them.
    speed, turn_radius, radius: ranges drawn uniformly (vehicle speed and turn radius, waypoint
    radius). tight_fraction: share of windows that are tight (a few percent of the slack scale).
    leg: mean path length per waypoint (default a quarter of the mean map side).
    """
    sx, sy = check_size(size)
    check(isinstance(vehicles, int) and vehicles >= 1, f"vehicles: {vehicles} must be at least 1")
    check(isinstance(waypoints, int) and waypoints >= 0, f"waypoints: {waypoints} must be >= 0")
    check(keepouts >= 0, f"keepouts: {keepouts} must be >= 0")
    check(gaussians >= 0, f"gaussians: {gaussians} must be >= 0")
    check(relative >= 0, f"relative: {relative} must be >= 0")
    check(slack >= 0 and math.isfinite(slack), f"slack: {slack:g} must be >= 0")
    check(makespan_weight >= 0, f"makespan_weight: {makespan_weight:g} must be >= 0")
    exact_fraction = check_fraction("exact_fraction", exact_fraction)
    tight_fraction = check_fraction("tight_fraction", tight_fraction)
    heading_fraction = check_fraction("heading_fraction", heading_fraction)
    forbidden_fraction = check_fraction("forbidden_fraction", forbidden_fraction)
    speed_lo, speed_hi = check_range("speed", speed)
    tr_lo, tr_hi = check_range("turn_radius", turn_radius)
    rad_lo, rad_hi = check_range("radius", radius, positive=False)
    check(rad_lo >= 0, f"radius: low end {rad_lo:g} must be >= 0")
    hw_lo, hw_hi = check_range("heading_width", heading_width)
    gh_lo, gh_hi = check_range("gaussian_height", gaussian_height)
    gs_lo, gs_hi = check_range("gaussian_sigma", gaussian_sigma)
    check(hw_hi < 360, f"heading_width: high end {hw_hi:g} must be below 360")
    if leg is None:
        leg = 0.25 * 0.5 * (sx + sy)
    check(leg > 0, f"leg: {leg:g} must be above 0")

    rng = np.random.default_rng(seed)
    q_pos = quantum(max(sx, sy))  # 200 -> 0.01
    r_arc_max = ARC_SPREAD * tr_hi
    # Paths keep this far from keep-outs, so waypoint circles (centre within 0.8 r of the path)
    # never reach into one.
    clearance = 2.0 * rad_hi + q_pos
    map_margin = 0.005 * min(sx, sy)  # the path keeps this far inside the map
    edge = 2.0 * r_arc_max + 2.0 * map_margin  # targets and starts keep this far from the border
    check(
        min(sx, sy) > 3.0 * edge,
        f"size: {sx:g} x {sy:g} is too small for turn radius up to {tr_hi:g} "
        f"(need each side above {3.0 * edge:g})",
    )

    # ---- vehicles
    vlist: list[Vehicle] = []
    for i in range(vehicles):
        sp = round(float(rng.uniform(speed_lo, speed_hi)), 1)
        tr = round(float(rng.uniform(tr_lo, tr_hi)), 2)
        sp = min(max(sp, speed_lo), speed_hi)
        tr = min(max(tr, tr_lo), tr_hi)
        x = round_to(float(rng.uniform(edge, sx - edge)), q_pos)
        y = round_to(float(rng.uniform(edge, sy - edge)), q_pos)
        h = round(float(rng.uniform(0.0, 360.0)), 1) % 360.0
        vlist.append(Vehicle(id=f"uav{i + 1}", start=(x, y), heading=h, speed=sp, turn_radius=tr))

    # ---- keep-outs, away from the starts
    tris: list[tuple[tuple[float, float], ...]] = []
    away = clearance + 2.0 * r_arc_max + 1.0
    side = min(sx, sy)
    for _ in range(keepouts):
        for _attempt in range(200):
            cx = float(rng.uniform(0.1 * sx, 0.9 * sx))
            cy = float(rng.uniform(0.1 * sy, 0.9 * sy))
            rad = float(rng.uniform(0.04, 0.10)) * side
            a0 = float(rng.uniform(0, 2 * math.pi))
            tri = []
            for j in range(3):
                a = a0 + 2 * math.pi * j / 3 + float(rng.uniform(-0.4, 0.4))
                rr = rad * float(rng.uniform(0.6, 1.0))
                px = min(max(cx + rr * math.cos(a), 0.0), sx)
                py = min(max(cy + rr * math.sin(a), 0.0), sy)
                tri.append((round_to(px, q_pos), round_to(py, q_pos)))
            t = tuple(tri)
            if abs(triangle_signed_area(t)) < 0.02 * rad * rad:
                continue
            if any(point_in_triangle(v.start[0], v.start[1], t, -away) for v in vlist):
                continue
            tris.append(t)
            break

    def free_point(x: float, y: float, margin: float) -> bool:
        return not any(point_in_triangle(x, y, t, -margin) for t in tris)

    def seg_ok(seg: Seg) -> bool:
        if not segment_in_map(seg, (sx, sy), -map_margin):
            return False
        return not any(segment_hits_triangle(seg, t, -clearance) for t in tris)

    # ---- waypoints per vehicle
    owner = rng.integers(0, vehicles, size=waypoints) if waypoints else np.zeros(0, dtype=int)
    counts = np.bincount(owner, minlength=vehicles)

    # ---- paths and drop points
    paths: list[list[Seg]] = []
    drops: list[_Drop] = []
    for i, v in enumerate(vlist):
        n = int(counts[i])
        if n == 0:
            paths.append([])
            continue
        target_len = n * leg * float(rng.uniform(0.8, 1.2))
        segs = _fly(rng, v, target_len, (sx, sy), edge, away, seg_ok, free_point)
        paths.append(segs)
        s0 = 0.05 * target_len
        width = (target_len - s0) / n
        for j in range(n):
            s = s0 + (j + float(rng.uniform(0.15, 0.85))) * width
            x, y, th = _pose_at(segs, s)
            drops.append(_Drop(i, s, s / v.speed, x, y, norm_deg(math.degrees(th))))

    horizon = max((d.time for d in drops), default=1.0)
    w_scale = slack * horizon
    q_t = quantum(horizon)

    # ---- waypoint attributes; ids w1..wN in a random order (the order tells nothing)
    order = rng.permutation(len(drops))
    wp_of_drop: dict[int, Waypoint] = {}
    for rank, di in enumerate(order):
        d = drops[int(di)]
        r = round(float(rng.uniform(rad_lo, rad_hi)), 2)
        r = min(max(r, rad_lo), rad_hi)
        off = 0.8 * r * float(rng.uniform(0.0, 1.0))
        ang = float(rng.uniform(0.0, 2 * math.pi))
        cx = round_to(d.x + off * math.cos(ang), q_pos)
        cy = round_to(d.y + off * math.sin(ang), q_pos)
        if not (0 <= cx <= sx and 0 <= cy <= sy and math.hypot(cx - d.x, cy - d.y) <= 0.9 * r):
            cx, cy = d.x, d.y
        window = _window(rng, d.time, w_scale, q_t, tight_fraction, open_windows)
        heading = (0.0, 360.0)
        if heading_ranges and float(rng.uniform()) < heading_fraction:
            heading = _heading_range(rng, d.heading, hw_lo, hw_hi)
        forb: tuple[str, ...] = ()
        if forbidden and vehicles > 1 and float(rng.uniform()) < forbidden_fraction:
            others = [j for j in range(vehicles) if j != d.vehicle]
            k = int(rng.integers(1, min(2, len(others)) + 1))
            pick = sorted(int(j) for j in rng.choice(others, size=k, replace=False))
            forb = tuple(vlist[j].id for j in pick)
        wp_of_drop[int(di)] = Waypoint(
            id=f"w{rank + 1}", center=(cx, cy), radius=r, window=window, heading=heading,
            forbidden_vehicles=forb,
        )
    wps = [wp_of_drop[int(di)] for di in order]

    # ---- relative constraints between random pairs
    rels: list[Relative] = []
    n_w = len(drops)
    pairs_seen: set[tuple[int, int]] = set()
    want = min(relative, n_w * (n_w - 1) // 2)
    tries = 0
    while len(rels) < want and tries < 100 * (want + 1):
        tries += 1
        a, b = (int(x) for x in rng.choice(n_w, size=2, replace=False))
        if (min(a, b), max(a, b)) in pairs_seen:
            continue
        pairs_seen.add((min(a, b), max(a, b)))
        delta = drops[b].time - drops[a].time
        fa, fb = wp_of_drop[a].id, wp_of_drop[b].id
        u = float(rng.uniform())
        if u < exact_fraction:
            rels.append(Relative(from_=fa, to=fb, min=delta, max=delta))
            continue
        kind = int(rng.integers(0, 3))
        lo = floor_to(delta - float(rng.uniform(0.05, 1.0)) * w_scale, q_t)
        hi = ceil_to(delta + float(rng.uniform(0.05, 1.0)) * w_scale, q_t)
        if kind == 0:
            rels.append(Relative(from_=fa, to=fb, min=lo))
        elif kind == 1:
            rels.append(Relative(from_=fa, to=fb, max=hi))
        else:
            rels.append(Relative(from_=fa, to=fb, min=lo, max=hi))

    # ---- cost field
    gs = []
    for _ in range(gaussians):
        gs.append(Gaussian(
            center=(round_to(float(rng.uniform(0, sx)), q_pos),
                    round_to(float(rng.uniform(0, sy)), q_pos)),
            height=round(float(rng.uniform(gh_lo, gh_hi)), 2),
            sigma=(round(float(rng.uniform(gs_lo, gs_hi)) * sx, 2),
                   round(float(rng.uniform(gs_lo, gs_hi)) * sy, 2)),
            correlation=round(float(rng.uniform(-0.6, 0.6)), 2),
        ))
    cost = CostField(base=1.0, gaussians=tuple(gs))

    inst = Instance(
        name=name or f"planted-v{vehicles}-wp{waypoints}-s{seed}",
        size=(sx, sy),
        units=Units(distance=units[0], time=units[1]) if units else None,
        vehicles=tuple(vlist),
        waypoints=tuple(sorted(wps, key=lambda w: int(w.id[1:]))),
        relative=tuple(rels),
        cost=cost,
        keepouts=tuple(tris),
        objective=Objective(makespan_weight=float(makespan_weight)),
    )
    plan = _plan(inst, paths, drops, wp_of_drop)
    return inst, plan


def _fly(rng, v: Vehicle, target_len: float, size, edge: float, target_margin: float,
         seg_ok, free_point) -> list[Seg]:
    """Segments from the vehicle's start: turn towards a random target, then straight to it."""
    sx, sy = size
    x, y, th = v.start[0], v.start[1], math.radians(v.heading)
    segs: list[Seg] = []
    total = 0.0
    tries = 0
    while total < target_len:
        tries += 1
        if tries > MAX_TRIES:
            raise RuntimeError(f"could not plant a path for {v.id}; try another seed")
        px = float(rng.uniform(edge, sx - edge))
        py = float(rng.uniform(edge, sy - edge))
        if not free_point(px, py, target_margin):
            continue
        if math.hypot(px - x, py - y) < 0.05 * min(sx, sy):
            continue
        cross = math.cos(th) * (py - y) - math.sin(th) * (px - x)
        k = 1 if cross > 0 else -1
        if float(rng.uniform()) < 0.2:
            k = -k
        r = v.turn_radius
        if float(rng.uniform()) >= 0.3:
            r = min(v.turn_radius * float(rng.uniform(1.0, ARC_SPREAD)), ARC_SPREAD * v.turn_radius)
        pieces = _turn_then_line(x, y, th, k, r, px, py)
        if pieces is None:
            continue
        if not all(seg_ok(p) for p in pieces):
            continue
        segs.extend(pieces)
        x, y, th = _seg_end(pieces[-1])
        th = float(norm_rad(th))
        total += sum(p.length for p in pieces)
    return segs


def _pose_at(segs: list[Seg], s: float) -> tuple[float, float, float]:
    """Pose at arc length s, in scalar math (bit-for-bit the same on every run)."""
    for seg in segs:
        if s <= seg.length or seg is segs[-1]:
            u = min(s, seg.length)
            if seg.k == 0:
                return (seg.x + u * math.cos(seg.theta), seg.y + u * math.sin(seg.theta),
                        seg.theta)
            cx, cy = seg.center()
            phi = seg.theta - seg.k * math.pi / 2.0 + seg.k * u / seg.radius
            return (cx + seg.radius * math.cos(phi), cy + seg.radius * math.sin(phi),
                    seg.theta + seg.k * u / seg.radius)
        s -= seg.length
    raise ValueError("empty path")


def _seg_end(seg: Seg) -> tuple[float, float, float]:
    return _pose_at([seg], seg.length)


def _sig(x: float) -> float:
    """x to 10 significant digits: costs come from vectorised sums whose last bits may vary
    from run to run (SIMD alignment); the contract's cost tolerance is 1e-3 relative."""
    return float(f"{x:.10g}")


def _turn_then_line(x, y, th, k, r, px, py) -> list[Seg] | None:
    """An arc of radius r turning k from pose (x, y, th) until heading at (px, py), then the line."""
    cx, cy = x - k * r * math.sin(th), y + k * r * math.cos(th)
    d = math.hypot(px - cx, py - cy)
    if d <= 1.001 * r:
        return None
    ell = math.sqrt(d * d - r * r)
    psi = math.atan2(py - cy, px - cx)
    phi = psi - k * math.atan2(ell, r)
    phi0 = th - k * math.pi / 2.0
    sweep = (k * (phi - phi0)) % (2.0 * math.pi)
    out: list[Seg] = []
    if sweep * r > 1e-9:
        arc = Seg(x, y, th, sweep * r, k, r)
        out.append(arc)
        x, y, th = _seg_end(arc)
        th = float(norm_rad(th))
    out.append(Seg(x, y, th, ell))
    return out


def _window(rng, t: float, w: float, q: float, tight_fraction: float, open_windows: bool = True):
    """A window around pass time t: tight, wide, opening late and never closing, or open.
    Without open_windows the last two kinds are wide too (the same draws either way)."""
    u = float(rng.uniform())
    a, b = float(rng.uniform()), float(rng.uniform())
    if u < tight_fraction:
        lo, hi = t - (0.02 + 0.08 * a) * w, t + (0.02 + 0.08 * b) * w
        return (max(0.0, floor_to(lo, q)), ceil_to(hi, q))
    rest = (u - tight_fraction) / max(1e-12, 1.0 - tight_fraction)
    if rest < 0.45 or not open_windows:  # wide
        lo, hi = t - (0.2 + 0.8 * a) * w, t + (0.2 + 0.8 * b) * w
        return (max(0.0, floor_to(lo, q)), ceil_to(hi, q))
    if rest < 0.75:  # opens late, never closes
        return (max(0.0, floor_to(t - (0.1 + 0.9 * a) * w, q)), None)
    return (0.0, None)


def _heading_range(rng, h: float, w_lo: float, w_hi: float) -> tuple[float, float]:
    width = float(rng.uniform(w_lo, w_hi))
    u = float(rng.uniform(0.1, 0.9))
    lo_raw = h - u * width
    lo = floor_to(lo_raw, 0.1)
    hi = ceil_to(lo_raw + width, 0.1)
    lo_n = round(norm_deg(lo), 1) % 360.0
    hi_n = round(norm_deg(hi), 1) % 360.0
    if lo_n == hi_n or not heading_in_range_deg(h, lo_n, hi_n):
        return (0.0, 360.0)
    return (lo_n, hi_n)


def _plan(inst: Instance, paths: list[list[Seg]], drops: list[_Drop],
          wp_of_drop: dict[int, Waypoint]) -> Plan:
    field = Field(inst.cost)
    vplans: list[VehiclePlan] = []
    for i, v in enumerate(inst.vehicles):
        mine = sorted((di for di, d in enumerate(drops) if d.vehicle == i),
                      key=lambda di: drops[di].time)
        if not mine:
            vplans.append(VehiclePlan(id=v.id, visits=(), path=(), cost=0.0, makespan=0.0))
            continue
        segs = paths[i]
        s_last = drops[mine[-1]].s
        # Keep the pieces up to the one holding the last visit (the path is longer than needed).
        cum = 0.0
        kept: list[Seg] = []
        for seg in segs:
            kept.append(seg)
            cum += seg.length
            if cum > s_last:
                break
        visits = tuple(
            Visit(waypoint=wp_of_drop[di].id, time=drops[di].time,
                  pose=(drops[di].x, drops[di].y, drops[di].heading))
            for di in mine
        )
        t_last = drops[mine[-1]].time
        vplans.append(VehiclePlan(
            id=v.id, visits=visits, path=tuple(to_model(s) for s in kept),
            cost=_sig(path_cost(field, kept, v.speed, upto=s_last)), makespan=t_last,
        ))
    cost = _sig(sum(vp.cost for vp in vplans))
    makespan = max(vp.makespan for vp in vplans)
    return Plan(
        format=PLAN_FORMAT,
        instance=inst,
        status="complete",
        objective=_sig(cost + inst.objective.makespan_weight * makespan),
        cost=cost,
        makespan=makespan,
        unassigned=(),
        vehicles=tuple(vplans),
    )
