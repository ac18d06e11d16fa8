"""The paper's baseline: one A* search over the combined task and motion planning problem.

Kiesel et al. (2012), Evaluation, "A Single Unified A* Search" (Figure 1c): "The state space
included the airplane's position, heading, and time. The available operators were turn left or
right 45 deg and go straight. For a heuristic, we calculated a minimum spanning tree of the
8-way grid path costs between waypoints on a discretized version of the problem, and added the
distance of the vehicle to the nearest waypoint." Failure was filling a 7 GB heap; here it is a
node (expansion) limit and, optionally, a memory limit (estimated from the number of stored states).

Search space and discretisation
-------------------------------
- **State**: the exact pose (x, y, heading), the arc length flown (time = arc length / speed),
  the set of waypoints achieved (a bitmask) and their visit times (needed for relative
  constraints; shared between a node and its descendants, never part of the duplicate key).
- **Headings** are the start heading plus multiples of 45 deg: heading index k in 0..7 and
  heading = heading0 + k * 45 deg, recomputed from k (no drift).
- **Operators** (each a flyable primitive from the state's pose):
  straight = a line of `step` (default: the smallest turn radius, the paper's grid cell);
  left / right = a 45 deg arc on a circle of the vehicle's turn radius (length r * pi / 4).
  End poses are computed in closed form from the arc geometry of the contract, so the chained
  primitives are a contract-exact path (every arc radius equals the turn radius).
- **Duplicate detection**: a state's key is (round(x / res), round(y / res), k, mask), with
  `res = step / 2` by default, plus a time bucket floor(t / (step / speed)) when the instance
  has temporal constraints (a finite window end, a window start above 0, or relative
  constraints); without them time cannot change what is feasible, so it is left out of the key
  and a state reached more cheaply dominates. A key keeps the cheapest state reaching it;
  the exact pose of that state is what is flown on, so merging never breaks the path.
- **Pruning**: a primitive leaving the map or passing inside a keep-out (exact tests of
  `geometry.keepout`, with a bounding-box prefilter) is dropped; so is a state from which a
  remaining waypoint's window end can no longer be reached even in a straight line, or a
  relative constraint can no longer hold.
- **Achieving a waypoint**: while a primitive is flown, each remaining waypoint whose circle
  it passes is checked at candidate points (the point nearest the centre, the window's start
  and end, and eight points spread along the primitive); the best candidate inside the circle
  at an allowed heading and time, for a vehicle that is not forbidden, becomes the visit
  (also mid-primitive, so small circles are not missed between lattice points). With relative
  constraints a second successor that does not claim the waypoints is generated too, since
  claiming one early can violate a constraint later.
- **Cost** of a primitive: the contract's cost integral divided by the speed, by
  Gauss-Legendre quadrature (4 nodes on pieces no longer than half the field's smallest
  standard deviation, Gaussians beyond 10 sigma skipped - agreeing with
  `geometry.costfield.segment_integral` to about 1e-9, but two orders of magnitude faster;
  the plan's reported costs are recomputed exactly by `assemble_plan`). The goal is all
  waypoints achieved; the path ends at the last visit (the last primitive is cut there and
  its cost counted only up to it).
- **Heuristic** (`heuristic="paper"`): the minimum spanning tree (Prim) of the remaining
  waypoints under pairwise 8-way grid path costs (`precompute`'s cheapest-path integrals
  between waypoints, symmetrised, less the base rate over both radii and never below the
  straight-line bound), plus the base-rate cost of the straight distance to the nearest
  remaining circle; MST values are cached per mask. `heuristic="euclid"` uses the straight-line
  bound for the tree too, which is admissible (the cost rate is at least `base` everywhere and
  a spanning tree is no heavier than the path through the same waypoints); the grid costs of
  the paper's heuristic are only estimates (cell means, octile lengths), so it is admissible
  in practice rather than by proof.
- **Ties** are broken by lower h, then by the order of generation (a counter), so the same
  input gives the same result.

Several vehicles (the paper used one): they are planned one after another, each by its own A*
over the waypoints still unassigned that it may achieve (visit times of earlier vehicles count
for relative constraints); a vehicle whose search has no solution leaves the waypoints to the
next one; the expansion budget is shared. This is neither optimal nor complete for V > 1.
"""

from __future__ import annotations

import heapq
import math
import time
from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from . import __version__
from .assemble import FlownVehicle, assemble_plan
from .geometry.angles import heading_in_range_deg, norm_deg
from .geometry.costfield import Field, segment_integral
from .geometry.keepout import segment_hits_triangle, segment_in_map
from .geometry.segments import Seg
from .model import Instance, Plan, Unassigned

