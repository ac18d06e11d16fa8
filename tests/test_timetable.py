"""Timetable LP and greedy technique (paper, "Generating a Timetable", Theorems 2 and 3)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.model import Instance
from wamp_cli.precompute import Estimates, Grid
from wamp_cli.stages import Assignment, Bounds, LPStatus
from wamp_cli.timetable import _STN, solve_timetable


def make_instance(n_v: int, windows, relative=(), makespan_weight: float = 0.0) -> Instance:
    """Vehicles and waypoints whose geometry is irrelevant: the estimates are made by hand."""
    return Instance.model_validate(
        {
            "size": [100, 100],
            "vehicles": [
                {"id": f"v{i}", "start": [1, 1], "heading": 0, "speed": 1.0, "turn_radius": 1}
                for i in range(n_v)
            ],
            "waypoints": [
                {"id": f"w{j}", "center": [50, 50], "radius": 1, "window": list(win)}
                for j, win in enumerate(windows)
            ],
            "relative": [
                {"from": f"w{a}", "to": f"w{b}", **({"min": lo} if lo is not None else {}),
                 **({"max": hi} if hi is not None else {})}
                for a, b, lo, hi in relative
            ],  # fmt: skip
            "cost": {"base": 1.0},
            "objective": {"makespan_weight": makespan_weight},
        }
    )


def make_estimates(n_v: int, n_w: int, legs: dict, default=(1.0, 1.0, 1.0, 1.0)) -> Estimates:
    """Estimates with speed 1 from {(node, waypoint): (t_min, c_fast, t_cheap, c_cheap)}."""
    k = n_v + n_w
    arrays = [np.empty((k, n_w)) for _ in range(4)]
    for n in range(k):
        for j in range(n_w):
            vals = legs.get((n, j), default)
            for a, v in zip(arrays, vals, strict=True):
                a[n, j] = v
    grid = Grid(cell=1.0, nx=1, ny=1, cost=np.ones((1, 1)), blocked=np.zeros((1, 1), bool))
    return Estimates(
        grid=grid,
        speeds=np.ones(n_v),
        n_vehicles=n_v,
        n_waypoints=n_w,
        fast_len=arrays[0],
        fast_int=arrays[1],
        cheap_len=arrays[2],
        cheap_int=arrays[3],
        dist_to=np.zeros((n_w, 1)),
        cost_to=np.zeros((n_w, 1)),
        goal_cells=tuple(np.zeros(1, dtype=np.int64) for _ in range(n_w)),
    )


def fast_cost(est: Estimates, asg: Assignment) -> float:
    return sum(
        est.leg(v, asg.node_before(v, k, est.n_vehicles), j).c_fast
        for v, route in enumerate(asg.routes)
        for k, j in enumerate(route)
    )


def check_feasible(inst: Instance, est: Estimates, asg: Assignment, tt, bounds=Bounds(), tol=1e-6):
    """Every window, relative constraint and leg minimum duration holds."""
    assert tt.status is LPStatus.OPTIMAL
    at = {}
    for v, (route, times) in enumerate(zip(asg.routes, tt.times, strict=True)):
        assert len(route) == len(times)
        prev = 0.0
        for k, (j, t) in enumerate(zip(route, times, strict=True)):
            n = asg.node_before(v, k, est.n_vehicles)
            e = est.leg(v, n, j)
            assert t - prev >= bounds.get(v, n, j, e.t_min) - tol
            w = inst.waypoints[j]
            assert w.t_start - tol <= t <= w.t_end + tol
            at[j] = t
            prev = t
    index = inst.waypoint_index()
    for r in inst.relative:
        a, b = index[r.from_], index[r.to]
        if a in at and b in at:
            assert r.lo - tol <= at[b] - at[a] <= r.hi + tol


# ----------------------------------------------------------------------------- Theorem 3


def theorem3(eps_extra: dict | None = None):
    """The paper's three-vehicle instance: w0=w1, w1=w2, w2=w3, w3=w2', w4=w3'."""
    n_v, n_w = 3, 5
    wp = n_v  # node index of waypoint 0
    legs = {
        (0, 0): (2.0, 40.0, 7.0, 10.0),  # v1 -> w1: at least 2, 6 per minute
        (1, 1): (1.0, 10.0, 7.0, 10.0),  # v2 -> w2: one minute, nothing to gain
        (2, 2): (1.0, 10.0, 7.0, 10.0),  # v3 -> w3
        (wp + 1, 3): (1.0, 40.0, 7.0, 10.0),  # w2 -> w2': at least 1, 5 per minute
        (wp + 2, 4): (1.0, 40.0, 7.0, 10.0),  # w3 -> w3'
    }
    relative = [
        (1, 0, 1.0, 1.0),  # v2 at w2 exactly one minute before v1 at w1
        (2, 0, 1.0, 1.0),
        (0, 3, 0.0, None),  # w2' any time after w1
        (0, 4, 0.0, None),
    ]
    inst = make_instance(n_v, [(0, 7)] * n_w, relative)
    est = make_estimates(n_v, n_w, legs, default=(50.0, 50.0, 50.0, 50.0))
    asg = Assignment(routes=((0,), (1, 3), (2, 4)))
    return inst, est, asg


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


