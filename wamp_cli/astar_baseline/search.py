"""One vehicle's A* over pose, arc length and the waypoints achieved (see the package doc)."""

from __future__ import annotations

import heapq
import math
import time
from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from ..geometry.angles import heading_in_range_deg, norm_deg
from ..geometry.costfield import Field
from ..geometry.keepout import segment_hits_triangle, segment_in_map
from ..geometry.path_cost import segment_integral
from ..geometry.segments import Seg
from ..model import Instance
from ..numeric import InstanceArrays
from .heuristic import spanning_tree_weight
from .primitives import QUARTER, CostRate, Primitive, motion_primitives, point_on

SAMPLES = 8  # points spread along a primitive when looking for a visit
# Memory of one stored state (node lists, duplicate table, open list), measured on CPython as
# the growth of the peak resident set between 26k and 230k states.
STATE_BYTES = 350


class BaselineStatus(StrEnum):
    SOLVED = "solved"
    NODE_LIMIT = "node_limit"
    MEMORY_LIMIT = "memory_limit"
    TIME_LIMIT = "time_limit"
    NO_SOLUTION = "no_solution"




@dataclass
class SearchOutcome:
    """Outcome of one vehicle's search."""

    status: BaselineStatus
    expanded: int
    generated: int
    best: int
    segs: tuple[Seg, ...] = ()
    visits: tuple[tuple[int, float], ...] = ()  # (waypoint index, time)
    cost: float = math.inf
    h_start: float = math.nan
    mem_mb: float = 0.0


# ----------------------------------------------------------------------------- public API


