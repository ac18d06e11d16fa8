"""Time-constrained A* on the 8-connected grid (paper, "Routing: Finding a Path").

The search minimises the grid cost (edge cost = length x mean of the two cells' rates) from the
cell holding the leg's start to any of the waypoint's goal cells. Blocked cells are impassable
(the start cell may be left and goal cells entered even when blocked), and a diagonal step needs
both cells it cuts past to be free. A label whose length so far plus the shortest remaining grid
length (`dist_to`, from the pre-computation) exceeds the leg's length budget is pruned, as in the
paper. The heuristic is the pre-computed cheapest cost-to-go (`cost_to`), which is exact without
the budget, so the unconstrained search only expands the cells on the cheapest path.

With a finite budget the search keeps, per cell, every label that is shorter than all the labels
already expanded there (they come out of the heap in cost order, so that is exactly Pareto
dominance on (cost, length)); the first goal label popped is then the cheapest grid path within
the budget. A cap on expansions bounds the work; `descend` gives the fallback: the fastest grid
path, found by following `dist_to` downhill.

Lengths are plain distances (per unit speed); a vehicle with speed v turns them into times.
"""

from __future__ import annotations

import enum
import heapq
import math
from collections.abc import Collection, Sequence
from dataclasses import dataclass
from itertools import count

import numpy as np

from ..compiled import kernel
from ..geometry.arrays import flat_contiguous
from ..stages import Grid

SQRT2 = math.sqrt(2.0)


class AStarStatus(enum.Enum):
    FOUND = "found"
    START_IS_GOAL = "start-is-goal"
    BAD_START = "bad-start"  # the start index is not a cell of the grid
    NO_GOAL = "no-goal"  # the waypoint has no goal cells
    NO_PATH = "no-path"  # everything reachable was pruned or expanded
    LIMIT = "limit"  # the expansion cap was reached


@dataclass(frozen=True)
class GridPath:
    status: AStarStatus
    cells: tuple[int, ...] = ()
    length: float = math.inf  # grid length of the path
    cost: float = math.inf  # grid cost integral
    expanded: int = 0

    @property
    def found(self) -> bool:
        return self.status in (AStarStatus.FOUND, AStarStatus.START_IS_GOAL)


