"""`render`: an instance or a plan drawn to a picture file."""

from __future__ import annotations

import io
from pathlib import Path

import matplotlib
import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.transforms import offset_copy

from ..errors import UsageError
from ..files import write_bytes_atomic
from ..geometry.angles import range_width_deg
from ..model import Instance, Plan
from .constraints import draw_constraints
from .labels import (
    labels_as_paths,
    title_of,
    unassigned_label,
)
from .layers import (
    draw_field,
    draw_keepouts,
    draw_plan,
    draw_start,
    draw_waypoint,
    start_marker,
)
from .style import (
    DPI,
    FIG_LONG,
    KEEPOUT_EDGE,
    KEEPOUT_FACE,
    PALETTE,
    RELATIVE_COLOR,
    TIMELINE_ROW,
    UNASSIGNED_COLOR,
    WEDGE_FACE,
)
from .timeline import draw_timeline

FORMATS = {".png": "png", ".svg": "svg"}


def render(obj: Instance | Plan, out: str | Path, *, title: str | None = None, fmt: str | None = None) -> None:
    """Draw an instance or a plan to `out`, a `.png` or `.svg` file (chosen by its extension), or
    to standard output for `-`, in `fmt` (`png` or `svg`, default `png`).

    `title` replaces the first title line (by default the instance's name); for a plan a second
    line always gives status, cost, makespan and objective. Raises `UsageError` for any other
    extension or format, or a `fmt` that contradicts the extension, before drawing anything.
    """
    if str(out) == "-":
        fmt = fmt or "png"
        if fmt not in FORMATS.values():
            raise UsageError(f"unsupported picture format {fmt!r}; use one of " + ", ".join(FORMATS.values()))
    else:
        path = Path(out)
        ext = path.suffix.lower()
        if ext not in FORMATS:
            shown = repr(ext) if ext else "none"
            raise UsageError(
                f"{path}: unsupported picture extension {shown}; use one of " + ", ".join(FORMATS)
            )
        if fmt is not None and fmt != FORMATS[ext]:
            raise UsageError(f"{path}: the extension {ext} contradicts the format {fmt!r}")
        fmt = FORMATS[ext]
    write_bytes_atomic(out, picture(obj, fmt, title=title))


def picture(obj: Instance | Plan, fmt: str, *, title: str | None = None) -> bytes:
    """The picture of an instance or a plan as the bytes of a `png` or `svg` file."""
    plan = obj if isinstance(obj, Plan) else None
    instance = obj.instance if isinstance(obj, Plan) else obj

    fig = draw(instance, plan, title)
    if fmt != "svg":
        labels_as_paths(fig)
    try:
        buf = io.BytesIO()
        rc = {"svg.fonttype": "none", "svg.hashsalt": "wamp"}  # text stays text; stable ids
        with matplotlib.rc_context(rc):
            metadata = {"Date": None} if fmt == "svg" else None
            fig.savefig(buf, format=fmt, dpi=DPI, bbox_inches="tight", metadata=metadata)
    finally:
        fig.clear()
        del fig
    return buf.getvalue()


