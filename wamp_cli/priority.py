"""The plan order of docs/formats.md: unassigned counts per priority, highest priority first,
compared lexicographically, then the objective.

Every stage that ranks assignments (the sequencer's incumbents, the planner's answer at a
deadline, which waypoint to give up first) ranks them by a `Priorities.score`: the sum, over
the waypoints kept, of `base ** level`, where `level` is the rank of the waypoint's priority
among the instance's distinct priorities (0 the lowest) and `base` is one more than the number
of waypoints. Keeping one waypoint of a level then outweighs keeping every waypoint of the
levels below, so comparing scores is comparing the counts per priority lexicographically.
Scores are Python integers (exact at any size); without priorities every weight is 1 and a
score is the number of waypoints kept, the order the paper's search has always used.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .model import Instance


@dataclass(frozen=True)
class Priorities:
    """Each waypoint's level (the rank of its priority, 0 the lowest) and weight, by index."""

    priorities: tuple[int, ...]  # per waypoint, as in the instance
    levels: tuple[int, ...]  # per waypoint: rank of its priority among the distinct ones

    @classmethod
    def of(cls, instance: Instance) -> Priorities:
        values = tuple(w.priority for w in instance.waypoints)
        rank = {p: k for k, p in enumerate(sorted(set(values)))}
        return cls(values, tuple(rank[p] for p in values))

    @property
    def uniform(self) -> bool:
        """Every waypoint has the same priority: a score is a count."""
        return len(set(self.levels)) <= 1

    @cached_property
    def weights(self) -> tuple[int, ...]:
        base = len(self.levels) + 1
        return tuple(base**level for level in self.levels)

    @cached_property
    def weights_array(self) -> np.ndarray:
        """The weights as floats, for ranking many candidates at once (exact while the largest
        score stays below 2**53; beyond, the ranking of near-equal candidates may blur)."""
        return np.array(self.weights, dtype=float)

    def score(self, kept: Iterable[int]) -> int:
        """The score of keeping these waypoint indices: higher is better."""
        if self.uniform:
            return sum(1 for _ in kept)
        w = self.weights
        return sum(w[j] for j in kept)

    def counts(self, left_out: Iterable[int]) -> dict[int, int]:
        """Waypoints left out per priority, every priority of the instance listed, highest first."""
        out = {p: 0 for p in sorted(set(self.priorities), reverse=True)}
        for j in left_out:
            out[self.priorities[j]] += 1
        return out

    def first_to_drop(self, candidates: Iterable[int]) -> int:
        """Of these waypoint indices, the one to give up first: the lowest level, and of those
        the last listed (a route's last waypoint, when given a route)."""
        best = None
        for j in candidates:
            if best is None or self.levels[j] <= self.levels[best]:
                best = j
        if best is None:
            raise ValueError("no waypoint to drop")
        return best
