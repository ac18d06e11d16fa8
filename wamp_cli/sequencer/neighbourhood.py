"""The neighbourhood of a search state, scored a whole move type at a time.

Each move (moves.py) evaluates all its candidates at once as grids over positions (see
segments.py), returning `Batch`es: the `min` surrogate value of the neighbour each grid cell
makes (the score the search ranks by), an exact window-feasibility mask (relative constraints
are left to the lazy STN check), the waypoints each row and column moves (for the tabu list),
and how to decode a cell into the arguments of `Move.apply`, which builds that one neighbour as
a `State`. What depends only on one route (its insertions, removals and reorderings) is cached
on its `RouteTable`, so an iteration re-evaluates only the routes the last move changed.
Positions are node positions in the route sequence `start, waypoints..., END`: the waypoint at
route index k sits at position k + 1.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache, wraps
from typing import Any

import numpy as np

from .grids import exchange, insertion_grid, or_opt, two_opt
from .grids import removal as grids_removal
from .problem import Problem
from .segments import Flags, Legs, RouteTable, Summary, cat, chain, finish
from .state import State

RouteGrid = tuple[np.ndarray, np.ndarray, np.ndarray]  # (cost, end, ok) of one route, same shape
# Routes of at most this many waypoints have their exchange, 2-opt and or-opt grids computed by
# the compiled loops of grids.py, longer ones by the array algebra of segments.py: per call the
# loops win on short routes (call overhead), the arrays on long ones (docs/design.md).
COMPILED_UP_TO = 24


@dataclass
class Batch:
    """A grid of candidates of one move type: cell i is row i // n_cols, column i % n_cols."""

    move: Move
    value: np.ndarray  # (rows, cols) score of each neighbour
    ok: np.ndarray  # (rows, cols) feasible (windows) and a valid move
    decode: Callable[[int, int], tuple[int, ...]]  # (row, col) -> arguments of move.apply
    moved_rows: np.ndarray  # (rows, q) waypoints a row moves, -1 padded
    moved_cols: np.ndarray | None = None  # (cols, q) waypoints a column moves

    def __len__(self) -> int:
        return int(self.value.size)

    def tabu(self, is_tabu: np.ndarray) -> np.ndarray:
        """Cells that move a tabu waypoint (`is_tabu[-1]`, the padding, is False)."""
        hit = is_tabu[self.moved_rows].any(axis=1)[:, None]
        if self.moved_cols is not None:
            hit = hit | is_tabu[self.moved_cols].any(axis=1)[None, :]
        return hit  # broadcasts against `value`

    def cell(self, i: int) -> tuple[int, int]:
        return divmod(int(i), self.value.shape[1])

    def arg(self, i: int) -> tuple[int, ...]:
        return self.decode(*self.cell(i))

    def moved(self, i: int) -> list[int]:
        r, c = self.cell(i)
        out = [int(x) for x in self.moved_rows[r] if x >= 0]
        if self.moved_cols is not None:
            out += [int(x) for x in self.moved_cols[c] if x >= 0]
        return out


class Neighbourhood:
    """Route tables of one state, and how a changed route scores as a whole state."""

    def __init__(self, problem: Problem, flags: Flags, state: State, table: Callable[[int, tuple[int, ...]], RouteTable]):
        self.problem, self.flags, self.state = problem, flags, state
        self.tables = [table(v, r) for v, r in enumerate(state.routes)]
        self.cost = np.array([t.cost for t in self.tables])
        self.end = np.array([t.end for t in self.tables])
        self.total = float(self.cost.sum())
        self.holding = np.array([h for h in state.holding if problem.possible[h]], dtype=np.intp)
        V = problem.n_vehicles
        self.mw = mw = problem.makespan_weight
        if mw > 0.0:
            ends = self.end
            self.others1 = np.array([np.max(np.delete(ends, v), initial=0.0) for v in range(V)])
            self.others2 = np.array([[np.max(np.delete(ends, [v, u]), initial=0.0) for u in range(V)] for v in range(V)])

    def value_one(self, v: int, cost: np.ndarray, end: np.ndarray) -> np.ndarray:
        """Surrogate of neighbours that change route v only."""
        val = (self.total - self.cost[v]) + cost
        if self.mw > 0.0:
            val = val + self.mw * np.maximum(end, self.others1[v])
        return val

    def value_two(self, v: int | np.ndarray, cv: np.ndarray, ev: np.ndarray, u: int, cu: np.ndarray, eu: np.ndarray) -> np.ndarray:
        """Surrogate of neighbours that change routes v and u (v may be a column of vehicles,
        one per row of `cv`)."""
        val = (self.total - self.cost[v] - self.cost[u]) + cv + cu
        if self.mw > 0.0:
            val = val + self.mw * np.maximum(np.maximum(ev, eu), self.others2[v, u])
        return val

    def batch(self, move: Move, v: int, grid: RouteGrid, decode: Callable[[int, int], tuple[int, ...]], rows: np.ndarray, cols: np.ndarray | None = None) -> Batch:
        cost, end, ok = grid
        return Batch(move, self.value_one(v, cost, end), ok, decode, rows, cols)