def random_case(rng: np.random.Generator, relative: bool):
    n_v = int(rng.integers(1, 4))
    n_w = int(rng.integers(2, 9))
    perm = rng.permutation(n_w)
    cuts = np.sort(rng.choice(np.arange(1, n_w), size=min(n_v - 1, n_w - 1), replace=False))
    routes = [tuple(int(j) for j in part) for part in np.split(perm, cuts)]
    routes += [()] * (n_v - len(routes))
    asg = Assignment(routes=tuple(routes))
    legs = {}
    for v, route in enumerate(asg.routes):
        for k, j in enumerate(route):
            n = asg.node_before(v, k, n_v)
            t_min = float(rng.uniform(0.5, 3.0))
            t_cheap = t_min + float(rng.uniform(0.0, 4.0))
            c_cheap = float(rng.uniform(1.0, 10.0))
            c_fast = c_cheap + float(rng.uniform(0.0, 10.0))
            legs[(n, j)] = (t_min, c_fast, t_cheap, c_cheap)
    windows = []
    for _ in range(n_w):
        s = float(rng.uniform(0.0, 8.0)) if rng.random() < 0.5 else 0.0
        e = s + float(rng.uniform(2.0, 15.0)) if rng.random() < 0.8 else None
        windows.append((s, e))
    rel = []
    if relative:
        for _ in range(int(rng.integers(1, 4))):
            a, b = rng.choice(n_w, size=2, replace=False)
            lo = float(rng.uniform(-3, 3))
            rel.append((int(a), int(b), lo, lo + float(rng.uniform(0, 6))))
    inst = make_instance(n_v, windows, rel)
    return inst, make_estimates(n_v, n_w, legs), asg


@pytest.mark.parametrize("seed", range(40))
def test_theorem2_greedy_is_optimal_without_relative_constraints(seed):
    inst, est, asg = random_case(np.random.default_rng(seed), relative=False)
    lp = solve_timetable(inst, est, asg, method="lp")
    gr = solve_timetable(inst, est, asg, method="greedy")
    assert lp.status is gr.status
    if lp.status is LPStatus.OPTIMAL:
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
        if lp.status is LPStatus.OPTIMAL:
            check_feasible(inst, est, asg, lp)
            check_feasible(inst, est, asg, gr)
            assert lp.objective <= gr.objective + 1e-6


def test_objective_is_cost_at_of_durations():
    inst, est, asg = random_case(np.random.default_rng(7), relative=False)
    for rate in (0.0, 2.0):
        tt = solve_timetable(inst, est, asg, free_rate=rate)
        if tt.status is not LPStatus.OPTIMAL:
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


def one_leg(t_min=1.0, c_fast=5.0, t_cheap=5.0, c_cheap=1.0, window=(0, None), weight=0.0):
    inst = make_instance(1, [window], makespan_weight=weight)
    est = make_estimates(1, 1, {(0, 0): (t_min, c_fast, t_cheap, c_cheap)})
    return inst, est, Assignment(routes=((0,),))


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
    assert tt.status is LPStatus.INFEASIBLE
    assert tt.times == ()


@pytest.mark.parametrize("method", ["lp", "greedy"])
def test_infeasible_relative(method):
    # t1 - t0 >= 2 and t0 - t1 >= 1 contradict each other.
    inst = make_instance(2, [(0, None), (0, None)], [(0, 1, 2.0, None), (1, 0, 1.0, None)])
    est = make_estimates(2, 2, {})
    asg = Assignment(routes=((0,), (1,)))
    assert solve_timetable(inst, est, asg, method=method).status is LPStatus.INFEASIBLE
    # One of them alone is fine, and binds across the vehicles.
    inst = make_instance(2, [(0, None), (0, None)], [(0, 1, 2.0, None)])
    tt = solve_timetable(inst, est, asg, method=method)
    check_feasible(inst, est, asg, tt)
    assert tt.times[1][0] - tt.times[0][0] >= 2.0 - 1e-9


