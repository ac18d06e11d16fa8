"""Route segment summaries: every move's feasibility and `min` surrogate in a few array operations.

Savelsbergh (1985), "Local search in routing problems with time windows", cited by the paper's
Sequencer section: a route piece flown with minimum leg durations, waiting when early, is
summarised by its duration `D`, the earliest time `A` it can reach its last node, the latest
time `L` it may reach its first node, and whether it is feasible at all (`ok`); the summary of a
concatenation follows from the summaries of its parts. Arriving at the first node at time
`t <= L` reaches the last node at `max(t + D, A)`. The pair `(Dc, Ac)` does the same with the
cheapest paths' durations (the `min` surrogate's clock) and `C` sums their costs.

A move rewrites one or two routes as concatenations of pieces of current routes (forward or
reversed) and single waypoints. A `RouteTable` holds the summaries of every forward and
reversed piece of one route as (m+2) x (m+2) matrices over positions (`start, waypoints...,
END`), and the route-ordered leg matrices, so a move type evaluates all its candidates as one
grid of array operations on slices -- no per-candidate Python, few gathers.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..compiled import kernel
from .problem import TIME_TOL, Problem


@dataclass(frozen=True)
class Flags:
    """Which parts of the summaries the problem needs (TSP-like instances need only costs)."""

    time: bool  # windows bind somewhere: track D, A, L and window feasibility
    end: bool  # route end times matter to the surrogate: track Dc, Ac
    finite: bool  # every leg is reachable: no need to mask unreachable ones

    @classmethod
    def of(cls, problem: Problem) -> Flags:
        V, W = problem.n_vehicles, problem.n_waypoints
        finite = bool(np.isfinite(problem.t_min[:, : V + W, V : V + W]).all())
        return cls(time=problem.has_windows, end=problem.needs_end_time, finite=finite)


_FIELDS = ("C", "ok", "D", "A", "L", "Dc", "Ac")
Arr = Any  # an array, or a scalar that broadcasts like one


class Summary:
    """Summaries of route pieces, arrays of any broadcastable shape; untracked fields are None."""

    __slots__ = _FIELDS

    def __init__(self, C: Arr, ok: Arr, D: Arr = None, A: Arr = None, L: Arr = None, Dc: Arr = None, Ac: Arr = None):
        self.C, self.ok, self.D, self.A, self.L, self.Dc, self.Ac = C, ok, D, A, L, Dc, Ac

    def map(self, f: Callable[[np.ndarray], np.ndarray]) -> Summary:
        return Summary(*(None if (x := getattr(self, k)) is None else f(np.asarray(x)) for k in _FIELDS))

    @property
    def T(self) -> Summary:
        return self.map(lambda x: x.T)

    def col(self) -> Summary:
        """Vector pieces as a column (for grids whose rows index them)."""
        return self.map(lambda x: x[:, None] if x.ndim == 1 else x)

    def row(self) -> Summary:
        return self.map(lambda x: x[None, :] if x.ndim == 1 else x)


@dataclass(frozen=True)
class Legs:
    """Legs between consecutive pieces: minimum duration, cheapest duration, cheapest cost."""

    t: np.ndarray
    tc: np.ndarray
    c: np.ndarray

    def map(self, f: Callable[[np.ndarray], np.ndarray]) -> Legs:
        return Legs(f(self.t), f(self.tc), f(self.c))

    @property
    def T(self) -> Legs:
        return self.map(lambda x: x.T)


@kernel
def _matrices(s, e, P, Q, Pc, Qc, use_time, use_end, tol, A, L, OK, Ar, Lr, OKr, Ac, Acr):
    """The summaries of every forward and reversed piece i..j of a route, written into the
    (M, M) matrices (see RouteTable): with x_k = s_k - P_k, A[i, j] = max(x_i..x_j) + P_j, and
    so on, each entry exactly as the running maxima and minima of NumPy over the upper
    triangle would make it (below the diagonal, j < i, -inf or inf plus the prefix, and True)."""
    M = s.size
    inf = np.inf
    for i in range(M):
        ra, rl, rar, rlr, rac, racr = -inf, inf, -inf, inf, -inf, -inf
        run = True
        for j in range(M):
            if j < i:
                if use_time:
                    A[i, j], L[i, j], OK[i, j] = -inf + P[j], inf + P[i], True
                    Ar[i, j], Lr[i, j] = -inf - Q[i], inf - Q[j]
                if use_end:
                    Ac[i, j], Acr[i, j] = -inf + Pc[j], -inf - Qc[i]
                continue
            if use_time:
                ra = np.maximum(ra, s[j] - P[j])
                A[i, j] = ra + P[j]
                rl = np.minimum(rl, e[j] - P[j])
                L[i, j] = rl + P[i]
                run = run and A[i, j] <= e[j] + tol
                OK[i, j] = run
                rar = np.maximum(rar, s[j] + Q[j])
                Ar[i, j] = rar - Q[i]
                rlr = np.minimum(rlr, e[j] + Q[j])
                Lr[i, j] = rlr - Q[j]
            if use_end:
                rac = np.maximum(rac, s[j] - Pc[j])
                Ac[i, j] = rac + Pc[j]
                racr = np.maximum(racr, s[j] + Qc[j])
                Acr[i, j] = racr - Qc[i]
    if use_time:  # OKr[i, j]: every k in i..j reaches its window end on the reversed piece k..j
        for j in range(M):
            for i in range(M - 1, j, -1):
                OKr[i, j] = True
            run = True
            for i in range(j, -1, -1):
                run = run and Ar[i, j] <= e[i] + tol
                OKr[i, j] = run
    return 0


KERNELS = (_matrices,)


def warm() -> None:
    """Compile (or load) the matrices on a two-position route, every flag set and unset."""
    one, sq = np.zeros(2), np.zeros((2, 2))
    for flag in (True, False):
        _matrices(one, one, one, one, one, one, flag, flag, TIME_TOL, sq, sq, np.zeros((2, 2), np.bool_), sq, sq,
                  np.zeros((2, 2), np.bool_), sq, sq)  # fmt: skip


class RouteTable:
    """Summaries of every piece of one route `start, waypoints..., END` (positions 0..m+1)."""

    def __init__(self, problem: Problem, flags: Flags, v: int, route: tuple[int, ...]):
        V = problem.n_vehicles
        self.problem, self.flags, self.v, self.route = problem, flags, v, route
        self.cache: dict = {}  # evaluations that depend on this route only (moves.py)
        self.m = m = len(route)
        self.M = M = m + 2
        self.nodes = nodes = np.array([v, *(V + j for j in route), problem.end_node], dtype=np.intp)
        # The last waypoint stays last when it is pinned (a final `return`).
        self.pin = m > 0 and bool(problem.pinned[route[-1]])
        self.mov = m - 1 if self.pin else m  # waypoints at positions 1..mov may move freely
        ix = np.ix_(nodes, nodes)
        self.legs = Legs(problem.t_min[v][ix], problem.t_cheap[v][ix], problem.c_cheap[v][ix])
        Tm, Tc, Cc = self.legs.t, self.legs.tc, self.legs.c
        zero = np.zeros(1)
        fwd_t, fwd_c = np.diagonal(Tm, 1), np.diagonal(Cc, 1)
        rev_t, rev_c = np.diagonal(Tm, -1), np.diagonal(Cc, -1)  # position k -> k-1
        self.P = np.concatenate([zero, np.cumsum(fwd_t)])
        self.Cp = np.concatenate([zero, np.cumsum(fwd_c)])
        rfin = np.isfinite(rev_t)
        self.rinf = np.concatenate([[0], np.cumsum(~rfin)])
        self.Q = np.concatenate([zero, np.cumsum(np.where(rfin, rev_t, 0.0))])
        self.Cq = np.concatenate([zero, np.cumsum(np.where(rfin, rev_c, 0.0))])
        s, e = problem.window_start[nodes], problem.window_end[nodes]
        self.s_pos, self.e_pos = s, e
        if flags.end:
            self.Pc = np.concatenate([zero, np.cumsum(np.diagonal(Tc, 1))])
            self.Qc = np.concatenate([zero, np.cumsum(np.where(rfin, np.diagonal(Tc, -1), 0.0))])
        if flags.time or flags.end:
            # The matrices over pairs of positions, in one compiled pass (`_matrices`).
            sq = lambda dtype=float: np.empty((M, M), dtype=dtype)  # noqa: E731
            unused = np.empty((0, 0))
            self.A, self.L, self.ok, self.Ar, self.Lr, self.okr = (
                (sq(), sq(), sq(bool), sq(), sq(), sq(bool)) if flags.time
                else (unused, unused, unused.astype(bool), unused, unused, unused.astype(bool)))  # fmt: skip
            self.Ac, self.Acr = (sq(), sq()) if flags.end else (unused, unused)
            _matrices(s, e, self.P, self.Q, self.Pc if flags.end else zero, self.Qc if flags.end else zero,
                      flags.time, flags.end, TIME_TOL, self.A, self.L, self.ok, self.Ar, self.Lr, self.okr,
                      self.Ac, self.Acr)  # fmt: skip
        whole = self.fwd(np.array([0]), np.array([M - 1]))
        cost, end = finish(problem, flags, whole)
        self.cost, self.end = float(cost[0]), float(end[0])

    def fwd(self, i: Arr, j: Arr) -> Summary:
        """Pieces i..j (positions, i <= j) flown forward; i, j index arrays or slices.

        With two slices the result is the block of rows i, columns j.
        """
        f = self.flags
        ii, jj = _orient(i, j)
        seg = Summary(self.Cp[jj] - self.Cp[ii], True)
        if f.time:
            seg.ok = self.ok[i, j]
            seg.D, seg.A, seg.L = self.P[jj] - self.P[ii], self.A[i, j], self.L[i, j]
        if f.end:
            seg.Dc, seg.Ac = self.Pc[jj] - self.Pc[ii], self.Ac[i, j]
        return seg

    def rev(self, i: Arr, j: Arr) -> Summary:
        """Pieces i..j flown backwards (j first, i last)."""
        f = self.flags
        ii, jj = _orient(i, j)
        ok = (self.rinf[jj] - self.rinf[ii]) == 0
        seg = Summary(self.Cq[jj] - self.Cq[ii], ok)
        if f.time:
            seg.ok = ok & self.okr[i, j]
            seg.D, seg.A, seg.L = self.Q[jj] - self.Q[ii], self.Ar[i, j], self.Lr[i, j]
        if f.end:
            seg.Dc, seg.Ac = self.Qc[jj] - self.Qc[ii], self.Acr[i, j]
        return seg

    def node(self, k: Arr) -> Summary:
        """The single waypoints at positions k."""
        return single(self.flags, self.s_pos[k], self.e_pos[k])


def _both_slices(i: Arr, j: Arr) -> bool:
    return isinstance(i, slice) and isinstance(j, slice)


def _orient(i: Arr, j: Arr) -> tuple[Arr, Arr]:
    """Index the 1-D prefix arrays so that a block (two slices) comes out rows x columns."""
    if _both_slices(i, j):
        return (i, None), (None, j)
    return i, j


def single(flags: Flags, s: np.ndarray, e: np.ndarray) -> Summary:
    """Single waypoints with windows [s, e] as pieces."""
    seg = Summary(0.0, True)
    if flags.time:
        seg.D, seg.A, seg.L = 0.0, s, e
    if flags.end:
        seg.Dc, seg.Ac = 0.0, s
    return seg


def cat(flags: Flags, a: Summary, leg: Legs, b: Summary) -> Summary:
    """Fly piece a, then the leg, then piece b (all broadcast together)."""
    if flags.finite:
        fin = True
        out = Summary(a.C + leg.c + b.C, a.ok & b.ok if (a.ok is not True or b.ok is not True) else True)
    else:
        fin = np.isfinite(leg.t)
        out = Summary(a.C + np.where(fin, leg.c, 0.0) + b.C, fin & a.ok & b.ok)
    if flags.time:
        l0 = leg.t if flags.finite else np.where(fin, leg.t, 0.0)
        out.ok = out.ok & (a.A + l0 <= b.L + TIME_TOL)
        out.D = a.D + l0 + b.D
        out.A = np.maximum(a.A + l0 + b.D, b.A)
        out.L = np.minimum(a.L, b.L - l0 - a.D)
    if flags.end:
        lc = leg.tc if flags.finite else np.where(fin, leg.tc, 0.0)
        out.Dc = a.Dc + lc + b.Dc
        out.Ac = np.maximum(a.Ac + lc + b.Dc, b.Ac)
    return out


def chain(flags: Flags, first: Summary, *rest: Legs | Summary) -> Summary:
    """first, leg, piece, leg, piece, ..."""
    out = first
    for k in range(0, len(rest), 2):
        out = cat(flags, out, rest[k], rest[k + 1])  # type: ignore[arg-type]
    return out


def finish(problem: Problem, flags: Flags, whole: Summary) -> tuple[np.ndarray, np.ndarray]:
    """`min` surrogate (cost, end time) of whole routes (start ... END); cost inf if infeasible.

    Paper, "Sequencer": the min estimate flies every leg on its cheapest path; a vehicle that
    arrives before a window opens waits, which costs `min_wait_rate` per unit of time.
    """
    cost = np.asarray(whole.C, dtype=float)
    if flags.end:
        end = np.asarray(whole.Ac, dtype=float)
        cost = cost + problem.min_wait_rate * (end - whole.Dc)
    else:
        end = np.zeros_like(cost)
    # `ok` broadcasts to the shape of `cost` (or is True): np.where broadcasts it.
    return np.where(whole.ok, cost, np.inf), end
