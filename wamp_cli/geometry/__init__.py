"""Geometry core: poses, segments, Dubins curves, keep-out tests, the cost field and its integral.

Every stage and the validator draw on this one package.
"""

from .angles import heading_in_range_deg, norm_deg, norm_rad, range_width_deg
from .costfield import Field
from .keepout import point_in_triangle, segment_hits_triangle, segment_in_map, starts_in_keepouts
from .path_cost import path_cost, path_integral, segment_integral
from .segments import PathGeom, Pose, Seg, arc, chain, from_model, line, to_model

__all__ = [
    "Field",
    "PathGeom",
    "Pose",
    "Seg",
    "arc",
    "chain",
    "from_model",
    "heading_in_range_deg",
    "line",
    "norm_deg",
    "norm_rad",
    "path_cost",
    "path_integral",
    "point_in_triangle",
    "range_width_deg",
    "segment_hits_triangle",
    "segment_in_map",
    "segment_integral",
    "starts_in_keepouts",
    "to_model",
]
