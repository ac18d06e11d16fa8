"""Reasons, in words a person can act on, for waypoints a plan leaves unassigned.

Checked in order, the first that applies wins: every vehicle forbidden; every allowed vehicle
starts inside a keep-out (it cannot fly at all); the waypoint's circle lies inside a keep-out;
no allowed vehicle can reach the waypoint (keep-outs enclose it or its approach); the window
closes before the earliest allowed vehicle can arrive (the pre-computed fastest leg, never less
than the straight line); its relative constraints contradict each other or the windows; the router gave it
up; otherwise it did not fit into any schedule beside the others.

The pre-flight check (`check.py`) asks the same questions before any grid exists: whether a
waypoint is impossible on its own (`impossible_alone`, with the straight line for the earliest
arrival) and which waypoints sit on a contradictory cycle (`conflict_cycles`).

Each reason starts with the waypoint's own id. Relative constraints bind achieved waypoints
only, so contradictions are looked for among the waypoints that could each be achieved on
their own: a cycle of constraints t(b) - t(a) <= w (windows tie each waypoint to time zero)
whose weights sum below zero, with the validator's time tolerance granted on every edge.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from .geometry.keepout import point_in_triangle, starts_in_keepouts
from .model import Instance
from .numeric import InstanceArrays
from .stages import Estimates
from .timetable.stn import STN

_MAX_IDS = 5  # waypoint ids named in one relative-constraint reason


def _fmt_time(t: float, unit: str | None) -> str:
    return f"{t:.3g} {unit}" if unit else f"{t:.3g}"


def straight_line_time(instance: Instance, v: int, j: int) -> float:
    """A lower bound on vehicle v's arrival at waypoint j's circle: the straight line."""
    veh, w = instance.vehicles[v], instance.waypoints[j]
    gap = math.hypot(w.center[0] - veh.start[0], w.center[1] - veh.start[1]) - w.radius
    return max(gap, 0.0) / veh.speed


@dataclass(frozen=True)
class Impossible:
    """Why a waypoint cannot be achieved even on its own: the waypoint's field to blame
    (`forbidden_vehicles`, `center`, `window`; empty when it is the vehicles' starts) and the
    reason, without the waypoint's id."""

    field: str
    reason: str


def impossible_alone(
    instance: Instance, j: int, trapped: Mapping[int, int], earliest: Callable[[int], float], unit: str | None
) -> Impossible | None:
    """Why waypoint j cannot be achieved even on its own, or None when it might be.

    `trapped` maps the vehicles that start inside a keep-out to that keep-out
    (`starts_in_keepouts`); `earliest(v)` is a lower bound on vehicle v's arrival at the
    circle, infinite when it cannot get there at all.
    """
    w = instance.waypoints[j]
    vids = [v.id for v in instance.vehicles]
    allowed = [v for v, vid in enumerate(vids) if w.allows(vid)]
    if not allowed:
        return Impossible("forbidden_vehicles", f"every vehicle is forbidden ({', '.join(vids)})")
    free = [v for v in allowed if v not in trapped]
    if not free:
        inside = ", ".join(f"{vids[v]} in keepouts[{trapped[v]}]" for v in allowed)
        return Impossible("", f"every allowed vehicle starts inside a keep-out ({inside}), so none can fly")
    for t, tri in enumerate(instance.keepouts):
        if point_in_triangle(w.center[0], w.center[1], tri, w.radius + instance.pos_tol):
            return Impossible("center", f"its circle lies inside a keep-out (keepouts[{t}]), where no vehicle may fly")
    first = min(earliest(v) for v in free)
    if not math.isfinite(first):
        return Impossible("", "no allowed vehicle can reach it (keep-outs enclose it or its approach)")
    if first > w.t_end and first > w.t_end + instance.time_tol:  # (time_tol reads every window)
        return Impossible(
            "window",
            f"window closes at {_fmt_time(w.t_end, unit)}; "
            f"the earliest allowed vehicle arrives at {_fmt_time(first, unit)}",
        )
    return None


def explain_unassigned(
    instance: Instance, est: Estimates, unassigned: Sequence[int], dropped: Mapping[int, str]
) -> dict[int, str]:
    if not unassigned:
        return {}
    unit = instance.units.time if instance.units else None
    trapped = starts_in_keepouts([v.start for v in instance.vehicles], instance.keepouts, instance.pos_tol)

    def earliest(j: int) -> Callable[[int], float]:
        # The estimate, but never below the straight line (it may reach a grid cell short of the circle).
        return lambda v: max(est.leg(v, v, j).t_min, straight_line_time(instance, v, j))

    alone = {j: impossible_alone(instance, j, trapped, earliest(j), unit) for j in range(len(instance.waypoints))}
    conflicts = relative_conflicts(instance, {j for j, why in alone.items() if why is None})
    out: dict[int, str] = {}
    for j in unassigned:
        w = instance.waypoints[j]
        if (why := alone[j]) is not None:
            out[j] = f"{w.id}: {why.reason}"
        elif j in conflicts:
            out[j] = conflicts[j]
        elif j in dropped:
            out[j] = f"{w.id}: {dropped[j]}"
        else:
            out[j] = f"{w.id}: could not be fitted into any allowed vehicle's schedule with the other waypoints"
    return out


def relative_conflicts(instance: Instance, possible: set[int]) -> dict[int, str]:
    """Reasons for the waypoints (of `possible`) on a contradictory cycle of constraints
    (`conflict_cycles`); each names the waypoints of its cycle, this waypoint first."""
    out: dict[int, str] = {}
    for j, cycle in conflict_cycles(instance, possible).items():
        out[j] = _conflict_reason([instance.waypoints[q].id for q in cycle.waypoints], cycle.windows)
    return out


@dataclass(frozen=True)
class ConflictCycle:
    """A contradictory cycle of constraints: its waypoints (by index, the one it was traced
    through first) and whether it passes through time zero, so that windows take part."""

    waypoints: tuple[int, ...]
    windows: bool


def conflict_cycles(instance: Instance, possible: set[int]) -> dict[int, ConflictCycle]:
    """The waypoints (of `possible`) on a contradictory cycle of constraints, with a cycle each.

    Nodes: time zero and every possible waypoint on a relative constraint between possible
    waypoints. Edges a -> b of weight w mean t(b) - t(a) <= w + tol: windows (time zero to the
    waypoint, t <= end; back, t >= max(start, 0)) and relative constraints (t(to) - t(from) <=
    max; t(from) - t(to) <= -min). A node on a negative closed walk cannot be achieved together
    with the other waypoints of that walk.
    """
    rels = [(a, b, lo, hi) for a, b, lo, hi in InstanceArrays.of(instance).relative() if a in possible and b in possible]
    if not rels:
        return {}
    nodes = sorted({a for a, _, _, _ in rels} | {b for _, b, _, _ in rels})
    pos = {j: i + 1 for i, j in enumerate(nodes)}  # node 0 is time zero
    n = len(nodes) + 1
    tol = instance.time_tol
    edges: list[tuple[int, int, float]] = []

    def edge(a: int, b: int, w: float) -> None:
        if w < math.inf:
            edges.append((a, b, w + tol))

    for j in nodes:
        wp = instance.waypoints[j]
        edge(0, pos[j], wp.t_end)
        edge(pos[j], 0, -max(wp.t_start, 0.0))
    for a, b, lo, hi in rels:
        edge(pos[a], pos[b], hi)
        edge(pos[b], pos[a], -lo)
    if not _has_negative_cycle(n, edges):
        return {}
    stn = STN(n, hops=True)
    for a, b, w in edges:
        stn.add(a, b, w)
    stn.close()
    out: dict[int, ConflictCycle] = {}
    order = {p: j for j, p in pos.items()}
    for p in range(1, n):
        if not stn.on_negative_cycle(p):
            continue
        walk, seen = stn.cycle_through(p)
        others = [order[q] for q in walk if q not in (0, p)]
        out[order[p]] = ConflictCycle((order[p], *dict.fromkeys(others)), 0 in seen)
    return out


def _has_negative_cycle(n: int, edges: list[tuple[int, int, float]]) -> bool:
    """Bellman-Ford from a virtual source joined to every point: O(n x edges) at worst, and a
    few sweeps on the networks of real instances, where the STN's closure (`STN.close`) is
    O(n^3): it is only built when there is a contradiction to name."""
    src = np.array([a for a, _, _ in edges], dtype=np.intp)
    dst = np.array([b for _, b, _ in edges], dtype=np.intp)
    w = np.array([x for _, _, x in edges], dtype=float)
    dist = np.zeros(n)
    for _ in range(n):
        new = dist.copy()
        np.minimum.at(new, dst, dist[src] + w)
        if np.array_equal(new, dist):
            return False
        dist = new
    return True


def _conflict_reason(ids: list[str], windows: bool) -> str:
    what = "relative constraints contradict each other" + (" or their windows" if windows else "")
    if len(ids) == 1:  # the walk could not be traced; say what is known
        return f"{ids[0]}: its {what}"
    shown = ids[:_MAX_IDS]
    more = len(ids) - len(shown)
    if more:
        names = f"{', '.join(shown)} and {more} more"
    else:
        names = f"{', '.join(shown[:-1])} and {shown[-1]}"
    return f"{names}: {what}, so not all of them can be achieved"
