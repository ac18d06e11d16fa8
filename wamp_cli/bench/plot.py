"""The bench's picture: the paper's Figure 3, mean time against mean cost per group."""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from pathlib import Path

from .discover import family_of, natural_key
from .results import PLOT_FORMATS, check_outputs
from .rows import GroupSummary
from .summary import size_key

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
    """Figure 3 of the paper: mean time vs mean cost per group, 95% error bars, size-ordered lines."""
    check_outputs(None, out)
    path = Path(out)
    ext = path.suffix.lower()
    import matplotlib
    from matplotlib.figure import Figure

    from ..files import write_bytes_atomic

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
        drawn = False
        labelled: set[str] = set()
        for sur in surrogates:
            pts = sorted(
                (s for s in items if s.surrogate == sur and math.isfinite(s.time_mean) and math.isfinite(s.cost_mean)),
                key=size_key,
            )
            if not pts:
                continue
            colour, marker = glyph[sur]
            ax.errorbar(
                [s.time_mean for s in pts],
                [s.cost_mean for s in pts],
                xerr=[_bar(s.time_ci) for s in pts],
                yerr=[_bar(s.cost_ci) for s in pts],
                fmt="-" + marker,
                color=colour,
                markersize=6,
                capsize=3,
                linewidth=1.2,
                elinewidth=0.9,
                label=sur,
            )
            for s in pts:
                if s.group not in labelled:  # once per group: the glyphs of one group sit together
                    labelled.add(s.group)
                    ax.annotate(s.group, (s.time_mean, s.cost_mean), xytext=(5, 5), textcoords="offset points", fontsize=7, color="0.25")
            drawn = True
        if drawn:
            ax.legend(title="surrogate", fontsize=8, title_fontsize=8)
            ax.set_xlim(left=0)  # a time is never negative, whatever the interval says
        else:
            ax.text(0.5, 0.5, "no valid complete plans", ha="center", va="center", transform=ax.transAxes)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("mean solve time (s)")
        ax.set_ylabel("mean cost (valid complete plans)")
        ax.grid(True, alpha=0.3)
    fig.suptitle("wamp bench: mean time and cost per group, 95% confidence intervals", fontsize=11)
    fmt = PLOT_FORMATS[ext]
    buf = io.BytesIO()
    try:
        with matplotlib.rc_context({"svg.hashsalt": "wamp"}):
            fig.savefig(buf, format=fmt, metadata={"Date": None} if fmt == "svg" else None)
    finally:
        fig.clear()
    write_bytes_atomic(path, buf.getvalue())


def _bar(ci: float) -> float:
    return ci if math.isfinite(ci) else 0.0
