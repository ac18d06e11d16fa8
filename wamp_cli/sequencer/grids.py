"""Compiled route grids: a move type's candidates on one route, cell by cell, in one loop.

The neighbourhood (neighbourhood.py) scores a move type on one route as a grid of
concatenations of route pieces (segments.py), a dozen NumPy calls per piece. With small routes
and many of them (16 vehicles of a dozen waypoints) the calls cost more than the arithmetic, so
the grids a search recomputes for every changed route are loops here. Each does exactly the
floating-point operations of `segments.cat` and `segments.finish`, in the same order, so the
scores are the same to the last bit and so are the plans.

Summaries are passed as the route table's arrays (prefix sums `Cp`, `P`, `Pc`; the matrices
`A`, `L`, `OK`, `Ac`); what the flags leave out is passed as an unused 1 x 1 array.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .problem import TIME_TOL
from .segments import RouteTable

_UNUSED = np.zeros((1, 1))
_UNUSED_1D = np.zeros(1)
_UNUSED_BOOL = np.zeros((1, 1), dtype=np.bool_)


@njit(cache=True)
def _insertion(Cp, P, Pc, A, L, OK, Ac, nodes, X, s_x, e_x, pinned_x, tm, tc, cc, use_time, use_end, finite,
               wait_rate, tol, pin, cost_out, end_out, ok_out):  # fmt: skip
    """Waypoint X[i] inserted before position q = c + 1 of the route (c = 0..m): the route's
    `min` surrogate cost, end time and feasibility at [i, c] (see `insertion`). The pieces
    before and after the gap are the same for every waypoint: the loop runs over gaps, then
    waypoints."""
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


KERNELS = (_insertion,)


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
