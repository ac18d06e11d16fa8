"""The numeric view of an instance that the sequencer searches over.

Paper, "Sequencer": the search only needs, per vehicle, the estimated minimum duration of every
leg (for the STN), the cheapest path's duration and cost (the `min` surrogate) and the
improvement slope (the `greedy` surrogate), plus windows, forbidden vehicles and relative
constraints. `Problem` gathers them once into dense arrays indexed by node (docs/design.md:
node v < V is vehicle v's start, node V + j is waypoint j), with one extra node `END` that every
route ends in (a leg into it takes no time and costs nothing), so that every route is a sequence
`start, waypoints..., END` and a move is a concatenation of pieces of such sequences.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..errors import ParamError
from ..geometry.keepout import starts_in_keepouts
from ..model import Instance
from ..numeric import InstanceArrays
from ..priority import Priorities
from ..stages import Bounds, Estimates
from .turns import turn_lengths

# Absolute slack on time comparisons, so that sums computed in different orders agree.
TIME_TOL = 1e-9


@dataclass(frozen=True)
class Rel:
    """A relative constraint between waypoint indices: lo <= t(b) - t(a) <= hi."""

    a: int
    b: int
    lo: float
    hi: float


@dataclass(frozen=True, eq=False)
class Problem:
    """Dense per-vehicle leg tables, windows and constraints (see the module doc)."""

    n_vehicles: int
    n_waypoints: int
    t_min: np.ndarray  # (V, N, N) minimum leg duration, turn pad and router bounds applied; inf: unreachable
    t_cheap: np.ndarray  # (V, N, N) duration of the cheapest path (>= t_min)
    c_cheap: np.ndarray  # (V, N, N) cost of the cheapest path
    c_fast: np.ndarray  # (V, N, N) cost of the fastest path
    t_min_est: np.ndarray  # (V, N, N) estimated fastest duration, without router bounds
    t_cheap_est: np.ndarray  # (V, N, N) estimated cheapest duration, without router bounds
    slope: np.ndarray  # (V, N, N) improvement slope (cost saved per unit of extra time)
    window_start: np.ndarray  # (N,) per node; 0 at vehicle starts, -inf at END
    window_end: np.ndarray  # (N,) per node; 0 at vehicle starts, +inf at END
    allowed: np.ndarray  # (V, W) vehicle may take the waypoint and can reach it within its window
    possible: np.ndarray  # (W,) some vehicle is allowed
    pinned: np.ndarray  # (W,) every other waypoint must come before it in time (a final "return")
    relative: tuple[Rel, ...]
    rel_of: tuple[tuple[int, ...], ...]  # per waypoint, indices into `relative`
    makespan_weight: float
    free_rate: float
    loiter: np.ndarray  # (N,) per node, what waiting near it costs as a multiple of free_rate (Estimates.loiter)
    priorities: Priorities  # the plan order's weights (uniform without priorities)
    turn_pad: float = 0.0  # turn radii added to t_min of the legs without a router bound
    turn_share: float = 0.0  # share of each leg's forced turn (turns.py) added to its t_min

    @cached_property
    def rel_arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The relative constraints as arrays (a, b, lo, hi)."""
        r = self.relative
        return (
            np.array([x.a for x in r], dtype=np.intp),
            np.array([x.b for x in r], dtype=np.intp),
            np.array([x.lo for x in r], dtype=float),
            np.array([x.hi for x in r], dtype=float),
        )

    @cached_property
    def min_wait_rate(self) -> float:
        """What a unit of waiting costs in the `min` surrogate, whose route-piece summaries
        (segments.py) add waiting up without knowing on which leg it falls: the free rate times
        the lowest waypoint `loiter` factor. Optimistic, as the `min` surrogate is, so never
        above what the `greedy` one charges on any leg into a waypoint."""
        W, V = self.n_waypoints, self.n_vehicles
        if W == 0:
            return self.free_rate
        return self.free_rate * float(np.min(self.loiter[V : V + W]))

    @property
    def end_node(self) -> int:
        return self.n_vehicles + self.n_waypoints

    @property
    def n_possible(self) -> int:
        return int(self.possible.sum())

    @property
    def full_score(self) -> int:
        """The plan-order score of scheduling every waypoint some vehicle may take."""
        return self.priorities.score(np.flatnonzero(self.possible).tolist())

    @property
    def has_windows(self) -> bool:
        """Some waypoint has a window that can bind (a start after 0 or a finite end)."""
        V = self.n_vehicles
        w_s, w_e = self.window_start[V : V + self.n_waypoints], self.window_end[V : V + self.n_waypoints]
        return bool(np.any(w_s > 0.0) or np.any(np.isfinite(w_e)))

    @property
    def needs_end_time(self) -> bool:
        """Route end times matter to the `min` surrogate: a makespan weight, or paid waiting."""
        V = self.n_vehicles
        waits = self.min_wait_rate > 0.0 and bool(np.any(self.window_start[V : V + self.n_waypoints] > 0.0))
        return self.makespan_weight > 0.0 or waits


