"""wamp: Waypoint Allocation and Motion Planning for fixed-wing fleets."""

__version__ = "0.1.0"
