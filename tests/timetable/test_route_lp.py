"""The `lp` surrogate: the LP objective of many assignments."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.stages import Assignment, Bounds, TimetableStatus
from wamp_cli.timetable import RouteLP, solve_timetable

from ._timetable_cases import (
    make_instance,
    random_case,
)


@pytest.mark.parametrize("seed", range(40))
def test_route_lp_equals_solve_timetable(seed):
    # The `lp` surrogate's RouteLP builds its legs in compiled code from the estimates' arrays;
    # its value must be exactly the timetable's objective (without presolve, as it solves),
    # under router bounds, makespan weights and free rates, and inf where that is not optimal.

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
        want = tt.objective if tt.status is TimetableStatus.OPTIMAL else math.inf
        assert got == want, (rate, weight, tt.status, tt.message)
    assert RouteLP(inst, est).objective(tuple(() for _ in asg.routes)) == 0.0


def test_route_lp_checks_its_routes():
    # The compiled kernels do not check bounds: RouteLP refuses what would read outside them.

    inst, est, asg = random_case(np.random.default_rng(7), relative=True)
    lp = RouteLP(inst, est)
    W = est.n_waypoints
    with pytest.raises(ValueError, match="outside"):
        lp.objective(((W,),) + tuple(() for _ in asg.routes[1:]))
    with pytest.raises(ValueError, match="routes for"):
        lp.objective(asg.routes + ((),))
    twice = ((0, 0),) + tuple(() for _ in asg.routes[1:])
    assert lp.objective(twice) == math.inf
    assert solve_timetable(inst, est, Assignment(twice)).status is TimetableStatus.INFEASIBLE
    small = make_instance(est.n_vehicles, [(0.0, None)])  # one waypoint, estimates for more
    with pytest.raises(ValueError, match="estimates are for"):
        RouteLP(small, est)
    with pytest.raises(ValueError, match="estimates are for"):
        solve_timetable(small, est, Assignment(tuple(() for _ in asg.routes)))
