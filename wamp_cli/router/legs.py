"""One leg at a time: the paper's three phases for one vehicle (paper, "Routing").

A `LegRouter` flies legs of one vehicle: a grid path (time-constrained A*), smoothing with
Dubins connections at both ends, and extension to the scheduled length; when no candidate
fits, a `FailedLeg` with the honest minimum length (verified by flying it). `route_vehicle`
(`route.py`) chains its legs into a vehicle's route.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..geometry.segments import Pose
from ..model import Instance
from ..stages import Estimates
from .connect import LEN_RTOL, CandidateSet, Egress, LegGoal
from .extension import TWO_PI, extend, run_on
from .grid_astar import AStarStatus, GridSearch
from .params import RouterParams
from .pieces import Clearance, GridRate, Piece, end_pose
from .smoothing import SmoothContext, Smoothed, smooth

BOUND_PAD = 1e-4  # relative slack added to a reported minimum when it still verifies


# ---------------------------------------------------------------------- per-object memos

# Per kind, the latest object and the value derived from it. Only the latest: the values hold
# their objects (a `GridRows` holds its Estimates), so weak references could never expire, and a
# memo of many would keep every solve's grids alive in a long-lived process.
_MEMO: dict[str, tuple[object, object, object]] = {}


STRETCH_CANDIDATES = 2
LIMIT_RETRY = 16  # label cap multiple for the one retry of an A* that hit its cap


def _memo(kind: str, obj: object, make, extra: object = None):
    """A value derived from `obj` (and `extra`, compared by value), made again when asked for
    another object of this kind."""
    hit = _MEMO.get(kind)
    if hit is not None and hit[0] is obj and hit[2] == extra:
        return hit[1]
    val = make()
    _MEMO[kind] = (obj, val, extra)
    return val


class GridRows:
    """What the router reads of one Estimates, per waypoint, and paths it found on its grid."""

    def __init__(self, est: Estimates):
        self.est = est
        self.goals: dict[int, frozenset[int]] = {}
        self.egress: dict[tuple, Egress | None] = {}  # (j, next, radius) -> egress points
        self.fastest: dict[tuple[int, int], object] = {}  # (start cell, j) -> GridPath
        self.cheapest: dict[tuple[int, int], object] = {}  # (start cell, j) -> GridPath

    def dist_to(self, j: int) -> np.ndarray:
        return self.est.dist_to[j]

    def cost_to(self, j: int) -> np.ndarray:
        return self.est.cost_to[j]

    def goals_of(self, j: int) -> frozenset[int]:
        if j not in self.goals:
            self.goals[j] = frozenset(int(c) for c in np.asarray(self.est.goal_cells[j]).ravel())
        return self.goals[j]


@dataclass
class FlownLeg:
    pieces: list[Piece]


@dataclass
class FailedLeg:
    min_length: float
    reason: str
    flown: list[Piece] | None = None  # the verified leg at min_length, when there is one


class LegRouter:
    def __init__(self, instance: Instance, est: Estimates, v: int, params: RouterParams):
        self.inst, self.est, self.v, self.p = instance, est, v, params
        veh = instance.vehicles[v]
        self.speed = float(veh.speed)
        self.r = float(veh.turn_radius)
        self.start = Pose(float(veh.start[0]), float(veh.start[1]), math.radians(veh.heading))
        self.field = _memo("rate", est.grid, lambda: GridRate(est.grid.cost, est.grid.cell,
                                                                instance.cost.base))
        self.search = _memo("search", est.grid, lambda: GridSearch(est.grid))
        self.rows = _memo("rows", est, lambda: GridRows(est))
        self.blocked = _memo("blocked", est.grid,
                             lambda: np.asarray(est.grid.blocked, dtype=bool).ravel())
        margin = params.margin * max(instance.size)
        self.clearance = _memo("clearance", instance, lambda: Clearance(instance, margin), margin)
        self.pos_tol = instance.pos_tol
        self.tw = params.time_weight * float(instance.cost.base)
        self.cap = int(params.max_expansions * est.grid.nx * est.grid.ny)
        self._smoothed: dict[tuple, Smoothed] = {}
        self._pools: dict[tuple, CandidateSet] = {}
        # A uniform cost rate and no keep-outs: a leg's best candidates are direct Dubins curves
        # (a grid path only approximates a straight line there), so `leg` tries them first.
        self.open_field = not instance.cost.gaussians and not instance.keepouts

    # ------------------------------------------------------------------ pieces of a leg

    def goal(self, j: int) -> LegGoal:
        w = self.inst.waypoints[j]
        return LegGoal(j, float(w.center[0]), float(w.center[1]), float(w.radius),
                       float(w.heading[0]), float(w.heading[1]))

    def egress(self, j: int, nxt: int | None, next_need: float = math.inf) -> Egress | None:
        """Points of the cheapest grid path from waypoint j towards the next waypoint."""
        if nxt is None:
            return None
        key = (j, nxt, self.r, tuple(self.p.connect))
        if key not in self.rows.egress:
            self.rows.egress[key] = self._egress(j, nxt)
        e = self.rows.egress[key]
        if e is None:
            return None
        wn = self.inst.waypoints[nxt]
        return Egress(e.x, e.y, e.theta, e.rem_cost, e.rem_len, float(wn.center[0]),
                      float(wn.center[1]), float(wn.radius), next_need)

    def _egress(self, j: int, nxt: int) -> Egress | None:
        g = self.est.grid
        w, wn = self.inst.waypoints[j], self.inst.waypoints[nxt]
        cost_n, dist_n = self.rows.cost_to(nxt), self.rows.dist_to(nxt)
        c0 = g.cell_of(float(w.center[0]), float(w.center[1]))
        path = self.search.descend(c0, self.rows.goals_of(nxt), cost_n, by_cost=True)
        if not path.found or len(path.cells) < 2:
            th = math.atan2(wn.center[1] - w.center[1], wn.center[0] - w.center[0])
            one = np.array
            return Egress(one([float(wn.center[0])]), one([float(wn.center[1])]), one([th]),
                          one([0.0]), one([0.0]))
        cells = np.asarray(path.cells, dtype=np.int64)
        xs, ys = g.center(cells)
        xs, ys = xs.astype(float), ys.astype(float)
        xs[0], ys[0] = float(w.center[0]), float(w.center[1])
        cum = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(xs), np.diff(ys)))])
        conn = sorted(self.p.connect)
        want = np.asarray([conn[0], conn[len(conn) // 2], conn[-1]], dtype=float) * self.r
        idx = np.unique(np.minimum(np.searchsorted(cum, want), len(cells) - 1))
        idx = idx[idx > 0]
        if idx.size == 0:
            idx = np.array([len(cells) - 1])
        ahead = np.minimum(idx + 2, len(cells) - 1)
        back = np.maximum(ahead - 4, 0)
        th = np.arctan2(ys[ahead] - ys[back], xs[ahead] - xs[back])
        rem_c = np.array([cost_n[int(c)] for c in cells[idx]])
        rem_l = np.array([dist_n[int(c)] for c in cells[idx]])
        ok = np.isfinite(rem_c) & np.isfinite(rem_l)
        if not ok.any():
            return None
        return Egress(xs[idx][ok], ys[idx][ok], th[ok], rem_c[ok], rem_l[ok])

    def smoothed(self, ctx: SmoothContext, start: Pose, cells: tuple[int, ...]) -> Smoothed:
        key = (start.x, start.y, cells, id(ctx.clearance))
        s = self._smoothed.get(key)
        if s is None:
            s = smooth(ctx, (start.x, start.y), cells)
            self._smoothed[key] = s
        return s

    def candidates(self, start: Pose, goal: LegGoal, smoothed: list[Smoothed],
                   egress: Egress | None, clr: Clearance) -> CandidateSet:
        p = self.p
        return CandidateSet(
            fld=self.field, clearance=clr, start=start, goal=goal, radius=self.r,
            smoothed=smoothed, egress=egress, connect=p.connect, n_headings=p.headings,
            n_targets=p.targets, time_weight=self.tw, next_weight=p.next_weight,
            pos_tol=self.pos_tol, max_checks=p.max_checks,
        )

    def try_pool(self, cs: CandidateSet, start: Pose, need: float, clr: Clearance,
                 limit: int | None = None) -> list[Piece] | None:
        """The best candidate of the pool that is clear and can be stretched to `need`."""
        for i, b in enumerate(cs.by_score(need, limit)):
            extra = need - b.length
            if extra <= 0.0:
                return b.pieces
            if extra < TWO_PI * self.r:
                g = cs.goal
                on = run_on(b.pieces, end_pose(start, b.segs), extra, (g.cx, g.cy, g.radius),
                            2.0 * self.pos_tol, clr)
                if on is not None:
                    return on
            # Stretches (Dubins words of a larger radius) cost more to find than loops and
            # bumps: only the best few candidates get them.
            ext = extend(b.pieces, start, extra, self.r, clr, self.field,
                         stretches=i < STRETCH_CANDIDATES)
            if ext is not None:
                return ext
        return None

    # ------------------------------------------------------------------ one leg

    def leg(self, start: Pose, need: float, j: int, nxt: int | None,
            next_need: float = math.inf, verify: bool = True) -> FlownLeg | FailedLeg:
        """Route one leg from `start` to waypoint j with length exactly `need`.

        nxt, next_need: the next waypoint and the next leg's required length (to choose the
        arrival pose so that the next leg is cheap and can be flown in time).
        """
        p = self.p
        goal = self.goal(j)
        clr = self.clearance.relaxed_for(start.x, start.y)
        ctx = SmoothContext(self.est.grid, self.blocked, self.field, clr, self.r, self.tw)
        egress = self.egress(j, nxt, next_need)
        grid = self.est.grid
        start_cell = grid.cell_of(start.x, start.y)
        goals = self.rows.goals_of(j)
        dist_j, cost_j = self.rows.dist_to(j), self.rows.cost_to(j)
        pools: list[CandidateSet] = []
        seen: set[tuple[int, ...]] = set()

        def pool_for(cells: tuple[int, ...] | None) -> CandidateSet:
            # The same pool comes back when a failure is verified (the leg is routed again with
            # more time) and in repairs: built once per route.
            key = (start.x, start.y, start.theta, j, nxt, next_need, cells, id(clr))
            cs = self._pools.get(key)
            if cs is None:
                sm = [self.smoothed(ctx, start, cells)] if cells else []
                cs = self.candidates(start, goal, sm, egress, clr)
                self._pools[key] = cs
            pools.append(cs)
            return cs

        if self.open_field:
            got = self.try_pool(pool_for(None), start, need, clr)
            if got is not None:
                return FlownLeg(got)
        # 1. Time-constrained A* with the leg's length budget; tighter budgets if smoothing
        #    made the leg late.
        budget = need
        for _round in range(1 + p.tighten):
            gp = self.search.astar(start_cell, goals, cost_j, dist_j, budget, self.cap,
                                   delta=p.label_gap * grid.cell)
            if gp.status is AStarStatus.LIMIT and _round == 0:
                # A budget close to the cheapest path's length makes the label search wide;
                # falling back to the fastest path can cost many times more (a straight line
                # through a maze's walls), so search once more with a larger cap.
                gp = self.search.astar(start_cell, goals, cost_j, dist_j, budget,
                                       LIMIT_RETRY * self.cap, delta=p.label_gap * grid.cell)
            if not gp.found or gp.cells in seen:
                break
            seen.add(gp.cells)
            cs = pool_for(gp.cells)
            got = self.try_pool(cs, start, need, clr)
            if got is not None:
                return FlownLeg(got)
            shortest = cs.shortest_clear()
            if shortest is None or shortest.length <= need * (1.0 + LEN_RTOL):
                break  # not late (the extension failed): a faster path will not help
            over = shortest.length - need
            budget = min(budget, gp.length) - over - 0.5 * grid.cell
            if not budget > dist_j[start_cell]:
                break
        # 2. The cheapest grid path (cost_to downhill): what A* looks for, when its label cap
        #    stopped it first (a budget at the path's exact length makes it search widely).
        cp = self.cheapest_path(start_cell, j)
        if cp.found and cp.cells not in seen:
            seen.add(cp.cells)
            got = self.try_pool(pool_for(cp.cells), start, need, clr)
            if got is not None:
                return FlownLeg(got)
        # 3. The fastest grid path (following dist_to downhill) and direct Dubins curves; these
        #    do not depend on the schedule, which keeps the reported minimum honest.
        fp = self.rows.fastest.get((start_cell, j))
        if fp is None:
            fp = self.search.descend(start_cell, goals, dist_j)
            self.rows.fastest[(start_cell, j)] = fp
        cells = fp.cells if fp.found and fp.cells not in seen else None
        fast = pool_for(cells)
        got = self.try_pool(fast, start, need, clr)
        if got is None:
            got = self.try_pool(fast, start, need, clr, limit=8 * p.max_checks)
        if got is not None:
            return FlownLeg(got)
        return self.failure(start, need, j, nxt, next_need, pools, clr, verify)

    def cheapest_path(self, start_cell: int, j: int):
        """The cheapest grid path from a cell to waypoint j (cost_to downhill), kept per cell."""
        cp = self.rows.cheapest.get((start_cell, j))
        if cp is None:
            cp = self.search.descend(start_cell, self.rows.goals_of(j), self.rows.cost_to(j), by_cost=True)
            self.rows.cheapest[(start_cell, j)] = cp
        return cp

    def leg_to(self, start: Pose, need: float, j: int, target: Pose) -> FlownLeg | None:
        """A leg to waypoint j of length exactly `need` that ends at the pose `target` (inside
        the waypoint, a heading in its range), or None when none found fits: the cheapest grid
        path's candidates and the direct Dubins curves, all ending there."""
        heading = math.degrees(target.theta) % 360.0
        goal = LegGoal(j, target.x, target.y, 0.0, heading, heading)
        clr = self.clearance.relaxed_for(start.x, start.y)
        ctx = SmoothContext(self.est.grid, self.blocked, self.field, clr, self.r, self.tw)
        cp = self.cheapest_path(self.est.grid.cell_of(start.x, start.y), j)
        smoothed = [self.smoothed(ctx, start, cp.cells)] if cp.found and cp.cells else []
        got = self.try_pool(self.candidates(start, goal, smoothed, None, clr), start, need, clr)
        return None if got is None else FlownLeg(got)

    def failure(self, start, need, j, nxt, next_need, pools, clr, verify) -> FailedLeg:
        """The smallest length above `need` at which some found candidate flies (verified)."""
        loop = TWO_PI * self.r
        options: list[float] = []
        early = False
        for cs in pools:
            tried_loops = 0
            for b in cs.by_length():
                if b.length > need * (1.0 + LEN_RTOL):
                    options.append(b.length)
                    break
                early = True
                if tried_loops < 3:
                    tried_loops += 1
                    if extend(b.pieces, start, loop, self.r, clr, self.field) is not None:
                        options.append(b.length + loop)
        options = sorted(set(x for x in options if x > need))
        if not options:
            return FailedLeg(math.inf, "no flyable leg found: every candidate hits a keep-out or "
                            "leaves the map")
        reason = (
            f"arrives early by less than a loop (2 pi r = {loop:.6g}) and no S-bump fits; "
            "asks for enough time to fly a loop"
            if early and options[0] > need
            else "the fastest flyable leg found is longer than the schedule allows"
        )
        if not verify or not self.p.verify:
            return FailedLeg(options[0], reason)
        for length in options[:3]:
            # A little slack absorbs the drift of this leg's start pose when earlier legs are
            # re-routed on the next timetable; the exact minimum is the fallback.
            for want in (length * (1.0 + BOUND_PAD), length):
                res = self.leg(start, want, j, nxt, next_need, verify=False)
                if isinstance(res, FlownLeg):
                    return FailedLeg(want, reason, res.pieces)
        return FailedLeg(options[0], reason + " (not verified)")