QUARTER = math.pi / 4.0
_GL_X, _GL_W = np.polynomial.legendre.leggauss(4)
MAX_PIECES = 64
_SAMPLES = 8  # points spread along a primitive when looking for a visit
_REACH_SIGMAS = 10.0  # a Gaussian is ignored beyond this many (largest) standard deviations
# Memory of one stored state (node lists, duplicate table, open list), measured on CPython as
# the growth of the peak resident set between 26k and 230k states.
STATE_BYTES = 350


class BaselineStatus(StrEnum):
    SOLVED = "solved"
    NODE_LIMIT = "node_limit"
    MEMORY_LIMIT = "memory_limit"
    TIME_LIMIT = "time_limit"
    NO_SOLUTION = "no_solution"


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


def _temporal(instance: Instance) -> bool:
    if instance.relative:
        return True
    return any(w.t_start > 0.0 or math.isfinite(w.t_end) for w in instance.waypoints)


def _mst(weights: np.ndarray) -> float:
    """Weight of a minimum spanning tree of a complete graph (Prim; zeros and inf allowed)."""
    n = weights.shape[0]
    if n <= 1:
        return 0.0
    in_tree = np.zeros(n, dtype=bool)
    in_tree[0] = True
    best = weights[0].astype(float).copy()
    total = 0.0
    for _ in range(n - 1):
        cand = np.where(in_tree, np.inf, best)
        j = int(np.argmin(cand))
        if not math.isfinite(float(cand[j])):
            return math.inf
        total += float(cand[j])
        in_tree[j] = True
        best = np.minimum(best, weights[j])
    return total


class _Rate:
    """Pure-Python cost rate, fast for single points (the A* inner loop)."""

    def __init__(self, field: Field):
        self.base = field.base
        self.uniform = field.uniform
        self.g = [
            (
                float(field.cx[i]),
                float(field.cy[i]),
                float(field.h[i]),
                float(field.qa[i]),
                float(field.qb[i]),
                float(field.qc[i]),
                (_REACH_SIGMAS * float(field.sig_max[i])) ** 2,
            )
            for i in range(field.h.size)
        ]
        self.piece = float(field.scale) / 2.0 if not field.uniform else math.inf

    def at(self, x: float, y: float) -> float:
        total = self.base
        exp = math.exp
        for cx, cy, h, qa, qb, qc, reach2 in self.g:
            dx = x - cx
            dy = y - cy
            if dx * dx + dy * dy > reach2:
                continue
            total += h * exp(-0.5 * (qa * dx * dx + qb * dx * dy + qc * dy * dy))
        return total


@dataclass(frozen=True)
class _Prim:
    """One operator from heading index k: displacement, new heading index, quadrature."""

    turn: int  # 0 straight, +1 left, -1 right
    length: float
    radius: float
    dx: float
    dy: float
    k_next: int
    nodes: tuple[tuple[float, float, float], ...]  # (ox, oy, weight) quadrature points


def _point(theta: float, turn: int, radius: float, s: float) -> tuple[float, float, float]:
    """Offset and heading at arc length s along a primitive that starts at the origin."""
    if turn == 0:
        return s * math.cos(theta), s * math.sin(theta), theta
    if turn > 0:
        phi = theta + s / radius
        return radius * (math.sin(phi) - math.sin(theta)), radius * (math.cos(theta) - math.cos(phi)), phi
    phi = theta - s / radius
    return radius * (math.sin(theta) - math.sin(phi)), radius * (math.cos(phi) - math.cos(theta)), phi


def _primitives(theta0: float, radius: float, step: float, piece: float) -> list[list[_Prim]]:
    out = []
    for k in range(8):
        theta = theta0 + k * QUARTER
        row = []
        for turn, length in ((0, step), (1, radius * QUARTER), (-1, radius * QUARTER)):
            dx, dy, _ = _point(theta, turn, radius, length)
            # Pieces of half the smallest sigma, at most MAX_PIECES: a valid sigma can be as
            # small as 1e-300, and the search only ranks with these sums (the plan's cost is
            # integrated exactly when it is assembled).
            n = 1 if not math.isfinite(piece) else int(min(MAX_PIECES, max(1, math.ceil(length / piece))))
            h = length / n
            nodes = []
            for p in range(n):
                for xg, wg in zip(_GL_X, _GL_W, strict=True):
                    s = (p + 0.5) * h + 0.5 * h * float(xg)
                    ox, oy, _ = _point(theta, turn, radius, s)
                    nodes.append((ox, oy, 0.5 * h * float(wg)))
            row.append(_Prim(turn, length, radius if turn else 0.0, dx, dy, (k + turn) % 8, tuple(nodes)))
        out.append(row)
    return out


