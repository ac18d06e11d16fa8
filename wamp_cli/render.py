"""Pictures of instances and plans, in the manner of Figure 1a of Kiesel et al. (2012).

The cost field is a heat map (white is cheap, red is dear), keep-outs are grey triangles,
waypoints are circles with their ids and allowed-heading wedges, vehicle starts are triangles
pointing along their headings. A plan adds each vehicle's flown path in its own colour, its
visits as "id @ time" labels, the unassigned waypoints as dashed red circles, and a title with
status, cost, makespan and objective.

Drawing uses `matplotlib.figure.Figure` directly (the Agg and SVG renderers, no pyplot), so no
global figure state builds up, and files are written atomically.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from pathlib import Path

import matplotlib
import numpy as np
from matplotlib import patheffects
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.markers import MarkerStyle
from matplotlib.patches import Circle, Patch, Polygon, Wedge
from matplotlib.path import Path as MplPath
from matplotlib.transforms import Affine2D, offset_copy

from .errors import UsageError
from .files import write_bytes_atomic
from .geometry.angles import range_width_deg
from .geometry.costfield import Field
from .geometry.segments import from_model
from .model import Instance, Plan, Waypoint

FORMATS = {".png": "png", ".svg": "svg"}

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

# Layers, bottom to top.
Z_FIELD, Z_KEEPOUT, Z_WAYPOINT, Z_WEDGE, Z_PATH, Z_VISIT, Z_START, Z_TEXT = range(8)

# A label's white halo is a second, stroke-only copy beneath it: text drawn with path effects
# becomes outlines in SVG, and the SVG should keep its labels as searchable text. In a raster
# picture the label itself is drawn as outlines too (`_labels_as_paths`), so that it sits exactly
# on its halo; Agg's hinted glyphs would be a pixel off.
_HALO = [patheffects.Stroke(linewidth=2.5, foreground="white")]
_THIN_HALO = [patheffects.withStroke(linewidth=1.8, foreground="white", alpha=0.85)]


def render(obj: Instance | Plan, out: str | Path, *, title: str | None = None) -> None:
    """Draw an instance or a plan to `out`, a `.png` or `.svg` file (chosen by its extension).

    `title` replaces the first title line (by default the instance's name); for a plan a second
    line always gives status, cost, makespan and objective. Raises `UsageError` for any other
    extension, before drawing anything.
    """
    path = Path(out)
    ext = path.suffix.lower()
    if ext not in FORMATS:
        shown = repr(ext) if ext else "none"
        raise UsageError(
            f"{path}: unsupported picture extension {shown}; use one of " + ", ".join(FORMATS)
        )
    fmt = FORMATS[ext]
    plan = obj if isinstance(obj, Plan) else None
    instance = obj.instance if isinstance(obj, Plan) else obj

    fig = _draw(instance, plan, title)
    if fmt != "svg":
        _labels_as_paths(fig)
    try:
        buf = io.BytesIO()
        rc = {"svg.fonttype": "none", "svg.hashsalt": "wamp"}  # text stays text; stable ids
        with matplotlib.rc_context(rc):
            metadata = {"Date": None} if fmt == "svg" else None
            fig.savefig(buf, format=fmt, dpi=DPI, bbox_inches="tight", metadata=metadata)
    finally:
        fig.clear()
        del fig
    write_bytes_atomic(path, buf.getvalue())


# ----------------------------------------------------------------------------- drawing


def _draw(instance: Instance, plan: Plan | None, title: str | None) -> Figure:
    xmax, ymax = (float(v) for v in instance.size)
    span = max(xmax, ymax)
    n_wp = len(instance.waypoints)
    fs = float(np.clip(9.0 - n_wp / 20.0, 5.0, 8.0))  # label size: smaller for crowded maps

    w_in = FIG_LONG * xmax / span
    h_in = FIG_LONG * ymax / span
    w_in, h_in = max(w_in, 4.0), max(h_in, 3.0)
    fig = Figure(figsize=(w_in + 1.6, h_in + 1.2), dpi=DPI)
    ax = fig.add_subplot(1, 1, 1)

    _draw_field(fig, ax, instance, fs)
    has_keepouts = _draw_keepouts(ax, instance)

    visited: set[str] = set()
    unassigned: list[str] = []
    colors: dict[str, str] = {}
    if plan is not None:
        colors = {vp.id: PALETTE[i % len(PALETTE)] for i, vp in enumerate(plan.vehicles)}
        visited = {v.waypoint for vp in plan.vehicles for v in vp.visits}
        unassigned = [u.waypoint for u in plan.unassigned]
    unassigned_set = set(unassigned)

    for wp in instance.waypoints:
        _draw_waypoint(
            ax,
            wp,
            span,
            fs,
            label=wp.id not in visited,
            unassigned=wp.id in unassigned_set,
        )

    handles: list = []
    if plan is not None:
        handles = _draw_plan(ax, instance, plan, colors, fs)

    for i, v in enumerate(instance.vehicles):
        color = colors.get(v.id, PALETTE[i % len(PALETTE)]) if plan is not None else "black"
        _draw_start(ax, v.start, v.heading, v.id, color, fs)

    if plan is None and instance.vehicles:
        handles.append(
            Line2D(
                [],
                [],
                color="black",
                marker=_start_marker(0.0),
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
    if unassigned:
        handles.append(
            Line2D(
                [],
                [],
                color=UNASSIGNED_COLOR,
                linestyle="--",
                marker="o",
                markerfacecolor="none",
                label=_unassigned_label(unassigned),
            )
        )
    if handles:
        ax.legend(
            # Below the x-axis label whatever the map's height: offset in inches, not axes.
            handles=handles,
            loc="upper center",
            bbox_to_anchor=(0.5, 0.0),
            bbox_transform=offset_copy(ax.transAxes, fig=fig, y=-0.5, units="inches"),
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
    ax.set_title(_title(instance, plan, title), fontsize=fs + 3)
    return fig


def _draw_field(fig: Figure, ax: Axes, instance: Instance, fs: float) -> None:
    xmax, ymax = (float(v) for v in instance.size)
    span = max(xmax, ymax)
    nx = max(30, round(GRID * xmax / span))
    ny = max(30, round(GRID * ymax / span))
    # Cell centres, so the image covers the map exactly.
    xs = (np.arange(nx) + 0.5) * (xmax / nx)
    ys = (np.arange(ny) + 0.5) * (ymax / ny)
    gx, gy = np.meshgrid(xs, ys)
    rates = Field(instance.cost).rate(gx, gy)
    lo = float(instance.cost.base)
    hi = float(rates.max())
    uniform = hi - lo <= 1e-9 * max(1.0, abs(lo))
    if uniform:
        hi = lo + max(abs(lo), 1e-9)  # all white, and a colour bar with one honest tick
    im = ax.imshow(
        rates,
        origin="lower",
        extent=(0.0, xmax, 0.0, ymax),
        cmap="Reds",
        vmin=lo,
        vmax=hi,
        interpolation="bilinear",
        zorder=Z_FIELD,
    )
    bar = fig.colorbar(im, ax=ax, fraction=0.046, pad=0.03, shrink=0.85)
    if uniform:
        bar.set_ticks([lo])
    bar.set_label("cost rate (uniform)" if uniform else "cost rate", fontsize=fs + 1)
    bar.ax.tick_params(labelsize=fs + 0.5)


def _draw_keepouts(ax: Axes, instance: Instance) -> bool:
    for tri in instance.keepouts:
        ax.add_patch(
            Polygon(
                np.asarray(tri, dtype=float),
                closed=True,
                facecolor=KEEPOUT_FACE,
                edgecolor=KEEPOUT_EDGE,
                linewidth=0.8,
                alpha=0.9,
                zorder=Z_KEEPOUT,
            )
        )
    return bool(instance.keepouts)


def _draw_waypoint(
    ax: Axes, wp: Waypoint, span: float, fs: float, *, label: bool, unassigned: bool
) -> None:
    cx, cy = (float(c) for c in wp.center)
    r = float(wp.radius)
    if unassigned:
        # Never smaller than a dot on the map, so a radius-0 waypoint still shows its ring.
        ring = max(r, 0.012 * span)
        ax.add_patch(
            Circle(
                (cx, cy),
                ring,
                fill=False,
                edgecolor=UNASSIGNED_COLOR,
                linestyle="--",
                linewidth=1.4,
                zorder=Z_WAYPOINT,
                path_effects=_THIN_HALO,
            )
        )
        ax.plot([cx], [cy], marker="x", color=UNASSIGNED_COLOR, markersize=4, zorder=Z_VISIT)
    elif r > 0:
        ax.add_patch(
            Circle(
                (cx, cy),
                r,
                facecolor=(1, 1, 1, 0.35),
                edgecolor="black",
                linewidth=0.9,
                zorder=Z_WAYPOINT,
            )
        )
    if not unassigned:
        ax.plot([cx], [cy], marker="o", color="black", markersize=2.2, zorder=Z_VISIT)

    _draw_heading(ax, wp, span)

    if label:
        color = UNASSIGNED_COLOR if unassigned else "black"
        _label(
            ax,
            wp.id,
            (cx, cy),
            (3.5, 3.5),
            fontsize=fs,
            color=color,
            fontweight="bold" if unassigned else "normal",
        )


def _draw_heading(ax: Axes, wp: Waypoint, span: float) -> None:
    lo, hi = (float(a) for a in wp.heading)
    width = range_width_deg(lo, hi)
    if width >= 360.0:
        return
    cx, cy = (float(c) for c in wp.center)
    reach = max(float(wp.radius), 0.025 * span)  # visible even on a tiny waypoint
    if width < 0.5:
        # A single allowed heading (or nearly): a thin ray.
        a = math.radians(lo + width / 2.0)
        ax.plot(
            [cx, cx + reach * math.cos(a)],
            [cy, cy + reach * math.sin(a)],
            color=WEDGE_FACE,
            linewidth=1.1,
            solid_capstyle="butt",
            zorder=Z_WEDGE,
        )
        return
    # Wedge runs counter-clockwise from theta1 to theta2, as the contract's range does.
    ax.add_patch(
        Wedge(
            (cx, cy),
            reach,
            lo,
            lo + width,
            facecolor=WEDGE_FACE,
            alpha=0.4,
            edgecolor=WEDGE_FACE,
            linewidth=0.7,
            zorder=Z_WEDGE,
        )
    )


def _label(
    ax: Axes, text: str, xy: tuple[float, float], offset: tuple[float, float], **style
) -> None:
    """Text at `offset` points from the data point `xy`, on a white halo."""
    common = {"xytext": offset, "textcoords": "offset points", "annotation_clip": False}
    halo = {**style, "color": "white"}
    ax.annotate(text, xy, **common, **halo, zorder=Z_TEXT - 0.5, path_effects=_HALO)
    ax.annotate(text, xy, **common, **style, zorder=Z_TEXT)


def _labels_as_paths(fig: Figure) -> None:
    for ax in fig.axes:
        for text in ax.texts:
            if text.get_zorder() == Z_TEXT:
                text.set_path_effects([patheffects.Normal()])


def _start_marker(heading_deg: float) -> MarkerStyle:
    # A notched triangle (a dart) whose tip points along +x, rotated to the heading: the notch
    # makes the direction unmistakable at any rotation.
    verts = [(1.0, 0.0), (-0.65, 0.5), (-0.3, 0.0), (-0.65, -0.5), (1.0, 0.0)]
    codes = [MplPath.MOVETO] + [MplPath.LINETO] * 3 + [MplPath.CLOSEPOLY]
    return MarkerStyle(MplPath(verts, codes), transform=Affine2D().rotate_deg(heading_deg))


def _draw_start(
    ax: Axes, start: Sequence[float], heading: float, vid: str, color: str, fs: float
) -> None:
    x, y = float(start[0]), float(start[1])
    ax.plot(
        [x],
        [y],
        marker=_start_marker(float(heading)),
        markersize=17,
        color=color,
        markeredgecolor="white" if color == "black" else "black",
        markeredgewidth=0.8,
        linestyle="none",
        zorder=Z_START,
    )
    _label(
        ax,
        vid,
        (x, y),
        (0, -10),
        ha="center",
        va="top",
        fontsize=fs + 1,
        fontweight="bold",
        color=color,
    )


def _draw_plan(ax: Axes, instance: Instance, plan: Plan, colors: dict[str, str], fs: float) -> list:
    handles = []
    for vp in plan.vehicles:
        color = colors[vp.id]
        xs, ys = _sample_path(vp.path)
        if xs.size:
            ax.plot(
                xs,
                ys,
                color=color,
                linewidth=1.8,
                zorder=Z_PATH,
                solid_joinstyle="round",
                path_effects=[patheffects.withStroke(linewidth=3.6, foreground="white", alpha=0.8)],
            )
            _draw_direction(ax, xs, ys, color)
        for visit in vp.visits:
            x, y = float(visit.pose[0]), float(visit.pose[1])
            ax.plot(
                [x],
                [y],
                marker="o",
                markersize=4.2,
                color=color,
                markeredgecolor="white",
                markeredgewidth=0.7,
                zorder=Z_VISIT,
            )
            _label(
                ax,
                f"{visit.waypoint} @ {_fmt_time(visit.time)}",
                (x, y),
                (3.5, 3.5),
                fontsize=fs,
                color=color,
            )
        n = len(vp.visits)
        handles.append(
            Line2D(
                [],
                [],
                color=color,
                linewidth=2.0,
                label=f"{vp.id}: {n} visit{'s' if n != 1 else ''}, cost {_fmt_num(vp.cost)}",
            )
        )
    return handles


def _sample_path(path: Sequence) -> tuple[np.ndarray, np.ndarray]:
    """Points along a plan path; arcs every 2 degrees so they look round."""
    xs: list[np.ndarray] = []
    ys: list[np.ndarray] = []
    for seg_model in path:
        seg = from_model(seg_model)
        if seg.is_arc and seg.length > 0:
            n = min(20000, max(8, math.ceil(seg.length / seg.radius / math.radians(2.0)))) + 1
        else:
            n = 2
        x, y, _ = seg.at(np.linspace(0.0, seg.length, n))
        xs.append(x)
        ys.append(y)
    if not xs:
        return np.empty(0), np.empty(0)
    return np.concatenate(xs), np.concatenate(ys)


def _draw_direction(ax: Axes, xs: np.ndarray, ys: np.ndarray, color: str) -> None:
    """Small arrowheads at a few points along the path, showing the direction of flight."""
    d = np.hypot(np.diff(xs), np.diff(ys))
    cum = np.concatenate([[0.0], np.cumsum(d)])
    total = float(cum[-1])
    if total <= 0:
        return
    for frac in (0.25, 0.5, 0.75):
        i = int(np.searchsorted(cum, frac * total))
        i = min(max(i, 1), len(xs) - 1)
        if d[i - 1] <= 0:
            continue
        ax.annotate(
            "",
            xy=(xs[i], ys[i]),
            xytext=(xs[i - 1], ys[i - 1]),
            arrowprops={
                "arrowstyle": "-|>",
                "color": color,
                "mutation_scale": 11,
                "linewidth": 0,
                "shrinkA": 0,
                "shrinkB": 0,
            },
            zorder=Z_PATH,
        )


# ----------------------------------------------------------------------------- text


def _fmt_num(x: float) -> str:
    """Compact: 3 significant digits below 100, whole numbers above (no exponents)."""
    x = float(x)
    if x == 0:
        return "0"
    if abs(x) >= 100 or not math.isfinite(x):
        return f"{x:,.0f}" if abs(x) < 1e15 else f"{x:.3g}"
    if abs(x) < 1e-3:
        return f"{x:.2g}"
    return f"{x:.3g}"


def _fmt_time(t: float) -> str:
    return _fmt_num(t)


def _unassigned_label(ids: Sequence[str], limit: int = 8) -> str:
    shown = ", ".join(ids[:limit])
    more = f", +{len(ids) - limit} more" if len(ids) > limit else ""
    return f"unassigned ({len(ids)}): {shown}{more}"


def _title(instance: Instance, plan: Plan | None, title: str | None) -> str:
    head = title if title is not None else (instance.name or ("plan" if plan else "instance"))
    counts = (
        f"{len(instance.vehicles)} vehicle{'s' if len(instance.vehicles) != 1 else ''}, "
        f"{len(instance.waypoints)} waypoint{'s' if len(instance.waypoints) != 1 else ''}"
    )
    if plan is None:
        return f"{head}\n{counts}" if head else counts
    stats = (
        f"{plan.status} · cost {_fmt_num(plan.cost)} · makespan {_fmt_num(plan.makespan)}"
        f" · objective {_fmt_num(plan.objective)}"
    )
    return f"{head} ({counts})\n{stats}" if head else stats
