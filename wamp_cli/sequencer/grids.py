"""Compiled route grids: a move type's candidates on one route, cell by cell, in one loop.

The neighbourhood (neighbourhood.py) scores a move type on one route as a grid of
concatenations of route pieces (segments.py), a dozen NumPy calls per piece. With small routes
and many of them (16 vehicles of a dozen waypoints) the calls cost more than the arithmetic, so
the grids a search recomputes for every changed route are loops here. Each does exactly the
floating-point operations of `segments.cat` and `segments.finish`, in the same order, so the
scores are the same to the last bit and so are the plans.

Summaries are passed as the route table's arrays (prefix sums `Cp`, `P`, `Pc`; the matrices
`A`, `L`, `OK`, `Ac`, and their reversed twins); what the flags leave out is passed as an unused
1 x 1 array. The piece helpers (`_fwd`, `_rev`, `_node`, `_cat`, `_put`) are inlined into each
loop: called, they would take the reference counts of the table's twenty arrays every time.
Per call the loops beat the arrays on short routes only, so the neighbourhood uses the exchange,
2-opt and or-opt loops up to `neighbourhood.COMPILED_UP_TO` waypoints, the insertion and removal
loops always (docs/design.md, "Compiled route grids").
"""

from __future__ import annotations

import numpy as np

from ..compiled import kernel
from .problem import TIME_TOL
from .segments import RouteTable

_UNUSED = np.zeros((1, 1))
_UNUSED_1D = np.zeros(1)
_UNUSED_BOOL = np.zeros((1, 1), dtype=np.bool_)


@kernel
def _insertion(Cp, P, Pc, A, L, OK, Ac, nodes, X, s_x, e_x, pinned_x, tm, tc, cc, use_time, use_end, finite,
               wait_rate, tol, pin, cost_out, end_out, ok_out):  # fmt: skip
    """Waypoint X[i] inserted before position q = c + 1 of the route (c = 0..m): the route's
    `min` surrogate cost, end time and feasibility at [i, c] (see `insertion`). The pieces
    before and after the gap are the same for every waypoint: the loop runs over gaps, then
    waypoints. The two concatenations are written out rather than joined with `_cat`: only
    the fields they need are computed, and the inlined helpers would make it slower to compile."""
    n_x, n_c = cost_out.shape
    last_pos = n_c  # position m + 1, the end node
    for c in range(n_c):
        q = c + 1
        a_node, b_node = nodes[q - 1], nodes[q]
        is_last = q == last_pos
        # piece a: positions 0..q-1; piece b: positions q..m+1
        aC, bC = Cp[q - 1] - Cp[0], Cp[last_pos] - Cp[q]
        a_ok = b_ok = True
        aA = bL = aDc = aAc = bDc = bAc = 0.0
        if use_time:
            a_ok, b_ok = OK[0, q - 1], OK[q, last_pos]
            aA, bL = A[0, q - 1], L[q, last_pos]
        if use_end:
            aDc, aAc = Pc[q - 1] - Pc[0], Ac[0, q - 1]
            bDc, bAc = Pc[last_pos] - Pc[q], Ac[q, last_pos]
        for i in range(n_x):
            x = X[i]
            # leg a -> x, the single waypoint x, leg x -> b (segments.cat twice, term by term)
            t1, t2 = tm[a_node, x], tm[x, b_node]
            fin1 = finite or np.isfinite(t1)
            fin2 = finite or np.isfinite(t2)
            C1 = aC + (cc[a_node, x] if fin1 else 0.0) + 0.0
            cost = C1 + (cc[x, b_node] if fin2 else 0.0) + bC
            ok = fin1 and fin2
            A1 = Dc1 = Ac1 = 0.0
            if use_time:
                l0 = t1 if fin1 else 0.0
                l2 = t2 if fin2 else 0.0
                A1 = np.maximum(aA + l0 + 0.0, s_x[i])
                ok = ok and a_ok and (aA + l0 <= e_x[i] + tol) and b_ok and (A1 + l2 <= bL + tol)
            end = 0.0
            if use_end:
                lc = tc[a_node, x] if fin1 else 0.0
                lc2 = tc[x, b_node] if fin2 else 0.0
                Dc1 = aDc + lc + 0.0
                Ac1 = np.maximum(aAc + lc + 0.0, s_x[i])
                end = np.maximum(Ac1 + lc2 + bDc, bAc)
                cost = cost + wait_rate * (end - (Dc1 + lc2 + bDc))
            if not ok:
                cost = np.inf
            valid = (not is_last and not pinned_x[i]) if pin else (not pinned_x[i] or is_last)
            cost_out[i, c] = cost
            end_out[i, c] = end
            ok_out[i, c] = np.isfinite(cost) and valid
    return 0