class GridSearch:
    """Searches on one grid; holds the grid's per-cell data as Python lists for speed."""

    def __init__(self, grid: Grid):
        self.grid = grid
        self.nx, self.ny, self.cell = grid.nx, grid.ny, float(grid.cell)
        self.n = grid.nx * grid.ny
        self.rate: list[float] = np.asarray(grid.cost, dtype=float).ravel().tolist()
        self.blocked: list[bool] = np.asarray(grid.blocked, dtype=bool).ravel().tolist()
        # The same as arrays, for the compiled descent.
        self.rate_array = np.array(grid.cost, dtype=np.float64).ravel()
        self.blocked_array = np.array(grid.blocked, dtype=np.bool_).ravel()
        c, d = self.cell, self.cell * SQRT2
        # (dx, dy, length); the first four are the straight moves.
        self.moves = ((1, 0, c), (-1, 0, c), (0, 1, c), (0, -1, c),
                      (1, 1, d), (-1, 1, d), (1, -1, d), (-1, -1, d))

    def neighbours(self, a: int, passable) -> list[tuple[int, float]]:
        """Cells reachable in one step from `a`, with the step's length (no corner cutting)."""
        nx = self.nx
        iy, ix = divmod(a, nx)
        blocked = self.blocked
        out = []
        for dx, dy, ln in self.moves:
            jx, jy = ix + dx, iy + dy
            if not (0 <= jx < nx and 0 <= jy < self.ny):
                continue
            b = jy * nx + jx
            if not passable(b):
                continue
            if dx and dy and (blocked[iy * nx + jx] or blocked[jy * nx + ix]):
                continue
            out.append((b, ln))
        return out

    def edge_cost(self, a: int, b: int, length: float) -> float:
        return length * 0.5 * (self.rate[a] + self.rate[b])

    def astar(
        self,
        start: int,
        goals: Collection[int],
        h_cost: Sequence[float],
        h_len: Sequence[float] | None = None,
        budget: float = math.inf,
        max_expansions: int | None = None,
        weight: float = 1.0,
        delta: float = 0.0,
    ) -> GridPath:
        """Cheapest grid path from `start` to a goal cell with length <= `budget`.

        h_cost: admissible cost-to-go per cell (the pre-computed cheapest cost), inf where a goal
        cannot be reached. h_len: shortest remaining length per cell (for the budget pruning).
        weight: heuristic inflation (1: optimal). delta: with a budget, a label is kept only when
        it is shorter than every label expanded at its cell by more than delta (0: exact).
        """
        if not (0 <= start < self.n):
            return GridPath(AStarStatus.BAD_START)
        goal_set = goals if isinstance(goals, (set, frozenset)) else set(int(g) for g in goals)
        if not goal_set:
            return GridPath(AStarStatus.NO_GOAL)
        if start in goal_set:
            return GridPath(AStarStatus.START_IS_GOAL, (start,), 0.0, 0.0, 0)
        constrained = math.isfinite(budget) and h_len is not None
        blocked = self.blocked
        rate = self.rate

        def passable(c: int) -> bool:
            return not blocked[c] or c in goal_set

        cap = max_expansions if max_expansions is not None else 4 * self.n
        inf = math.inf
        # Labels: parents[i] = index of the parent label, cells[i] = its cell.
        lab_cell: list[int] = [start]
        lab_parent: list[int] = [-1]
        best_len: dict[int, float] = {}  # cell -> shortest expanded length (closed when unconstrained)
        h0 = h_cost[start]
        h0 = 0.0 if not math.isfinite(h0) else float(h0)
        tie = count()
        heap: list[tuple[float, float, int, float, float, int, int]] = [
            (h0, h0, next(tie), 0.0, 0.0, start, 0)
        ]
        expanded = 0
        nx, ny = self.nx, self.ny
        moves = self.moves
        while heap:
            _f, _h, _c, g, gl, a, lab = heapq.heappop(heap)
            if constrained:
                if gl >= best_len.get(a, inf) - delta:
                    continue
            elif a in best_len:
                continue
            best_len[a] = gl
            if a in goal_set:
                path = []
                i = lab
                while i >= 0:
                    path.append(lab_cell[i])
                    i = lab_parent[i]
                path.reverse()
                return GridPath(AStarStatus.FOUND, tuple(path), gl, g, expanded)
            expanded += 1
            if expanded > cap:
                return GridPath(AStarStatus.LIMIT, expanded=expanded)
            iy, ix = divmod(a, nx)
            ra = rate[a]
            for dx, dy, ln in moves:
                jx, jy = ix + dx, iy + dy
                if jx < 0 or jx >= nx or jy < 0 or jy >= ny:
                    continue
                b = jy * nx + jx
                if blocked[b] and b not in goal_set:
                    continue
                if dx and dy and (blocked[iy * nx + jx] or blocked[jy * nx + ix]):
                    continue
                nl = gl + ln
                if constrained:
                    if nl + h_len[b] > budget or nl >= best_len.get(b, inf) - delta:
                        continue
                elif b in best_len:
                    continue
                hb = h_cost[b]
                if hb == inf:
                    continue
                ng = g + ln * 0.5 * (ra + rate[b])
                lab_cell.append(b)
                lab_parent.append(lab)
                heapq.heappush(heap, (ng + weight * hb, hb, next(tie), ng, nl, b, len(lab_cell) - 1))
        return GridPath(AStarStatus.NO_PATH, expanded=expanded)

    def descend(self, start: int, goals: Collection[int], to_go: Sequence[float],
                by_cost: bool = False) -> GridPath:
        """Follow a cost-to-go map downhill (`dist_to`: the fastest grid path) to a goal cell.

        At each cell the step minimising step value + to_go of the next cell is taken (for an
        exact Dijkstra map that is a shortest path); the step value is the step's length, or its
        grid cost with `by_cost` (for `cost_to`: the cheapest path). Returns NO_PATH when no
        step leads anywhere finite.
        """
        if not (0 <= start < self.n):
            return GridPath(AStarStatus.BAD_START)
        goal_set = goals if isinstance(goals, (set, frozenset)) else set(int(g) for g in goals)
        if not goal_set:
            return GridPath(AStarStatus.NO_GOAL)
        if start in goal_set:
            return GridPath(AStarStatus.START_IS_GOAL, (start,), 0.0, 0.0, 0)
        goal = np.zeros(self.n, dtype=np.bool_)
        goal[np.fromiter(goal_set, dtype=np.intp, count=len(goal_set))] = True
        path = np.empty(self.n + 1, dtype=np.int64)
        to_go = flat_contiguous(np.asarray(to_go, dtype=float), (self.n,))
        found, steps, length, cost = _descend(int(start), goal, to_go, bool(by_cost), self.rate_array,
                                              self.blocked_array, self.nx, self.ny, self.cell, path)  # fmt: skip
        if not found:
            return GridPath(AStarStatus.NO_PATH, expanded=steps)
        return GridPath(AStarStatus.FOUND, tuple(path[:steps].tolist()), length, cost, steps)

    def _len(self, a: int, b: int) -> float:
        ay, ax = divmod(a, self.nx)
        by, bx = divmod(b, self.nx)
        return self.cell * (SQRT2 if (ax != bx and ay != by) else 1.0)


