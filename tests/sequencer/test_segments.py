"""Route tables: the compiled matrices are bitwise NumPy's running maxima and minima."""

from __future__ import annotations

import numpy as np
import pytest

from wamp_cli.sequencer.problem import TIME_TOL
from wamp_cli.sequencer.segments import Flags, RouteTable

from .test_moves import random_problem


def _running(x: np.ndarray, fill: float, ufunc) -> np.ndarray:
    """R[i, j] = ufunc over x[i..j] for j >= i, the running value of `fill` below."""
    n = len(x)
    return ufunc.accumulate(np.where(np.arange(n)[None, :] >= np.arange(n)[:, None], x[None, :], fill), axis=1)


def reference(t: RouteTable) -> dict[str, np.ndarray]:
    s, e, P, Q, M = t.s_pos, t.e_pos, t.P, t.Q, t.M
    lower = np.arange(M)[None, :] < np.arange(M)[:, None]
    out = {}
    if t.flags.time:
        out["A"] = _running(s - P, -np.inf, np.maximum) + P[None, :]
        out["L"] = _running(e - P, np.inf, np.minimum) + P[:, None]
        out["ok"] = np.logical_and.accumulate((out["A"] <= e[None, :] + TIME_TOL) | lower, axis=1)
        out["Ar"] = _running(s + Q, -np.inf, np.maximum) - Q[:, None]
        out["Lr"] = _running(e + Q, np.inf, np.minimum) - Q[None, :]
        zr = (out["Ar"] <= e[:, None] + TIME_TOL) | lower
        out["okr"] = np.logical_and.accumulate(zr[::-1], axis=0)[::-1]
    if t.flags.end:
        out["Ac"] = _running(s - t.Pc, -np.inf, np.maximum) + t.Pc[None, :]
        out["Acr"] = _running(s + t.Qc, -np.inf, np.maximum) - t.Qc[:, None]
    return out


@pytest.mark.parametrize("seed", range(10))
def test_route_table_matrices_are_the_running_extremes(seed: int) -> None:
    rng = np.random.default_rng(seed)
    _inst, _est, p = random_problem(rng, windows=seed % 3 != 0, mw=0.5 if seed % 4 == 1 else 0.0,
                                    free_rate=1.0 if seed % 2 else 0.0, pinned=seed % 5 == 2)  # fmt: skip
    flags = Flags.of(p)
    with np.errstate(invalid="ignore"):  # unreachable legs make inf - inf
        for v in range(p.n_vehicles):
            for _ in range(6):
                route = tuple(int(j) for j in rng.permutation(p.n_waypoints)[: int(rng.integers(0, p.n_waypoints + 1))])
                t = RouteTable(p, flags, v, route)
                for name, want in reference(t).items():
                    got = getattr(t, name)
                    assert np.array_equal(got, want, equal_nan=want.dtype != bool), name