# -- pieces of one route, as scalars: (C, ok, D, A, L, Dc, Ac), segments.Summary's fields ----------
# `tab` is `_arrays(t)`: (Cp, P, Pc, A, L, OK, Ac, Cq, Q, Qc, Ar, Lr, OKr, Acr, rinf, s, e, Tm, Tc, Cc).


@kernel(inline="always")
def _fwd(tab, i, j, use_time, use_end):
    """RouteTable.fwd(i, j): positions i..j flown forward."""
    Cp, P, Pc, A, L, OK, Ac = tab[0], tab[1], tab[2], tab[3], tab[4], tab[5], tab[6]
    ok = True
    D = AA = LL = Dc = Acc = 0.0
    if use_time:
        ok = OK[i, j]
        D, AA, LL = P[j] - P[i], A[i, j], L[i, j]
    if use_end:
        Dc, Acc = Pc[j] - Pc[i], Ac[i, j]
    return (Cp[j] - Cp[i], ok, D, AA, LL, Dc, Acc)


@kernel(inline="always")
def _rev(tab, i, j, use_time, use_end):
    """RouteTable.rev(i, j): positions i..j flown backwards."""
    Cq, Q, Qc, Ar, Lr, OKr, Acr, rinf = tab[7], tab[8], tab[9], tab[10], tab[11], tab[12], tab[13], tab[14]
    ok = (rinf[j] - rinf[i]) == 0
    D = AA = LL = Dc = Acc = 0.0
    if use_time:
        ok = ok and OKr[i, j]
        D, AA, LL = Q[j] - Q[i], Ar[i, j], Lr[i, j]
    if use_end:
        Dc, Acc = Qc[j] - Qc[i], Acr[i, j]
    return (Cq[j] - Cq[i], ok, D, AA, LL, Dc, Acc)


@kernel(inline="always")
def _node(tab, k):
    """RouteTable.node(k): the single waypoint at position k."""
    s, e = tab[15], tab[16]
    return (0.0, True, 0.0, s[k], e[k], 0.0, s[k])


@kernel(inline="always")
def _cat(a, tab, i, j, b, use_time, use_end, finite, tol):
    """segments.cat(a, leg, b) with the route's leg from position i to position j."""
    lt, ltc, lc = tab[17][i, j], tab[18][i, j], tab[19][i, j]
    aC, aok, aD, aA, aL, aDc, aAc = a
    bC, bok, bD, bA, bL, bDc, bAc = b
    fin = finite or np.isfinite(lt)
    C = aC + (lc if fin else 0.0) + bC
    ok = fin and aok and bok
    D = AA = LL = Dc = Acc = 0.0
    if use_time:
        l0 = lt if fin else 0.0
        ok = ok and (aA + l0 <= bL + tol)
        D = aD + l0 + bD
        AA = np.maximum(aA + l0 + bD, bA)
        LL = np.minimum(aL, bL - l0 - aD)
    if use_end:
        l1 = ltc if fin else 0.0
        Dc = aDc + l1 + bDc
        Acc = np.maximum(aAc + l1 + bDc, bAc)
    return (C, ok, D, AA, LL, Dc, Acc)


