"""The paper's baseline: one A* search over the combined task and motion planning problem.

Kiesel et al. (2012), Evaluation, "A Single Unified A* Search" (Figure 1c): "The state space
included the airplane's position, heading, and time. The available operators were turn left or
right 45 deg and go straight. For a heuristic, we calculated a minimum spanning tree of the
8-way grid path costs between waypoints on a discretized version of the problem, and added the
distance of the vehicle to the nearest waypoint." Failure was filling a 7 GB heap; here it is a
node (expansion) limit and, optionally, a memory limit (estimated from the number of stored states).

Search space and discretisation
-------------------------------
- **State**: the exact pose (x, y, heading), the arc length flown (time = arc length / speed),
  the set of waypoints achieved (a bitmask) and their visit times (needed for relative
  constraints; shared between a node and its descendants, never part of the duplicate key).
- **Headings** are the start heading plus multiples of 45 deg: heading index k in 0..7 and
  heading = heading0 + k * 45 deg, recomputed from k (no drift).
- **Operators** (each a flyable primitive from the state's pose):
  straight = a line of `step` (default: the smallest turn radius, the paper's grid cell);
  left / right = a 45 deg arc on a circle of the vehicle's turn radius (length r * pi / 4).
  End poses are computed in closed form from the arc geometry of the contract, so the chained
  primitives are a contract-exact path (every arc radius equals the turn radius).
- **Duplicate detection**: a state's key is (round(x / res), round(y / res), k, mask), with
  `res = step / 2` by default, plus a time bucket floor(t / (step / speed)) when the instance
  has temporal constraints (a finite window end, a window start above 0, or relative
  constraints); without them time cannot change what is feasible, so it is left out of the key
  and a state reached more cheaply dominates. A key keeps the cheapest state reaching it;
  the exact pose of that state is what is flown on, so merging never breaks the path.
- **Pruning**: a primitive leaving the map or passing inside a keep-out (exact tests of
  `geometry.keepout`, with a bounding-box prefilter) is dropped; so is a state from which a
  remaining waypoint's window end can no longer be reached even in a straight line, or a
  relative constraint can no longer hold.
- **Achieving a waypoint**: while a primitive is flown, each remaining waypoint whose circle
  it passes is checked at candidate points (the point nearest the centre, the window's start
  and end, and eight points spread along the primitive); the best candidate inside the circle
  at an allowed heading and time, for a vehicle that is not forbidden, becomes the visit
  (also mid-primitive, so small circles are not missed between lattice points). With relative
  constraints a second successor that does not claim the waypoints is generated too, since
  claiming one early can violate a constraint later.
- **Cost** of a primitive: the contract's cost integral divided by the speed, by
  Gauss-Legendre quadrature (4 nodes on pieces no longer than half the field's smallest
  standard deviation, Gaussians beyond 10 sigma skipped - agreeing with
  `geometry.costfield.segment_integral` to about 1e-9, but two orders of magnitude faster;
  the plan's reported costs are recomputed exactly by `assemble_plan`). The goal is all
  waypoints achieved; the path ends at the last visit (the last primitive is cut there and
  its cost counted only up to it).
- **Heuristic** (`heuristic="paper"`): the minimum spanning tree (Prim) of the remaining
  waypoints under pairwise 8-way grid path costs (`precompute`'s cheapest-path integrals
  between waypoints, symmetrised, less the base rate over both radii and never below the
  straight-line bound), plus the base-rate cost of the straight distance to the nearest
  remaining circle; MST values are cached per mask. `heuristic="euclid"` uses the straight-line
  bound for the tree too, which is admissible (the cost rate is at least `base` everywhere and
  a spanning tree is no heavier than the path through the same waypoints); the grid costs of
  the paper's heuristic are only estimates (cell means, octile lengths), so it is admissible
  in practice rather than by proof.
- **Ties** are broken by lower h, then by the order of generation (a counter), so the same
  input gives the same result.

Several vehicles (the paper used one): they are planned one after another, each by its own A*
over the waypoints still unassigned that it may achieve (visit times of earlier vehicles count
for relative constraints); a vehicle whose search has no solution leaves the waypoints to the
next one; the expansion budget is shared. This is neither optimal nor complete for V > 1.
"""


from .primitives import motion_primitives
from .search import BaselineStatus
from .solve import STATE_BYTES, AStarResult, solve_astar

__all__ = ["STATE_BYTES", "AStarResult", "BaselineStatus", "motion_primitives", "solve_astar"]