@kernel
def _descend(start, goal, to_go, by_cost, rate, blocked, nx, ny, cell, path):
    """`GridSearch.descend`'s walk, compiled: from `start`, the unvisited neighbour (straight
    moves first, then diagonals, in `GridSearch.moves` order; blocked cells only where they are
    goals; no corner cutting) minimising step + to_go, until a goal. Writes the cells into
    `path`; returns (found, cells in path, length, cost)."""
    n = nx * ny
    seen = np.zeros(n, dtype=np.bool_)
    seen[start] = True
    path[0] = start
    steps = 1
    length = 0.0
    cost = 0.0
    diagonal = cell * SQRT2
    a = start
    for _ in range(n):
        iy, ix = divmod(a, nx)
        best = -1
        best_v = math.inf
        for m in range(8):
            dx = (1, -1, 0, 0, 1, -1, 1, -1)[m]
            dy = (0, 0, 1, -1, 1, 1, -1, -1)[m]
            jx, jy = ix + dx, iy + dy
            if not (0 <= jx < nx and 0 <= jy < ny):
                continue
            b = jy * nx + jx
            if blocked[b] and not goal[b]:
                continue
            if m >= 4 and (blocked[iy * nx + jx] or blocked[jy * nx + ix]):
                continue
            ln = cell if m < 4 else diagonal
            step = ln * 0.5 * (rate[a] + rate[b]) if by_cost else ln
            v = step + to_go[b]
            if v < best_v and not seen[b]:
                best, best_v = b, v
        if best < 0:
            return False, steps, math.inf, math.inf
        by, bx = divmod(best, nx)
        ln = cell * (SQRT2 if (ix != bx and iy != by) else 1.0)
        length += ln
        cost += ln * 0.5 * (rate[a] + rate[best])
        a = best
        path[steps] = a
        steps += 1
        seen[a] = True
        if goal[a]:
            return True, steps, length, cost
    return False, steps, math.inf, math.inf


KERNELS = (_descend,)


def warm() -> None:
    """Run the descent on a 3 x 1 grid (the solver's types)."""
    grid = Grid(nx=3, ny=1, cell=1.0, blocked=np.zeros((1, 3), dtype=bool), cost=np.ones((1, 3)))
    GridSearch(grid).descend(0, {2}, np.array([2.0, 1.0, 0.0]))
