"""Compiled route grids: bitwise the concatenations of segments.py they stand for, so that the
neighbourhood may use either (`neighbourhood.COMPILED_UP_TO`)."""

from __future__ import annotations

import numpy as np
import pytest

from wamp_cli.sequencer import grids, neighbourhood
from wamp_cli.sequencer.segments import Flags, RouteTable, chain, finish, single

from .test_moves import random_problem


def _grid(t: RouteTable, whole, shape, valid=None):
    cost, end = finish(t.problem, t.flags, whole)
    cost, end = np.broadcast_to(cost, shape), np.broadcast_to(end, shape)
    ok = np.isfinite(cost)
    return cost, end, ok if valid is None else ok & valid


def insertion_reference(t: RouteTable, xs: np.ndarray):
    p, f, u, m = t.problem, t.flags, t.v, t.m
    q = np.arange(1, m + 2)
    X = p.n_vehicles + xs
    into, back = np.ix_(t.nodes, X), np.ix_(X, t.nodes)
    legs = lambda ix: type(t.legs)(p.t_min[u][ix], p.t_cheap[u][ix], p.c_cheap[u][ix])  # noqa: E731
    whole = chain(f, t.fwd(np.zeros_like(q), q - 1).row(), legs(into).map(lambda a: a[: m + 1].T),
                  single(f, p.window_start[X], p.window_end[X]).col(), legs(back).map(lambda a: a[:, 1 : m + 2]),
                  t.fwd(q, np.full_like(q, m + 1)).row())  # fmt: skip
    pinned_x, last = p.pinned[xs][:, None], (q == m + 1)[None, :]
    return _grid(t, whole, (len(xs), m + 1), (~last & ~pinned_x) if t.pin else (~pinned_x | last))


def removal_reference(t: RouteTable):
    k = np.arange(1, t.m + 1)
    skip = t.legs.map(lambda a: np.diagonal(a, 2))
    return _grid(t, chain(t.flags, t.fwd(np.zeros_like(k), k - 1), skip, t.fwd(k + 1, np.full_like(k, t.m + 1))), (t.m,))


def _same(got, want) -> bool:
    return all(np.array_equal(g, np.broadcast_to(w, g.shape), equal_nan=g.dtype != bool) for g, w in zip(got, want, strict=True))


@pytest.mark.parametrize("seed", range(12))
def test_every_grid_is_bitwise_its_concatenation(seed: int, monkeypatch) -> None:
    rng = np.random.default_rng(seed)
    _inst, _est, p = random_problem(rng, windows=seed % 3 != 0, mw=0.5 if seed % 4 == 1 else 0.0,
                                    free_rate=1.0 if seed % 2 else 0.0, pinned=seed % 5 == 2)  # fmt: skip
    flags = Flags.of(p)
    with np.errstate(invalid="ignore"):  # unreachable legs make inf - inf in the references
        _compare_on_random_routes(rng, p, flags, monkeypatch)


def _both(monkeypatch, f, *args):
    """f(fresh table, *args) by the compiled loops and by the array algebra."""
    out = []
    for limit in (10**9, -1):
        monkeypatch.setattr(neighbourhood, "COMPILED_UP_TO", limit)
        out.append(f(RouteTable(*args[0]), *args[1:]))
    return out


def _compare_on_random_routes(rng: np.random.Generator, p, flags: Flags, monkeypatch) -> None:
    for v in range(p.n_vehicles):
        for _ in range(8):
            route = tuple(int(j) for j in rng.permutation(p.n_waypoints)[: int(rng.integers(0, p.n_waypoints + 1))])
            table = (p, flags, v, route)
            t = RouteTable(*table)
            xs = np.flatnonzero(p.allowed[v] & ~np.isin(np.arange(p.n_waypoints), route))
            assert _same(grids.insertion_grid(t, xs), insertion_reference(t, xs))
            assert _same(grids.removal(t), removal_reference(t))
            compiled, arrays = _both(monkeypatch, neighbourhood.two_opt_grid, table)
            assert (compiled is None) == (arrays is None) and (compiled is None or _same(compiled, arrays))
            compiled, arrays = _both(monkeypatch, neighbourhood.exchange_grids, table)
            for got, want in zip(compiled, arrays, strict=True):
                assert (got is None) == (want is None) and (got is None or _same(got, want))
            for n in (1, 2, 3):
                for flips in ((False,), (False, True)):
                    compiled, arrays = _both(monkeypatch, neighbourhood.or_opt_grids, table, n, flips)
                    assert len(compiled) == len(arrays)
                    assert all(_same(g, w) for g, w in zip(compiled, arrays, strict=True))
