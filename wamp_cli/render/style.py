"""The pictures' style: sizes, colours and layers."""

from __future__ import annotations

GRID = 300  # heat-map cells along the longer side of the map
DPI = 150
FIG_LONG = 10.0  # inches of the map's longer side (before colour bar and legend)

# Vehicle colours: dark and saturated, none of them red, so paths stand out on the heat map.
PALETTE = (
    "#1f4fb4",  # blue
    "#138a36",  # green
    "#7b2fbe",  # purple
    "#0b9bb0",  # teal
    "#e08a00",  # amber
    "#222222",  # near black
    "#c2389a",  # magenta
    "#6b8e23",  # olive
    "#4b6b8a",  # slate
    "#8b5a2b",  # brown
)
UNASSIGNED_COLOR = "#d7191c"
KEEPOUT_FACE = "#8c8c8c"
KEEPOUT_EDGE = "#4d4d4d"
WEDGE_FACE = "#1b6f94"
CONSTRAINT_TEXT = "#444444"  # windows, pins and forbidden vehicles under a waypoint
RELATIVE_COLOR = "#5a3e8c"  # relative constraints
WINDOW_ALPHA = 0.28  # a window bar in the timeline, in its vehicle's colour
TIMELINE_ROW = 0.42  # inches per vehicle row in the timeline

# Layers, bottom to top.
Z_FIELD, Z_KEEPOUT, Z_WAYPOINT, Z_WEDGE, Z_PATH, Z_VISIT, Z_START, Z_TEXT = range(8)
