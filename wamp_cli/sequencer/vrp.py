"""The VRPTW inside a sequencing problem, solved by PyVRP's iterated local search.

The part of WAMP's sequencing that is a vehicle routing problem with time windows is handed to
PyVRP (Wouda, Lan and Kool's state-of-the-art VRP solver): a fleet with a start depot per
vehicle, open routes, time windows, vehicles forbidden from some waypoints, and waypoints that
may be dropped. What PyVRP cannot express (relative constraints, a final "return", the
makespan weight, the `greedy` and `lp` surrogates) the tabu search then repairs and refines,
starting from PyVRP's routes (`sequencer.sequence`).

The model, in PyVRP's integer units:

- **Locations**: each vehicle's start (its depot), one shared end depot, each waypoint some
  vehicle may take (a client).
- **Routing profiles**, one per vehicle (speeds, router bounds and forbidden waypoints differ):
  a leg's duration is its minimum duration (`Problem.t_min`: the estimate, or the router's
  bound), rounded up, so that what PyVRP finds feasible meets the windows with the true
  minimum durations; its distance is its cheapest path's cost less the waiting rate times that
  duration, so that distance plus `free_rate` x route duration (travel and waiting) is the
  `min` surrogate's cost with the fastest clock. Legs into the end depot are free (open
  routes); legs a vehicle may not fly are given `UNREACHABLE`.
- **Clients** are required (PyVRP is much faster so): when no route can take a waypoint in its
  window, PyVRP's best routes miss it, and the repair before the tabu search drops what the STN
  blames; the tabu search then tries to insert it again.

Then the **fleet descent** (`_fewer_vehicles`): while PyVRP's answer is feasible, it solves
again with one vehicle fewer of a type that runs two routes or more, and keeps that answer when
it is feasible and cheaper.

PyVRP stops after a number of iterations (`MaxIterations`), or when the stage's time
allowance runs out first (then `solve_vrptw` says so): unless the clock cuts it, the same
problem and seed give the same routes on any machine.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from ..model import Instance
from .problem import Problem
from .state import State

# Integer time units in the horizon (durations are rounded up to these, windows inwards).
TIME_UNITS = 1_000_000.0
# A leg no vehicle of that profile may fly: beyond any horizon, but far from overflowing sums.
UNREACHABLE = 1 << 42
# Time added to every leg for turning, in turn radii flown (docs/design.md).
TURN_PAD = 1.0
# The clients in each client's granular neighbourhood of PyVRP's local search (PyVRP's default
# is 50; docs/design.md).
NEIGHBOURS = 50


def _horizon(problem: Problem) -> float:
    """A time by which every route ends: the latest finite window end, or the sum of every
    waypoint's slowest finite reach, whichever is larger."""
    V, W = problem.n_vehicles, problem.n_waypoints
    ends = problem.window_end[V : V + W]
    t = problem.t_min[:, : V + W, V : V + W]
    legs = np.where(np.isfinite(t), t, 0.0).max(axis=(0, 1)) if W else np.zeros(0)
    finite_ends = ends[np.isfinite(ends)]
    return max(1.0, float(finite_ends.max()) if finite_ends.size else 0.0, float(legs.sum()))


@dataclass(frozen=True)
class VrptwModel:
    """PyVRP's data for a problem, and how to read its solutions back."""

    data: object  # pyvrp.ProblemData
    clients: list[int]  # waypoint index of each client
    vehicles_of_type: list[list[int]]  # the vehicles (indices) of each vehicle type, in order