# -- per-route evaluations (cached on the route table) ----------------------------------------


def _cached(name: str) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Memoise a function of one route (and hashable extras) on that route's table."""

    def wrap(f: Callable[..., Any]) -> Callable[..., Any]:
        @wraps(f)
        def inner(t: RouteTable, *args: Any) -> Any:
            key = (name, *args)
            hit = t.cache.get(key)
            if hit is None:
                hit = t.cache[key] = f(t, *args)
            return hit

        return inner

    return wrap


def route_grid(t: RouteTable, whole: Summary, shape: tuple[int, ...], valid: np.ndarray | None = None) -> RouteGrid:
    cost, end = finish(t.problem, t.flags, whole)
    # Most grids come out whole: np.broadcast_to costs more than the arithmetic here.
    if cost.shape != shape:
        cost = np.broadcast_to(cost, shape)
    if end.shape != shape:
        end = np.broadcast_to(end, shape)
    ok = np.isfinite(cost)
    if valid is not None:
        ok = ok & valid
    return cost, end, ok


def outside_legs(t: RouteTable, xs: np.ndarray) -> tuple[Legs, Legs]:
    """Legs from every position of route t to each waypoint xs, and from xs back."""
    p, u = t.problem, t.v
    X = p.n_vehicles + xs
    into, back = np.ix_(t.nodes, X), np.ix_(X, t.nodes)
    return (
        Legs(p.t_min[u][into], p.t_cheap[u][into], p.c_cheap[u][into]),
        Legs(p.t_min[u][back], p.t_cheap[u][back], p.c_cheap[u][back]),
    )


@_cached("insertion")
def insertion(t: RouteTable) -> tuple[np.ndarray, RouteGrid]:
    """Each allowed waypoint not on the route, inserted at each route index 0..m.

    Returns `xs` and the route's (cost, end, ok), shape (len(xs), m + 1): the concatenation
    start..q-1, x, q..END for q = 1..m+1, a pinned waypoint (a final return) only last and
    nothing after one, compiled (`grids.insertion_grid`).
    """
    p, u = t.problem, t.v
    on = np.zeros(p.n_waypoints, dtype=bool)
    on[list(t.route)] = True
    xs = np.flatnonzero(p.allowed[u] & ~on)
    return xs, insertion_grid(t, xs)


@_cached("removal")
def removal(t: RouteTable) -> RouteGrid:
    """Remove the waypoint at each route index 0..m-1: (cost, end, ok), shape (m,) (compiled:
    `grids.removal`)."""
    return grids_removal(t)


@_cached("exchange")
def exchange_grids(t: RouteTable) -> tuple[RouteGrid | None, RouteGrid | None]:
    """Adjacent pairs (a, a+1) as a column; pairs a < b - 1 on the grid a, b = 1..mov."""
    return exchange(t) if t.m <= COMPILED_UP_TO else _exchange_arrays(t)


@_cached("2-opt")
def two_opt_grid(t: RouteTable) -> RouteGrid | None:
    """Reverse positions a..b, b >= a + 2, on the grid a, b = 1..mov."""
    if t.mov < 3:
        return None
    return two_opt(t) if t.m <= COMPILED_UP_TO else _two_opt_arrays(t)


@lru_cache(maxsize=256)
def _upper(n: int, k: int) -> np.ndarray:
    out = np.triu(np.ones((n, n), dtype=bool), k=k)
    out.flags.writeable = False
    return out


def _exchange_arrays(t: RouteTable) -> tuple[RouteGrid | None, RouteGrid | None]:
    """`exchange_grids` with the array algebra."""
    f, mov, end, L = t.flags, t.mov, t.m + 1, t.legs
    adj = grid = None
    if mov >= 2:
        a = np.arange(1, mov)
        d2 = L.map(lambda x: np.diagonal(x, 2))
        whole = chain(
            f,
            t.fwd(np.zeros_like(a), a - 1), d2.map(lambda x: x[a - 1]), t.node(a + 1),
            L.map(lambda x: np.diagonal(x, -1)[a]), t.node(a), d2.map(lambda x: x[a]),
            t.fwd(a + 2, np.full_like(a, end)),
        )
        adj = route_grid(t, whole.col(), (mov - 1, 1))
    if mov >= 3:
        ar = np.arange(1, mov + 1)
        whole = chain(
            f,
            t.fwd(np.zeros_like(ar), ar - 1).col(),
            L.map(lambda x: x[0:mov, 1 : mov + 1]),
            t.node(ar).row(),
            L.map(lambda x: x.T[2 : mov + 2, 1 : mov + 1]),
            t.fwd(slice(2, mov + 2), slice(0, mov)),
            L.map(lambda x: x.T[1 : mov + 1, 0:mov]),
            t.node(ar).col(),
            L.map(lambda x: x[1 : mov + 1, 2 : mov + 2]),
            t.fwd(ar + 1, np.full_like(ar, end)).row(),
        )
        grid = route_grid(t, whole, (mov, mov), _upper(mov, 2))
    return adj, grid


