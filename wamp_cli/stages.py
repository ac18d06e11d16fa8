"""Values passed between pipeline stages (see docs/design.md).

Each stage takes what it needs and returns one of these; none reaches into another's internals:
the pre-computation returns `Estimates` (on a `Grid`, read leg by leg as `LegEstimate`s), the
sequencer an `Assignment`, the timetable a `Timetable`, the router paths or `RouteFailure`s,
which come back upstream as `Bounds`.
"""

from __future__ import annotations

import enum
import functools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .geometry.segments import Seg

SQRT2 = math.sqrt(2.0)
# LegEstimates kept by `Estimates.leg` (about 350 bytes each).
LEG_MEMO = 100_000


# ----------------------------------------------------------------------------- precompute


@dataclass(frozen=True)
class LegEstimate:
    """Estimated time/cost trade-off of one leg for one vehicle (Figure 1b of the paper).

    Times are durations, costs are the contract's cost (integral divided by speed).
    """

    t_min: float  # duration of the fastest path
    c_fast: float  # its cost
    t_cheap: float  # duration of the cheapest path (>= t_min)
    c_cheap: float  # its cost (<= c_fast)
    # What a unit of waiting on this leg costs, as a multiple of the free rate: the cheapest
    # rate a loop near either end of the leg flies at, over the base rate (`Estimates.loiter`).
    wait_factor: float = 1.0

    @functools.cached_property
    def slope(self) -> float:
        """Improvement slope: cost saved per unit of extra time, between fastest and cheapest."""
        span = self.t_cheap - self.t_min
        if not (span > 0.0) or not math.isfinite(span):
            return 0.0
        return max(0.0, (self.c_fast - self.c_cheap) / span)

    def cost_at(self, duration: float, free_rate: float = 0.0) -> float:
        """Estimated cost when the leg is given `duration` (>= t_min): time beyond the cheapest
        path costs `free_rate * wait_factor` per unit."""
        d = max(duration, self.t_min)
        reduced = min(d, self.t_cheap) - self.t_min
        return self.c_fast - self.slope * reduced + free_rate * self.wait_factor * max(0.0, d - self.t_cheap)

    @property
    def reachable(self) -> bool:
        return math.isfinite(self.t_min)


