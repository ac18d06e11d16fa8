"""Reasons, in words a person can act on, for waypoints a plan leaves unassigned.

Checked in order, the first that applies wins: every vehicle forbidden; no allowed vehicle can
reach the waypoint at all (keep-outs); the window closes before the earliest allowed vehicle can
arrive; its relative constraints contradict each other or the windows; the router gave it up;
otherwise it did not fit into any schedule beside the others.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import NegativeCycleError, bellman_ford

from .model import Instance
from .precompute import Estimates


def _fmt_time(t: float, unit: str | None) -> str:
    return f"{t:.3g} {unit}" if unit else f"{t:.3g}"


def explain_unassigned(
    instance: Instance, est: Estimates, unassigned: Sequence[int], dropped: Mapping[int, str]
) -> dict[int, str]:
    unit = instance.units.time if instance.units else None
    vids = [v.id for v in instance.vehicles]
    conflicts = _relative_conflicts(instance)
    out: dict[int, str] = {}
    for j in unassigned:
        w = instance.waypoints[j]
        allowed = [v for v, vid in enumerate(vids) if vid not in w.forbidden_vehicles]
        if not allowed:
            out[j] = f"{w.id}: every vehicle is forbidden ({', '.join(vids)})"
            continue
        earliest = min(est.leg(v, v, j).t_min for v in allowed)
        if not math.isfinite(earliest):
            out[j] = f"{w.id}: no allowed vehicle can reach it (keep-outs enclose it or its approach)"
            continue
        if earliest > w.t_end + instance.time_tol:
            out[j] = (
                f"{w.id}: window closes at {_fmt_time(w.t_end, unit)}; "
                f"the earliest allowed vehicle arrives at {_fmt_time(earliest, unit)}"
            )
            continue
        if j in conflicts:
            out[j] = conflicts[j]
            continue
        if j in dropped:
            out[j] = f"{w.id}: {dropped[j]}"
            continue
        out[j] = f"{w.id}: could not be fitted into any allowed vehicle's schedule with the other waypoints"
    return out


def _relative_conflicts(instance: Instance) -> dict[int, str]:
    """Waypoints whose relative constraints and windows alone are contradictory (a negative cycle)."""
    if not instance.relative:
        return {}
    idx = instance.waypoint_index()
    n = len(instance.waypoints) + 1  # node 0 is time zero
    rows: list[int] = []
    cols: list[int] = []
    vals: list[float] = []

    def edge(a: int, b: int, w: float) -> None:  # t_b - t_a <= w
        if math.isfinite(w):
            rows.append(a)
            cols.append(b)
            vals.append(w)

    for j, w in enumerate(instance.waypoints):
        edge(0, j + 1, w.t_end)
        edge(j + 1, 0, -max(w.t_start, 0.0))
    for r in instance.relative:
        a, b = idx[r.from_] + 1, idx[r.to] + 1
        edge(a, b, r.hi)
        edge(b, a, -r.lo)
    graph = coo_matrix((np.array(vals) + 0.0, (rows, cols)), shape=(n, n)).tocsr()
    # csgraph drops explicit zeros; shift zero weights to a tiny value of the right sign.
    graph.data[graph.data == 0.0] = 1e-300
    try:
        bellman_ford(graph, directed=True, indices=0)
        return {}
    except NegativeCycleError:
        pass
    # Find the waypoints on contradictory relative constraints, pairwise.
    out: dict[int, str] = {}
    for r in instance.relative:
        a, b = idx[r.from_], idx[r.to]
        wa, wb = instance.waypoints[a], instance.waypoints[b]
        lo = max(r.lo, wb.t_start - wa.t_end)
        hi = min(r.hi, wb.t_end - max(wa.t_start, 0.0))
        others = [q for q in instance.relative if q is not r and {q.from_, q.to} == {r.from_, r.to}]
        for q in others:
            if q.from_ == r.from_:
                lo, hi = max(lo, q.lo), min(hi, q.hi)
            else:
                lo, hi = max(lo, -q.hi), min(hi, -q.lo)
        if lo > hi + instance.time_tol:
            msg = f"{wa.id} and {wb.id}: relative constraints contradict each other or their windows"
            out.setdefault(a, msg)
            out.setdefault(b, msg)
    if not out:
        # A longer cycle: name every waypoint on a relative constraint as suspect.
        for r in instance.relative:
            for k in (idx[r.from_], idx[r.to]):
                out.setdefault(k, f"{instance.waypoints[k].id}: its relative constraints form a contradictory cycle")
    return out
