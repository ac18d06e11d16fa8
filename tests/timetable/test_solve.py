"""Timetable LP and greedy technique (paper, "Generating a Timetable", Theorems 2 and 3)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.stages import Assignment, Bounds, TimetableStatus
from wamp_cli.timetable import solve_timetable

from ._timetable_cases import (
    check_feasible,
    fast_cost,
    make_estimates,
    make_instance,
    one_leg,
    random_case,
    theorem3,
)


def test_theorem3_lp_beats_greedy():
    inst, est, asg = theorem3()
    base = fast_cost(est, asg)
    lp = solve_timetable(inst, est, asg, method="lp")
    gr = solve_timetable(inst, est, asg, method="greedy")
    check_feasible(inst, est, asg, lp)
    check_feasible(inst, est, asg, gr)
    assert lp.objective - base == pytest.approx(-50.0, abs=1e-6)
    assert -31.0 <= gr.objective - base <= -30.0 + 1e-6
    # The optimum of the proof: w1 at 2, w2 and w3 at 1, w2' and w3' at 7.
    assert lp.times[0] == pytest.approx((2.0,), abs=1e-6)
    assert lp.times[1] == pytest.approx((1.0, 7.0), abs=1e-6)
    assert lp.times[2] == pytest.approx((1.0, 7.0), abs=1e-6)
    # Greedy: w1 as late as possible (7), so w2', w3' gain nothing.
    assert gr.times[0][0] == pytest.approx(7.0, abs=1e-6)


# ----------------------------------------------------------------------------- Theorem 2


@pytest.mark.parametrize("seed", range(40))
def test_theorem2_greedy_is_optimal_without_relative_constraints(seed):
    inst, est, asg = random_case(np.random.default_rng(seed), relative=False)
    lp = solve_timetable(inst, est, asg, method="lp")
    gr = solve_timetable(inst, est, asg, method="greedy")
    assert lp.status is gr.status
    if lp.status is TimetableStatus.OPTIMAL:
        check_feasible(inst, est, asg, lp)
        check_feasible(inst, est, asg, gr)
        assert gr.objective == pytest.approx(lp.objective, rel=1e-7, abs=1e-6)


@pytest.mark.parametrize("seed", range(40))
def test_lp_never_worse_than_greedy(seed):
    inst, est, asg = random_case(np.random.default_rng(1000 + seed), relative=True)
    for rate in (0.0, 0.7):
        lp = solve_timetable(inst, est, asg, method="lp", free_rate=rate)
        gr = solve_timetable(inst, est, asg, method="greedy", free_rate=rate)
        assert lp.status is gr.status  # both decide feasibility exactly
        if lp.status is TimetableStatus.OPTIMAL:
            check_feasible(inst, est, asg, lp)
            check_feasible(inst, est, asg, gr)
            assert lp.objective <= gr.objective + 1e-6


def test_objective_is_cost_at_of_durations():
    inst, est, asg = random_case(np.random.default_rng(7), relative=False)
    for rate in (0.0, 2.0):
        tt = solve_timetable(inst, est, asg, free_rate=rate)
        if tt.status is not TimetableStatus.OPTIMAL:
            continue
        total, makespan = 0.0, 0.0
        for v, (route, times) in enumerate(zip(asg.routes, tt.times, strict=True)):
            prev = 0.0
            for k, (j, t) in enumerate(zip(route, times, strict=True)):
                total += est.leg(v, asg.node_before(v, k, est.n_vehicles), j).cost_at(t - prev, rate)
                prev = t
            makespan = max(makespan, prev)
        assert tt.objective == pytest.approx(total, rel=1e-9)


# ----------------------------------------------------------------------------- the rest


@pytest.mark.parametrize("method", ["lp", "greedy"])
def test_windows_respected(method):
    inst, est, asg = one_leg(window=(0, 3.0))
    tt = solve_timetable(inst, est, asg, method=method)
    assert tt.times == ((pytest.approx(3.0),),)  # as much of the cheap path as fits
    assert tt.objective == pytest.approx(5.0 - 1.0 * 2.0)
    inst, est, asg = one_leg(window=(8.0, 10.0))
    tt = solve_timetable(inst, est, asg, method=method)
    assert tt.times[0][0] == pytest.approx(8.0)  # waits for the window: free time
    assert tt.objective == pytest.approx(1.0)
    tt = solve_timetable(inst, est, asg, method=method, free_rate=0.5)
    assert tt.objective == pytest.approx(1.0 + 0.5 * 3.0)


@pytest.mark.parametrize("method", ["lp", "greedy"])
def test_infeasible_window(method):
    inst, est, asg = one_leg(t_min=4.0, window=(0, 3.0))
    tt = solve_timetable(inst, est, asg, method=method)
    assert tt.status is TimetableStatus.INFEASIBLE
    assert tt.times == ()


@pytest.mark.parametrize("method", ["lp", "greedy"])
def test_infeasible_relative(method):
    # t1 - t0 >= 2 and t0 - t1 >= 1 contradict each other.
    inst = make_instance(2, [(0, None), (0, None)], [(0, 1, 2.0, None), (1, 0, 1.0, None)])
    est = make_estimates(2, 2, {})
    asg = Assignment(routes=((0,), (1,)))
    assert solve_timetable(inst, est, asg, method=method).status is TimetableStatus.INFEASIBLE
    # One of them alone is fine, and binds across the vehicles.
    inst = make_instance(2, [(0, None), (0, None)], [(0, 1, 2.0, None)])
    tt = solve_timetable(inst, est, asg, method=method)
    check_feasible(inst, est, asg, tt)
    assert tt.times[1][0] - tt.times[0][0] >= 2.0 - 1e-9


@pytest.mark.parametrize("method", ["lp", "greedy"])
def test_unreachable_leg_is_infeasible(method):
    inst, est, asg = one_leg(t_min=math.inf, t_cheap=math.inf)
    tt = solve_timetable(inst, est, asg, method=method)
    assert tt.status is TimetableStatus.INFEASIBLE
    assert "cannot reach" in tt.message


@pytest.mark.parametrize("method", ["lp", "greedy"])
def test_bound_raises_minimum_duration(method):
    # Slope 0 on the first leg: both methods give it its minimum duration.
    inst = make_instance(1, [(0, None), (0, None)])
    est = make_estimates(1, 2, {(0, 0): (1.0, 3.0, 4.0, 3.0), (1, 1): (2.0, 9.0, 6.0, 1.0)})
    asg = Assignment(routes=((0, 1),))
    before = solve_timetable(inst, est, asg, method=method)
    assert before.times[0] == pytest.approx((1.0, 7.0))
    bounds = Bounds().with_bound(0, 0, 0, 2.5)
    after = solve_timetable(inst, est, asg, bounds, method=method)
    check_feasible(inst, est, asg, after, bounds)
    assert after.times[0] == pytest.approx((2.5, 8.5))
    # A bound past the cheapest duration: the excess is free time, the cost stays the cheapest.
    bounds = Bounds().with_bound(0, 1, 1, 10.0)
    tt = solve_timetable(inst, est, asg, bounds, method=method)
    assert tt.times[0] == pytest.approx((1.0, 11.0))
    assert tt.objective == pytest.approx(3.0 + 1.0)


def test_makespan_weight_pulls_times_earlier():
    inst, est, asg = one_leg()  # slope 1 per unit of time, from t=1 to t=5
    assert solve_timetable(inst, est, asg).times[0][0] == pytest.approx(5.0)
    tt = solve_timetable(inst, est, asg, makespan_weight=2.0)
    assert tt.times[0][0] == pytest.approx(1.0)
    assert tt.objective == pytest.approx(5.0 + 2.0 * 1.0)
    inst, est, asg = one_leg(weight=2.0)  # the instance's weight is the default
    assert solve_timetable(inst, est, asg).times[0][0] == pytest.approx(1.0)
    tt = solve_timetable(inst, est, asg, makespan_weight=0.5)
    assert tt.times[0][0] == pytest.approx(5.0)
    assert tt.objective == pytest.approx(1.0 + 0.5 * 5.0)


def test_steep_leg_does_not_swamp_the_others():
    # One leg with an enormous slope over a tiny span; the other leg must still get its time.
    inst = make_instance(2, [(0, None), (0, None)])
    est = make_estimates(2, 2, {(0, 0): (1.0, 1e6, 1.0 + 1e-9, 1.0), (1, 1): (1.0, 5.0, 3.0, 1.0)})
    asg = Assignment(routes=((0,), (1,)))
    for method in ("lp", "greedy"):
        tt = solve_timetable(inst, est, asg, method=method)
        assert tt.times[1][0] == pytest.approx(3.0)
        assert tt.times[0][0] == pytest.approx(1.0 + 1e-9, abs=1e-7)


def test_makespan_is_the_latest_vehicle():
    inst = make_instance(2, [(0, None), (0, None)], makespan_weight=1.0)
    est = make_estimates(2, 2, {(0, 0): (1.0, 2.0, 1.0, 2.0), (1, 1): (3.0, 4.0, 3.0, 4.0)})
    tt = solve_timetable(inst, est, Assignment(routes=((0,), (1,))))
    assert tt.objective == pytest.approx(2.0 + 4.0 + 3.0)


@pytest.mark.parametrize("method", ["lp", "greedy"])
def test_no_legs(method):
    inst = make_instance(2, [(0, None)])
    est = make_estimates(2, 1, {})
    tt = solve_timetable(inst, est, Assignment(routes=((), ()), unassigned=(0,)), method=method)
    assert tt.status is TimetableStatus.OPTIMAL
    assert tt.times == ((), ())
    assert tt.objective == 0.0


def test_bad_arguments():
    inst, est, asg = one_leg()
    with pytest.raises(ValueError):
        solve_timetable(inst, est, asg, method="simplex")
    with pytest.raises(ValueError):
        solve_timetable(inst, est, asg, free_rate=-1.0)


def test_a_router_bound_is_not_given_the_turn_allowance_again():
    """The allowance is time beyond the estimate t_min; a router bound already includes the
    turn. With time worth something (makespan weight), a leg bounded above t_min + allowance
    gets exactly the bound, and one bounded below it gets t_min + allowance."""
    inst = make_instance(1, [(0, 1e6), (0, 1e6)], makespan_weight=1.0)
    est = make_estimates(1, 2, {(0, 0): (2.0, 2.0, 2.0, 2.0), (1, 1): (3.0, 3.0, 3.0, 3.0)})
    asg = Assignment(((0, 1),), ())
    allowance = ((0.5, 0.4),)
    free = solve_timetable(inst, est, asg, allowance=allowance)
    assert free.times[0] == pytest.approx((2.5, 5.9))
    bounds = Bounds().with_bound(0, 0, 0, 3.0).with_bound(0, 1, 1, 3.1)
    tt = solve_timetable(inst, est, asg, bounds, allowance=allowance)
    assert tt.status is TimetableStatus.OPTIMAL
    # Leg 0: bound 3.0 > 2.0 + 0.5, so 3.0 (not 3.5); leg 1: bound 3.1 < 3.0 + 0.4, so 3.4.
    assert tt.times[0] == pytest.approx((3.0, 6.4))


def test_waiting_goes_on_the_earliest_leg_it_can():
    """Waiting for a window costs the same on any leg before it; the LP's tie-break puts it on
    the first, the same way on every re-solve (HiGHS alone puts it on the last one here)."""
    inst = make_instance(1, [(0, 1e6), (0, 1e6), (0, 1e6), (30.0, 1e6)])
    est = make_estimates(1, 4, {(n, n): (1.0, 1.0, 1.0, 1.0) for n in range(4)})
    tt = solve_timetable(inst, est, Assignment(((0, 1, 2, 3),), ()), free_rate=1.0)
    assert tt.status is TimetableStatus.OPTIMAL
    assert tt.times[0] == pytest.approx((27.0, 28.0, 29.0, 30.0))


def test_waiting_goes_where_loitering_is_cheapest():
    """With `Estimates.loiter`, a unit of waiting on a leg costs the free rate times the lower of
    its ends' factors: the LP waits on the cheapest leg, and the objective prices it so; the
    `lp` surrogate (RouteLP) agrees."""
    from dataclasses import replace

    from wamp_cli.timetable import RouteLP

    inst = make_instance(1, [(0, 1e6), (0, 1e6), (0, 1e6), (30.0, 1e6)])
    est = make_estimates(1, 4, {(n, n): (1.0, 1.0, 1.0, 1.0) for n in range(4)})
    # Nodes: start, w0..w3. Loitering is dear everywhere but near w2: the legs into and out of
    # it wait cheaply, and the tie-break picks the earlier.
    priced = replace(est, loiter=np.array([5.0, 5.0, 5.0, 1.5, 5.0]))
    asg = Assignment(((0, 1, 2, 3),), ())
    tt = solve_timetable(inst, priced, asg, free_rate=1.0)
    assert tt.status is TimetableStatus.OPTIMAL
    assert tt.times[0] == pytest.approx((1.0, 2.0, 29.0, 30.0))  # the 26 h wait on w1 -> w2
    assert tt.objective == pytest.approx(4.0 + 1.5 * 26.0)
    assert RouteLP(inst, priced, free_rate=1.0).objective([(0, 1, 2, 3)]) == pytest.approx(tt.objective)
    # Without the factors every leg waits at the free rate itself, on the earliest leg.
    flat = solve_timetable(inst, est, asg, free_rate=1.0)
    assert flat.objective == pytest.approx(4.0 + 26.0)


@pytest.mark.parametrize("seed", range(30))
def test_without_presolve_the_same_status_and_objective(seed):
    # The `lp` surrogate solves its LPs without HiGHS's presolve: only the objective is used,
    # and it must be the same (the timetable may be another of several optimal ones).
    inst, est, asg = random_case(np.random.default_rng(2000 + seed), relative=seed % 2 == 0)
    for rate in (0.0, 0.7):
        on = solve_timetable(inst, est, asg, method="lp", free_rate=rate)
        off = solve_timetable(inst, est, asg, method="lp", free_rate=rate, presolve=False)
        assert on.status is off.status
        if on.status is TimetableStatus.OPTIMAL:
            check_feasible(inst, est, asg, off)
            assert off.objective == pytest.approx(on.objective, rel=1e-9, abs=1e-9)


def test_a_kept_leg_keeps_its_flown_duration_unless_a_constraint_needs_more():
    """`Bounds.kept` (a re-plan's old legs): time that would lower the estimated cost goes to
    the other legs, and a window that needs more time lengthens a kept leg only as much as it
    must."""
    # Leg 0 may save cost up to duration 4 (slope 1); it was flown in 2.
    inst = make_instance(1, [(0, None), (0, None)])
    est = make_estimates(1, 2, {(0, 0): (1.0, 5.0, 4.0, 2.0), (1, 1): (1.0, 3.0, 3.0, 1.0)})
    asg = Assignment(routes=((0, 1),))
    free = solve_timetable(inst, est, asg, Bounds({(0, 0, 0): 2.0}))
    assert free.times[0][0] == pytest.approx(4.0)  # spends time where it saves cost
    kept = solve_timetable(inst, est, asg, Bounds({(0, 0, 0): 2.0}, kept=frozenset({(0, 0, 0)})))
    assert kept.times[0][0] == pytest.approx(2.0)
    assert kept.times[0][1] - kept.times[0][0] == pytest.approx(3.0)  # the other leg still saves
    # The first waypoint's window opens at 2.5: the kept leg is lengthened just that far.
    inst = make_instance(1, [(2.5, None), (0, None)])
    late = solve_timetable(inst, est, asg, Bounds({(0, 0, 0): 2.0}, kept=frozenset({(0, 0, 0)})))
    assert late.times[0][0] == pytest.approx(2.5)
    # Raising a kept leg's bound (router feedback) keeps it kept.
    assert Bounds({(0, 0, 0): 2.0}, kept=frozenset({(0, 0, 0)})).with_bound(0, 0, 0, 3.0).kept == {(0, 0, 0)}
