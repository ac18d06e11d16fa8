"""The `lp` surrogate: the timetable LP's optimal objective for many assignments of one instance."""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence

import numpy as np

from ..model import Instance
from ..numeric import InstanceArrays
from ..stages import Bounds, Estimates, TimetableStatus
from .highs import run_highs
from .legs import LegArrays, arrivals, route_legs
from .lp import build_lp, durations


class RouteLP:
    """The timetable LP's objective for many assignments of one instance: the `lp` surrogate.

    `objective(routes)` equals `solve_timetable(instance, estimates, Assignment(routes), bounds,
    method="lp", free_rate=..., makespan_weight=..., presolve=False).objective` (inf when that
    is not optimal; a test compares them on random states) without making a `TimetableLeg` per
    leg: the legs come from the estimates' arrays in compiled code (`route_legs`), and the same
    `lp_model` and `arrivals` turn them into the LP and its value. Routes (one per vehicle) are checked,
    since the kernels index by them: a waypoint index out of range is a ValueError, a waypoint
    assigned twice gives inf (`solve_timetable`: infeasible).
    """

    def __init__(self, instance: Instance, estimates: Estimates, bounds: Bounds = Bounds(), *,
                 free_rate: float = 0.0, makespan_weight: float | None = None):  # fmt: skip
        estimates.check_sizes(len(instance.vehicles), len(instance.waypoints))
        V, W = estimates.n_vehicles, estimates.n_waypoints
        self.rate = float(free_rate)
        self.weight = float(instance.objective.makespan_weight if makespan_weight is None else makespan_weight)
        self.speeds = np.ascontiguousarray(estimates.speeds, dtype=float)
        self.tables = tuple(np.ascontiguousarray(a, dtype=float)
                            for a in (estimates.fast_len, estimates.fast_int, estimates.cheap_len, estimates.cheap_int))  # fmt: skip
        # Each leg's minimum duration: t_min, or a router bound above it (`Bounds.get`).
        t_bound = self.tables[0][None, :, :] / self.speeds[:, None, None]
        for (v, n, j), d in bounds.min_duration.items():
            if 0 <= v < V and 0 <= n < V + W and 0 <= j < W:
                t_bound[v, n, j] = max(float(t_bound[v, n, j]), float(d))
        self.t_bound = np.ascontiguousarray(t_bound)
        self.loiter = np.ones(V + W) if estimates.loiter is None else np.ascontiguousarray(estimates.loiter, dtype=float)
        self.inst = InstanceArrays.of(instance)
        self.n_vehicles, self.n_waypoints = V, W

    def objective(self, routes: Sequence[Sequence[int]]) -> float:
        if len(routes) != self.n_vehicles:
            raise ValueError(f"{len(routes)} routes for {self.n_vehicles} vehicles")
        lengths = [len(r) for r in routes]
        flat = np.fromiter(itertools.chain.from_iterable(routes), dtype=np.int64, count=sum(lengths))
        if flat.size == 0:
            return 0.0
        if flat.min() < 0 or flat.max() >= self.n_waypoints:
            raise ValueError(f"a waypoint index outside 0..{self.n_waypoints - 1} in {routes!r}")
        if np.bincount(flat).max() > 1:  # a waypoint assigned twice
            return math.inf
        starts = np.zeros(len(lengths) + 1, dtype=np.int64)
        starts[1:] = np.cumsum(lengths)
        arr = LegArrays(*route_legs(flat, starts, self.n_vehicles, *self.tables, self.speeds, self.t_bound, self.loiter))
        if arr.veh.size == 0:  # a leg no vehicle can fly
            return math.inf
        model = build_lp(arr, np.zeros(flat.size), self.inst, self.rate, self.weight)
        status, x, _ = run_highs(*model, presolve=False)
        if status is not TimetableStatus.OPTIMAL:
            return math.inf
        return float(arrivals(arr.veh, arr.t_min, arr.c_fast, arr.t_cheap, arr.slope, arr.wait, durations(x, arr),
                              self.rate, self.weight)[1])  # fmt: skip