def _two_opt_arrays(t: RouteTable) -> RouteGrid:
    """`two_opt_grid` with the array algebra (t.mov >= 3)."""
    f, mov, L = t.flags, t.mov, t.legs
    ar = np.arange(1, mov + 1)
    whole = chain(
        f,
        t.fwd(np.zeros_like(ar), ar - 1).col(),
        L.map(lambda x: x[0:mov, 1 : mov + 1]),
        t.rev(slice(1, mov + 1), slice(1, mov + 1)),
        L.map(lambda x: x[1 : mov + 1, 2 : mov + 2]),
        t.fwd(ar + 1, np.full_like(ar, t.m + 1)).row(),
    )
    return route_grid(t, whole, (mov, mov), _upper(mov, 2))


@lru_cache(maxsize=1024)
def _or_masks(mov: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(valid, forward) on the grid of piece starts a = 1..mov-n+1 and gaps c = 0..mov."""
    a = np.arange(1, mov - n + 2)[:, None]
    c = np.arange(0, mov + 1)[None, :]
    forward = c > a + n - 1
    valid = forward | (c < a - 1)
    if n == 1:
        valid &= (c != a + 1) & (c != a - 2)  # those are adjacent exchanges
    valid.flags.writeable = False
    forward.flags.writeable = False
    return valid, forward


@_cached("or-opt")
def or_opt_grids(t: RouteTable, n: int, flips: tuple[bool, ...]) -> list[RouteGrid]:
    """Move the piece at positions a..a+n-1 (reversed if flipped) to after gap position c.

    One grid per entry of `flips`, over piece starts a = 1..mov-n+1 and gaps c = 0..mov.
    """
    mov = t.mov
    if mov - n + 1 < 1 or mov < n + 1 or not _or_masks(mov, n)[0].any():
        return []
    if t.m <= COMPILED_UP_TO:
        return [or_opt(t, n, flip) for flip in flips]
    return _or_opt_arrays(t, n, flips)


def _or_opt_arrays(t: RouteTable, n: int, flips: tuple[bool, ...]) -> list[RouteGrid]:
    """`or_opt_grids` with the array algebra (a grid with some valid cell)."""
    f, mov, end, L = t.flags, t.mov, t.m + 1, t.legs
    na = mov - n + 1
    valid, forward = _or_masks(mov, n)
    a = np.arange(1, na + 1)
    c = np.arange(0, mov + 1)
    skip = L.map(lambda x: np.diagonal(x, n + 1)[a - 1][:, None])  # a-1 -> b+1
    pre_f = t.fwd(np.zeros_like(a), a - 1).col()
    mid_f = t.fwd(slice(1 + n, mov + 2), slice(0, mov + 1))
    suf_f = t.fwd(c + 1, np.full_like(c, end)).row()
    pre_b = t.fwd(np.zeros_like(c), c).row()
    mid_b = t.fwd(slice(1, mov + 2), slice(0, na)).T
    suf_b = t.fwd(a + n, np.full_like(a, end)).col()
    head = cat(f, pre_f, skip, mid_f)  # start .. c, the piece taken out
    tail = cat(f, mid_b, skip, suf_b)  # c+1 .. end, the piece taken out
    out_grids = []
    shape = (na, mov + 1)
    for flip in flips:
        if flip:
            piece = t.rev(a, a + n - 1).col()
            into = L.map(lambda x: x.T[n : na + n, 0 : mov + 1])  # c -> last of the piece
            out = L.map(lambda x: x[1 : na + 1, 1 : mov + 2])  # first of the piece -> c+1
        else:
            piece = t.fwd(a, a + n - 1).col()
            into = L.map(lambda x: x.T[1 : na + 1, 0 : mov + 1])  # c -> a
            out = L.map(lambda x: x[n : na + n, 1 : mov + 2])  # b -> c+1
        later = chain(f, head, into, piece, out, suf_f)
        earlier = chain(f, pre_b, into, piece, out, tail)
        cf, ef, okf = route_grid(t, later, shape)
        cb, eb, okb = route_grid(t, earlier, shape)
        out_grids.append((np.where(forward, cf, cb), np.where(forward, ef, eb), np.where(forward, okf, okb) & valid))
    return out_grids


def route_array(t: RouteTable) -> np.ndarray:
    hit = t.cache.get("route")
    if hit is None:
        hit = t.cache["route"] = np.array(t.route, dtype=np.intp)
    return hit


class Move:
    """One operator of the neighbourhood."""

    name = "move"
    gain = 0  # change in the number of assigned waypoints

    def candidates(self, nb: Neighbourhood) -> list[Batch]:
        raise NotImplementedError

    def apply(self, state: State, args: tuple[int, ...]) -> State:
        raise NotImplementedError

    def score_change(self, batch: Batch, weights: np.ndarray) -> np.ndarray | float:
        """How each cell of `batch` changes the plan-order score (`priority.Priorities`), given
        the waypoints' weights: a move that only reorders or relocates leaves it alone; one
        that assigns (`gain` 1) or unassigns (`gain` -1) the row's waypoint adds or takes its
        weight."""
        if self.gain == 0:
            return 0.0
        return self.gain * weights[batch.moved_rows[:, 0]][:, None]
