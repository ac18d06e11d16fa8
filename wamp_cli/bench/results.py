"""The bench's results file (`.csv` or `.json`) and the check of output paths."""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Sequence
from dataclasses import fields
from pathlib import Path
from typing import Any

from ..errors import UsageError
from .rows import BenchRow, GroupSummary

RESULTS_FORMAT = "wamp-bench/1"
PLOT_FORMATS = {".png": "png", ".svg": "svg"}
RESULT_FORMATS = (".csv", ".json")


def _csv_cell(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ""
    return str(v)


def check_outputs(out: str | Path | None, plot: str | Path | None) -> None:
    """UsageError/OutputError for a results file or picture that `write_results` or
    `plot_results` would refuse; `wamp bench` asks before its solves, not after them."""
    from ..files import check_output_path

    for path, formats, option in ((out, RESULT_FORMATS, "--out"), (plot, PLOT_FORMATS, "--plot")):
        if path is None:
            continue
        check_output_path(path)
        if Path(path).suffix.lower() not in formats:
            raise UsageError(f"{option}: {str(path)!r} must end in {' or '.join(formats)}")


def write_results(rows: Sequence[BenchRow], summaries: Sequence[GroupSummary], out: str | Path) -> None:
    """Rows as `.csv`, or rows and groups as `.json`; atomically. Other extensions: UsageError."""
    from ..files import write_text_atomic

    check_outputs(out, None)
    path = Path(out)
    ext = path.suffix.lower()
    if ext == ".csv":
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        names = [f.name for f in fields(BenchRow)]
        w.writerow(names)
        for r in rows:
            w.writerow([_csv_cell(getattr(r, n)) for n in names])
        text = buf.getvalue()
    else:
        doc = {
            "format": RESULTS_FORMAT,
            "rows": [r.to_dict() for r in rows],
            "groups": [s.to_dict() for s in summaries],
        }
        text = json.dumps(doc, indent=1, allow_nan=False) + "\n"
    write_text_atomic(path, text)
