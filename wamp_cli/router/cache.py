"""Routed legs, kept for re-use (paper, "When Routing Fails": "the router caches the route for
each successful leg ... re-used from the cache").

A leg is identified by (vehicle, start pose rounded, waypoint, scheduled duration); the value
is the leg's pieces `(k, radius, length)`, re-flown from the exact start pose on a hit, or the
failure it produced (so a failing leg is not searched again either). One cache serves one
instance and one set of router parameters.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..geometry.segments import Pose
from .pieces import Piece

LegKey = tuple[int, float, float, float, int, float]


@dataclass(frozen=True)
class CachedLeg:
    pieces: tuple[Piece, ...] | None  # None: the leg failed
    min_length: float = math.inf  # for a failure: the honest minimum length found
    reason: str = ""


@dataclass
class LegCache:
    """Legs by (vehicle, start pose, waypoint, duration); counts hits."""

    digits: int = 9
    hits: int = 0
    misses: int = 0
    _legs: dict[LegKey, CachedLeg] = field(default_factory=dict)
    # When a list: every `put` is also appended to it (a forked router sends these home).
    journal: list[tuple[LegKey, CachedLeg]] | None = None
    # Per vehicle, a hash of the sequence of its entries put so far (see `version`).
    _versions: dict[int, int] = field(default_factory=dict)
    # (vehicle, waypoint) -> a pose inside the waypoint from which a held leg departs (a
    # re-plan's old plan: where it arrived); see `arrival`.
    arrivals: dict[tuple[int, int], Pose] = field(default_factory=dict)

    def key(self, v: int, pose: Pose, j: int, t_start: float, t_end: float) -> LegKey:
        d = self.digits
        th = math.fmod(pose.theta, 2.0 * math.pi)
        if th < 0:
            th += 2.0 * math.pi
        # Only the duration matters: a leg starts where the last one ended, after it has flown
        # exactly speed x t_start, so the length to fly is speed x (t_end - t_start), whenever
        # in the timetable the leg falls.
        return (int(v), round(pose.x, d), round(pose.y, d), round(th, d), int(j),
                round(float(t_end) - float(t_start), d + 3))

    def get(self, key: LegKey) -> CachedLeg | None:
        leg = self._legs.get(key)
        if leg is None:
            self.misses += 1
        else:
            self.hits += 1
        return leg

    def peek(self, key: LegKey) -> CachedLeg | None:
        """The entry for `key`, without counting a hit or a miss."""
        return self._legs.get(key)

    def arrival(self, v: int, j: int, nxt: int, t_at: float, t_next: float) -> Pose | None:
        """Where vehicle v should arrive at waypoint j (at time t_at) for its next leg, to
        waypoint nxt at t_next, to be found flown here: a pose of `arrivals` whose leg of that
        duration the cache holds, or None. A leg routed to end there makes the rest of an
        unchanged route hit the cache, where any other arrival would route it all again."""
        pose = self.arrivals.get((v, j))
        if pose is None:
            return None
        leg = self._legs.get(self.key(v, pose, nxt, t_at, t_next))
        return pose if leg is not None and leg.pieces is not None else None

    def version(self, v: int) -> int:
        """Which entries vehicle v has: equal versions, equal entries (the same puts in the
        same order). Routing vehicle v reads only v's entries, so a route computed for the same
        inputs at the same version is the same route."""
        return self._versions.get(v, 0)

    def put(self, key: LegKey, leg: CachedLeg) -> None:
        self._legs[key] = leg
        self._versions[key[0]] = hash((self._versions.get(key[0], 0), key, leg))
        if self.journal is not None:
            self.journal.append((key, leg))

    def __len__(self) -> int:
        return len(self._legs)

    def clear(self) -> None:
        self._legs.clear()
        self._versions.clear()
        self.arrivals.clear()
        self.hits = self.misses = 0
