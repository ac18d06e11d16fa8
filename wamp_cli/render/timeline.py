"""A plan's timeline: one row per vehicle, each visit a dot at its time on its window's bar.

Within a row the visits take turns on up to `LANES` lanes, so that overlapping windows stay
apart; a window without an end runs to the panel's right edge, and the default window (from 0,
without an end) has no bar at all. The unassigned waypoints'
windows get a last row of their own, in the unassigned colour. Waypoint ids label the dots
while the plan has at most `ID_LABELS` visits.
"""

from __future__ import annotations

import math

from matplotlib.axes import Axes

from ..model import Plan
from .labels import fmt_num
from .style import UNASSIGNED_COLOR, WINDOW_ALPHA, Z_TEXT, Z_VISIT, Z_WAYPOINT

LANES = 4
ID_LABELS = 40


def time_span(plan: Plan) -> float:
    """The panel's right edge: past the makespan and every finite window end it shows."""
    ends = [plan.makespan]
    for w in plan.instance.waypoints:
        if w.window[1] is not None:
            ends.append(float(w.window[1]))
    top = max((e for e in ends if math.isfinite(e)), default=0.0)
    return 1.05 * top if top > 0 else 1.0


def draw_timeline(ax: Axes, plan: Plan, colors: dict[str, str], fs: float) -> None:
    inst = plan.instance
    windows = {w.id: w.window for w in inst.waypoints}
    right = time_span(plan)
    rows: list[tuple[str, str, list[tuple[str, float | None]]]] = [
        (vp.id, colors[vp.id], [(v.waypoint, float(v.time)) for v in vp.visits]) for vp in plan.vehicles
    ]
    if plan.unassigned:
        rows.append(("unassigned", UNASSIGNED_COLOR, [(u.waypoint, None) for u in plan.unassigned]))
    label_ids = sum(len(r[2]) for r in rows) <= ID_LABELS
    for row, (_, color, visits) in enumerate(rows):
        lanes = min(LANES, max(1, len(visits)))
        for k, (wid, t) in enumerate(visits):
            y = row + (0.0 if lanes == 1 else 0.6 * ((k % lanes) / (lanes - 1) - 0.5))
            start, end = windows.get(wid, (0.0, None))
            lo, hi = max(float(start), 0.0), right if end is None else float(end)
            if lo > 0.0 or end is not None:  # the default window, from 0 with no end, has no bar
                ax.plot([lo, hi], [y, y], color=color, alpha=WINDOW_ALPHA, linewidth=4.0, solid_capstyle="butt",
                        zorder=Z_WAYPOINT)  # fmt: skip
                ax.plot([lo, lo], [y - 0.09, y + 0.09], color=color, linewidth=0.8, zorder=Z_WAYPOINT)
            if end is not None:
                ax.plot([hi, hi], [y - 0.09, y + 0.09], color=color, linewidth=0.8, zorder=Z_WAYPOINT)
            if t is not None:
                ax.plot([t], [y], marker="o", markersize=4.2, color=color, markeredgecolor="white",
                        markeredgewidth=0.6, zorder=Z_VISIT)  # fmt: skip
            if label_ids:
                ax.annotate(wid, (lo if t is None else t, y), xytext=(0, 3.5), textcoords="offset points",
                            ha="center", va="bottom", fontsize=max(fs - 1.5, 4.5), color=color, zorder=Z_TEXT)  # fmt: skip
    ax.set_xlim(0.0, right)
    ax.set_ylim(len(rows) - 0.5, -0.75)  # room above the top lane for its labels
    ax.set_yticks(range(len(rows)), [name for name, _, _ in rows])
    for tick, (_, color, _) in zip(ax.get_yticklabels(), rows, strict=True):
        tick.set_color(color)
    unit = inst.units.time if inst.units and inst.units.time else None
    ax.set_xlabel(f"time ({unit})" if unit else "time", fontsize=fs + 1)
    ax.tick_params(labelsize=fs + 0.5)
    ax.grid(axis="x", color="#dddddd", linewidth=0.6)
    ax.set_axisbelow(True)
    ax.set_title(f"visits (dots) in their windows (bars); makespan {fmt_num(plan.makespan)}", fontsize=fs + 1)