@dataclass
class _Search:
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
    use_time = _temporal(instance) if time_in_state is None else bool(time_in_state)

    n_w = len(instance.waypoints)
    pair = _pair_costs(instance, heuristic)  # (W, W) integrals, divide by speed per vehicle
    setup = time.perf_counter() - t0  # the heuristic's pre-computation, which no limit cuts short
    field = Field(instance.cost)
    rate = _Rate(field)
    state_limit = None if memory_limit_mb is None else int(memory_limit_mb * 2**20 / STATE_BYTES)

    remaining = list(range(n_w))
    fixed_times: dict[int, float] = {}
    flown: list[FlownVehicle] = []
    expanded = generated = 0
    best_total = 0
    status = BaselineStatus.SOLVED
    total_cost = 0.0
    h_start = math.nan
    failure: _Search | None = None
    forbidden_all = [
        j for j, w in enumerate(instance.waypoints) if all(v.id in w.forbidden_vehicles for v in instance.vehicles)
    ]
    for vi, vehicle in enumerate(instance.vehicles):
        targets = [j for j in remaining if vehicle.id not in instance.waypoints[j].forbidden_vehicles]
        stop = failure is not None and failure.status in (BaselineStatus.NODE_LIMIT, BaselineStatus.MEMORY_LIMIT,
                                                          BaselineStatus.TIME_LIMIT)  # fmt: skip
        if not targets or stop:
            flown.append(FlownVehicle())
            continue
        out = _search(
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


def _pair_costs(instance: Instance, heuristic: str) -> np.ndarray:
    """(W, W) lower-bound-like cost integrals between waypoints for the heuristic's MST."""
    n_w = len(instance.waypoints)
    if n_w == 0:
        return np.zeros((0, 0))
    base = float(instance.cost.base)
    cx = np.array([w.center[0] for w in instance.waypoints])
    cy = np.array([w.center[1] for w in instance.waypoints])
    r = np.array([w.radius for w in instance.waypoints])
    d = np.hypot(cx[:, None] - cx[None, :], cy[:, None] - cy[None, :])
    euclid = base * np.maximum(0.0, d - r[:, None] - r[None, :])
    if heuristic == "euclid":
        return euclid
    from .precompute import precompute

    est = precompute(instance)
    n_v = len(instance.vehicles)
    g = np.asarray(est.cheap_int[n_v:, :], dtype=float)
    g = np.minimum(g, g.T) - base * (r[:, None] + r[None, :])
    g = np.where(np.isfinite(g), g, -np.inf)  # unreachable on the grid: fall back to the line
    out = np.maximum(euclid, g)
    np.fill_diagonal(out, 0.0)
    return out


# ----------------------------------------------------------------------------- one vehicle


def _search(
    instance: Instance,
    vi: int,
    targets: list[int],
    fixed_times: dict[int, float],
    pair: np.ndarray,
    rate: _Rate,
    field: Field,
    step: float,
    res: float,
    use_time: bool,
    budget: int,
    state_limit: int | None,
    deadline: float | None = None,
) -> _Search:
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
    wid_index = instance.waypoint_index()
    # Relative constraints as (from, to, lo, hi) over waypoint indices, touching a target.
    rels = []
    for rel in instance.relative:
        a, b = wid_index[rel.from_], wid_index[rel.to]
        if a in pos or b in pos:
            rels.append((a, b, rel.lo, rel.hi))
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
            v = _mst(tpair[np.ix_(left, left)]) if len(left) > 1 else 0.0
            mst_cache[mask] = v
        return v

    prims = _primitives(theta0, radius, step, rate.piece)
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

    def visit_candidates(x, y, k, s0, prim: _Prim, mask: int) -> list[tuple[float, int]]:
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
            cands = [length * i / _SAMPLES for i in range(1, _SAMPLES + 1)]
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
                ox, oy, hd = _point(theta, prim.turn, radius, sc)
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
            return _Search(BaselineStatus.NODE_LIMIT, expanded, generated, best_count, h_start=h0)
        if deadline is not None and expanded % 1024 == 0 and time.perf_counter() > deadline:
            return _Search(BaselineStatus.TIME_LIMIT, expanded, generated, best_count, h_start=h0)
        if state_limit is not None and generated > state_limit:
            mem_mb = generated * STATE_BYTES / 2**20
            return _Search(BaselineStatus.MEMORY_LIMIT, expanded, generated, best_count, h_start=h0, mem_mb=mem_mb)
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
    return _Search(BaselineStatus.NO_SOLUTION, expanded, generated, best_count, h_start=h0)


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
    return _Search(
        BaselineStatus.SOLVED, expanded, generated, n_t, segs=tuple(segs), visits=tuple(visits),
        cost=ng[idx], h_start=h0,
    )  # fmt: skip
