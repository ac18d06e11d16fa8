"""A simple temporal network (Cervoni, Cesta and Oddi 1994) over all-pairs shortest paths.

Time points 0..n-1, point 0 the origin (t = 0). A constraint t_b - t_a <= w is an edge a -> b of
weight w; after `close`, `dist[a, b]` is the tightest implied bound on t_b - t_a (Floyd-Warshall)
and a negative cycle means the constraints are inconsistent. The greedy timetable lengthens legs
in it (`tighten`); the diagnosis names the waypoints on a contradictory cycle (`cycle_through`).
The sequencer checks its candidates with a network of its own (`sequencer.stn`), propagated
incrementally and compiled, since it runs for every candidate the search takes.
"""

from __future__ import annotations

import numpy as np

# Distances are floored here, so that a negative cycle cannot run them down to -inf.
FLOOR = -1e300


class STN:
    """A simple temporal network of `n` time points (see the module doc).

    `tol` is the slack of `consistent` and `tighten`; with `hops`, `close` also records the
    next hop of every shortest path, for `cycle_through`.
    """

    def __init__(self, n: int, tol: float = 0.0, *, hops: bool = False):
        self.n = n
        self.tol = tol
        self.dist = np.full((n, n), np.inf)
        np.fill_diagonal(self.dist, 0.0)
        self.hops = hops
        self.hop: np.ndarray | None = None

    def add(self, a: int, b: int, w: float) -> None:
        """Require t_b - t_a <= w (before `close`)."""
        if w < self.dist[a, b]:
            self.dist[a, b] = w

    def close(self) -> bool:
        """Floyd-Warshall; False when the network is inconsistent."""
        d = self.dist
        hop = np.where(np.isfinite(d), np.arange(self.n)[None, :], -1) if self.hops else None
        for k in range(self.n):
            via = d[:, k, None] + d[None, k, :]
            if hop is not None:
                better = via < d
                if better.any():
                    hop = np.where(better, hop[:, k : k + 1], hop)
            np.minimum(d, via, out=d)
            np.maximum(d, FLOOR, out=d)
        self.hop = hop
        return self.consistent()

    def consistent(self) -> bool:
        return bool(np.all(np.diag(self.dist) >= -self.tol))

    def tighten(self, a: int, b: int, w: float) -> bool:
        """Add t_b - t_a <= w to a closed network in O(n^2).

        Refused (False, network unchanged) when it would close a negative cycle, which for a
        closed network happens exactly when dist[b, a] + w < 0.
        """
        if self.dist[b, a] + w < -self.tol:
            return False
        d = self.dist
        np.minimum(d, d[:, a, None] + w + d[None, b, :], out=d)
        return True

    def earliest(self) -> np.ndarray:
        """The earliest consistent time of every point: -dist[x, 0]."""
        return -self.dist[:, 0]

    def on_negative_cycle(self, p: int) -> bool:
        return bool(self.dist[p, p] < 0.0)

    def cycle_through(self, p: int) -> tuple[list[int], set[int]]:
        """The points of a negative cycle through p, from its next hop back to p (or until the
        hops repeat), and the set of them; needs a network closed with `hops`."""
        if self.hop is None:
            raise ValueError("cycle_through needs a network closed with hops=True")
        walk: list[int] = []
        seen: set[int] = set()
        cur = p
        for _ in range(2 * self.n):
            cur = int(self.hop[cur, p])
            if cur < 0 or cur in seen:
                break
            seen.add(cur)
            walk.append(cur)
            if cur == p:
                break
        return walk, seen