def draw(instance: Instance, plan: Plan | None, title: str | None) -> Figure:
    xmax, ymax = (float(v) for v in instance.size)
    span = max(xmax, ymax)
    n_wp = len(instance.waypoints)
    fs = float(np.clip(9.0 - n_wp / 20.0, 5.0, 8.0))  # label size: smaller for crowded maps

    w_in = FIG_LONG * xmax / span
    h_in = FIG_LONG * ymax / span
    w_in, h_in = max(w_in, 4.0), max(h_in, 3.0)
    if plan is None:
        fig = Figure(figsize=(w_in + 1.6, h_in + 1.2), dpi=DPI)
        ax = fig.add_subplot(1, 1, 1)
        below = ax
    else:
        # The map above, the timeline below it: a row per vehicle (and one for the unassigned).
        rows = len(plan.vehicles) + (1 if plan.unassigned else 0)
        tl_in = max(1.2, TIMELINE_ROW * rows + 0.6)
        gap = 1.1  # inches for the map's x label and the timeline's title
        fig = Figure(figsize=(w_in + 1.6, h_in + 1.2 + gap + tl_in), dpi=DPI)
        grid = fig.add_gridspec(2, 1, height_ratios=[h_in, tl_in], hspace=gap / ((h_in + tl_in) / 2.0))
        ax = fig.add_subplot(grid[0])
        below = fig.add_subplot(grid[1])

    draw_field(fig, ax, instance, fs)
    has_keepouts = draw_keepouts(ax, instance)

    visited: set[str] = set()
    unassigned: list[str] = []
    # Vehicle colours by instance order; an instance's starts are black unless a pin needs them.
    pins = any(w.vehicle is not None for w in instance.waypoints)
    colors: dict[str, str] = {v.id: PALETTE[i % len(PALETTE)] for i, v in enumerate(instance.vehicles)}
    if plan is not None:
        colors.update({vp.id: PALETTE[i % len(PALETTE)] for i, vp in enumerate(plan.vehicles)})
        visited = {v.waypoint for vp in plan.vehicles for v in vp.visits}
        unassigned = [u.waypoint for u in plan.unassigned]
    unassigned_set = set(unassigned)

    for wp in instance.waypoints:
        draw_waypoint(
            ax,
            wp,
            span,
            fs,
            label=wp.id not in visited,
            unassigned=wp.id in unassigned_set,
        )

    draw_constraints(ax, instance, colors, span, fs)

    handles: list = []
    if plan is not None:
        handles = draw_plan(ax, instance, plan, colors, fs)
        draw_timeline(below, plan, colors, fs)

    for v in instance.vehicles:
        color = colors[v.id] if plan is not None or pins else "black"
        draw_start(ax, v.start, v.heading, v.id, color, fs)

    if plan is None and instance.vehicles:
        handles.append(
            Line2D(
                [],
                [],
                color="black",
                marker=start_marker(0.0),
                markersize=11,
                linestyle="none",
                label="vehicle start",
            )
        )
    if instance.waypoints:
        handles.append(
            Line2D(
                [],
                [],
                color="black",
                marker="o",
                markersize=9,
                markerfacecolor="none",
                markeredgewidth=0.9,
                linestyle="none",
                label="waypoint (radius)",
            )
        )
    if any(range_width_deg(*w.heading) < 360.0 for w in instance.waypoints):
        handles.append(
            Patch(facecolor=WEDGE_FACE, alpha=0.4, edgecolor=WEDGE_FACE, label="allowed headings")
        )
    if has_keepouts:
        handles.append(Patch(facecolor=KEEPOUT_FACE, edgecolor=KEEPOUT_EDGE, label="keep-out"))
    if pins:
        handles.append(Line2D([], [], color="black", marker="o", markersize=10, markerfacecolor="none",
                              markeredgewidth=2.0, linestyle="none", label="pinned (its vehicle's colour)"))  # fmt: skip
    if instance.relative:
        handles.append(Line2D([], [], color=RELATIVE_COLOR, linestyle=(0, (4, 3)), linewidth=1.0,
                              label="relative timing (from → to)"))  # fmt: skip
    if unassigned:
        handles.append(
            Line2D(
                [],
                [],
                color=UNASSIGNED_COLOR,
                linestyle="--",
                marker="o",
                markerfacecolor="none",
                label=unassigned_label(unassigned),
            )
        )
    if handles:
        ax.legend(
            # Below the x-axis label whatever the map's height: offset in inches, not axes.
            handles=handles,
            loc="upper center",
            bbox_to_anchor=(0.5, 0.0),
            bbox_transform=offset_copy(below.transAxes, fig=fig, y=-0.5, units="inches"),
            ncol=min(len(handles), 4),
            fontsize=fs + 1,
            frameon=False,
        )

    ax.set_xlim(0.0, xmax)
    ax.set_ylim(0.0, ymax)
    ax.set_aspect("equal")
    unit = instance.units.distance if instance.units and instance.units.distance else None
    ax.set_xlabel(f"x ({unit})" if unit else "x", fontsize=fs + 1)
    ax.set_ylabel(f"y ({unit})" if unit else "y", fontsize=fs + 1)
    ax.tick_params(labelsize=fs + 0.5)
    ax.set_title(title_of(instance, plan, title), fontsize=fs + 3)
    return fig


