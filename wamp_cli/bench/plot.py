"""The bench's picture: the paper's Figure 3, mean time against mean cost per group, as markers."""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from .discover import family_of, natural_key
from .results import PLOT_FORMATS, check_outputs
from .rows import GroupSummary
from .summary import size_key

if TYPE_CHECKING:
    from matplotlib.figure import Figure

_GLYPHS = {"min": ("tab:blue", "o"), "greedy": ("tab:orange", "s"), "lp": ("tab:green", "^")}
_MORE = [("tab:red", "D"), ("tab:purple", "v"), ("tab:brown", "P"), ("tab:pink", "X")]


def _panels(summaries: Sequence[GroupSummary]) -> list[tuple[str, list[GroupSummary]]]:
    by_family: dict[str, list[GroupSummary]] = {}
    for s in summaries:
        by_family.setdefault(family_of(s.group), []).append(s)
    panels, others = [], []
    for fam in sorted(by_family, key=natural_key):
        items = by_family[fam]
        if len({s.group for s in items}) >= 2:
            panels.append((f"groups {fam}", items))
        else:
            others.extend(items)
    if others:
        panels.append(("other groups" if panels else "", others))
    return panels


def plot_results(summaries: Sequence[GroupSummary], out: str | Path) -> None:
    """Write `bench_figure` as a `.png` or `.svg` picture, atomically."""
    check_outputs(None, out)
    path = Path(out)
    import matplotlib

    from ..files import write_bytes_atomic

    fig = bench_figure(summaries)
    fmt = PLOT_FORMATS[path.suffix.lower()]
    buf = io.BytesIO()
    try:
        with matplotlib.rc_context({"svg.hashsalt": "wamp"}):
            fig.savefig(buf, format=fmt, metadata={"Date": None} if fmt == "svg" else None)
    finally:
        fig.clear()
    write_bytes_atomic(path, buf.getvalue())


def bench_figure(summaries: Sequence[GroupSummary]) -> Figure:
    """Figure 3 of the paper: mean time against mean cost, one marker per group and surrogate
    with 95% error bars, one panel per family of groups.

    Groups are different instances, so nothing joins one group's marker to another's; a faint
    line joins the markers of one group across surrogates (the same instances, solved in
    different ways), so that what a surrogate changes is seen at a glance.
    """
    from matplotlib.figure import Figure

    panels = _panels(summaries) or [("", [])]
    cols = min(3, len(panels))
    nrows = math.ceil(len(panels) / cols)
    fig = Figure(figsize=(5.2 * cols, 4.2 * nrows), dpi=120, layout="constrained")
    surrogates: list[str] = []
    for s in summaries:
        if s.surrogate not in surrogates:
            surrogates.append(s.surrogate)
    spare = iter(_MORE * (1 + len(surrogates)))
    glyph = {s: _GLYPHS.get(s) or next(spare) for s in surrogates}
    for k, (title, items) in enumerate(panels):
        ax = fig.add_subplot(nrows, cols, k + 1)
        plotted = sorted(
            (s for s in items if math.isfinite(s.time_mean) and math.isfinite(s.cost_mean)),
            key=lambda s: (size_key(s), surrogates.index(s.surrogate)),
        )
        by_group: dict[str, list[GroupSummary]] = {}
        for s in plotted:
            by_group.setdefault(s.group, []).append(s)
        for group, pts in by_group.items():
            if len(pts) >= 2:
                ax.plot([s.time_mean for s in pts], [s.cost_mean for s in pts], "-", color="0.6",
                        linewidth=0.8, zorder=1)  # fmt: skip
            first = pts[0]
            ax.annotate(group, (first.time_mean, first.cost_mean), xytext=(5, 5), textcoords="offset points",
                        fontsize=7, color="0.25")  # fmt: skip
        for sur in surrogates:
            pts = [s for s in plotted if s.surrogate == sur]
            if not pts:
                continue
            colour, marker = glyph[sur]
            ax.errorbar(
                [s.time_mean for s in pts],
                [s.cost_mean for s in pts],
                xerr=[_bar(s.time_ci) for s in pts],
                yerr=[_bar(s.cost_ci) for s in pts],
                fmt=marker,
                linestyle="none",
                color=colour,
                markersize=6,
                capsize=3,
                elinewidth=0.9,
                label=sur,
                zorder=2,
            )
        if plotted:
            ax.legend(title="surrogate", fontsize=8, title_fontsize=8)
            ax.set_xlim(left=0)  # a time is never negative, whatever the interval says
        else:
            ax.text(0.5, 0.5, "no valid complete plans", ha="center", va="center", transform=ax.transAxes)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("mean solve time (s)")
        ax.set_ylabel("mean cost (valid complete plans)")
        ax.grid(True, alpha=0.3)
    title = "wamp bench: mean time and cost per group, 95% confidence intervals"
    fig.suptitle(title if cols > 1 else title.replace(", ", ",\n", 1), fontsize=11)  # one panel is narrow
    return fig


def _bar(ci: float) -> float:
    return ci if math.isfinite(ci) else 0.0