@kernel(inline="always")
def _put(w, use_end, wait_rate, valid, r, c, cost_out, end_out, ok_out):
    """segments.finish and route_grid for one cell."""
    cost, end = w[0], 0.0
    if use_end:
        end = w[6]
        cost = cost + wait_rate * (end - w[5])
    if not w[1]:
        cost = np.inf
    cost_out[r, c] = cost
    end_out[r, c] = end
    ok_out[r, c] = np.isfinite(cost) and valid


@kernel
def _removal(tab, m, use_time, use_end, finite, wait_rate, tol, cost_out, end_out, ok_out):
    """Remove the waypoint at position k = r + 1: see `removal`."""
    for r in range(m):
        k = r + 1
        w = _cat(_fwd(tab, 0, k - 1, use_time, use_end), tab, k - 1, k + 1, _fwd(tab, k + 1, m + 1, use_time, use_end),
                 use_time, use_end, finite, tol)  # fmt: skip
        _put(w, use_end, wait_rate, True, r, 0, cost_out, end_out, ok_out)
    return 0


@kernel
def _two_opt(tab, mov, m, use_time, use_end, finite, wait_rate, tol, cost_out, end_out, ok_out):
    """Reverse positions a..b (a = r + 1, b = c + 1, b >= a + 2): see `two_opt`."""
    for r in range(mov):
        head = _fwd(tab, 0, r, use_time, use_end)
        for c in range(mov):
            w = _cat(head, tab, r, c + 1, _rev(tab, r + 1, c + 1, use_time, use_end), use_time, use_end, finite, tol)
            w = _cat(w, tab, r + 1, c + 2, _fwd(tab, c + 2, m + 1, use_time, use_end), use_time, use_end, finite, tol)
            _put(w, use_end, wait_rate, c >= r + 2, r, c, cost_out, end_out, ok_out)
    return 0


@kernel
def _exchange(tab, mov, m, use_time, use_end, finite, wait_rate, tol, adj_cost, adj_end, adj_ok, cost_out,
              end_out, ok_out):  # fmt: skip
    """Swap the waypoints at positions a and b: adjacent (b = a + 1, a = r + 1) into the adj_
    column, a < b - 1 (a = r + 1, b = c + 1) on the grid: see `exchange`."""
    for r in range(mov - 1):
        a = r + 1
        w = _cat(_fwd(tab, 0, a - 1, use_time, use_end), tab, a - 1, a + 1, _node(tab, a + 1), use_time, use_end, finite, tol)
        w = _cat(w, tab, a + 1, a, _node(tab, a), use_time, use_end, finite, tol)
        w = _cat(w, tab, a, a + 2, _fwd(tab, a + 2, m + 1, use_time, use_end), use_time, use_end, finite, tol)
        _put(w, use_end, wait_rate, True, r, 0, adj_cost, adj_end, adj_ok)
    if mov < 3:
        return 0
    for r in range(mov):
        a = r + 1
        head = _fwd(tab, 0, r, use_time, use_end)
        for c in range(mov):
            b = c + 1
            w = _cat(head, tab, r, b, _node(tab, b), use_time, use_end, finite, tol)
            w = _cat(w, tab, b, r + 2, _fwd(tab, r + 2, c, use_time, use_end), use_time, use_end, finite, tol)
            w = _cat(w, tab, c, a, _node(tab, a), use_time, use_end, finite, tol)
            w = _cat(w, tab, a, c + 2, _fwd(tab, c + 2, m + 1, use_time, use_end), use_time, use_end, finite, tol)
            _put(w, use_end, wait_rate, c >= r + 2, r, c, cost_out, end_out, ok_out)
    return 0


