"""Hand-made timetable cases: instances whose geometry is irrelevant, estimates by hand."""

from __future__ import annotations

import numpy as np

from wamp_cli.model import Instance
from wamp_cli.stages import Assignment, Bounds, Estimates, Grid, TimetableStatus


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
    assert tt.status is TimetableStatus.OPTIMAL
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


def one_leg(t_min=1.0, c_fast=5.0, t_cheap=5.0, c_cheap=1.0, window=(0, None), weight=0.0):
    inst = make_instance(1, [window], makespan_weight=weight)
    est = make_estimates(1, 1, {(0, 0): (t_min, c_fast, t_cheap, c_cheap)})
    return inst, est, Assignment(routes=((0,),))
