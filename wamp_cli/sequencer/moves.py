"""The moves: the paper's five operators, and two stronger ones for routes.

Paper, "Sequencer": "The neighborhood of a state is given by five operators: relocate a waypoint
by moving it from one vehicle to a specific location in the ordering for another vehicle,
exchange two waypoints in the ordering on a single vehicle, unassign a waypoint by moving it
from a vehicle's ordering to the holding list, assign a waypoint to a specific location in the
ordering for a vehicle and exchange a waypoint on the holding list with an assigned waypoint on
a vehicle." Lau, Sim and Teo (2003) also relocate within a route. Stronger moves for long
routes: 2-opt (reverse a piece of a route), used when `SequencerParams.strong_moves` is set, and
or-opt (move a piece of two or three waypoints, possibly reversed), available but not used by
default (see `default_moves`). How each scores its candidates: neighbourhood.py.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .neighbourhood import (
    Batch,
    Move,
    Neighbourhood,
    exchange_grids,
    insertion,
    or_opt_grids,
    outside_legs,
    removal,
    route_array,
    route_grid,
    two_opt_grid,
)
from .segments import chain, single
from .state import State


class Assign(Move):
    """Assign a holding-list waypoint to a position in a vehicle's route."""

    name, gain = "assign", 1

    def candidates(self, nb: Neighbourhood) -> list[Batch]:
        if len(nb.holding) == 0:
            return []
        out = []
        for u, t in enumerate(nb.tables):
            xs, (cost, end, ok) = insertion(t)
            rows = np.flatnonzero(np.isin(xs, nb.holding))
            if len(rows) == 0:
                continue
            h = xs[rows]
            out.append(nb.batch(self, u, (cost[rows], end[rows], ok[rows]), lambda r, c, h=h, u=u: (int(h[r]), u, c), h[:, None]))
        return out

    def apply(self, state: State, args: tuple[int, ...]) -> State:
        h, u, k = args
        r = state.routes[u]
        return state.with_routes({u: r[:k] + (h,) + r[k:]}, state.holding_without(h))


class Unassign(Move):
    """Move an assigned waypoint back to the holding list."""

    name, gain = "unassign", -1

    def candidates(self, nb: Neighbourhood) -> list[Batch]:
        out = []
        for v, t in enumerate(nb.tables):
            if t.m == 0:
                continue
            cost, end, ok = removal(t)
            grid = (cost[:, None], end[:, None], ok[:, None])
            out.append(nb.batch(self, v, grid, lambda r, c, v=v: (v, r), route_array(t)[:, None]))
        return out

    def apply(self, state: State, args: tuple[int, ...]) -> State:
        v, k = args
        r = state.routes[v]
        return state.with_routes({v: r[:k] + r[k + 1 :]}, state.holding_with(r[k]))


class Relocate(Move):
    """Move a waypoint from one vehicle's route to a position in another vehicle's route."""

    name = "relocate"

    def candidates(self, nb: Neighbourhood) -> list[Batch]:
        # One batch per receiving vehicle u, its rows every waypoint of the other routes that u
        # may fly: with many vehicles, a batch per pair of routes costs more in NumPy's per-call
        # overhead than in arithmetic.
        p = nb.problem
        if p.n_vehicles < 2:
            return []
        given = [(v, t) for v, t in enumerate(nb.tables) if t.m > 0]
        if not given:
            return []
        owner = np.concatenate([np.full(t.m, v, dtype=np.intp) for v, t in given])
        index = np.concatenate([np.arange(t.m) for _v, t in given])
        waypoint = np.concatenate([route_array(t) for _v, t in given])
        rcost, rend, rok = (np.concatenate(parts) for parts in zip(*(removal(t) for _v, t in given), strict=True))
        lookup = np.full(p.n_waypoints, -1, dtype=np.intp)
        out = []
        for u, tu in enumerate(nb.tables):
            xs, (icost, iend, iok) = insertion(tu)
            if len(xs) == 0:
                continue
            lookup[xs] = np.arange(len(xs))
            rows = lookup[waypoint]  # row of each given waypoint in u's table; -1: not allowed or on u
            lookup[xs] = -1
            ks = np.flatnonzero(rows >= 0)
            if len(ks) == 0:
                continue
            R = rows[ks]
            value = nb.value_two(owner[ks, None], rcost[ks, None], rend[ks, None], u, icost[R], iend[R])
            ok = rok[ks, None] & iok[R]
            decode = lambda r, c, u=u, ks=ks: (int(owner[ks[r]]), int(index[ks[r]]), u, c)  # noqa: E731
            out.append(Batch(self, value, ok, decode, waypoint[ks][:, None]))
        return out

    def apply(self, state: State, args: tuple[int, ...]) -> State:
        v, k, u, q = args
        rv, ru = state.routes[v], state.routes[u]
        return state.with_routes({v: rv[:k] + rv[k + 1 :], u: ru[:q] + (rv[k],) + ru[q:]})