def search_vehicle(
    instance: Instance,
    vi: int,
    targets: list[int],
    fixed_times: dict[int, float],
    pair: np.ndarray,
    rate: CostRate,
    field: Field,
    step: float,
    res: float,
    use_time: bool,
    budget: int,
    state_limit: int | None,
    deadline: float | None = None,
) -> SearchOutcome:
    vehicle = instance.vehicles[vi]
    speed = float(vehicle.speed)
    radius = float(vehicle.turn_radius)
    theta0 = math.radians(vehicle.heading)
    base = rate.base
    xmax, ymax = float(instance.size[0]), float(instance.size[1])
    wps = instance.waypoints
    n_t = len(targets)
    full = (1 << n_t) - 1
    # Per target: centre, radius, window in arc length, heading range (None = any).
    tx = [float(wps[j].center[0]) for j in targets]
    ty = [float(wps[j].center[1]) for j in targets]
    tr = [float(wps[j].radius) for j in targets]
    ts = [float(wps[j].t_start) * speed for j in targets]
    te = [float(wps[j].t_end) * speed for j in targets]
    th = [None if wps[j].heading[1] - wps[j].heading[0] >= 360.0 else wps[j].heading for j in targets]
    pos = {j: b for b, j in enumerate(targets)}
    # Relative constraints as (from, to, lo, hi) over waypoint indices, touching a target.
    rels = [(a, b, lo, hi) for a, b, lo, hi in InstanceArrays.of(instance).relative() if a in pos or b in pos]
    rels_of: dict[int, list[tuple[int, int, float, float]]] = {j: [] for j in targets}
    for rl in rels:
        for j in (rl[0], rl[1]):
            if j in rels_of:
                rels_of[j].append(rl)
    n_w = len(wps)

    tpair = pair[np.ix_(targets, targets)] / speed
    mst_cache: dict[int, float] = {}

    def mst(mask: int) -> float:
        v = mst_cache.get(mask)
        if v is None:
            left = [b for b in range(n_t) if not (mask >> b) & 1]
            v = spanning_tree_weight(tpair[np.ix_(left, left)]) if len(left) > 1 else 0.0
            mst_cache[mask] = v
        return v

    prims = motion_primitives(theta0, radius, step, rate.piece)
    reach = max(step, radius * QUARTER)  # no primitive point is further than this from its start
    tris = [tuple(tuple(map(float, p)) for p in tri) for tri in instance.keepouts]
    tri_box = [
        (min(p[0] for p in t) - reach, min(p[1] for p in t) - reach, max(p[0] for p in t) + reach,
         max(p[1] for p in t) + reach)
        for t in tris
    ]  # fmt: skip
    size = (xmax, ymax)

    tres = step / speed  # time bucket when time is part of the state
    nxb = int(xmax / res) + 3
    nyb = int(ymax / res) + 3

    def key_of(x: float, y: float, k: int, mask: int, s: float) -> int:
        kk = (round(x / res) + 1) + nxb * ((round(y / res) + 1) + nyb * (k + 8 * mask))
        if use_time:
            kk += nxb * nyb * 8 * (full + 1) * int(s / speed / tres)
        return kk

    def h_at(x: float, y: float, mask: int) -> float:
        best = math.inf
        for b in range(n_t):
            if not (mask >> b) & 1:
                d = math.hypot(x - tx[b], y - ty[b]) - tr[b]
                if d < best:
                    best = d
        return base * max(0.0, best) / speed + mst(mask)

    def dead(x: float, y: float, s: float, mask: int, times: tuple) -> bool:
        """Can a remaining window end or relative constraint no longer be met?"""
        for b in range(n_t):
            if not (mask >> b) & 1 and te[b] != math.inf:
                if s + max(0.0, math.hypot(x - tx[b], y - ty[b]) - tr[b]) > te[b] * (1 + 1e-12):
                    return True
        t_now = s / speed
        for a, b2, lo, hi in rels:
            ta, tb = times[a], times[b2]
            if ta is not None and tb is None and b2 in pos and t_now - ta > hi:
                return True
            if tb is not None and ta is None and a in pos and tb - t_now < lo:
                return True
        return False

    # Node storage (parallel lists).
    nx_: list[float] = []
    ny_: list[float] = []
    nk: list[int] = []
    ns: list[float] = []
    ng: list[float] = []
    nmask: list[int] = []
    npar: list[int] = []
    nprim: list[int] = []  # index into prims[k_parent], -1 at the root
    ncut: list[float] = []  # flown length of the primitive (< full only at a goal)
    ntimes: list[tuple] = []
    nvis: list[tuple | None] = []  # (waypoint index, time) added by this node's primitive
    nkey: list[int] = []

    times0 = tuple(fixed_times.get(j) for j in range(n_w))
    x0, y0 = float(vehicle.start[0]), float(vehicle.start[1])
    best_g: dict[int, float] = {}

    def add(x, y, k, s, g, mask, par, prim, cut, times, vis) -> int | None:
        kk = key_of(x, y, k, mask, s)
        old = best_g.get(kk)
        if old is not None and old <= g:
            return None
        best_g[kk] = g
        nx_.append(x)
        ny_.append(y)
        nk.append(k)
        ns.append(s)
        ng.append(g)
        nmask.append(mask)
        npar.append(par)
        nprim.append(prim)
        ncut.append(cut)
        ntimes.append(times)
        nvis.append(vis)
        nkey.append(kk)
        return len(ng) - 1

    root = add(x0, y0, 0, 0.0, 0.0, 0, -1, -1, 0.0, times0, None)
    h0 = h_at(x0, y0, 0)
    heap: list[tuple[float, float, int]] = [(h0, h0, root)]
    expanded = 0
    generated = 1
    best_count = 0

    def visit_candidates(x, y, k, s0, prim: Primitive, mask: int) -> list[tuple[float, int]]:
        """(arc length within the primitive, target bit) for every target this primitive achieves."""
        theta = theta0 + k * QUARTER
        out = []
        for b in range(n_t):
            if (mask >> b) & 1:
                continue
            cxw, cyw, rw = tx[b], ty[b], tr[b]
            if math.hypot(x - cxw, y - cyw) > rw + prim.length + 1e-9:
                continue
            length = prim.length
            cands = [length * i / SAMPLES for i in range(1, SAMPLES + 1)]
            for sw in (ts[b] - s0, te[b] - s0):
                if 0.0 < sw < length:
                    cands.append(sw)
            if prim.turn == 0:
                u = (cxw - x) * math.cos(theta) + (cyw - y) * math.sin(theta)
            else:
                ccx = x - prim.turn * radius * math.sin(theta)
                ccy = y + prim.turn * radius * math.cos(theta)
                psi0 = theta - prim.turn * math.pi / 2.0
                psi = math.atan2(cyw - ccy, cxw - ccx)
                u = ((psi - psi0) * prim.turn) % (2.0 * math.pi) * radius
            if 0.0 < u < length:
                cands.append(u)
            best_d, best_s = math.inf, None
            for sc in cands:
                ox, oy, hd = point_on(theta, prim.turn, radius, sc)
                d = math.hypot(x + ox - cxw, y + oy - cyw)
                if d > rw or d >= best_d:
                    continue
                if not (ts[b] <= s0 + sc <= te[b]):
                    continue
                if th[b] is not None and not heading_in_range_deg(norm_deg(math.degrees(hd)), th[b][0], th[b][1]):
                    continue
                best_d, best_s = d, sc
            if best_s is not None:
                out.append((best_s, b))
        out.sort()
        return out

    while heap:
        f, _h, idx = heapq.heappop(heap)
        if ng[idx] > best_g.get(nkey[idx], math.inf):
            continue  # a cheaper copy of this state was found later
        mask = nmask[idx]
        if mask == full:
            return _finish(prims, theta0, x0, y0, npar, nprim, nk, nx_, ny_, ncut, nvis, ng, idx,
                           expanded, generated, n_t, h0)  # fmt: skip
        if expanded >= budget:
            return SearchOutcome(BaselineStatus.NODE_LIMIT, expanded, generated, best_count, h_start=h0)
        if deadline is not None and expanded % 1024 == 0 and time.perf_counter() > deadline:
            return SearchOutcome(BaselineStatus.TIME_LIMIT, expanded, generated, best_count, h_start=h0)
        if state_limit is not None and generated > state_limit:
            mem_mb = generated * STATE_BYTES / 2**20
            return SearchOutcome(BaselineStatus.MEMORY_LIMIT, expanded, generated, best_count, h_start=h0, mem_mb=mem_mb)
        expanded += 1
        x, y, k, s0, g0, times = nx_[idx], ny_[idx], nk[idx], ns[idx], ng[idx], ntimes[idx]
        theta = theta0 + k * QUARTER
        for pi, prim in enumerate(prims[k]):
            ex, ey = x + prim.dx, y + prim.dy
            # Map and keep-outs (exact tests only near the border or a triangle).
            if not (reach <= x <= xmax - reach and reach <= y <= ymax - reach):
                seg = Seg(x, y, theta, prim.length, prim.turn, prim.radius)
                if not segment_in_map(seg, size, 0.0):
                    continue
            hit = False
            for tb, tri in zip(tri_box, tris, strict=True):
                if tb[0] <= x <= tb[2] and tb[1] <= y <= tb[3]:
                    if segment_hits_triangle(Seg(x, y, theta, prim.length, prim.turn, prim.radius), tri, 0.0):
                        hit = True
                        break
            if hit:
                continue
            cost = 0.0
            if rate.uniform:
                cost = base * prim.length
            else:
                for ox, oy, w in prim.nodes:
                    cost += w * rate.at(x + ox, y + oy)
            g = g0 + cost / speed
            s = s0 + prim.length
            achieved = visit_candidates(x, y, k, s0, prim, mask)
            variants: list[tuple[int, tuple, tuple | None, float]] = []  # (mask, times, visits, last s)
            if achieved:
                new_mask, new_times, vis, last = mask, list(times), [], 0.0
                for sc, b in achieved:
                    j = targets[b]
                    t = (s0 + sc) / speed
                    ok = True
                    for a, b2, lo, hi in rels_of[j]:
                        other = new_times[b2] if a == j else new_times[a]
                        if other is None:
                            continue
                        diff = (other - t) if a == j else (t - other)
                        if diff < lo or diff > hi:
                            ok = False
                            break
                    if not ok:
                        continue
                    new_mask |= 1 << b
                    new_times[j] = t
                    vis.append((j, t))
                    last = sc
                if vis:
                    variants.append((new_mask, tuple(new_times), tuple(vis), last))
                    if any(rels_of[j] for j, _ in vis):
                        variants.append((mask, times, None, prim.length))
                else:
                    variants.append((mask, times, None, prim.length))
            else:
                variants.append((mask, times, None, prim.length))
            for vmask, vtimes, vis, last in variants:
                if vmask == full:
                    # The path ends at the last visit: cut the primitive there.
                    seg = Seg(x, y, theta, prim.length, prim.turn, prim.radius)
                    gg = g0 + segment_integral(field, seg, last) / speed
                    child = add(ex, ey, prim.k_next, s, gg, vmask, idx, pi, last, vtimes, vis)
                    if child is not None:
                        generated += 1
                        best_count = max(best_count, n_t)
                        heapq.heappush(heap, (gg, 0.0, child))
                    continue
                if dead(ex, ey, s, vmask, vtimes):
                    continue
                hh = h_at(ex, ey, vmask)
                if not math.isfinite(hh):
                    continue
                child = add(ex, ey, prim.k_next, s, g, vmask, idx, pi, prim.length, vtimes, vis)
                if child is None:
                    continue
                generated += 1
                if vis:
                    best_count = max(best_count, bin(vmask).count("1"))
                heapq.heappush(heap, (g + hh, hh, child))
    return SearchOutcome(BaselineStatus.NO_SOLUTION, expanded, generated, best_count, h_start=h0)


def _finish(prims, theta0, x0, y0, npar, nprim, nk, nx_, ny_, ncut, nvis, ng, idx, expanded, generated, n_t, h0):
    """Segments and visits of the path to goal node `idx`."""
    chain_ = []
    i = idx
    while npar[i] >= 0:
        chain_.append(i)
        i = npar[i]
    chain_.reverse()
    segs: list[Seg] = []
    visits: list[tuple[int, float]] = []
    for i in chain_:
        p = npar[i]
        prim = prims[nk[p]][nprim[i]]
        theta = theta0 + nk[p] * QUARTER
        segs.append(Seg(nx_[p], ny_[p], theta, ncut[i], prim.turn, prim.radius))
        if nvis[i]:
            visits.extend(nvis[i])
    visits.sort(key=lambda v: v[1])
    return SearchOutcome(
        BaselineStatus.SOLVED, expanded, generated, n_t, segs=tuple(segs), visits=tuple(visits),
        cost=ng[idx], h_start=h0,
    )  # fmt: skip
