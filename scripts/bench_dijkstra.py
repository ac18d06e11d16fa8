"""Benchmark: the pre-computation's grid searches, wamp's compiled ones against scipy's Dijkstra.

On each application grid (35,000 cells, 41 waypoints) both run every waypoint's search over
length and over cost; prints the median time per search over --runs runs and checks that the
distances agree. The one-time cost of the compiled kernels (building them, or loading them from
disk, in this process) is printed apart.

    python scripts/bench_dijkstra.py [--dir instances/application] [--runs 5]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from wamp_cli import compiled
from wamp_cli.files import load_instance
from wamp_cli.precompute import build_grid, goal_cells
from wamp_cli.precompute import searches as dj
from wamp_cli.stages import SQRT2

MOVES = ((-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1))


def scipy_graph(grid, goals, by_cost):
    """The grid as scipy's input: one node per cell plus a virtual source per waypoint."""
    nx, ny, n = grid.nx, grid.ny, grid.n_cells
    free = ~grid.blocked
    pad = np.zeros((ny + 2, nx + 2), dtype=bool)
    pad[1:-1, 1:-1] = free
    rows, cols, vals = [], [], []
    cells = np.arange(n).reshape(ny, nx)
    cost = grid.cost
    for dy, dx in MOVES:
        ok = pad[1 + dy : ny + 1 + dy, 1 + dx : nx + 1 + dx] & free
        if dx and dy:
            ok &= pad[1 + dy : ny + 1 + dy, 1 : nx + 1] & pad[1 : ny + 1, 1 + dx : nx + 1 + dx]
        ys, xs = np.nonzero(ok)
        length = grid.cell * (SQRT2 if dx and dy else 1.0)
        w = length * 0.5 * (cost[ys, xs] + cost[ys + dy, xs + dx]) if by_cost else np.full(ys.size, length)
        rows.append(cells[ys, xs])
        cols.append(cells[ys + dy, xs + dx])
        vals.append(w)
    for j, g in enumerate(goals):
        rows.append(np.full(g.size, n + j))
        cols.append(g)
        vals.append(np.full(g.size, 1e-300))  # csgraph drops exact zeros
    m = n + len(goals)
    return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(m, m))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dir", default="instances/application")
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()

    t0 = time.perf_counter()
    loaded = "compiled" if compiled.load().compiled else "loaded from disk"
    print(f"one-time kernel set-up in this process ({loaded}, {compiled.mode()}): {time.perf_counter() - t0:.2f} s\n")
    print(f"{'instance':18} {'cells':>6} {'searches':>8}  {'scipy ms/search (len, cost)':>28}  {'wamp ms/search (len, cost)':>27}  speed-up")
    ratios = []
    for path in sorted(Path(args.dir).glob("*.yaml")):
        inst = load_instance(path)
        grid, _ = build_grid(inst)
        goals = tuple(goal_cells(inst, grid))
        n, w = grid.n_cells, len(goals)
        ks = np.arange(w)
        free = ~grid.blocked
        row = []
        for by_cost in (False, True):
            g = scipy_graph(grid, goals, by_cost)
            out = (np.empty((w, n)), np.empty((w, n), np.int32), np.empty((w, n)))
            ts_scipy, ts_wamp = [], []
            for _ in range(args.runs):
                t = time.perf_counter()
                want = dijkstra(g, directed=True, indices=n + ks, return_predecessors=True)[0][:, :n]
                ts_scipy.append(time.perf_counter() - t)
                t = time.perf_counter()
                dj.grid_search(free, grid.cost, grid.cell, goals, ks, by_cost, out)
                ts_wamp.append(time.perf_counter() - t)
            for j, gc in enumerate(goals):
                want[j, gc] = 0.0
            if not np.array_equal(want, out[0]):
                raise SystemExit(f"{path.name}: distances differ from scipy's ({'cost' if by_cost else 'length'})")
            row.append((statistics.median(ts_scipy) / w * 1e3, statistics.median(ts_wamp) / w * 1e3))
        s = row[0][0] + row[1][0]
        o = row[0][1] + row[1][1]
        ratios.append(s / o)
        print(f"{path.stem:18} {n:6d} {2 * w:8d}  {row[0][0]:13.2f} {row[1][0]:14.2f}  {row[0][1]:13.2f} {row[1][1]:13.2f}  {s / o:7.2f}x")
    print(f"\nmedian speed-up over {len(ratios)} grids: {statistics.median(ratios):.2f}x (distances identical to scipy's)")


if __name__ == "__main__":
    main()
