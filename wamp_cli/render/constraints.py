"""The instance's constraints on the map: windows, pins, forbidden vehicles, relative timing.

A waypoint's window, pin and forbidden vehicles make one small grey label under it
(`[0.64, 1.68] · only uav1 · not uav2`); a pinned waypoint also gets a ring in its vehicle's
colour. A relative constraint is a dashed arrow from its `from` waypoint to its `to` waypoint,
labelled with the bounds on the time between them (`Δt ≥ 0.5`, `Δt [0.5, 1]`). Crowded maps get
fewer labels: windows up to `WINDOW_LABELS` waypoints (the timeline panel of a plan shows every
window), vehicle names up to `VEHICLE_LABELS`, relative bounds up to `RELATIVE_LABELS`
constraints; the rings and arrows are always drawn.
"""

from __future__ import annotations

import math

from matplotlib.axes import Axes
from matplotlib.patches import Circle

from ..model import Instance, Relative, Waypoint
from .labels import fmt_num, halo_text
from .style import CONSTRAINT_TEXT, RELATIVE_COLOR, Z_PATH, Z_WAYPOINT

WINDOW_LABELS = 20  # waypoints at most for window labels
VEHICLE_LABELS = 50  # waypoints at most for "only" / "not" labels
RELATIVE_LABELS = 12  # relative constraints at most for their bounds


def window_label(wp: Waypoint) -> str | None:
    """`[start, end]` (`open` for no end), or None for the default window from 0 with no end."""
    start, end = wp.window
    if start <= 0 and end is None:
        return None
    return f"[{fmt_num(start)}, {'open' if end is None else fmt_num(end)}]"


def constraint_label(wp: Waypoint, n_waypoints: int) -> str | None:
    """The waypoint's window, pin and forbidden vehicles, as far as the map's crowding allows."""
    parts: list[str] = []
    if n_waypoints <= WINDOW_LABELS and (window := window_label(wp)):
        parts.append(window)
    if n_waypoints <= VEHICLE_LABELS:
        if wp.vehicle is not None:
            parts.append(f"only {wp.vehicle}")
        if wp.forbidden_vehicles:
            parts.append("not " + ", ".join(wp.forbidden_vehicles))
    return " · ".join(parts) or None


def draw_constraints(ax: Axes, instance: Instance, colors: dict[str, str], span: float, fs: float) -> None:
    """Every waypoint's label and pin ring, and every relative constraint's arrow."""
    n = len(instance.waypoints)
    for wp in instance.waypoints:
        cx, cy = (float(c) for c in wp.center)
        if wp.vehicle is not None:
            ax.add_patch(Circle((cx, cy), max(float(wp.radius), 0.012 * span) + 0.004 * span, fill=False,
                                edgecolor=colors.get(wp.vehicle, "black"), linewidth=2.0,
                                zorder=Z_WAYPOINT + 0.5))  # fmt: skip
        label = constraint_label(wp, n)
        if label:
            halo_text(ax, label, (cx, cy), (3.5, -3.0), fontsize=max(fs - 1.0, 4.5), color=CONSTRAINT_TEXT,
                      va="top")  # fmt: skip
    where = {w.id: (float(w.center[0]), float(w.center[1])) for w in instance.waypoints}
    for rel in instance.relative:
        draw_relative(ax, rel, where[rel.from_], where[rel.to], len(instance.relative) <= RELATIVE_LABELS, fs)


def relative_label(rel: Relative) -> str:
    if rel.min is not None and rel.max is not None:
        return f"Δt [{fmt_num(rel.min)}, {fmt_num(rel.max)}]"
    if rel.min is not None:
        return f"Δt ≥ {fmt_num(rel.min)}"
    if rel.max is not None:
        return f"Δt ≤ {fmt_num(rel.max)}"
    return "Δt any"


def draw_relative(ax: Axes, rel: Relative, a: tuple[float, float], b: tuple[float, float], label: bool,
                  fs: float) -> None:  # fmt: skip
    """A dashed arrow from `a` (the `from` waypoint) to `b`, bent a little to its right, so that
    two constraints between the same waypoints in opposite directions stay apart."""
    bend = 0.2
    ax.annotate("", xy=b, xytext=a, annotation_clip=False, zorder=Z_PATH - 0.5,
                arrowprops={"arrowstyle": "-|>", "color": RELATIVE_COLOR, "linestyle": (0, (4, 3)),
                            "linewidth": 1.0, "mutation_scale": 11, "shrinkA": 4, "shrinkB": 4,
                            "connectionstyle": f"arc3,rad={bend}"})  # fmt: skip
    if not label:
        return
    # The bent arrow's middle: matplotlib's arc3 puts its control point `bend` chord lengths to
    # the chord's right (the map's aspect is equal), and a quadratic curve passes half way.
    dx, dy = b[0] - a[0], b[1] - a[1]
    mx, my = (a[0] + b[0]) / 2.0 + bend / 2.0 * dy, (a[1] + b[1]) / 2.0 - bend / 2.0 * dx
    if math.hypot(dx, dy) == 0.0:
        return
    halo_text(ax, relative_label(rel), (mx, my), (0, 0), fontsize=max(fs - 1.0, 4.5), color=RELATIVE_COLOR,
              ha="center", va="center")  # fmt: skip