@pytest.mark.parametrize("method", ["lp", "greedy"])
def test_unreachable_leg_is_infeasible(method):
    inst, est, asg = one_leg(t_min=math.inf, t_cheap=math.inf)
    tt = solve_timetable(inst, est, asg, method=method)
    assert tt.status is LPStatus.INFEASIBLE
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
    assert tt.status is LPStatus.OPTIMAL
    assert tt.times == ((), ())
    assert tt.objective == 0.0


def test_bad_arguments():
    inst, est, asg = one_leg()
    with pytest.raises(ValueError):
        solve_timetable(inst, est, asg, method="simplex")
    with pytest.raises(ValueError):
        solve_timetable(inst, est, asg, free_rate=-1.0)


def test_stn():
    stn = _STN(3, 1e-12)
    stn.add(1, 0, -2.0)  # t1 >= 2
    stn.add(0, 2, 5.0)  # t2 <= 5
    stn.add(2, 1, -1.0)  # t2 - t1 >= 1
    assert stn.close()
    assert stn.dist[1, 2] == pytest.approx(3.0)  # t2 - t1 <= 5 - 2
    assert list(stn.earliest()) == pytest.approx([0.0, 2.0, 3.0])
    assert not stn.tighten(2, 1, -3.5)  # t2 - t1 >= 3.5 cannot hold; unchanged
    assert stn.tighten(2, 1, -3.0)
    assert list(stn.earliest()) == pytest.approx([0.0, 2.0, 5.0])
    bad = _STN(2, 1e-12)
    bad.add(0, 1, 1.0)
    bad.add(1, 0, -2.0)
    assert not bad.close()


def test_turn_allowance_for_a_route_straight_through_circles():
    """Three waypoints in a row, flown straight through: no turning, but the estimates (centre
    to circle) credit the middle circle's radius on arriving and again on leaving, so the
    second leg gets half that radius back as allowance; a U-turn gets a turn's worth."""
    from wamp_cli.precompute import precompute
    from wamp_cli.timetable import turn_allowances

    def inst(third: tuple[float, float]) -> Instance:
        return Instance.model_validate({
            "size": [100, 100],
            "vehicles": [{"id": "a", "start": [10, 50], "heading": 0, "speed": 1.0, "turn_radius": 1}],
            "waypoints": [{"id": "w0", "center": [30, 50], "radius": 2},
                          {"id": "w1", "center": list(third), "radius": 2}],
            "cost": {"base": 1.0},
        })

    straight = inst((60, 50))
    allow = turn_allowances(straight, precompute(straight), Assignment(((0, 1),), ()))[0]
    assert allow[0] == pytest.approx(0.0, abs=0.05)
    assert allow[1] == pytest.approx(1.0, abs=0.1)  # half of w0's radius 2
    back = inst((12, 50))  # behind the start: a U-turn after w0
    allow = turn_allowances(back, precompute(back), Assignment(((0, 1),), ()))[0]
    assert allow[1] > 2.0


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
    assert tt.status is LPStatus.OPTIMAL
    # Leg 0: bound 3.0 > 2.0 + 0.5, so 3.0 (not 3.5); leg 1: bound 3.1 < 3.0 + 0.4, so 3.4.
    assert tt.times[0] == pytest.approx((3.0, 6.4))


def test_waiting_goes_on_the_earliest_leg_it_can():
    """Waiting for a window costs the same on any leg before it; the LP's tie-break puts it on
    the first, the same way on every re-solve (HiGHS alone puts it on the last one here)."""
    inst = make_instance(1, [(0, 1e6), (0, 1e6), (0, 1e6), (30.0, 1e6)])
    est = make_estimates(1, 4, {(n, n): (1.0, 1.0, 1.0, 1.0) for n in range(4)})
    tt = solve_timetable(inst, est, Assignment(((0, 1, 2, 3),), ()), free_rate=1.0)
    assert tt.status is LPStatus.OPTIMAL
    assert tt.times[0] == pytest.approx((27.0, 28.0, 29.0, 30.0))