class Exchange(Move):
    """Exchange two waypoints in the ordering of a single vehicle."""

    name = "exchange"

    def candidates(self, nb: Neighbourhood) -> list[Batch]:
        out = []
        for v, t in enumerate(nb.tables):
            adj, grid = exchange_grids(t)
            route = route_array(t)
            if adj is not None:
                pairs = np.stack([route[: t.mov - 1], route[1 : t.mov]], axis=1)
                out.append(nb.batch(self, v, adj, lambda r, c, v=v: (v, r, r + 1), pairs))
            if grid is not None:
                mv = route[: t.mov, None]
                out.append(nb.batch(self, v, grid, lambda r, c, v=v: (v, r, c), mv, mv))
        return out

    def apply(self, state: State, args: tuple[int, ...]) -> State:
        v, i, k = args
        r = list(state.routes[v])
        r[i], r[k] = r[k], r[i]
        return state.with_routes({v: tuple(r)})


class SwapHolding(Move):
    """Exchange a holding-list waypoint with an assigned one (which goes to the holding list)."""

    name = "swap-holding"

    def candidates(self, nb: Neighbourhood) -> list[Batch]:
        if len(nb.holding) == 0:
            return []
        p, f = nb.problem, nb.flags
        out = []
        for v, t in enumerate(nb.tables):
            hs = nb.holding[p.allowed[v, nb.holding]]
            m = t.m
            if m == 0 or len(hs) == 0:
                continue
            k = np.arange(1, m + 1)
            into, back = outside_legs(t, hs)
            X = p.n_vehicles + hs
            whole = chain(
                f,
                t.fwd(np.zeros_like(k), k - 1).row(),
                into.map(lambda a, m=m: a[0:m].T),
                single(f, p.window_start[X], p.window_end[X]).col(),
                back.map(lambda a, m=m: a[:, 2 : m + 2]),
                t.fwd(k + 1, np.full_like(k, m + 1)).row(),
            )
            # A pinned waypoint may only take the last place.
            valid = ~p.pinned[hs][:, None] | (k == m)[None, :]
            grid = route_grid(t, whole, (len(hs), m), valid)
            out.append(nb.batch(self, v, grid, lambda r, c, v=v, hs=hs: (int(hs[r]), v, c), hs[:, None], route_array(t)[:, None]))
        return out

    def score_change(self, batch: Batch, weights: np.ndarray) -> np.ndarray:
        """The row's waypoint comes in, the column's goes out."""
        return weights[batch.moved_rows[:, 0]][:, None] - weights[batch.moved_cols[:, 0]][None, :]

    def apply(self, state: State, args: tuple[int, ...]) -> State:
        h, v, k = args
        r = state.routes[v]
        holding = tuple(x for x in state.holding if x != h) + (r[k],)
        return state.with_routes({v: r[:k] + (h,) + r[k + 1 :]}, holding)


class TwoOpt(Move):
    """Reverse the piece of a route between two waypoints (a stronger move)."""

    name = "2-opt"

    def candidates(self, nb: Neighbourhood) -> list[Batch]:
        out = []
        for v, t in enumerate(nb.tables):
            grid = two_opt_grid(t)
            if grid is not None:
                mv = route_array(t)[: t.mov, None]
                out.append(nb.batch(self, v, grid, lambda r, c, v=v: (v, r, c), mv, mv))
        return out

    def apply(self, state: State, args: tuple[int, ...]) -> State:
        v, i, k = args
        r = state.routes[v]
        return state.with_routes({v: r[:i] + r[i : k + 1][::-1] + r[k + 1 :]})


class OrOpt(Move):
    """Move a piece of `length` consecutive waypoints elsewhere in the same route.

    Length 1 is the paper's relocate within a route (Lau, Sim and Teo allow it); lengths 2 and 3,
    optionally reversed, are or-opt, one of the stronger moves.
    """

    def __init__(self, lengths: Sequence[int] = (1,), reverse: bool = False):
        self.lengths, self.reverse = tuple(lengths), reverse
        self.name = "relocate-within" if self.lengths == (1,) else "or-opt"

    def candidates(self, nb: Neighbourhood) -> list[Batch]:
        out = []
        width = max(self.lengths)
        for v, t in enumerate(nb.tables):
            route = route_array(t)
            for n in self.lengths:
                na = t.mov - n + 1
                if na < 1:
                    continue
                mv = np.full((na, width), -1, dtype=np.intp)
                for i in range(n):
                    mv[:, i] = route[i : i + na]
                flips = (False, True) if (self.reverse and n > 1) else (False,)
                for flip, grid in zip(flips, or_opt_grids(t, n, flips), strict=False):
                    out.append(nb.batch(self, v, grid, lambda r, c, v=v, n=n, fl=int(flip): (v, r, n, c, fl), mv))
        return out

    def apply(self, state: State, args: tuple[int, ...]) -> State:
        v, i, n, c, flip = args
        r = state.routes[v]
        piece = r[i : i + n]
        if flip:
            piece = piece[::-1]
        rest = r[:i] + r[i + n :]
        # Gap c follows position c (route index c - 1); after the piece it shifts left by n.
        at = c - n if c > i + n - 1 else c
        return state.with_routes({v: rest[:at] + piece + rest[at:]})


def default_moves(strong: bool) -> list[Move]:
    """The paper's five moves (relocate both across and within routes), plus 2-opt if `strong`.

    Or-opt of two or three waypoints (`OrOpt((2, 3), reverse=True)`) is not in the list: on the
    TSP benchmark (scripts/bench_sequencer.py) and on application-like instances it made the
    search slower without making it better once 2-opt and the kicks are there.
    """
    moves: list[Move] = [Assign(), Relocate(), OrOpt((1,)), Exchange(), SwapHolding(), Unassign()]
    if strong:
        moves.append(TwoOpt())
    return moves
