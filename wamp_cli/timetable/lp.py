"""The paper's timetable LP (paper, "Generating a Timetable"), solved with HiGHS.

Each leg i has a reduction duration `dur_red_i` between its fastest and its cheapest path's
durations, priced at minus its improvement slope, and a free duration `dur_free_i >= 0` beyond
the cheapest path, priced at `free_rate` times the leg's wait factor (`LegEstimate.wait_factor`:
what loitering near it costs; 0 in the paper: "additional time can be added for free"). Arrival times are the running sums of
the durations; windows and relative constraints bound them; a makespan variable
`M >= t_last(v)` carries the objective's makespan weight. The LP is built by a compiled kernel
(`lp_model`) straight into HiGHS's column-wise arrays, because the `lp` surrogate builds one
for every candidate the sequencer scores.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ..compiled import kernel
from ..model import Instance
from ..numeric import InstanceArrays
from ..stages import Assignment, Timetable, TimetableStatus
from .highs import run_highs
from .legs import LegArrays, TimetableLeg, leg_arrays, timetable_from

# Tie-break towards earlier arrivals among equally cheap timetables: every unit of duration
# costs this fraction of the smallest positive slope (or of max(1, free rate, makespan weight)).
# Far below any real price difference; the reported objective is computed exactly from the
# durations, without it.
TIE_BREAK = 1e-7


def solve_lp(
    instance: Instance,
    assignment: Assignment,
    legs: Sequence[TimetableLeg],
    rate: float,
    weight: float,
    allowance: Sequence[Sequence[float]] | None = None,
    presolve: bool = True,
) -> Timetable:
    """The paper's LP: min sum(-slope*dur_red + free_rate*dur_free) + w*M, HiGHS."""
    want = np.zeros(len(legs))
    if allowance is not None:
        # The allowance is time beyond the estimate t_min; a router bound is an honest minimum
        # that already includes the turning, so only what the estimate wants beyond it counts.
        # A kept leg's bound is a duration it was flown in: it wants nothing more.
        want = np.array([0.0 if leg.kept else max(0.0, leg.est.t_min + float(allowance[leg.vehicle][leg.index]) - leg.t_bound)
                         for leg in legs])  # fmt: skip
    arr = leg_arrays(legs)
    model = build_lp(arr, want, InstanceArrays.of(instance), rate, weight)
    keep_durations(model[0], legs, rate, weight)
    status, x, message = run_highs(*model, presolve)
    if status is TimetableStatus.INFEASIBLE:
        return Timetable(TimetableStatus.INFEASIBLE, message=f"timetable LP infeasible: {message}")
    if status is not TimetableStatus.OPTIMAL:
        return Timetable(TimetableStatus.ERROR, message=f"timetable LP: {message}")
    return timetable_from(assignment, legs, durations(x, arr), rate, weight, "lp", arr)


def build_lp(arr: LegArrays, want: np.ndarray, inst: InstanceArrays, rate: float, weight: float) -> tuple:
    """`lp_model` of these legs: the arguments of `run_highs` (less presolve)."""
    return lp_model(arr.veh, arr.idx, arr.wp, arr.slope, arr.red_lo, arr.red_hi, arr.free_lo, arr.wait, arr.t_bound, want,
                    inst.window_start, inst.window_end, inst.rel_from, inst.rel_to, inst.rel_lo, inst.rel_hi,
                    inst.window_scale, rate, weight)  # fmt: skip


def keep_durations(cost: np.ndarray, legs: Sequence[TimetableLeg], rate: float, weight: float) -> None:
    """Price each unit of a kept leg's duration (`TimetableLeg.kept`: already flown at its
    bound) above anything a unit of time can save elsewhere (every slope, the free rate, the
    makespan weight): the LP then keeps such a leg as flown unless a window or a relative
    constraint needs it longer, and then lengthens it as little as it can. Its bound already
    forbids shorter. In place, on `lp_model`'s column costs."""
    kept = [i for i, leg in enumerate(legs) if leg.kept]
    if not kept:
        return
    price = 1.0 + max([1.0, weight, *(rate * leg.est.wait_factor for leg in legs), *(leg.slope for leg in legs)])
    for i in kept:
        cost[2 * i] += price
        cost[2 * i + 1] += price


def durations(x: np.ndarray, arr: LegArrays) -> np.ndarray:
    """Each leg's duration from the LP's solution: its reduction and free time, within bounds."""
    n = arr.veh.size
    return np.clip(x[0 : 2 * n : 2], arr.red_lo, arr.red_hi) + np.maximum(x[1 : 2 * n : 2], arr.free_lo)