@dataclass(frozen=True)
class Grid:
    """An 8-connected grid of square cells over [0, nx*cell] x [0, ny*cell] covering the map."""

    cell: float
    nx: int
    ny: int
    cost: np.ndarray  # (ny, nx) mean cost rate of each cell
    blocked: np.ndarray  # (ny, nx) True where a keep-out touches the cell

    @property
    def n_cells(self) -> int:
        return self.nx * self.ny

    def cell_of(self, x: float, y: float) -> int:
        """Flat index (row-major, iy * nx + ix) of the cell holding (x, y), clamped to the grid."""
        ix = min(max(int(x // self.cell), 0), self.nx - 1)
        iy = min(max(int(y // self.cell), 0), self.ny - 1)
        return iy * self.nx + ix

    def center(self, flat: int | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        iy, ix = np.divmod(flat, self.nx)
        return (ix + 0.5) * self.cell, (iy + 0.5) * self.cell

    def tree_sums(self, pred: np.ndarray, dist: np.ndarray, weight: str) -> np.ndarray:
        """Per-cell sums of `weight` ("length" or "cost") along a predecessor tree (`pred[c]`
        the next cell from c, -1 at the roots), by pointer doubling; inf where `dist` is."""
        n, nx = self.n_cells, self.nx
        cells = np.arange(n, dtype=np.int64)
        ptr = np.where(pred >= 0, pred, cells).astype(np.int64)
        diag = (cells % nx != ptr % nx) & (cells // nx != ptr // nx)
        acc = np.where(diag, SQRT2 * self.cell, self.cell)
        if weight == "cost":
            c = self.cost.ravel()
            acc = acc * 0.5 * (c + c[ptr])
        acc = np.where(pred >= 0, acc, 0.0)
        for _ in range(64):
            nxt = ptr[ptr]
            if np.array_equal(nxt, ptr):
                break
            acc = acc + acc[ptr]
            ptr = nxt
        return np.where(np.isfinite(dist), acc, np.inf)


class Rows:
    """Per-waypoint rows over the grid's cells, indexed as a (W, n_cells) array would be in
    the forms `rows[j]`, `rows[j, cells]`, `rows[:, cells]`, `rows[[j, ...]]` and `.shape`
    (others, such as a boolean mask of rows, need `np.asarray(rows)`), but kept as separate rows: the
    pre-computation takes the rows of waypoints searched before (`precompute.kept`) as they
    are, instead of copying every row into one block on every solve."""

    __slots__ = ("rows", "shape", "dtype")

    def __init__(self, rows: Sequence[np.ndarray], n_cells: int, dtype: Any = float):
        self.rows = tuple(rows)
        self.shape = (len(self.rows), int(n_cells))
        self.dtype = np.dtype(dtype)

    def __len__(self) -> int:
        return len(self.rows)

    def __getitem__(self, key: Any) -> np.ndarray:
        which, cells = (key[0], key[1:]) if isinstance(key, tuple) else (key, ())
        if isinstance(which, (int, np.integer)):
            row = self.rows[which]
            return row[cells[0]] if cells else row
        picked = self.rows[which] if isinstance(which, slice) else [self.rows[i] for i in np.asarray(which)]
        if not picked:
            return np.asarray(self)[key]
        return np.stack([r[cells[0]] if cells else r for r in picked])

    def __array__(self, dtype: Any = None, copy: Any = None) -> np.ndarray:
        out = np.stack(self.rows) if self.rows else np.zeros(self.shape, self.dtype)
        return out if dtype is None else out.astype(dtype)


@dataclass(frozen=True)
class Estimates:
    """What the sequencer, timetable and router know before any path is flown."""

    grid: Grid
    speeds: np.ndarray  # (V,)
    n_vehicles: int
    n_waypoints: int
    fast_len: np.ndarray  # (V+W, W) length of the fastest path, node -> waypoint
    fast_int: np.ndarray  # (V+W, W) its cost integral
    cheap_len: np.ndarray  # (V+W, W) length of the cheapest path
    cheap_int: np.ndarray  # (V+W, W) its cost integral
    dist_to: np.ndarray | Rows  # (W, n_cells) grid distance from each cell to waypoint j's goal cells
    cost_to: np.ndarray | Rows  # (W, n_cells) cheapest grid cost integral from each cell to waypoint j
    goal_cells: tuple[np.ndarray, ...]  # per waypoint, flat cell indices counted as its goal
    warnings: tuple[str, ...] = field(default=())
    # Optional extras filled by `precompute` (None when an Estimates is built by hand): for each
    # waypoint j and cell c, the next cell on the shortest (fast_pred) / cheapest (cheap_pred)
    # grid path from c to j's goal cells; -1 at goal cells and where j is unreachable.
    fast_pred: np.ndarray | Rows | None = field(default=None, repr=False)  # (W, n_cells) int32
    cheap_pred: np.ndarray | Rows | None = field(default=None, repr=False)  # (W, n_cells) int32
    # Per node (V + W): the cheapest cost rate of a loop of the smallest turn radius near it
    # (`precompute.loiter`), as a multiple of the field's base rate; None: waiting costs the
    # free rate alike on every leg (`LegEstimate.wait_factor` 1).
    loiter: np.ndarray | None = field(default=None, repr=False)

    def leg(self, v: int, n: int, j: int) -> LegEstimate:
        """Estimate for vehicle v flying from node n (see docs/design.md) to waypoint j
        (made once per leg: the timetable LP of every candidate asks for its legs again)."""
        key = (v, n, j)
        got = self._legs.get(key)
        if got is None:
            if len(self._legs) >= LEG_MEMO:
                self._legs.clear()
            s = float(self.speeds[v])
            got = self._legs[key] = LegEstimate(
                t_min=float(self.fast_len[n, j]) / s,
                c_fast=float(self.fast_int[n, j]) / s,
                t_cheap=float(self.cheap_len[n, j]) / s,
                c_cheap=float(self.cheap_int[n, j]) / s,
                wait_factor=1.0 if self.loiter is None else float(min(self.loiter[n], self.loiter[self.n_vehicles + j])),
            )
        return got

    @functools.cached_property
    def _legs(self) -> dict[tuple[int, int, int], LegEstimate]:
        return {}

    def check_sizes(self, n_vehicles: int, n_waypoints: int) -> None:
        """Raise ValueError unless these estimates are for that many vehicles and waypoints
        (the compiled kernels index an instance's arrays by the estimates' indices)."""
        if (self.n_vehicles, self.n_waypoints) != (n_vehicles, n_waypoints):
            raise ValueError(
                f"estimates are for {self.n_vehicles} vehicles and {self.n_waypoints} waypoints, "
                f"the instance has {n_vehicles} and {n_waypoints}"
            )

    def grid_path(self, j: int, cell: int, cheapest: bool = True) -> np.ndarray:
        """Flat cells of the cheapest (or shortest) grid path from `cell` to waypoint j's goal.

        Follows the Dijkstra predecessors of "Pre-computation"; empty when j is unreachable from
        `cell`, just `[cell]` when `cell` is a goal cell. Needs an Estimates from `precompute`.
        """
        row = self._pred(cheapest)[j]
        dist = self.cost_to if cheapest else self.dist_to
        if not math.isfinite(float(dist[j, cell])):
            return np.empty(0, dtype=np.int64)
        out = [int(cell)]
        for _ in range(row.size):
            nxt = int(row[out[-1]])
            if nxt < 0:
                break
            out.append(nxt)
        return np.asarray(out, dtype=np.int64)

    def cheap_len_map(self, j: int) -> np.ndarray:
        """Per-cell length of the cheapest grid path to waypoint j (inf where unreachable)."""
        return self.grid.tree_sums(self._pred(True)[j], self.cost_to[j], "length")

    def fast_int_map(self, j: int) -> np.ndarray:
        """Per-cell cost integral of the shortest grid path to waypoint j (inf where unreachable)."""
        return self.grid.tree_sums(self._pred(False)[j], self.dist_to[j], "cost")

    def _pred(self, cheapest: bool) -> np.ndarray:
        pred = self.cheap_pred if cheapest else self.fast_pred
        if pred is None:
            raise ValueError("this Estimates carries no predecessor maps")
        return pred


# ----------------------------------------------------------------------------- sequencer


@dataclass(frozen=True)
class Assignment:
    """The sequencer's answer: an ordered route of waypoint indices per vehicle, plus the rest."""

    routes: tuple[tuple[int, ...], ...]
    unassigned: tuple[int, ...] = ()

    def node_before(self, v: int, k: int, n_vehicles: int) -> int:
        """The node the k-th leg of vehicle v starts from (its start, or the previous waypoint)."""
        return v if k == 0 else n_vehicles + self.routes[v][k - 1]

    @property
    def n_assigned(self) -> int:
        return sum(len(r) for r in self.routes)


# ----------------------------------------------------------------------------- timetable


class TimetableStatus(enum.Enum):
    OPTIMAL = "optimal"
    INFEASIBLE = "infeasible"
    ERROR = "error"


@dataclass(frozen=True)
class Timetable:
    """Arrival times per vehicle, aligned with `Assignment.routes`, and the estimated objective."""

    status: TimetableStatus
    times: tuple[tuple[float, ...], ...] = ()
    objective: float = math.inf
    message: str = ""


# ----------------------------------------------------------------------------- router


@dataclass(frozen=True)
class RouteFailure:
    """A leg the router could not fly in time: its true minimum duration goes back upstream."""

    vehicle: int
    leg: int  # index into the vehicle's route
    node: int  # from-node (docs/design.md)
    waypoint: int
    min_duration: float  # what the router found it really needs (inf: not at all)
    reason: str = ""
    # Further legs of the same route that failed when the router went on past this one at its
    # minimum duration (RouterParams.lookahead); their start poses are that continuation's.
    later: tuple[RouteFailure, ...] = ()
    # When the look-ahead reached the route's end: the whole route flown with every failing leg
    # at its minimum and each visit after one that much later, as segments and visit times
    # (empty otherwise); the planner's answer at the deadline keeps the visits it still meets.
    # A route stopped before leg `leg` (router.STOPPED): the legs flown before it.
    late_segs: tuple[Seg, ...] = ()
    late_times: tuple[float, ...] = ()
    # Legs the router flew or found in its cache on this route before it gave up (the look-ahead
    # included), as `VehicleRoute.legs_routed` counts them on a route that succeeds.
    legs_routed: int = 0


# (vehicle, from-node, to-waypoint) -> minimum duration learned from the router.
BoundKey = tuple[int, int, int]


@dataclass(frozen=True)
class Bounds:
    """Minimum leg durations fed back by the router (paper, "When Routing Fails").

    `kept`: legs whose bound is a duration already flown (a re-plan's old legs, `replan`); the
    timetable keeps them at it unless a constraint needs them longer, so that the router's
    cache still holds them flown.
    """

    min_duration: Mapping[BoundKey, float] = field(default_factory=dict)
    kept: frozenset[BoundKey] = frozenset()

    def get(self, v: int, n: int, j: int, default: float) -> float:
        return max(default, self.min_duration.get((v, n, j), -math.inf))

    def with_bound(self, v: int, n: int, j: int, duration: float) -> Bounds:
        new = dict(self.min_duration)
        new[(v, n, j)] = max(duration, new.get((v, n, j), -math.inf))
        return Bounds(new, self.kept)
