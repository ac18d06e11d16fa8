"""Text on the pictures: labels with white halos, numbers, the title."""

from __future__ import annotations

import math
from collections.abc import Sequence

from matplotlib import patheffects
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ..model import Instance, Plan
from .style import (
    Z_TEXT,
)

# A label's white halo is a second, stroke-only copy beneath it: text drawn with path effects
# becomes outlines in SVG, and the SVG should keep its labels as searchable text. In a raster
# picture the label itself is drawn as outlines too (`labels_as_paths`), so that it sits exactly
# on its halo; Agg's hinted glyphs would be a pixel off.
HALO = [patheffects.Stroke(linewidth=2.5, foreground="white")]
THIN_HALO = [patheffects.withStroke(linewidth=1.8, foreground="white", alpha=0.85)]




def halo_text(
    ax: Axes, text: str, xy: tuple[float, float], offset: tuple[float, float], **style
) -> None:
    """Text at `offset` points from the data point `xy`, on a white halo."""
    common = {"xytext": offset, "textcoords": "offset points", "annotation_clip": False}
    halo = {**style, "color": "white"}
    ax.annotate(text, xy, **common, **halo, zorder=Z_TEXT - 0.5, path_effects=HALO)
    ax.annotate(text, xy, **common, **style, zorder=Z_TEXT)


def labels_as_paths(fig: Figure) -> None:
    for ax in fig.axes:
        for text in ax.texts:
            if text.get_zorder() == Z_TEXT:
                text.set_path_effects([patheffects.Normal()])






def fmt_num(x: float) -> str:
    """Compact: 3 significant digits below 100, whole numbers above (no exponents)."""
    x = float(x)
    if x == 0:
        return "0"
    if abs(x) >= 100 or not math.isfinite(x):
        return f"{x:,.0f}" if abs(x) < 1e15 else f"{x:.3g}"
    if abs(x) < 1e-3:
        return f"{x:.2g}"
    return f"{x:.3g}"


def fmt_time(t: float) -> str:
    return fmt_num(t)


def unassigned_label(ids: Sequence[str], limit: int = 8) -> str:
    shown = ", ".join(ids[:limit])
    more = f", +{len(ids) - limit} more" if len(ids) > limit else ""
    return f"unassigned ({len(ids)}): {shown}{more}"


def title_of(instance: Instance, plan: Plan | None, title: str | None) -> str:
    head = title if title is not None else (instance.name or ("plan" if plan else "instance"))
    counts = (
        f"{len(instance.vehicles)} vehicle{'s' if len(instance.vehicles) != 1 else ''}, "
        f"{len(instance.waypoints)} waypoint{'s' if len(instance.waypoints) != 1 else ''}"
    )
    if plan is None:
        return f"{head}\n{counts}" if head else counts
    stats = (
        f"{plan.status} · cost {fmt_num(plan.cost)} · makespan {fmt_num(plan.makespan)}"
        f" · objective {fmt_num(plan.objective)}"
    )
    return f"{head} ({counts})\n{stats}" if head else stats
