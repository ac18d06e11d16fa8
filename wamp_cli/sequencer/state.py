"""A search state: the holding list and an ordered route per vehicle.

Paper, "Sequencer": "The search is over ordered partial assignments of waypoints to vehicles. In
each state, there is a set of waypoints that have yet to be assigned called the holding list and
there is a set of ordered waypoints assigned to each vehicle."
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from ..stages import Assignment


@dataclass(frozen=True)
class State:
    """Immutable: every move returns a new state. `holding` is kept sorted."""

    routes: tuple[tuple[int, ...], ...]
    holding: tuple[int, ...]

    @classmethod
    def empty(cls, n_vehicles: int, n_waypoints: int) -> State:
        """The paper's initial state: every waypoint in the holding list."""
        return cls(tuple(() for _ in range(n_vehicles)), tuple(range(n_waypoints)))

    @classmethod
    def from_assignment(cls, assignment: Assignment, n_waypoints: int) -> State:
        """A state from an assignment; waypoints it does not mention go to the holding list."""
        seen: set[int] = set()
        routes = []
        for r in assignment.routes:
            kept = []
            for j in r:
                if 0 <= j < n_waypoints and j not in seen:
                    seen.add(j)
                    kept.append(j)
            routes.append(tuple(kept))
        holding = tuple(j for j in range(n_waypoints) if j not in seen)
        return cls(tuple(routes), holding)

    @cached_property
    def where(self) -> dict[int, tuple[int, int]]:
        """Assigned waypoint -> (vehicle, index in its route)."""
        return {j: (v, k) for v, r in enumerate(self.routes) for k, j in enumerate(r)}

    @property
    def n_assigned(self) -> int:
        return sum(len(r) for r in self.routes)

    def to_assignment(self) -> Assignment:
        return Assignment(routes=self.routes, unassigned=self.holding)

    # -- small edits the moves are made of -----------------------------------------------

    def with_routes(self, changes: dict[int, tuple[int, ...]], holding: tuple[int, ...] | None = None) -> State:
        routes = tuple(changes.get(v, r) for v, r in enumerate(self.routes))
        return State(routes, self.holding if holding is None else tuple(sorted(holding)))

    def holding_without(self, j: int) -> tuple[int, ...]:
        return tuple(h for h in self.holding if h != j)

    def holding_with(self, j: int) -> tuple[int, ...]:
        return tuple(sorted((*self.holding, j)))
