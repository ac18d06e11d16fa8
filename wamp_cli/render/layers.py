"""What a picture is made of: the cost field, keep-outs, waypoints, starts and flown paths."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib import patheffects
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.markers import MarkerStyle
from matplotlib.patches import Circle, Polygon, Wedge
from matplotlib.path import Path as MplPath
from matplotlib.transforms import Affine2D

from ..geometry.angles import range_width_deg
from ..geometry.costfield import Field
from ..geometry.segments import from_model
from ..model import Instance, Plan, Waypoint
from .labels import (
    THIN_HALO,
    fmt_num,
    fmt_time,
    halo_text,
)
from .style import (
    GRID,
    KEEPOUT_EDGE,
    KEEPOUT_FACE,
    UNASSIGNED_COLOR,
    WEDGE_FACE,
    Z_FIELD,
    Z_KEEPOUT,
    Z_PATH,
    Z_START,
    Z_VISIT,
    Z_WAYPOINT,
    Z_WEDGE,
)


def draw_field(fig: Figure, ax: Axes, instance: Instance, fs: float) -> None:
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


def draw_keepouts(ax: Axes, instance: Instance) -> bool:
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


def draw_waypoint(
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
                path_effects=THIN_HALO,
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

    draw_heading(ax, wp, span)

    if label:
        color = UNASSIGNED_COLOR if unassigned else "black"
        halo_text(
            ax,
            wp.id,
            (cx, cy),
            (3.5, 3.5),
            fontsize=fs,
            color=color,
            fontweight="bold" if unassigned else "normal",
        )


def draw_heading(ax: Axes, wp: Waypoint, span: float) -> None:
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


def start_marker(heading_deg: float) -> MarkerStyle:
    # A notched triangle (a dart) whose tip points along +x, rotated to the heading: the notch
    # makes the direction unmistakable at any rotation.
    verts = [(1.0, 0.0), (-0.65, 0.5), (-0.3, 0.0), (-0.65, -0.5), (1.0, 0.0)]
    codes = [MplPath.MOVETO] + [MplPath.LINETO] * 3 + [MplPath.CLOSEPOLY]
    return MarkerStyle(MplPath(verts, codes), transform=Affine2D().rotate_deg(heading_deg))


def draw_start(
    ax: Axes, start: Sequence[float], heading: float, vid: str, color: str, fs: float
) -> None:
    x, y = float(start[0]), float(start[1])
    ax.plot(
        [x],
        [y],
        marker=start_marker(float(heading)),
        markersize=17,
        color=color,
        markeredgecolor="white" if color == "black" else "black",
        markeredgewidth=0.8,
        linestyle="none",
        zorder=Z_START,
    )
    halo_text(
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


def draw_plan(ax: Axes, instance: Instance, plan: Plan, colors: dict[str, str], fs: float) -> list:
    handles = []
    for vp in plan.vehicles:
        color = colors[vp.id]
        xs, ys = sample_path(vp.path)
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
            draw_direction(ax, xs, ys, color)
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
            halo_text(
                ax,
                f"{visit.waypoint} @ {fmt_time(visit.time)}",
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
                label=f"{vp.id}: {n} visit{'s' if n != 1 else ''}, cost {fmt_num(vp.cost)}",
            )
        )
    return handles


def sample_path(path: Sequence) -> tuple[np.ndarray, np.ndarray]:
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


def draw_direction(ax: Axes, xs: np.ndarray, ys: np.ndarray, color: str) -> None:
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


