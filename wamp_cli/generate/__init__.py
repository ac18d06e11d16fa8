"""Deterministic instance generators (`wamp generate`).

- `planted`: feasible by construction, returns (Instance, Plan) with the proving plan.
- `application`: like the paper's industrial instances (200x200 mi, 3 vehicles, 41 waypoints).
- `scaling`: the paper's waypoint- and vehicle-scaling sets.
- `tsp`: a TSPLIB EUC_2D file as a one-vehicle closed-tour instance.
- `vrptw`: a Solomon file as an m-VRPTW instance.
- `maze`: a maze of high-cost walls for the router.

The typer sub-commands live in `wamp_cli.generate.commands.app`.
"""

from .application import application, application_with_plan
from .maze import maze
from .planted import planted
from .scaling import scaling, scaling_instance
from .tsp import read_optima, read_tour, read_tsplib, tour_length, tsp
from .vrptw import read_best_known, read_solomon, vrptw

__all__ = [
    "application",
    "application_with_plan",
    "maze",
    "planted",
    "read_best_known",
    "read_optima",
    "read_solomon",
    "read_tour",
    "read_tsplib",
    "scaling",
    "scaling_instance",
    "tour_length",
    "tsp",
    "vrptw",
]