def test_highs_prints_nothing_on_standard_output():
    """HiGHS prints a banner when a solver is made; `wamp solve -o -` writes the plan to
    standard output, so a fresh process solving an LP timetable must print nothing there."""
    import subprocess
    import sys

    code = (
        "from wamp_cli.timetable import _run_highs\n"
        "import numpy as np\n"
        "i4 = np.int32\n"
        "st, x, msg = _run_highs(np.array([1.0, -1.0]), np.zeros(2), np.array([np.inf, 2.0]), np.array([3.0]),"
        " np.array([0, 1, 2], i4), np.array([0, 0], i4), np.array([1.0, 1.0]), 1e-9)\n"
        "import sys; sys.stderr.write(f'{st.name} {x.tolist()}')\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout == ""
    assert out.stderr.startswith("OPTIMAL [0.0, 2.0]")


@pytest.mark.parametrize("seed", range(30))
def test_without_presolve_the_same_status_and_objective(seed):
    # The `lp` surrogate solves its LPs without HiGHS's presolve: only the objective is used,
    # and it must be the same (the timetable may be another of several optimal ones).
    inst, est, asg = random_case(np.random.default_rng(2000 + seed), relative=seed % 2 == 0)
    for rate in (0.0, 0.7):
        on = solve_timetable(inst, est, asg, method="lp", free_rate=rate)
        off = solve_timetable(inst, est, asg, method="lp", free_rate=rate, presolve=False)
        assert on.status is off.status
        if on.status is LPStatus.OPTIMAL:
            check_feasible(inst, est, asg, off)
            assert off.objective == pytest.approx(on.objective, rel=1e-9, abs=1e-9)


@pytest.mark.parametrize("seed", range(40))
def test_route_lp_equals_solve_timetable(seed):
    # The `lp` surrogate's RouteLP builds its legs in compiled code from the estimates' arrays;
    # its value must be exactly the timetable's objective (without presolve, as it solves),
    # under router bounds, makespan weights and free rates, and inf where that is not optimal.
    from wamp_cli.timetable import RouteLP

    rng = np.random.default_rng(3000 + seed)
    inst, est, asg = random_case(rng, relative=seed % 2 == 0)
    if seed % 5 == 4:  # a leg no vehicle can fly
        v = next(v for v, r in enumerate(asg.routes) if r)
        est.fast_len[v, asg.routes[v][0]] = np.inf
    bounds = Bounds()
    for v, route in enumerate(asg.routes):
        for k, j in enumerate(route):
            if rng.random() < 0.3:
                bounds = bounds.with_bound(v, asg.node_before(v, k, est.n_vehicles), j, float(rng.uniform(0.5, 8.0)))
    for rate, weight in ((0.0, None), (0.7, 0.0), (0.2, 0.5)):
        tt = solve_timetable(inst, est, asg, bounds, method="lp", free_rate=rate, makespan_weight=weight, presolve=False)
        got = RouteLP(inst, est, bounds, free_rate=rate, makespan_weight=weight).objective(asg.routes)
        want = tt.objective if tt.status is LPStatus.OPTIMAL else math.inf
        assert got == want, (rate, weight, tt.status, tt.message)
    assert RouteLP(inst, est).objective(tuple(() for _ in asg.routes)) == 0.0


def test_route_lp_checks_its_routes():
    # The compiled kernels do not check bounds: RouteLP refuses what would read outside them.
    from wamp_cli.timetable import RouteLP

    inst, est, asg = random_case(np.random.default_rng(7), relative=True)
    lp = RouteLP(inst, est)
    W = est.n_waypoints
    with pytest.raises(ValueError, match="outside"):
        lp.objective(((W,),) + tuple(() for _ in asg.routes[1:]))
    with pytest.raises(ValueError, match="routes for"):
        lp.objective(asg.routes + ((),))
    twice = ((0, 0),) + tuple(() for _ in asg.routes[1:])
    assert lp.objective(twice) == math.inf
    assert solve_timetable(inst, est, Assignment(twice)).status is LPStatus.INFEASIBLE
    small = make_instance(est.n_vehicles, [(0.0, None)])  # one waypoint, estimates for more
    with pytest.raises(ValueError, match="estimates are for"):
        RouteLP(small, est)
    with pytest.raises(ValueError, match="estimates are for"):
        solve_timetable(small, est, Assignment(tuple(() for _ in asg.routes)))