@kernel
def _or_opt(tab, mov, m, n, flip, use_time, use_end, finite, wait_rate, tol, cost_out, end_out, ok_out):
    """Move the piece at positions a..b = a+n-1 (a = r + 1; reversed if `flip`) to after gap
    position c: see `or_opt`."""
    for r in range(mov - n + 1):
        a = r + 1
        b = a + n - 1
        piece = _rev(tab, a, b, use_time, use_end) if flip else _fwd(tab, a, b, use_time, use_end)
        first, last = (b, a) if flip else (a, b)  # the piece's first and last position flown
        for c in range(mov + 1):
            forward = c > b
            valid = forward or c < a - 1
            if n == 1:
                valid = valid and c != a + 1 and c != a - 2
            # Forward (c > b): start..a-1, b+1..c, the piece, c+1..END, the piece's old place
            # closed first; backward: start..c, the piece, then c+1..a-1, b+1..END, closed
            # first. One concatenation of each kind, their operands chosen by direction.
            lo, hi = (0, c) if forward else (c + 1, m + 1)
            closed = _cat(_fwd(tab, lo, a - 1, use_time, use_end), tab, a - 1, b + 1,
                          _fwd(tab, b + 1, hi, use_time, use_end), use_time, use_end, finite, tol)  # fmt: skip
            left = closed if forward else _fwd(tab, 0, c, use_time, use_end)
            right = _fwd(tab, c + 1, m + 1, use_time, use_end) if forward else closed
            w = _cat(left, tab, c, first, piece, use_time, use_end, finite, tol)
            w = _cat(w, tab, last, c + 1, right, use_time, use_end, finite, tol)
            _put(w, use_end, wait_rate, valid, r, c, cost_out, end_out, ok_out)
    return 0


def _arrays(t: RouteTable) -> tuple:
    """The route table's arrays in the order the kernels read them (cached on the table)."""
    hit = t.cache.get("grids.arrays")
    if hit is None:
        f = t.flags
        time_ = (t.A, t.L, t.ok) if f.time else (_UNUSED, _UNUSED, _UNUSED_BOOL)
        time_r = (t.Ar, t.Lr, t.okr) if f.time else (_UNUSED, _UNUSED, _UNUSED_BOOL)
        hit = t.cache["grids.arrays"] = tuple(np.ascontiguousarray(a) for a in (
            t.Cp, t.P, t.Pc if f.end else _UNUSED_1D, *time_, t.Ac if f.end else _UNUSED,
            t.Cq, t.Q, t.Qc if f.end else _UNUSED_1D, *time_r, t.Acr if f.end else _UNUSED,
            t.rinf.astype(np.int64), np.asarray(t.s_pos, dtype=float), np.asarray(t.e_pos, dtype=float),
            t.legs.t, t.legs.tc, t.legs.c,
        ))  # fmt: skip
    return hit