@kernel
def lp_model(veh, idx, wp, slope, red_lo, red_hi, free_lo, wait, t_bound, want, w_start, w_end, rel_a, rel_b,
             rel_lo, rel_hi, scale, rate, weight):  # fmt: skip
    """The timetable LP of legs given as arrays (a vehicle's legs consecutive, in route order),
    as HiGHS takes it: column costs and bounds, row upper bounds (every row is `A x <= b`), the
    column-wise matrix and the primal feasibility tolerance (`scale` is the instance's
    `window_scale`).
    Compiled: the `lp` surrogate builds one for every candidate the sequencer scores.

    A unit of leg i's free duration costs `rate * wait[i]` (`LegEstimate.wait_factor`).

    Columns: red_0, free_0, red_1, free_1, ..., then a shortfall per leg that wants more time
    (`want` > 0, the soft allowance), then the makespan M when `weight` > 0.
    """
    n_legs = veh.size
    n_soft = 0
    for i in range(n_legs):
        if want[i] > 0.0:
            n_soft += 1
    use_m = weight > 0.0
    n_base = 2 * n_legs + n_soft
    n_var = n_base + (1 if use_m else 0)
    top = weight
    for i in range(n_legs):
        if rate * wait[i] > top:
            top = rate * wait[i]
    tie = top if top > 1.0 else 1.0
    for i in range(n_legs):
        if 0.0 < slope[i] < tie:
            tie = slope[i]
        if slope[i] > top:
            top = slope[i]
    tie = 1e-7 * tie  # TIE_BREAK times the smallest positive slope: never outweighs a real one
    # A unit of unmet allowance costs more than any slope, rate or makespan weight can save.
    penalty = 2.0 * (top + 1.0)

    # Each vehicle's legs form a range; the arrival time at leg i is the sum of both durations
    # of the legs first[i]..i of its vehicle.
    first = np.empty(n_legs, np.int64)
    route_len = np.zeros(n_legs, np.int64)
    pos_of = np.full(w_start.size, -1, np.int64)  # waypoint -> its leg
    for i in range(n_legs):
        first[i] = i if i == 0 or veh[i] != veh[i - 1] else first[i - 1]
        pos_of[wp[i]] = i
    for i in range(n_legs - 1, -1, -1):
        route_len[i] = idx[i] + 1 if i == n_legs - 1 or veh[i + 1] != veh[i] else route_len[i + 1]

    c = np.zeros(n_var)
    lb = np.zeros(n_var)
    ub = np.full(n_var, np.inf)
    s_i = 0
    for i in range(n_legs):
        if want[i] > 0.0:
            c[2 * n_legs + s_i] = penalty
            ub[2 * n_legs + s_i] = want[i]
            s_i += 1
    for i in range(n_legs):
        c[2 * i] = -slope[i] + tie
        # Waiting may cost the same on several legs before a window, so the LP's choice among
        # them is arbitrary and moves between re-solves, and every leg whose duration moves is
        # routed again. The tie-break, rising along the route, puts it on the earliest such leg.
        c[2 * i + 1] = rate * wait[i] + tie * (1.0 + idx[i] / route_len[i])
        lb[2 * i], ub[2 * i] = red_lo[i], red_hi[i]
        lb[2 * i + 1] = free_lo[i]
    if use_m:
        c[n_var - 1] = weight
        lb[n_var - 1] = 0.0

    # Rows, each `sign1 * T(leg1) + sign2 * T(leg2) + extra <= rhs`, where T(i) sums both
    # durations of legs first[i]..i; leg -1 is no term, extra_col -1 no extra entry.
    n_rel = rel_a.size
    max_rows = 2 * n_legs + 2 * n_rel + n_legs + n_soft
    leg1, sign1 = np.full(max_rows, -1, np.int64), np.zeros(max_rows)
    leg2, sign2 = np.full(max_rows, -1, np.int64), np.zeros(max_rows)
    xcol, xval, rhs = np.full(max_rows, -1, np.int64), np.zeros(max_rows), np.zeros(max_rows)
    m = 0
    for i in range(n_legs):  # windows: -t_j <= -t_start, t_j <= t_end
        ws, we = w_start[wp[i]], w_end[wp[i]]
        if ws > 0.0:  # t_j >= 0 holds anyway
            leg1[m], sign1[m], rhs[m] = i, -1.0, -ws
            m += 1
        if math.isfinite(we):
            leg1[m], sign1[m], rhs[m] = i, 1.0, we
            m += 1
    for r in range(n_rel):  # lo <= t_b - t_a <= hi, when both are assigned
        ia, ib = pos_of[rel_a[r]], pos_of[rel_b[r]]
        if ia < 0 or ib < 0:
            continue
        if math.isfinite(rel_hi[r]):
            leg1[m], sign1[m], leg2[m], sign2[m], rhs[m] = ib, 1.0, ia, -1.0, rel_hi[r]
            m += 1
        if math.isfinite(rel_lo[r]):
            leg1[m], sign1[m], leg2[m], sign2[m], rhs[m] = ib, -1.0, ia, 1.0, -rel_lo[r]
            m += 1
    if use_m:  # t_last(v) - M <= 0
        for i in range(n_legs):
            if i == n_legs - 1 or veh[i + 1] != veh[i]:
                leg1[m], sign1[m], xcol[m], xval[m], rhs[m] = i, 1.0, n_var - 1, -1.0, 0.0
                m += 1
    s_i = 0
    for i in range(n_legs):  # red_i + free_i + short_i >= t_bound_i + want_i
        if want[i] > 0.0:
            # Only leg i's own durations: a range of one leg, given as its own first.
            leg1[m], sign1[m], xcol[m], xval[m], rhs[m] = i, -1.0, 2 * n_legs + s_i, -1.0, -(t_bound[i] + want[i])
            leg2[m] = -2  # marks "leg1 alone, not its prefix"
            m += 1
            s_i += 1

    # Column-wise, rows ascending, zeros dropped: a relative constraint between two waypoints
    # of one route has both prefixes, and the shared legs cancel. Both columns of a leg have
    # the same entries: the rows whose prefix (or own leg) covers it.
    lo1 = np.empty(m, np.int64)
    lo2 = np.empty(m, np.int64)
    for r in range(m):
        lo1[r] = leg1[r] if leg2[r] == -2 else first[leg1[r]]
        lo2[r] = first[leg2[r]] if leg2[r] >= 0 else 0
    cap = 2 * n_legs * m + m  # room for every entry: each leg's two columns in every row, the extras
    a_start = np.zeros(n_var + 1, np.int32)
    a_index = np.empty(cap, np.int32)
    a_value = np.empty(cap)
    k = 0
    for i in range(n_legs):
        k0 = k
        for r in range(m):
            a = sign1[r] if lo1[r] <= i <= leg1[r] else 0.0
            if leg2[r] >= 0 and lo2[r] <= i <= leg2[r]:
                a += sign2[r]
            if a != 0.0:
                a_index[k], a_value[k] = r, a
                k += 1
        n_col = k - k0
        a_index[k : k + n_col], a_value[k : k + n_col] = a_index[k0:k], a_value[k0:k]  # free_i as red_i
        k += n_col
        a_start[2 * i + 1], a_start[2 * i + 2] = k0 + n_col, k
    for col in range(2 * n_legs, n_var):  # the shortfalls and M: their rows' extra entries
        for r in range(m):
            if xcol[r] == col:
                a_index[k], a_value[k] = r, xval[r]
                k += 1
        a_start[col + 1] = k

    # Feasibility tolerance relative to the time scale (`legs.time_scale`).
    total = 0.0
    for i in range(n_legs):
        total += t_bound[i] + (red_hi[i] - red_lo[i])
    tol = 1e-9 * (total if total > scale else scale)  # REL_TOL times the time scale
    tol = 1e-10 if tol < 1e-10 else (1e-7 if tol > 1e-7 else tol)
    return c, lb, ub, rhs[:m].copy(), a_start, a_index[:k].copy(), a_value[:k].copy(), tol


KERNELS = (lp_model,)


def warm() -> None:
    """Compile (or load) `lp_model` on one tiny leg, of the types the solver passes."""
    i8 = np.int64
    arr = LegArrays(np.zeros(1, i8), np.zeros(1, i8), np.zeros(1, i8), *(np.ones(1) for _ in range(10)))
    ints = np.zeros(0, i8)
    win = np.zeros(1)
    lp_model(arr.veh, arr.idx, arr.wp, arr.slope, arr.red_lo, arr.red_hi, arr.free_lo, arr.wait, arr.t_bound, np.zeros(1),
             win, win, ints, ints, win[:0], win[:0], 1.0, 0.0, 1.0)  # fmt: skip
