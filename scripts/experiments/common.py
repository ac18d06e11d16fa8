"""What every experiment of `make paper` shares: the configuration, small helpers, solving
with the plans kept, and the sections of the document."""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import multiprocessing
import os
import shutil
import statistics
import subprocess
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

SCRIPTS = Path(__file__).resolve().parents[1]
ROOT = SCRIPTS.parent
for _path in (SCRIPTS, ROOT):  # `peers` beside this package, `wamp_cli` from the checkout
    if str(_path) not in sys.path:
        sys.path.insert(0, str(_path))

SECTIONS = ("scaling", "tsp", "tsp-large", "vrptw", "application", "replan", "maze", "feedback", "astar", "turns")
STAGES = ("precompute", "sequencer", "timetable", "router")
TSPLIB = ROOT / "instances" / "tsplib"
TSPLIB_LARGE = ROOT / "instances" / "tsplib-large"
SOLOMON = ROOT / "instances" / "solomon"
PAPER_CMD = "make paper"  # = .venv/bin/python scripts/paper.py --jobs 1

import numpy as np  # noqa: E402

from wamp_cli.bench import (  # noqa: E402
    BenchParams,
    BenchRow,
    format_number,
    run_bench,
)


@dataclass(frozen=True)
class Config:
    quick: bool
    jobs: int
    time_limit: float
    out: Path
    fig_dir: Path
    work: Path
    peers: bool
    progress: bool
    sections: tuple[str, ...]
    # scaling
    scaling_per_point: int
    scaling_names: tuple[str, ...] | None
    scaling_surrogates: tuple[str, ...]
    # tsp
    tsp_names: tuple[str, ...] | None  # None: every TSPLIB instance of 40..105 cities
    tsp_seeds: tuple[int, ...]
    tsp_methods: tuple[str, ...]
    tsp_large_names: tuple[str, ...] | None  # None: every instance of instances/tsplib-large
    # vrptw
    vrptw_names: tuple[str, ...]
    # application (instances/application/ and instances/mission/)
    app_count: int
    mission_count: int | None  # None: every file of instances/mission/
    app_seeds: tuple[int, ...]
    # maze
    maze_count: int
    # astar
    astar_k: int
    astar_max_n: int
    astar_node_limit: int
    # turns (scripts/turns_bench.py)
    turns_sizes: tuple[int, ...]
    turns_count: int  # instances per size up to turns_bench.EXACT_UP_TO waypoints
    turns_long_count: int  # beyond it
    turns_search_seconds: float

    @property
    def command(self) -> str:
        """The command line that reproduces this run."""
        parts = [".venv/bin/python scripts/paper.py"]
        if self.quick:
            parts.append("--quick")
        parts.append(f"--jobs {self.jobs}")
        if not self.peers:
            parts.append("--no-peers")
        if self.sections != SECTIONS:
            parts.append("--sections " + ",".join(self.sections))
        return " ".join(parts)


# ============================================================================ small helpers


def rel(path: Path | str) -> str:
    p = Path(path).resolve()
    for base in (ROOT, Path.cwd().resolve()):
        try:
            return p.relative_to(base).as_posix()
        except ValueError:
            pass
    return str(path)


def log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def fmt(x: Any, spec: str = ".3g") -> str:
    """bench's number format, with the document's shorter default."""
    return format_number(x, spec)


def pm(mean: float, ci: float, spec: str = ".3g") -> str:
    if not math.isfinite(mean):
        return "-"
    return f"{mean:{spec}} ± {format_number(ci, '.2g')}"


def md_table(headers: Sequence[str], rows: Sequence[Sequence[Any]], right: Sequence[bool] | None = None) -> str:
    right = right or [i > 0 for i in range(len(headers))]
    out = ["| " + " | ".join(headers) + " |", "|" + "|".join("---:" if r else "---" for r in right) + "|"]
    for r in rows:
        out.append("| " + " | ".join(str(c) for c in r) + " |")
    return "\n".join(out)


def median(xs: Sequence[float]) -> float:
    xs = [x for x in xs if x is not None and math.isfinite(x)]
    return statistics.median(xs) if xs else math.nan


def quantiles(xs: Sequence[float]) -> tuple[float, float]:
    xs = sorted(x for x in xs if math.isfinite(x))
    if not xs:
        return math.nan, math.nan
    return float(np.percentile(xs, 25)), float(np.percentile(xs, 75))


def write_csv(path: Path, headers: Sequence[str], rows: Sequence[Sequence[Any]]) -> None:
    from wamp_cli.files import write_text_atomic

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(headers)
    for r in rows:
        w.writerow(["" if (isinstance(c, float) and not math.isfinite(c)) or c is None else c for c in r])
    write_text_atomic(path, buf.getvalue())