def _grid(shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return np.empty(shape), np.empty(shape), np.empty(shape, dtype=np.bool_)


def removal(t: RouteTable) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Remove the waypoint at each route index 0..m-1: (cost, end, ok), each of shape (m,), the
    concatenation start..k-1, k+1..END for positions k = 1..m."""
    f, p = t.flags, t.problem
    out = _grid((t.m, 1))
    _removal(_arrays(t), t.m, f.time, f.end, f.finite, float(p.min_wait_rate), TIME_TOL, *out)
    return out[0].reshape(-1), out[1].reshape(-1), out[2].reshape(-1)


def two_opt(t: RouteTable) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Reverse positions a..b, b >= a + 2, on the grid a, b = 1..mov (t.mov >= 3): (cost, end,
    ok), the concatenation start..a-1, b..a reversed, b+1..END."""
    f, p = t.flags, t.problem
    out = _grid((t.mov, t.mov))
    _two_opt(_arrays(t), t.mov, t.m, f.time, f.end, f.finite, float(p.min_wait_rate), TIME_TOL, *out)
    return out


def exchange(t: RouteTable) -> tuple[tuple[np.ndarray, ...] | None, tuple[np.ndarray, ...] | None]:
    """Swap the waypoints at positions a and b: adjacent pairs (a, a + 1), a = 1..mov-1, as a
    column (t.mov >= 2, else None), and a < b - 1 on the grid a, b = 1..mov (t.mov >= 3, else
    None); (cost, end, ok) each."""
    f, p, mov = t.flags, t.problem, t.mov
    adj = _grid((max(mov - 1, 0), 1))
    grid = _grid((mov, mov) if mov >= 3 else (0, 0))
    if mov >= 2:
        _exchange(_arrays(t), mov, t.m, f.time, f.end, f.finite, float(p.min_wait_rate), TIME_TOL, *adj, *grid)
    return (adj if mov >= 2 else None), (grid if mov >= 3 else None)


def or_opt(t: RouteTable, n: int, flip: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Move the piece of n waypoints at positions a..a+n-1 (reversed if `flip`) to after gap
    position c, on the grid of piece starts a = 1..mov-n+1 and gaps c = 0..mov: (cost, end, ok),
    ok only where the move is one (not where it is the piece's own place or an adjacent
    exchange)."""
    f, p, mov = t.flags, t.problem, t.mov
    out = _grid((mov - n + 1, mov + 1))
    _or_opt(_arrays(t), mov, t.m, n, flip, f.time, f.end, f.finite, float(p.min_wait_rate), TIME_TOL, *out)
    return out


def insertion_grid(t: RouteTable, xs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Waypoints `xs` inserted at each route index 0..m of route table `t`: (cost, end, ok),
    each of shape (len(xs), m + 1), as `neighbourhood.insertion` defines them."""
    p, f, u, m = t.problem, t.flags, t.v, t.m
    shape = (len(xs), m + 1)
    cost, end, ok = np.empty(shape), np.empty(shape), np.empty(shape, dtype=np.bool_)
    X = (p.n_vehicles + xs).astype(np.int64)
    _insertion(t.Cp, t.P, t.Pc if f.end else _UNUSED_1D, t.A if f.time else _UNUSED, t.L if f.time else _UNUSED,
               t.ok if f.time else _UNUSED_BOOL, t.Ac if f.end else _UNUSED, t.nodes.astype(np.int64), X,
               p.window_start[X], p.window_end[X], p.pinned[xs], p.t_min[u], p.t_cheap[u], p.c_cheap[u],
               f.time, f.end, f.finite, float(p.min_wait_rate), TIME_TOL, t.pin, cost, end, ok)  # fmt: skip
    return cost, end, ok


KERNELS = (_insertion, _removal, _two_opt, _exchange, _or_opt)


def warm() -> None:
    """Compile (or load) the grids on a one-waypoint route with every flag set and unset."""
    one = np.zeros(2)
    sq = np.zeros((2, 2))
    legs = np.zeros((3, 3))
    for flag in (True, False):
        _insertion(one, one, one, sq, sq, np.ones((2, 2), np.bool_), sq, np.array([0, 2], np.int64),
                   np.array([1], np.int64), np.zeros(1), np.ones(1), np.zeros(1, np.bool_), legs, legs, legs,
                   flag, flag, flag, 1.0, TIME_TOL, flag, np.empty((1, 1)), np.empty((1, 1)),
                   np.empty((1, 1), np.bool_))  # fmt: skip
    tab = (one, one, one, sq, sq, np.ones((2, 2), np.bool_), sq, one, one, one, sq, sq, np.ones((2, 2), np.bool_),
           sq, np.zeros(2, np.int64), one, one, sq, sq, sq)  # fmt: skip
    for flag in (True, False):
        _removal(tab, 0, flag, flag, flag, 1.0, TIME_TOL, *_grid((0, 1)))
        _two_opt(tab, 0, 0, flag, flag, flag, 1.0, TIME_TOL, *_grid((0, 0)))
        _exchange(tab, 0, 0, flag, flag, flag, 1.0, TIME_TOL, *_grid((0, 1)), *_grid((0, 0)))
        _or_opt(tab, 0, 0, 1, flag, flag, flag, flag, 1.0, TIME_TOL, *_grid((0, 0)))