def vrptw_model(instance: Instance, problem: Problem) -> VrptwModel:
    """PyVRP's `ProblemData` of `problem` (see the module doc).

    Vehicles that PyVRP cannot tell apart (the same start, the same minimum durations and
    cheapest costs from it and between waypoints, the same allowed waypoints) share a vehicle
    type; vehicle types with the same legs between waypoints share a routing profile. PyVRP's
    search is several times faster with one type of ten vehicles than with ten types of one.
    """
    import pyvrp

    V, W = problem.n_vehicles, problem.n_waypoints
    clients = [j for j in range(W) if problem.possible[j]]
    C = len(clients)
    horizon = _horizon(problem)
    scale = TIME_UNITS / horizon  # integer units per unit of time: the horizon is TIME_UNITS
    rate = float(problem.free_rate)
    # Costs in units of the waiting rate's time units, or on their own scale without waiting.
    cost_scale = scale / rate if rate > 0.0 else TIME_UNITS / max(1.0, _cost_span(problem))
    nodes = np.array([V + j for j in clients], dtype=np.intp)
    # Time to turn, which the estimates (straight lines) leave out and the router needs: with
    # it, PyVRP leaves that much slack before each window (less what `problem.t_min` has already).
    pad = max(0.0, TURN_PAD - problem.turn_pad)
    turn_pad = [pad * float(veh.turn_radius) / float(veh.speed) for veh in instance.vehicles]

    def legs(v: int, src: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Integer durations and distances of vehicle v from nodes `src` to every client."""
        t = problem.t_min[v][np.ix_(src, nodes)] + turn_pad[v]
        c = problem.c_cheap[v][np.ix_(src, nodes)]
        ok = np.isfinite(t) & problem.allowed[v, clients][None, :]
        with np.errstate(invalid="ignore"):
            dur = np.where(ok, np.ceil(t * scale - 1e-9), UNREACHABLE).astype(np.int64)
            dist = np.where(ok, np.maximum(0.0, np.round((c - rate * t) * cost_scale)), UNREACHABLE).astype(np.int64)
        return dur, dist

    # Profiles: the legs between waypoints; depots: the start positions; vehicle types: both
    # and the legs from the start.
    between = [legs(v, nodes) for v in range(V)]
    starts = [legs(v, np.array([v], dtype=np.intp)) for v in range(V)]
    profile_of: dict[bytes, int] = {}
    depot_of: dict[tuple[float, float], int] = {}
    type_of: dict[tuple, int] = {}
    vehicle_profile, vehicle_depot, vehicles_of_type, type_key = [], [], [], []
    for v, veh in enumerate(instance.vehicles):
        key = between[v][0].tobytes() + between[v][1].tobytes()
        vehicle_profile.append(profile_of.setdefault(key, len(profile_of)))
        vehicle_depot.append(depot_of.setdefault((float(veh.start[0]), float(veh.start[1])), len(depot_of)))
        tk = (vehicle_depot[v], vehicle_profile[v], starts[v][0].tobytes(), starts[v][1].tobytes())
        if tk not in type_of:
            type_of[tk] = len(type_of)
            vehicles_of_type.append([])
            type_key.append(v)
        vehicles_of_type[type_of[tk]].append(v)
    n_depots = len(depot_of)
    end = n_depots  # the end depot's location
    n_loc = n_depots + 1 + C
    first_client = n_depots + 1
    distances, durations = [], []
    for p in range(len(profile_of)):
        v = vehicle_profile.index(p)
        dur = np.full((n_loc, n_loc), UNREACHABLE, dtype=np.int64)
        dist = np.full((n_loc, n_loc), UNREACHABLE, dtype=np.int64)
        dur[first_client:, first_client:], dist[first_client:, first_client:] = between[v]
        for u in range(V):  # the start rows of the vehicles of this profile
            if vehicle_profile[u] == p:
                dur[vehicle_depot[u], first_client:], dist[vehicle_depot[u], first_client:] = starts[u][0][0], starts[u][1][0]
        dur[:, end] = 0  # open routes: ending costs nothing
        dist[:, end] = 0
        np.fill_diagonal(dur, 0)
        np.fill_diagonal(dist, 0)
        distances.append(dist)
        durations.append(dur)

    positions = [None] * n_depots
    for (x, y), d in depot_of.items():
        positions[d] = (x, y)
    mid = (0.5 * float(instance.size[0]), 0.5 * float(instance.size[1]))
    points = [*positions, mid, *(tuple(instance.waypoints[j].center) for j in clients)]
    locations = [pyvrp.Location(float(x), float(y)) for x, y in points]
    depots = [pyvrp.Depot(location=k) for k in range(n_depots + 1)]
    late = int(math.ceil(horizon * scale)) + 1
    vrp_clients = []
    for c, j in enumerate(clients):
        ws, we = float(problem.window_start[V + j]), float(problem.window_end[V + j])
        early = int(math.ceil(max(0.0, ws) * scale - 1e-9))
        tw_late = late if not math.isfinite(we) else int(math.floor(we * scale + 1e-9))
        vrp_clients.append(pyvrp.Client(location=first_client + c, tw_early=early, tw_late=max(early, tw_late)))
    vehicle_types = [
        pyvrp.VehicleType(num_available=len(vs), start_depot=vehicle_depot[vs[0]], end_depot=end, tw_early=0,
                          start_late=0, tw_late=late, unit_distance_cost=1, unit_duration_cost=1 if rate > 0.0 else 0,
                          profile=vehicle_profile[vs[0]])
        for vs in vehicles_of_type
    ]  # fmt: skip
    data = pyvrp.ProblemData(locations, vrp_clients, depots, vehicle_types, distances, durations)
    return VrptwModel(data, clients, vehicles_of_type)


def _cost_span(problem: Problem) -> float:
    c = problem.c_cheap[np.isfinite(problem.c_cheap)]
    return float(c.sum()) if c.size else 1.0


def solve_vrptw(instance: Instance, problem: Problem, iterations: int, seed: int,
                initial: State | None = None, seconds: float = math.inf,
                descent_iterations: int = 0) -> tuple[State, bool]:
    """PyVRP's routes for `problem` after `iterations` iterations (from `initial` when given),
    then its fleet descent (`descent_iterations` per step, see `_fewer_vehicles`), as a search
    state (waypoints it left out in the holding list), and whether `seconds` ran out first
    (then the routes depend on the machine's speed)."""
    import pyvrp
    from pyvrp import SolveParams
    from pyvrp.search import NeighbourhoodParams
    from pyvrp.stop import MaxIterations, MaxRuntime, MultipleCriteria

    model = vrptw_model(instance, problem)
    data, clients = model.data, model.clients
    params = SolveParams(neighbourhood=NeighbourhoodParams(num_neighbours=NEIGHBOURS))
    client_of = {j: c for c, j in enumerate(clients)}
    type_of = {v: k for k, vs in enumerate(model.vehicles_of_type) for v in vs}
    end = time.perf_counter() + seconds

    def run(data: object, budget: int, warm: object = None) -> tuple[object, bool]:
        stop = MaxIterations(budget)
        if math.isfinite(seconds):
            stop = MultipleCriteria([stop, MaxRuntime(max(0.0, end - time.perf_counter()))])
        res = pyvrp.solve(data, stop=stop, seed=seed, collect_stats=False, display=False, params=params,
                          initial_solution=warm)
        return res, res.num_iterations < budget

    warm = None
    if initial is not None:
        routes = []
        for v, r in enumerate(initial.routes):
            visits = [client_of[j] for j in r if j in client_of]
            if visits:
                acts = [pyvrp.Activity(pyvrp.ActivityType.CLIENT, c) for c in visits]
                routes.append(pyvrp.Route(data, acts, type_of[v]))
        warm = pyvrp.Solution(data, routes)
    res, cut = run(data, iterations, warm)
    if initial is not None and not res.best.is_feasible():
        return initial, cut  # cut before it found a feasible one
    best, cost = res.best, res.cost()
    while descent_iterations > 0 and not cut and best.is_feasible():
        smaller = _fewer_vehicles(data, best)
        if smaller is None:
            break
        if time.perf_counter() >= end:  # no time for another run (PyVRP's set-up is not free)
            cut = True
            break
        fewer, cut = run(smaller, descent_iterations)
        if not fewer.cost() < cost:  # PyVRP's cost is infinite when the answer is infeasible
            break
        best, cost = fewer.best, fewer.cost()
    routes: list[tuple[int, ...]] = [() for _ in range(problem.n_vehicles)]
    free = [list(vs) for vs in model.vehicles_of_type]  # the vehicles of each type not yet given a route
    for route in best.routes():
        v = free[route.vehicle_type()].pop(0)
        routes[v] = tuple(clients[a.idx] for a in route if a.is_client())
    placed = {j for r in routes for j in r}
    state = State(tuple(routes), tuple(j for j in range(problem.n_waypoints) if j not in placed))
    return state, cut


def _fewer_vehicles(data: object, solution: object) -> object | None:
    """`data` with one vehicle fewer of a type than `solution` uses: of the type of its route
    with the fewest clients among the types with two routes or more (the lowest type on ties);
    None when no type has two. Other types keep their number in `data`.

    PyVRP's search, asked to serve every client with the vehicles it is given, rarely empties
    a route of a feasible solution by itself, although a vehicle fewer is often much cheaper
    when every route pays for its waiting from time 0 (docs/design.md, "The fleet descent").
    Like PyVRP's `minimise_fleet`, the fleet descent solves again with fewer vehicles, afresh,
    and keeps the answer when it is feasible and cheaper.
    (A type of one vehicle cannot go: PyVRP's types have at least one, and its index names
    the vehicles' routes.)
    """
    routes = solution.routes()
    used = [0] * data.num_vehicle_types
    for route in routes:
        used[route.vehicle_type()] += 1
    shared = [r for r in routes if used[r.vehicle_type()] >= 2]
    if not shared:
        return None
    kind = min(shared, key=lambda r: (len(r), r.vehicle_type())).vehicle_type()
    types = list(data.vehicle_types())
    types[kind] = types[kind].replace(num_available=used[kind] - 1)
    return data.replace(vehicle_types=types)