def build_problem(
    instance: Instance,
    estimates: Estimates,
    bounds: Bounds = Bounds(),
    *,
    free_rate: float = 0.0,
    makespan_weight: float | None = None,
    turn_pad: float = 0.0,
    turn_share: float = 0.0,
) -> Problem:
    """Gather the sequencer's arrays from an instance, its estimates and the router's bounds.

    `turn_pad` (in turn radii) lengthens each leg into a waypoint without a router bound by the
    time its vehicle takes to fly that many of its turn radii: the estimates are straight lines,
    the router flies Dubins curves, so schedules the STN passes on bare estimates leave no time
    to turn where windows are tight (docs/design.md, "Ruin and recreate ...").
    """
    V, W = len(instance.vehicles), len(instance.waypoints)
    estimates.check_sizes(V, W)
    arrays = InstanceArrays.of(instance)
    N = V + W + 1
    end = V + W
    speeds = np.asarray(estimates.speeds, dtype=float)

    def table(src: np.ndarray, end_value: float) -> np.ndarray:
        out = np.full((V, N, N), np.inf)
        src = np.asarray(src, dtype=float)
        out[:, : V + W, V : V + W] = src[None, :, :] / speeds[:, None, None]
        out[:, :, end] = end_value
        out[:, end, :] = np.inf
        return out

    t_min_est = table(estimates.fast_len, 0.0)
    t_cheap_est = np.maximum(table(estimates.cheap_len, 0.0), t_min_est)
    c_fast = table(estimates.fast_int, 0.0)
    c_cheap = table(estimates.cheap_int, 0.0)
    t_min = t_min_est.copy()
    if turn_pad > 0.0:  # time to turn, which the straight-line estimates leave out
        radii = np.array([float(veh.turn_radius) for veh in instance.vehicles])
        t_min[:, : V + W, V : V + W] += (turn_pad * radii / speeds)[:, None, None]
    if turn_share > 0.0:
        t_min[:, : V + W, V : V + W] += turn_share * turn_lengths(instance) / speeds[:, None, None]
    # What `allowed` is judged on: the router's bounds, never a pad.
    reach = t_min_est.copy() if turn_pad > 0.0 or turn_share > 0.0 else t_min
    for (v, n, j), d in bounds.min_duration.items():
        if 0 <= v < V and 0 <= n < V + W and 0 <= j < W:
            # A router bound is an honest minimum that includes the turn: no pad on top of it.
            t_min[v, n, V + j] = reach[v, n, V + j] = max(t_min_est[v, n, V + j], float(d))
    t_cheap = np.maximum(t_cheap_est, t_min)
    with np.errstate(invalid="ignore", divide="ignore"):
        span = t_cheap_est - t_min_est
        slope = np.where(
            (span > 0.0) & np.isfinite(span), np.maximum(0.0, (c_fast - c_cheap) / span), 0.0
        )
    slope = np.where(np.isfinite(slope), slope, 0.0)

    window_start = np.zeros(N)
    window_end = np.zeros(N)
    window_start[V:end], window_end[V:end] = arrays.window_start, arrays.window_end
    window_start[end], window_end[end] = -np.inf, np.inf

    allowed = arrays.allowed.copy()
    for v in range(V):
        earliest = _earliest_from(reach[v, : V + W, : V + W], v)
        allowed[v] &= earliest[V:] <= window_end[V : V + W] + TIME_TOL
    # A vehicle that starts strictly inside a keep-out cannot fly at all (no point of a path may
    # lie inside one, its first included); diagnose says so for the waypoints this leaves out.
    for v in starts_in_keepouts([veh.start for veh in instance.vehicles], instance.keepouts, instance.pos_tol):
        allowed[v] = False
    possible = allowed.any(axis=0)

    rels = tuple(Rel(a, b, lo, hi) for a, b, lo, hi in arrays.relative())
    rel_of: list[list[int]] = [[] for _ in range(W)]
    for i, r in enumerate(rels):
        rel_of[r.a].append(i)
        rel_of[r.b].append(i)
    pinned = _pinned(W, rels, possible)
    mw = instance.objective.makespan_weight if makespan_weight is None else makespan_weight
    loiter = np.ones(N)
    if estimates.loiter is not None:
        loiter[: V + W] = estimates.loiter
    if not (free_rate >= 0.0 and math.isfinite(free_rate)):
        raise ParamError("free_rate", free_rate, "must be a finite number >= 0")
    return Problem(
        n_vehicles=V,
        n_waypoints=W,
        t_min=t_min,
        t_cheap=t_cheap,
        c_cheap=c_cheap,
        c_fast=c_fast,
        t_min_est=t_min_est,
        t_cheap_est=t_cheap_est,
        slope=slope,
        window_start=window_start,
        window_end=window_end,
        allowed=allowed,
        possible=possible,
        pinned=pinned,
        relative=rels,
        rel_of=tuple(tuple(x) for x in rel_of),
        makespan_weight=float(mw),
        free_rate=float(free_rate),
        loiter=loiter,
        priorities=Priorities.of(instance),
        turn_pad=float(turn_pad),
        turn_share=float(turn_share),
    )


def _earliest_from(t: np.ndarray, source: int) -> np.ndarray:
    """Shortest durations from `source` over any chain of legs (a relaxation of every route)."""
    d = t[source].copy()
    d[source] = 0.0
    for _ in range(len(d)):
        nd = np.minimum(d, np.min(d[:, None] + t, axis=0))
        if np.array_equal(nd, d):
            break
        d = nd
    return d


def _pinned(W: int, rels: tuple[Rel, ...], possible: np.ndarray) -> np.ndarray:
    """Waypoints that every other possible waypoint must precede in time (lo >= 0 towards them).

    On one vehicle such a waypoint can only be last, so the moves never place anything after it;
    this keeps a TSP's final `return` from making most of the neighbourhood infeasible.
    """
    before: list[set[int]] = [set() for _ in range(W)]
    for r in rels:
        if r.lo >= 0.0:
            before[r.b].add(r.a)
        if r.hi <= 0.0:
            before[r.a].add(r.b)
    others = set(np.flatnonzero(possible).tolist())
    out = np.zeros(W, dtype=bool)
    for j in range(W):
        if possible[j] and len(others) > 1 and others - {j} <= before[j]:
            out[j] = True
    return out