def save_figure(fig: Any, path: Path) -> None:
    from wamp_cli.files import write_bytes_atomic

    buf = io.BytesIO()
    try:
        fig.savefig(buf, format="png")
    finally:
        fig.clear()
    write_bytes_atomic(path, buf.getvalue())


def new_figure(w: float, h: float) -> Any:
    from matplotlib.figure import Figure

    return Figure(figsize=(w, h), dpi=110, layout="constrained")


def pmap(fn: Callable[[Any], Any], items: Sequence[Any], jobs: int) -> list[Any]:
    """`[fn(x) for x in items]`, in `jobs` spawned worker processes when jobs > 1."""
    items = list(items)
    if jobs <= 1 or len(items) <= 1:
        return [fn(x) for x in items]
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=min(jobs, len(items)), mp_context=ctx) as ex:
        return list(ex.map(fn, items))


def fresh_dir(path: Path) -> Path:
    if path.exists():
        shutil.rmtree(path)
    path.mkdir(parents=True)
    return path


def run_wamp(args: Sequence[str]) -> str:
    """Run the `wamp` command line (as `python -m wamp_cli`, same interpreter); its stdout."""
    proc = subprocess.run([sys.executable, "-m", "wamp_cli", *args], cwd=ROOT, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"wamp {' '.join(args)} failed ({proc.returncode}): {proc.stderr.strip()}")
    return proc.stdout


# ============================================================================ solving with plans kept


def instance_key(instance: Any) -> str:
    from wamp_cli.files import instance_to_data

    return hashlib.sha1(json.dumps(instance_to_data(instance), sort_keys=True).encode()).hexdigest()[:16]


def plan_file(plans: str | Path, instance: Any, surrogate: str, sequencer: str, seed: int) -> Path:
    return Path(plans) / f"{instance_key(instance)}-{sequencer}-{surrogate}-s{seed}.plan.json"


@dataclass(frozen=True)
class KeepPlans:
    """A `run_bench` solve function: `planner.solve`, writing each plan to `plans`."""

    plans: str
    sequencer: str = "auto"

    def __call__(self, instance: Any, *, surrogate: str, seed: int, time_limit: float, max_iterations: int | None) -> Any:
        from wamp_cli.files import plan_to_json, write_text_atomic
        from wamp_cli.planner import SolveParams, solve

        plan = solve(instance, SolveParams(surrogate=surrogate, sequencer=self.sequencer, seed=seed,
                                           time_limit=time_limit, max_iterations=max_iterations))
        write_text_atomic(plan_file(self.plans, instance, surrogate, self.sequencer, seed), plan_to_json(plan))
        return plan


@dataclass
class Solved:
    """One bench row with its plan (None when the solve raised) and its seed."""

    row: BenchRow
    plan: Any
    seed: int
    path: Path  # the instance file
    label: str = ""  # method shown in tables (surrogate, or "nn")


def bench(cfg: Config, folder: Path, surrogates: Sequence[str], seed: int, plans: Path,
          sequencer: str = "auto") -> list[Solved]:
    from wamp_cli.files import load_instance, load_plan

    plans.mkdir(parents=True, exist_ok=True)
    rows = run_bench(folder, BenchParams(jobs=cfg.jobs, time_limit=cfg.time_limit, surrogates=tuple(surrogates), seed=seed),
                     solve_fn=KeepPlans(str(plans), sequencer), progress=cfg.progress)
    out = []
    for r in rows:
        path = folder / r.instance
        plan = None
        if r.status != "error":
            pf = plan_file(plans, load_instance(path), r.surrogate, sequencer, seed)
            plan = load_plan(pf) if pf.exists() else None
        label = "nn" if sequencer == "nn" else r.surrogate
        out.append(Solved(replace(r, surrogate=label), plan, seed, path, label))
    return out


def copy_instances(paths: Sequence[Path], folder: Path) -> Path:
    fresh_dir(folder)
    for p in paths:
        shutil.copyfile(p, folder / p.name)
    return folder


def stage(plan: Any, *keys: str) -> Any:
    cur = (plan.stats or {}) if plan is not None else {}
    for k in ("stages", *keys):
        if not isinstance(cur, dict) or k not in cur:
            return None
        cur = cur[k]
    return cur


@dataclass
class Section:
    key: str
    title: str
    body: str = ""
    seconds: float = 0.0
    headline: dict[str, Any] = field(default_factory=dict)
    solved: list[tuple[str, Solved]] = field(default_factory=list)  # (set name, solve) for `feedback`


def fig_link(cfg: Config, name: str, alt: str) -> str:
    rel_dir = os.path.relpath(cfg.fig_dir.resolve(), cfg.out.resolve().parent)
    return f"![{alt}]({Path(rel_dir, name).as_posix()})"


def data_link(cfg: Config, name: str) -> str:
    rel_dir = os.path.relpath(cfg.fig_dir.resolve(), cfg.out.resolve().parent)
    return f"[`{name}`]({Path(rel_dir, name).as_posix()})"
