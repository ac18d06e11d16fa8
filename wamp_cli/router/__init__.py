"""The router: flyable paths that meet the timetable (paper, "Routing" and "When Routing Fails").

`route_vehicle` routes one vehicle leg by leg: time-constrained grid A* (`grid_astar`),
smoothing (`smoothing`) with Dubins connections (`connect`), extension to the scheduled time
(`extension`), and a cache of routed legs (`cache`).
"""

from .cache import LegCache
from .params import RouterParams
from .route import STOPPED, VehicleRoute, cached_legs, route_vehicle

__all__ = [
    "STOPPED",
    "LegCache",
    "RouterParams",
    "VehicleRoute",
    "cached_legs",
    "route_vehicle",
]
