"""`make paper`: the experiments of Kiesel et al. (2012), "Evaluation", as one command.

Writes `docs/results.md` and, under `docs/results/`, every figure (PNG) and the raw numbers
behind each table (CSV). Every table and figure says the command and the seeds that made it.

    .venv/bin/python scripts/paper.py [--quick] [--jobs N] [--sections scaling,tsp,...]
        [--no-peers] [--out docs/results.md] [--fig-dir docs/results] [--work out/paper]

Sections (paper section in brackets):

- `scaling`     waypoint and vehicle scaling for the min, greedy and lp surrogates [Scaling
                Behavior, Figure 3 left and centre]
- `tsp`         the sequencer against optimal TSPLIB tours, min / greedy / nearest neighbour
                [Evaluating the Scheduler, Figure 3 right]
- `vrptw`       the m-VRPTW reduction of Solomon instances beside OR-Tools and PyVRP (the
                optional `bench` extra; see scripts/peers.py) [Relations to Other Problems]
- `application` the application set: mean, median and worst solve time [Application]
- `maze`        the router on mazes: pictures and each leg against the cheapest grid path
                [Evaluating the Router, Figure 1d]
- `feedback`    how often routing failed and fed back; final objective against the
                sequencer's surrogate estimate [When Routing Fails]; uses the plans of the
                sections above that ran in the same invocation
- `astar`       the unified A* baseline's failure rate for 1..6 waypoints beside the planner
                [A Single Unified A* Search, Figure 1c]

`--quick` runs tiny subsets with a 0.5 s time limit (for development and tests/test_paper.py);
its numbers mean nothing. `--jobs N` solves in N worker processes (timings are then only
comparable between runs with the same N). Plans and generated instances go to `--work`.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import io
import json
import math
import multiprocessing
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field, replace
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from wamp_cli.bench import (  # noqa: E402
    BenchParams,
    BenchRow,
    _fmt,
    collect_instances,
    mean_ci,
    plot_results,
    run_bench,
    summarize,
    write_results,
)

SECTIONS = ("scaling", "tsp", "vrptw", "application", "maze", "feedback", "astar")
STAGES = ("precompute", "sequencer", "timetable", "router")
TSPLIB = ROOT / "instances" / "tsplib"
SOLOMON = ROOT / "instances" / "solomon"
PAPER_CMD = "make paper"  # = .venv/bin/python scripts/paper.py --jobs 1


# ============================================================================ configuration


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
    # vrptw
    vrptw_names: tuple[str, ...]
    # application
    app_count: int
    app_seeds: tuple[int, ...]
    # maze
    maze_count: int
    # astar
    astar_k: int
    astar_max_n: int
    astar_node_limit: int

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


def make_config(args: argparse.Namespace) -> Config:
    sections = tuple(s for s in SECTIONS if s in set(args.sections.split(","))) if args.sections else SECTIONS
    unknown = set(args.sections.split(",")) - set(SECTIONS) if args.sections else set()
    if unknown:
        raise SystemExit(f"--sections: unknown {', '.join(sorted(unknown))}; choose from {', '.join(SECTIONS)}")
    common = dict(
        quick=args.quick, jobs=args.jobs, out=Path(args.out).resolve(), fig_dir=Path(args.fig_dir).resolve(),
        work=Path(args.work).resolve(), peers=not args.no_peers, progress=not args.no_progress, sections=sections,
    )
    if args.quick:
        return Config(
            **common, time_limit=0.5,
            scaling_per_point=1, scaling_names=("wp10-v4-s0", "wp20-v4-s0"),
            scaling_surrogates=("greedy",),
            tsp_names=("eil51",), tsp_seeds=(0,), tsp_methods=("greedy", "nn"),
            vrptw_names=("R101",),
            app_count=1, app_seeds=(0,),
            maze_count=1,
            astar_k=1, astar_max_n=2, astar_node_limit=20_000,
        )
    return Config(
        **common, time_limit=10.0,
        scaling_per_point=5, scaling_names=None, scaling_surrogates=("min", "greedy", "lp"),
        tsp_names=None, tsp_seeds=(0, 1), tsp_methods=("min", "greedy", "nn"),
        vrptw_names=("C101", "C201", "R101", "R201", "RC101", "RC201"),
        app_count=10, app_seeds=(0, 1, 2),
        maze_count=3,
        astar_k=10, astar_max_n=6, astar_node_limit=200_000,
    )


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
    return _fmt(x, spec)


def pm(mean: float, ci: float, spec: str = ".3g") -> str:
    if not math.isfinite(mean):
        return "-"
    return f"{mean:{spec}} ± {_fmt(ci, '.2g')}"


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
    sequencer: str = "tabu"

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
          sequencer: str = "tabu") -> list[Solved]:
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


# ============================================================================ sections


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


# ---------------------------------------------------------------------------- scaling


def scaling_paths(cfg: Config) -> list[Path]:
    folder = ROOT / "instances" / "scaling"
    paths = collect_instances(folder)
    if cfg.scaling_names is not None:
        return [p for p in paths if p.stem in cfg.scaling_names]
    keep = []
    for p in paths:
        seed = int(p.stem.rsplit("-s", 1)[1])
        if seed < cfg.scaling_per_point:
            keep.append(p)
    return keep


def sec_scaling(cfg: Config) -> Section:
    sec = Section("scaling", "Scaling: waypoints and vehicles (paper, Figure 3 left and centre)")
    paths = scaling_paths(cfg)
    folder = copy_instances(paths, cfg.work / "scaling" / "instances")
    solved = bench(cfg, folder, cfg.scaling_surrogates, 0, cfg.work / "scaling" / "plans")
    rows = [s.row for s in solved]
    summ = summarize(rows)
    write_results(rows, summ, cfg.fig_dir / "scaling.csv")
    plot_results(summ, cfg.fig_dir / "scaling.png")
    sec.solved = [("scaling", s) for s in solved]

    full = len(paths) == len(collect_instances(ROOT / "instances" / "scaling"))
    surr = " ".join(f"--surrogate {s}" for s in cfg.scaling_surrogates)
    cmd = f"wamp bench instances/scaling {surr} --time-limit {cfg.time_limit:g} --seed 0 --jobs {cfg.jobs}"
    table = []
    for s in summ:
        table.append([s.group, s.surrogate, s.n, pm(s.time_mean, s.time_ci, ".2f"), pm(s.cost_mean, s.cost_ci, ".4g"),
                      f"{s.complete}/{s.n}", s.not_valid])
    times = {}
    for sur in cfg.scaling_surrogates:
        ts = [r.seconds for r in rows if r.surrogate == sur and math.isfinite(r.seconds)]
        times[sur] = (max(ts) if ts else math.nan, sum(t > cfg.time_limit for t in ts))
    complete = sum(r.valid and r.status == "complete" for r in rows)
    sec.headline = {"complete": complete, "rows": len(rows), "worst": times}
    worst = "; ".join(f"{k}: slowest {fmt(v[0], '.2f')} s, {v[1]} over the limit" for k, v in times.items())
    sec.body = f"""
Instances: `instances/scaling/` ({len(paths)} files: {"all of them" if full else ", ".join(p.stem for p in paths)}),
written by `wamp generate scaling -o instances/scaling --count 5 --seed 0` (seeds in
`instances/README.md`): `wpN-v4-sI` has N = 10/20/30/40 waypoints and 4 vehicles, `vN-wp20-sI`
N = 1/2/4/8/16 vehicles and 20 waypoints, {cfg.scaling_per_point if cfg.scaling_names is None else 1} instance(s) per point.
Each instance is solved once per surrogate with planner seed 0 and a {cfg.time_limit:g} s time limit;
every plan is checked by the validator.

Command (the same rows as this section{"" if full else ", on the subset above"}): `{cmd}`.
Rows: {data_link(cfg, "scaling.csv")}.

Means with 95% confidence half-widths (Student's t over the instances of a point; cost over
valid complete plans only). {complete}/{len(rows)} plans are valid and complete. {worst}.

{md_table(["group", "surrogate", "n", "mean time (s)", "mean cost", "complete", "not valid"], table)}

{fig_link(cfg, "scaling.png", "Mean time against mean cost per group, 95% intervals")}

*Figure: mean solve time against mean cost, one glyph per point and surrogate, 95% intervals
both ways, lines through the points in size order (the paper's Figure 3, left and centre).
Made by `plot_results` from the rows above.*
"""
    return sec


# ---------------------------------------------------------------------------- tsp


def tsp_names(cfg: Config) -> list[str]:
    from wamp_cli.generate import read_optima, read_tsplib

    if cfg.tsp_names is not None:
        return list(cfg.tsp_names)
    names = []
    for name in read_optima(TSPLIB / "optima.csv"):
        _, coords, _ = read_tsplib(TSPLIB / f"{name}.tsp")
        if 40 <= len(coords) <= 105:
            names.append(name)
    return names


def tsp_optimum(name: str) -> tuple[float, bool]:
    """(optimal tour length, exact): the optimal tour's Euclidean length, else optima.csv (rounded edges)."""
    from wamp_cli.generate import read_optima, read_tour, read_tsplib, tour_length

    tour = TSPLIB / "opt_tours" / f"{name}.opt.tour"
    if tour.exists():
        _, coords, _ = read_tsplib(TSPLIB / f"{name}.tsp")
        return tour_length(coords, read_tour(tour)), True
    return read_optima(TSPLIB / "optima.csv")[name], False


def closed_tour_length(plan: Any) -> float:
    """Euclidean length of the plan's visiting order: start, the cities, back (the `return` waypoint)."""
    inst = plan.instance
    centre = {w.id: w.center for w in inst.waypoints}
    pts = [inst.vehicles[0].start] + [centre[v.waypoint] for v in plan.vehicles[0].visits]
    return float(sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(pts, pts[1:], strict=False)))


def sec_tsp(cfg: Config) -> Section:
    from wamp_cli.generate import read_tsplib

    sec = Section("tsp", "The sequencer against optimal TSP tours (paper, Figure 3 right)")
    names = tsp_names(cfg)
    folder = fresh_dir(cfg.work / "tsp" / "instances")
    files = [f"instances/tsplib/{n}.tsp" for n in names]
    gen_cmd = f"wamp generate tsp {' '.join(files)} -o DIR"
    run_wamp(["generate", "tsp", *files, "-o", str(folder)])
    same = all((folder / f"{n}.yaml").read_bytes() == (ROOT / "instances" / "tsp" / f"{n}.yaml").read_bytes()
               for n in names if (ROOT / "instances" / "tsp" / f"{n}.yaml").exists())
    plans = cfg.work / "tsp" / "plans"
    solved: list[Solved] = []
    tabu = tuple(m for m in cfg.tsp_methods if m != "nn")
    for seed in cfg.tsp_seeds:
        if tabu:
            solved += bench(cfg, folder, tabu, seed, plans)
    if "nn" in cfg.tsp_methods:  # deterministic: one run
        solved += bench(cfg, folder, ("min",), 0, plans, sequencer="nn")
    sec.solved = [("tsp", s) for s in solved]

    opt = {n: tsp_optimum(n) for n in names}
    cities = {n: len(read_tsplib(TSPLIB / f"{n}.tsp")[1]) for n in names}
    records = []  # name, method, seed, status, flown ratio, tour ratio, seconds
    for s in solved:
        n = s.path.stem
        o, _ = opt[n]
        ok = s.row.valid and s.row.status == "complete"
        flown = s.row.cost / o if ok else math.nan
        tour = closed_tour_length(s.plan) / o if ok and s.plan is not None else math.nan
        records.append((n, s.label, s.seed, s.row.status if s.row.valid else "invalid", flown, tour, s.row.seconds))
    write_csv(cfg.fig_dir / "tsp.csv", ["instance", "method", "seed", "status", "flown_over_optimal",
                                        "tour_over_optimal", "seconds"], records)
    methods = [m for m in cfg.tsp_methods]
    table = []
    for n in names:
        o, exact = opt[n]
        line = [n, cities[n], f"{o:.1f}" + ("" if exact else " *")]
        for m in methods:
            rs = [r for r in records if r[0] == n and r[1] == m]
            fl = median([r[4] for r in rs])
            tr = median([r[5] for r in rs])
            sec_ = median([r[6] for r in rs])
            bad = sum(r[3] != "complete" for r in rs)
            line.append(f"{fmt(fl, '.4f')} / {fmt(tr, '.4f')} ({fmt(sec_, '.1f')} s)" + (f" {bad} not complete" if bad else ""))
        table.append(line)
    overall = {}
    for m in methods:
        fl = [r[4] for r in records if r[1] == m]
        tr = [r[5] for r in records if r[1] == m]
        q1, q3 = quantiles(fl)
        overall[m] = {"median": median(fl), "q1": q1, "q3": q3, "max": max((x for x in fl if math.isfinite(x)), default=math.nan),
                      "tour_median": median(tr), "n": len(fl), "within5": sum(x <= 1.05 for x in fl if math.isfinite(x)),
                      "complete": sum(math.isfinite(x) for x in fl), "seconds": median([r[6] for r in records if r[1] == m])}
    sec.headline = overall
    tsp_box(cfg, records, names, cities, methods)
    summary = md_table(
        ["method", "runs", "median flown / optimal", "IQR", "worst", "median tour / optimal", "runs within 5%", "median s"],
        [[m, f"{v['complete']}/{v['n']}", fmt(v["median"], ".4f"), f"{fmt(v['q1'], '.4f')}-{fmt(v['q3'], '.4f')}",
          fmt(v["max"], ".4f"), fmt(v["tour_median"], ".4f"), f"{v['within5']}/{v['n']}", fmt(v["seconds"], ".1f")]
         for m, v in overall.items()],
    )
    target = "; ".join(f"{m}: median {fmt(v['median'], '.4f')} ({'within' if v['median'] <= 1.05 else 'NOT within'} 5%)"
                       for m, v in overall.items() if m != "nn" and math.isfinite(v["median"]))
    seeds = ", ".join(map(str, cfg.tsp_seeds))
    sec.body = f"""
Instances: the {len(names)} TSPLIB instances of 40 to 105 cities in `instances/tsplib/`
({", ".join(names)}), converted by `{gen_cmd}` (one vehicle, speed 1, turn radius 1e-3 x the
map side, uniform cost 1, a `return` waypoint on the first city forced last: a closed tour).
{"The converted files are byte-identical to `instances/tsp/`." if same else "NOTE: the converted files differ from `instances/tsp/`."}
Methods: the tabu sequencer with the `min` and `greedy` surrogates (planner seeds {seeds}), and
the nearest-neighbour baseline (`--sequencer nn`, deterministic, one run), all through the whole
planner with the default {cfg.time_limit:g} s time limit. Per run:
`wamp solve instances/tsp/NAME.yaml --surrogate S --seed SEED --time-limit {cfg.time_limit:g}`
(`--sequencer nn` for the baseline). Rows: {data_link(cfg, "tsp.csv")}.

*Optimal* is the Euclidean length of TSPLIB's optimal tour (`opt_tours/`); for the instances
marked * TSPLIB ships no tour and it is `optima.csv`'s value, which rounds every edge to an
integer (so that ratio is off by up to a few 0.01%). *flown / optimal* is the plan's cost (the
length flown, turns included) over the optimum; *tour / optimal* is the straight-line length
of the plan's visiting order over the optimum (the sequencer's quality without the turns).
Each cell: median flown / median tour ratio (median seconds) over the runs.

{md_table(["instance", "cities", "optimal", *[f"{m}: flown / tour (s)" for m in methods]], table)}

Over all runs ({len(names)} instances x seeds):

{summary}

Target (median within 5% of optimal at the default time limit): {target or "-"}.
The paper's sequencer was about 20% above optimal.

{fig_link(cfg, "tsp.png", "Box plots of the ratio to optimal")}

*Figure: flown cost over the optimal tour, per method and size class (boxes: quartiles and
median; whiskers: min and max; as the paper's Figure 3 right). Data: `tsp.csv`.*
"""
    return sec


def tsp_box(cfg: Config, records: list[tuple], names: list[str], cities: dict[str, int], methods: list[str]) -> None:
    fig = new_figure(7.5, 4.2)
    ax = fig.add_subplot(1, 1, 1)
    small = [n for n in names if cities[n] < 90]
    large = [n for n in names if cities[n] >= 90]
    data, labels = [], []
    for group, members in ((f"{min((cities[n] for n in small), default=0)}-{max((cities[n] for n in small), default=0)}", small),
                           (f"{min((cities[n] for n in large), default=0)}-{max((cities[n] for n in large), default=0)}", large)):
        if not members:
            continue
        for m in methods:
            vals = [r[4] for r in records if r[1] == m and r[0] in members and math.isfinite(r[4])]
            data.append(vals or [math.nan])
            labels.append(f"{m}\n{group} cities")
    ax.boxplot(data, whis=(0, 100))
    ax.set_xticks(range(1, len(labels) + 1), labels, fontsize=8)
    ax.axhline(1.0, color="0.5", lw=0.8)
    ax.axhline(1.05, color="tab:red", lw=0.8, ls="--", label="5% over optimal")
    ax.set_ylabel("flown cost / optimal tour")
    ax.legend(fontsize=8)
    ax.grid(True, axis="y", alpha=0.3)
    ax.set_title("Sequencer on TSPLIB (min, greedy: tabu search; nn: nearest neighbour)", fontsize=10)
    save_figure(fig, cfg.fig_dir / "tsp.png")


# ---------------------------------------------------------------------------- vrptw


def shifted_vrptw(inst: Any) -> Any:
    """The instance moved by the generator's margin (5% of the larger extent) in x and y, the map
    grown by it on each side: no customer on the map's edge (see docs/results.md, the m-VRPTW
    section). Distances, windows and the objective are unchanged."""
    from wamp_cli.model import Instance

    xs = [w.center[0] for w in inst.waypoints] + [inst.vehicles[0].start[0]]
    ys = [w.center[1] for w in inst.waypoints] + [inst.vehicles[0].start[1]]
    m = float(math.ceil(0.05 * max(max(xs) - min(xs), max(ys) - min(ys), 1.0)))
    vs = tuple(v.model_copy(update={"start": (v.start[0] + m, v.start[1] + m)}) for v in inst.vehicles)
    ws = tuple(w.model_copy(update={"center": (w.center[0] + m, w.center[1] + m)}) for w in inst.waypoints)
    name = (inst.name or "").rstrip(")") + f"; shifted by [{m:g}, {m:g}] so that no customer is on the map's edge)"
    data = inst.model_copy(update={"vehicles": vs, "waypoints": ws, "size": (inst.size[0] + 2 * m, inst.size[1] + 2 * m),
                                   "name": name}).model_dump(mode="json", by_alias=True)
    return Instance.model_validate(data)


def peer_task(args: tuple[str, str, float, int, str]) -> dict[str, Any]:
    """Run one peer on one instance, score its routes (point to point) and fly them with WAMP."""
    import peers

    from wamp_cli.files import load_instance, plan_to_json, write_text_atomic

    path, solver, time_limit, seed, plans = args
    inst = load_instance(path)
    prob = peers.from_instance(inst)
    fn = peers.solve_ortools if solver == "ortools" else peers.solve_pyvrp
    try:
        res = fn(prob, time_limit, seed)
    except Exception as exc:  # report, never fake
        return {"solver": solver, "version": "-", "status": "error", "message": f"{type(exc).__name__}: {exc}"}
    out: dict[str, Any] = {"solver": res.solver, "version": res.version, "status": res.status, "message": res.message,
                           "seconds": res.seconds}
    if res.status != "solved":
        return out
    ev = peers.evaluate(prob, res.routes)
    out.update(point=ev.objective if ev.feasible else math.nan, distance=ev.distance, used=ev.used_vehicles,
               feasible=ev.feasible, late=len(ev.late), missing=len(ev.missing))
    t0 = time.perf_counter()
    plan, why = peers.fly(inst, res.routes, time_limit)
    out["fly_seconds"] = time.perf_counter() - t0
    out["flown"] = plan.objective if plan is not None else math.nan
    out["fly_note"] = why
    if plan is not None:
        write_text_atomic(Path(plans) / f"{Path(path).stem}-{solver}-flown.plan.json", plan_to_json(plan))
    return out


def sec_vrptw(cfg: Config) -> Section:
    import peers

    from wamp_cli.files import load_instance
    from wamp_cli.generate import read_best_known
    from wamp_cli.generate._common import instance_yaml

    sec = Section("vrptw", "m-VRPTW: Solomon instances beside OR-Tools and PyVRP")
    best = read_best_known(SOLOMON / "best_known.csv")
    raw = fresh_dir(cfg.work / "vrptw" / "generated")
    folder = fresh_dir(cfg.work / "vrptw" / "instances")
    plans = cfg.work / "vrptw" / "plans"
    fresh_dir(plans)
    gen_cmds, files = [], []
    edge: dict[str, list[str]] = {}
    for name in cfg.vrptw_names:
        m = best[name][0]
        run_wamp(["generate", "vrptw", f"instances/solomon/{name}.txt", "-o", str(raw), "--vehicles", str(m)])
        gen_cmds.append(f"wamp generate vrptw instances/solomon/{name}.txt -o DIR --vehicles {m}")
        inst = load_instance(raw / f"{name}-m{m}.yaml")
        edge[name] = [w.id for w in inst.waypoints
                      if min(w.center[0], w.center[1]) <= 0.0 or w.center[0] >= inst.size[0] or w.center[1] >= inst.size[1]]
        if edge[name]:  # a generator that leaves customers on the map's edge: move them inside
            (folder / f"{name}-m{m}.yaml").write_text(instance_yaml(shifted_vrptw(inst)), encoding="utf-8")
        else:  # as written by `wamp generate vrptw`
            shutil.copyfile(raw / f"{name}-m{m}.yaml", folder / f"{name}-m{m}.yaml")
        files.append(folder / f"{name}-m{m}.yaml")
    solved = bench(cfg, folder, ("greedy",), 0, plans)
    sec.solved = [("vrptw", s) for s in solved]
    by_name = {s.path.stem: s for s in solved}

    peer_rows: dict[tuple[str, str], dict[str, Any]] = {}
    have = {"ortools": peers.ortools_version(), "pyvrp": peers.pyvrp_version()}
    if cfg.peers:
        tasks = [(str(f), s, cfg.time_limit, 0, str(plans)) for f in files for s in ("ortools", "pyvrp") if have[s]]
        for t, r in zip(tasks, pmap(peer_task, tasks, cfg.jobs), strict=True):
            peer_rows[(Path(t[0]).stem, t[1])] = r

    records, table = [], []
    ratios: dict[str, list[float]] = {"ortools": [], "pyvrp": []}  # WAMP / peer, both flown
    point_ratios: dict[str, list[float]] = {"ortools": [], "pyvrp": []}  # WAMP flown / peer point
    for f in files:
        stem = f.stem
        name = stem.split("-m")[0]
        s = by_name[stem]
        inst = load_instance(f)
        prob = peers.from_instance(inst)
        wamp_point = math.nan
        if s.plan is not None:
            idx = {w.id: k for k, w in enumerate(inst.waypoints)}
            routes = [[idx[v.waypoint] for v in vp.visits] for vp in s.plan.vehicles]
            ev = peers.evaluate(prob, routes)
            wamp_point = ev.objective if not ev.late and not ev.repeated else math.nan
        ok = s.row.valid and s.row.status == "complete"
        wamp_cell = f"{s.row.objective:.1f}" if ok else f"{s.row.status}, {s.row.unassigned} unassigned ({fmt(s.row.objective, '.1f')})"
        used = sum(1 for vp in s.plan.vehicles if vp.visits) if s.plan is not None else 0
        line = [name, prob.vehicles, wamp_cell, f"{used}", fmt(wamp_point, ".1f"), f"{s.row.seconds:.1f}"]
        rec = [name, prob.vehicles, s.row.status, s.row.valid, s.row.objective, wamp_point, s.row.seconds]
        for solver in ("ortools", "pyvrp"):
            r = peer_rows.get((stem, solver))
            if r is None:
                line += ["not run" if have[solver] else "not installed", "-"]
                rec += [None, None, None]
                continue
            if r["status"] != "solved":
                line += [f"{r['status']}: {r.get('message', '')}", "-"]
                rec += [None, None, r.get("seconds")]
                continue
            flown = fmt(r["flown"], ".1f") if math.isfinite(r["flown"]) else ("not flyable †" if "infeasible" in r["fly_note"] else r["fly_note"])
            line += [f"{fmt(r['point'], '.1f')} ({r['used']} veh.)", flown]
            rec += [r["point"], r["flown"], r["seconds"]]
            if ok and math.isfinite(r["flown"]):
                ratios[solver].append(s.row.objective / r["flown"])
            if ok and math.isfinite(r["point"]):
                point_ratios[solver].append(s.row.objective / r["point"])
        line.append(f"{best[name][0]} / {best[name][1]:.1f}")
        table.append(line)
        records.append(rec)
    write_csv(cfg.fig_dir / "vrptw.csv", ["instance", "vehicles", "wamp_status", "wamp_valid", "wamp_objective",
                                          "wamp_order_point_objective", "wamp_seconds", "ortools_point", "ortools_flown",
                                          "ortools_seconds", "pyvrp_point", "pyvrp_flown", "pyvrp_seconds"], records)
    vrptw_figure(cfg, records)
    sec.headline = {"ratios": ratios, "point_ratios": point_ratios, "records": records, "have": have, "peers": cfg.peers}

    versions = ", ".join(f"{'OR-Tools' if k == 'ortools' else 'PyVRP'} {v}" for k, v in have.items() if v)
    missing = [k for k, v in have.items() if not v]
    peer_note = ""
    if not cfg.peers:
        peer_note = "\n**The peers were not run (`--no-peers`).**\n"
    elif missing:
        peer_note = f"\n**Not installed, so not run: {', '.join(missing)}** (`pip install -e '.[bench]'`).\n"
    edge_note = "; ".join(f"{n}: {', '.join(ids)}" for n, ids in edge.items() if ids)
    if edge_note:
        shift_text = f"""Then, in the files where the generator left customers on the map's edge ({edge_note}),
every point is moved by the generator's margin (5% of the larger extent, rounded up) in x and y
and the map grown by it on each side (`shifted_vrptw` in `scripts/paper.py`): a radius-0
waypoint on the edge can only be passed tangentially, and the router finds no flyable leg to
it. The shift changes no distance, window or objective."""
    else:
        shift_text = """The files are used as written (no customer lies on the map's edge; the
generator keeps every customer a margin inside)."""
    rsum = []
    for k in ("ortools", "pyvrp"):
        peer = "OR-Tools" if k == "ortools" else "PyVRP"
        for what, v in (("the peer's own point-to-point objective", point_ratios[k]), ("the peer's routes flown by WAMP", ratios[k])):
            if v:
                rsum.append(f"- WAMP / {peer}, against {what} ({len(v)} instances where WAMP is complete): "
                            f"median {median(v):.3f}, range {min(v):.3f}-{max(v):.3f}")
    if cfg.peers and not any(point_ratios.values()):
        rsum.append("- No instance where both WAMP's plan is complete and a peer solved it.")
    sec.body = f"""
Instances: {", ".join(cfg.vrptw_names)} from `instances/solomon/`, each converted with the
fleet size M of its best-known solution (`instances/solomon/best_known.csv`):
{"; ".join(f"`{c}`" for c in gen_cmds)}.
{shift_text}

The problem (identical for all three, read from the WAMP instance by `scripts/peers.py`):
M vehicles leave the depot at time 0, speed 1; open routes (no return); no capacities, no
service times; each window bounds the arrival, waiting is allowed; the objective is the
instance's, cost + 0 x makespan with cost rate 1, i.e. **the length flown up to each vehicle's
last visit, loitering included = the sum over vehicles of the last visit's time** (not the
travelled distance of the classic VRPTW). OR-Tools minimises the span of a time dimension whose
start is fixed at 0 (guided local search from parallel cheapest insertion); PyVRP minimises route
duration with the start window [0, 0] (unit duration cost 1, distance cost 0). Both get the same
{cfg.time_limit:g} s time limit as WAMP (`wamp solve FILE --time-limit {cfg.time_limit:g} --seed 0`,
greedy surrogate) and seed 0; {versions or "no peer installed"}.
{peer_note}
Columns: *WAMP* is the validated plan's objective (flown with the turn radius); *WAMP order,
point* the same visiting order scored point to point (straight lines, instant turns), as the
peers score theirs; *point* is a peer's own solution scored that way (a lower bound on what can
be flown); *flown* is that solution's routes flown by WAMP's own timetable and router without
reordering (`peers.fly`, validated): the peer's objective under WAMP's definition. The
best-known column (vehicles / distance, with capacities, service times and the return to the
depot) is context only, not a bound. Rows: {data_link(cfg, "vrptw.csv")}.

{md_table(["instance", "M", "WAMP", "WAMP vehicles used", "WAMP order, point", "WAMP s",
           "OR-Tools point", "OR-Tools flown", "PyVRP point", "PyVRP flown", "best known"], table)}

† WAMP's timetable finds no times for that visiting order once the legs' flyable durations
(turns at the customers with the instance's turn radius, learnt from the router) replace the
straight-line ones: the peer's solution misses a window by the few hundredths that turning
costs, so it is not a solution of the WAMP instance as it stands.

WAMP stopped after {fmt(median([by_name[f.stem].row.seconds for f in files]), '.1f')} s (median) of its {cfg.time_limit:g} s: its sequencer
ends on its stall rule (no new incumbent for a while); the peers use the whole limit.

Ratios (> 1: WAMP's plan costs more; against the point objective the ratio favours the peer,
whose routes would cost at least that much when flown):

{chr(10).join(rsum) or "No peer comparison (peers not run)."}

{fig_link(cfg, "vrptw.png", "Objectives relative to the best peer")}

*Figure: each objective over the best peer's point-to-point objective on that instance (lower
is better; a missing bar: no such number, e.g. an incomplete WAMP plan or routes WAMP could not
fly). Data: `vrptw.csv`.*
"""
    return sec


def vrptw_figure(cfg: Config, records: list[list[Any]]) -> None:
    fig = new_figure(7.5, 3.8)
    ax = fig.add_subplot(1, 1, 1)
    names = [r[0] for r in records]
    series = [("WAMP (flown)", 4, "tab:blue"), ("OR-Tools point", 7, "tab:orange"), ("OR-Tools flown", 8, "tab:red"),
              ("PyVRP point", 10, "tab:green"), ("PyVRP flown", 11, "tab:olive")]
    width = 0.16
    for k, (label, col, colour) in enumerate(series):
        vals = []
        for r in records:
            ref = min((x for x in (r[7], r[10]) if x is not None and math.isfinite(x)), default=math.nan)
            v = r[col]
            ok = v is not None and math.isfinite(v) and (col != 4 or (r[2] == "complete" and r[3]))
            vals.append(v / ref if ok and math.isfinite(ref) else 0.0)
        ax.bar(np.arange(len(names)) + (k - 2) * width, vals, width, label=label, color=colour)
    ax.axhline(1.0, color="0.4", lw=0.8)
    ax.set_xticks(range(len(names)), names)
    ax.set_ylabel("objective / best peer (point)")
    ax.legend(fontsize=7, ncols=3)
    ax.grid(True, axis="y", alpha=0.3)
    ax.set_title("m-VRPTW (open, uncapacitated, no service): lower is better; 0 = none", fontsize=10)
    save_figure(fig, cfg.fig_dir / "vrptw.png")


# ---------------------------------------------------------------------------- application


def sec_application(cfg: Config) -> Section:
    sec = Section("application", "The application set (paper, \"Application\")")
    all_paths = collect_instances(ROOT / "instances" / "application")
    paths = all_paths[: cfg.app_count]
    folder = copy_instances(paths, cfg.work / "application" / "instances")
    plans = cfg.work / "application" / "plans"
    solved: list[Solved] = []
    for seed in cfg.app_seeds:
        solved += bench(cfg, folder, ("greedy",), seed, plans)
    sec.solved = [("application", s) for s in solved]
    rows = [s.row for s in solved]
    secs = [r.seconds for r in rows if math.isfinite(r.seconds)]
    valid = sum(r.valid for r in rows)
    complete = sum(r.valid and r.status == "complete" for r in rows)
    stage_med = {st: median([getattr(r, f"{st}_s") for r in rows]) for st in STAGES}
    per = []
    for p in paths:
        rs = [s for s in solved if s.path.name == p.name]
        per.append([p.stem, fmt(median([s.row.seconds for s in rs]), ".2f"), fmt(max(s.row.seconds for s in rs), ".2f"),
                    *[fmt(median([getattr(s.row, f"{st}_s") for s in rs]), ".2f") for st in STAGES],
                    fmt(median([s.row.cost for s in rs if s.row.valid and s.row.status == "complete"]), ".2f"),
                    f"{sum(s.row.valid and s.row.status == 'complete' for s in rs)}/{len(rs)}"])
    write_csv(cfg.fig_dir / "application.csv",
              ["instance", "seed", "status", "valid", "cost", "objective", "seconds", *[f"{s}_s" for s in STAGES]],
              [[s.path.stem, s.seed, s.row.status, s.row.valid, s.row.cost, s.row.objective, s.row.seconds,
                *[getattr(s.row, f"{st}_s") for st in STAGES]] for s in solved])
    application_figure(cfg, solved, paths)
    mean, ci = mean_ci(secs)
    sec.headline = {"median": median(secs), "mean": mean, "ci": ci, "worst": max(secs, default=math.nan),
                    "valid": valid, "complete": complete, "n": len(rows), "stages": stage_med}
    seeds = ", ".join(map(str, cfg.app_seeds))
    full = len(paths) == len(all_paths)
    sec.body = f"""
Instances: `instances/application/` ({len(paths)} {"files, all of them" if full else "file(s): " + ", ".join(p.stem for p in paths)};
`wamp generate application -o instances/application --count 10 --seed 0`): 200 x 200 mi,
3 vehicles, 41 waypoints, as the paper's industrial set. Each is solved with the defaults
(greedy surrogate, tabu sequencer, LP timetable, {cfg.time_limit:g} s limit) once per planner seed
{seeds}: `wamp bench instances/application --time-limit {cfg.time_limit:g} --seed SEED --jobs {cfg.jobs}`
for each seed. Rows: {data_link(cfg, "application.csv")}.

Over the {len(rows)} solves: **median {fmt(median(secs), '.2f')} s, mean {pm(mean, ci, '.2f')} s (95%
interval), worst {fmt(max(secs, default=math.nan), '.2f')} s**; {valid}/{len(rows)} plans valid,
{complete}/{len(rows)} complete. Median seconds per stage: {", ".join(f"{k} {fmt(v, '.2f')}" for k, v in stage_med.items())}
(the rest is assembling and validating the plan). The paper reports a mean of 2.5 s on a
3.16 GHz machine (C++), and the partner's system about 7 s.

{md_table(["instance", "median s", "worst s", *[f"{s} s" for s in STAGES], "median cost", "complete"], per)}

{fig_link(cfg, "application.png", "Solve time per application instance, by stage")}

*Figure: median seconds per stage (stacked) for each instance; dots are the individual solves.
Data: `application.csv`.*
"""
    return sec


def application_figure(cfg: Config, solved: list[Solved], paths: list[Path]) -> None:
    fig = new_figure(7.5, 3.6)
    ax = fig.add_subplot(1, 1, 1)
    x = np.arange(len(paths))
    bottom = np.zeros(len(paths))
    for st, colour in zip(STAGES, ("tab:gray", "tab:blue", "tab:green", "tab:orange"), strict=True):
        vals = np.array([median([getattr(s.row, f"{st}_s") for s in solved if s.path.name == p.name]) for p in paths])
        vals = np.nan_to_num(vals)
        ax.bar(x, vals, 0.6, bottom=bottom, label=st, color=colour)
        bottom += vals
    for k, p in enumerate(paths):
        ts = [s.row.seconds for s in solved if s.path.name == p.name]
        ax.plot([k] * len(ts), ts, "k.", ms=4)
    ax.axhline(cfg.time_limit, color="tab:red", lw=0.8, ls="--", label="time limit")
    ax.set_xticks(x, [p.stem.replace("application-", "") for p in paths])
    ax.set_ylabel("seconds")
    ax.legend(fontsize=7, ncols=5)
    ax.grid(True, axis="y", alpha=0.3)
    ax.set_title("Application set: solve time by stage (bars: medians; dots: solves)", fontsize=10)
    save_figure(fig, cfg.fig_dir / "application.png")


# ---------------------------------------------------------------------------- maze


def leg_costs(plan: Any, time_limit: float) -> list[dict[str, Any]]:
    """Each flown leg's cost against the cheapest and the shortest grid path of the planner's grid."""
    from wamp_cli.geometry import Field, path_cost
    from wamp_cli.geometry.segments import from_model
    from wamp_cli.planner import Planner, SolveParams

    inst = plan.instance
    planner = Planner(inst, SolveParams(time_limit=time_limit))  # the same grid as the solve
    est = planner._precompute()
    fld = Field(inst.cost)
    idx = {w.id: k for k, w in enumerate(inst.waypoints)}
    V = len(inst.vehicles)
    out = []
    for v, (vp, veh) in enumerate(zip(plan.vehicles, inst.vehicles, strict=True)):
        segs = [from_model(s) for s in vp.path]
        prev_cost, prev_t, node = 0.0, 0.0, v
        for k, visit in enumerate(vp.visits):
            j = idx[visit.waypoint]
            c = path_cost(fld, segs, veh.speed, veh.speed * visit.time)
            le = est.leg(v, node, j)
            out.append({"vehicle": veh.id, "leg": k + 1, "to": visit.waypoint, "flown_cost": c - prev_cost,
                        "flown_time": visit.time - prev_t, "cheap_cost": le.c_cheap, "cheap_time": le.t_cheap,
                        "fast_cost": le.c_fast, "fast_time": le.t_min})
            prev_cost, prev_t, node = c, visit.time, V + j
    return out


def maze_note(ratios: list[float]) -> str:
    bad = [r for r in ratios if r > 1.5]
    if not bad:
        return ""
    return f"""
**{len(bad)} of {len(ratios)} legs cost more than 1.5 x the cheapest grid path**: look at the
pictures for those legs; a path straight through a wall followed by a loiter loop means the
router preferred a direct curve to the grid path. (Before commit 5d38d58 every maze leg did
that: the router scored direct candidates from the cost rate at three points of the chord.)
"""


def sec_maze(cfg: Config) -> Section:
    from wamp_cli.render import render

    sec = Section("maze", "The router on mazes (paper, Figure 1d)")
    all_paths = collect_instances(ROOT / "instances" / "maze")
    paths = all_paths[: cfg.maze_count]
    folder = copy_instances(paths, cfg.work / "maze" / "instances")
    solved = bench(cfg, folder, ("greedy",), 0, cfg.work / "maze" / "plans")
    sec.solved = [("maze", s) for s in solved]
    table, records, pics = [], [], []
    for s in solved:
        stem = s.path.stem
        if s.plan is None:
            table.append([stem, "-", "no plan: " + s.row.error, "", "", "", ""])
            continue
        plan_out = cfg.work / "maze" / f"{stem}.plan.json"
        shutil.copyfile(plan_file(cfg.work / "maze" / "plans", s.plan.instance, "greedy", "tabu", 0), plan_out)
        pic = f"maze-{stem}.png"
        render(s.plan, cfg.fig_dir / pic)
        pics.append((stem, pic, s))
        for leg in leg_costs(s.plan, cfg.time_limit):
            ratio = leg["flown_cost"] / leg["cheap_cost"] if leg["cheap_cost"] > 0 else math.nan
            table.append([stem, f"{leg['vehicle']} #{leg['leg']} -> {leg['to']}", f"{leg['flown_cost']:.1f}",
                          f"{leg['cheap_cost']:.1f}", fmt(ratio, ".3f"), f"{leg['fast_cost']:.1f}",
                          f"{leg['flown_time']:.1f} / {leg['cheap_time']:.1f} / {leg['fast_time']:.1f}"])
            records.append([stem, leg["vehicle"], leg["leg"], leg["to"], leg["flown_cost"], leg["cheap_cost"],
                            leg["fast_cost"], leg["flown_time"], leg["cheap_time"], leg["fast_time"]])
    write_csv(cfg.fig_dir / "maze.csv", ["instance", "vehicle", "leg", "to", "flown_cost", "cheapest_grid_cost",
                                         "shortest_path_cost", "flown_time", "cheapest_grid_time", "shortest_time"], records)
    ratios = [r[4] / r[5] for r in records if r[5] > 0]
    sec.headline = {"ratios": ratios, "valid": sum(s.row.valid for s in solved), "n": len(solved)}
    pictures = "\n\n".join(
        f"{fig_link(cfg, pic, stem)}\n\n*{stem}: `wamp solve instances/maze/{stem}.yaml --seed 0 --time-limit {cfg.time_limit:g} -o P` "
        f"then `wamp render P -o {pic}`; {s.row.status}, {'valid' if s.row.valid else 'NOT valid'}, cost {s.row.cost:.1f}.*"
        for stem, pic, s in pics)
    sec.body = f"""
Instances: `instances/maze/` ({", ".join(p.stem for p in paths)}; `wamp generate maze -o instances/maze --count 3 --seed 0`):
four walls of Gaussians 50 x the base rate, each with one cheap gap, the gaps alternating up
and down; one vehicle, one or two waypoints with wide windows. Solved with the defaults and seed 0
(`wamp bench instances/maze --time-limit {cfg.time_limit:g} --seed 0`); {sec.headline['valid']}/{len(solved)} plans valid.

Each leg's flown cost (the plan's path integral between the two visits) beside the cheapest
8-connected grid path between the same places on the planner's own grid (the pre-computation's
`cheap_int`: a curvature-free reference from cell-mean costs, so an estimate rather than a strict
lower bound), and the shortest path's cost (the straight line, through the walls). Times:
flown / cheapest grid path / shortest. Rows: {data_link(cfg, "maze.csv")}.

{md_table(["maze", "leg", "flown cost", "cheapest grid path", "flown / cheapest", "straight line", "time flown / cheapest / straight"], table)}

Flown over cheapest grid path, all legs: {", ".join(f"{r:.3f}" for r in ratios) or "-"}.
{maze_note(ratios)}

{pictures}
"""
    return sec


# ---------------------------------------------------------------------------- feedback


def sec_feedback(cfg: Config, done: list[Section]) -> Section:
    sec = Section("feedback", "Routing failures, feedback, and the surrogate's accuracy")
    solved = [(name, s) for d in done for name, s in d.solved]
    if not solved:
        sec.body = "\nNo planner runs in this invocation (run it with the other sections).\n"
        return sec
    groups: dict[tuple[str, str], list[Solved]] = {}
    for name, s in solved:
        groups.setdefault((name, s.label), []).append(s)
    table, records, pts = [], [], []
    all_fail = []
    for (name, label), ss in groups.items():
        plans = [s.plan for s in ss if s.plan is not None]
        fails = [stage(p, "router", "failures") or 0 for p in plans]
        replans = [stage(p, "feedback", "replans") or 0 for p in plans]
        restarts = [stage(p, "feedback", "restarts") or 0 for p in plans]
        dropped = [stage(p, "feedback", "dropped") or 0 for p in plans]
        acc, acc_tt = [], []
        for s in ss:
            p = s.plan
            if p is None or not (s.row.valid and p.status == "complete"):
                continue
            est = stage(p, "sequencer", "surrogate_objective")
            tt = stage(p, "timetable", "objective")
            if est and est > 0:
                acc.append(p.objective / est)
                pts.append((name, label, est, p.objective))
            if tt and tt > 0:
                acc_tt.append(p.objective / tt)
            records.append([name, label, s.path.stem, s.seed, stage(p, "router", "failures"), stage(p, "feedback", "replans"),
                            stage(p, "feedback", "restarts"), stage(p, "feedback", "dropped"), est, tt, p.objective])
        all_fail += fails
        q1, q3 = quantiles(acc)
        table.append([name, label, len(ss), f"{sum(f > 0 for f in fails)}/{len(plans)}", fmt(statistics.fmean(fails) if fails else math.nan, ".2f"),
                      sum(replans), sum(restarts), sum(dropped),
                      f"{fmt(median(acc), '.3f')} ({fmt(q1, '.3f')}-{fmt(q3, '.3f')})", fmt(median(acc_tt), ".3f")])
    write_csv(cfg.fig_dir / "feedback.csv", ["set", "method", "instance", "seed", "router_failures", "replans", "restarts",
                                             "dropped", "surrogate_estimate", "timetable_estimate", "final_objective"], records)
    feedback_figure(cfg, pts)
    all_acc = [o / e for _, _, e, o in pts]
    sec.headline = {"with_failure": sum(f > 0 for f in all_fail), "plans": len(all_fail), "acc_median": median(all_acc),
                    "acc_q": quantiles(all_acc)}
    sec.body = f"""
From the plans of the sections above (same runs, nothing solved again; made by
`{cfg.command}`, which reads every plan it wrote in `{rel(cfg.work)}/`): the planner records,
per solve, the router's failed legs (`stats.stages.router.failures`), the replans that fed the
router's true minimum durations back into the timetable (`feedback.replans`), the sequencer
restarts when that timetable became infeasible (`feedback.restarts`), the waypoints given up
(`feedback.dropped`), the sequencer's surrogate estimate of the objective of its final
assignment (`sequencer.surrogate_objective`, from its last run) and the LP timetable's
estimate (`timetable.objective`). Accuracy is the final plan's objective (flown, validated)
over those estimates, on valid complete plans. Rows: {data_link(cfg, "feedback.csv")}.

{md_table(["set", "method", "solves", "with a router failure", "mean failures", "replans", "restarts", "dropped",
           "final / surrogate: median (IQR)", "final / LP timetable: median"], table)}

Overall: {sec.headline['with_failure']}/{sec.headline['plans']} solves had at least one router
failure; final objective / surrogate estimate: median {fmt(median(all_acc), '.3f')} (IQR
{fmt(sec.headline['acc_q'][0], '.3f')}-{fmt(sec.headline['acc_q'][1], '.3f')}).

{fig_link(cfg, "feedback.png", "Final objective against the surrogate estimate")}

*Figure: final flown objective over the sequencer's surrogate estimate, per set and method
(boxes: quartiles and median, whiskers: min and max, dots: plans; log scale). Data:
`feedback.csv`.*
"""
    return sec


def feedback_figure(cfg: Config, pts: list[tuple[str, str, float, float]]) -> None:
    fig = new_figure(7.5, 4.0)
    ax = fig.add_subplot(1, 1, 1)
    keys: list[tuple[str, str]] = []
    for name, label, _, _ in pts:
        if (name, label) not in keys:
            keys.append((name, label))
    data = [[o / e for n, m, e, o in pts if (n, m) == key] for key in keys]
    if keys:
        ax.boxplot(data, whis=(0, 100), showfliers=False)
        rng = np.random.default_rng(0)
        for k, vals in enumerate(data):
            ax.plot(k + 1 + rng.uniform(-0.15, 0.15, len(vals)), vals, ".", color="tab:blue", ms=4, alpha=0.6)
        ax.set_xticks(range(1, len(keys) + 1), [f"{n}\n{m}" for n, m in keys], fontsize=8)
        ax.set_yscale("log")
    else:
        ax.text(0.5, 0.5, "no valid complete plans", ha="center", va="center", transform=ax.transAxes)
    ax.axhline(1.0, color="0.4", lw=0.8)
    ax.set_ylabel("final objective / surrogate estimate")
    ax.grid(True, axis="y", alpha=0.3, which="both")
    ax.set_title("Surrogate accuracy (1 = the sequencer's estimate was exact)", fontsize=10)
    save_figure(fig, cfg.fig_dir / "feedback.png")


# ---------------------------------------------------------------------------- astar


def astar_task(args: tuple[int, int, int, float]) -> dict[str, Any]:
    """One Figure 1c instance: the unified A* and the planner, both validated."""
    from astar_failure_rate import instance

    from wamp_cli.astar_baseline import AStarStatus, solve_astar
    from wamp_cli.planner import SolveParams, solve
    from wamp_cli.validate import validate_plan

    n, seed, node_limit, time_limit = args
    inst = instance(n, seed, 200.0)
    res = solve_astar(inst, node_limit=node_limit)
    bad = validate_plan(res.plan)
    a_ok = res.status is AStarStatus.SOLVED and not bad and res.plan.status == "complete"
    t0 = time.perf_counter()
    plan = solve(inst, SolveParams(time_limit=time_limit, seed=0))
    p_secs = time.perf_counter() - t0
    p_ok = plan.status == "complete" and not validate_plan(plan)
    return {"n": n, "seed": seed, "astar_status": res.status.value, "astar_valid": not bad, "astar_ok": a_ok,
            "expanded": res.expanded, "astar_seconds": res.seconds, "astar_cost": res.plan.cost if a_ok else math.nan,
            "planner_ok": p_ok, "planner_status": plan.status, "planner_seconds": p_secs,
            "planner_cost": plan.cost if p_ok else math.nan}


def sec_astar(cfg: Config) -> Section:
    sec = Section("astar", "The unified A* baseline (paper, Figure 1c)")
    tasks = [(n, 1000 * n + i, cfg.astar_node_limit, cfg.time_limit) for n in range(1, cfg.astar_max_n + 1) for i in range(cfg.astar_k)]
    res = pmap(astar_task, tasks, cfg.jobs)
    write_csv(cfg.fig_dir / "astar.csv", list(res[0].keys()), [list(r.values()) for r in res])
    table, fail = [], {}
    for n in range(1, cfg.astar_max_n + 1):
        rs = [r for r in res if r["n"] == n]
        a_fail = 100.0 * sum(not r["astar_ok"] for r in rs) / len(rs)
        p_fail = 100.0 * sum(not r["planner_ok"] for r in rs) / len(rs)
        fail[n] = (a_fail, p_fail)
        ratio = [r["astar_cost"] / r["planner_cost"] for r in rs if r["astar_ok"] and r["planner_ok"] and r["planner_cost"] > 0]
        statuses = {}
        for r in rs:
            statuses[r["astar_status"]] = statuses.get(r["astar_status"], 0) + 1
        table.append([n, len(rs), f"{a_fail:.0f}", ", ".join(f"{k} {v}" for k, v in sorted(statuses.items())),
                      f"{statistics.fmean(r['expanded'] for r in rs):.0f}", f"{statistics.fmean(r['astar_seconds'] for r in rs):.1f}",
                      f"{p_fail:.0f}", f"{statistics.fmean(r['planner_seconds'] for r in rs):.2f}",
                      f"{median(ratio):.3f} (n={len(ratio)})" if ratio else "-"])
    astar_figure(cfg, fail)
    sec.headline = {"fail": fail, "k": cfg.astar_k}
    sec.body = f"""
Instances: for N = 1..{cfg.astar_max_n} waypoints, {cfg.astar_k} single-vehicle planted instances
each on the paper's 200 x 200 map, without temporal constraints (windows opened to [0, inf), no
heading ranges, no forbidden vehicles, no relative constraints): `instance(N, seed)` of
`scripts/astar_failure_rate.py`, seeds 1000 N + i, i = 0..{cfg.astar_k - 1}. The A* is
`wamp_cli/astar_baseline.py` (state: pose, heading in 45° steps, time, waypoints achieved;
moves: left 45°, right 45°, straight; heuristic: MST of grid path costs plus the distance to the
nearest waypoint) with a limit of {cfg.astar_node_limit:,} expansions (the paper's limit was a
7 GB Java heap). Failure = no valid complete plan (node limit, or no solution). The planner runs
on the same instances with the defaults ({cfg.time_limit:g} s, seed 0). Equivalent command:
`.venv/bin/python scripts/astar_failure_rate.py --k {cfg.astar_k} --max-n {cfg.astar_max_n} --node-limit {cfg.astar_node_limit}
--planner-time-limit {cfg.time_limit:g}` (the same search as `wamp solve FILE --method astar --node-limit {cfg.astar_node_limit}`).
Rows: {data_link(cfg, "astar.csv")}.

{md_table(["waypoints", "instances", "A* failure %", "A* outcomes", "A* mean expansions", "A* mean s",
           "planner failure %", "planner mean s", "A* cost / planner cost (median, both solved)"], table)}

The paper's A* failed on part of the instances already at one waypoint and did worse with more.

{fig_link(cfg, "astar.png", "Failure rate of the unified A* and of the planner")}

*Figure: failure percentage by number of waypoints. Data: `astar.csv`.*
"""
    return sec


def astar_figure(cfg: Config, fail: dict[int, tuple[float, float]]) -> None:
    fig = new_figure(6.0, 3.4)
    ax = fig.add_subplot(1, 1, 1)
    ns = sorted(fail)
    x = np.arange(len(ns))
    ax.bar(x - 0.2, [fail[n][0] for n in ns], 0.4, label="unified A*", color="tab:red")
    ax.bar(x + 0.2, [fail[n][1] for n in ns], 0.4, label="wamp planner", color="tab:blue")
    ax.set_xticks(x, [str(n) for n in ns])
    ax.set_xlabel("waypoints (1 vehicle, no temporal constraints)")
    ax.set_ylabel("failure %")
    ax.set_ylim(0, 105)
    ax.legend(fontsize=8)
    ax.grid(True, axis="y", alpha=0.3)
    save_figure(fig, cfg.fig_dir / "astar.png")


# ============================================================================ the document


def machine(commit_override: str | None = None) -> dict[str, str]:
    """CPU, cores, Python, and the code under test: its commit and any uncommitted changes.
    Taken at the start of the run (others may commit while it runs)."""
    import wamp_cli

    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    commit, dirty = "?", ""
    try:
        got = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True)
        if got.returncode == 0:
            commit = got.stdout.strip()
            dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                                   capture_output=True, text=True).stdout
    except OSError:
        pass
    if commit_override:
        commit = (f"{commit_override} (run from a clean export of it, `git archive {commit_override}`, so that "
                  "edits made by others during the run could not change the code under test)")
        dirty = ""
    changed = [line[3:] for line in dirty.splitlines() if len(line) > 3]
    return {"cpu": cpu, "cores": str(os.cpu_count()), "python": platform.python_version(),
            "commit": commit + (" with uncommitted changes to " + ", ".join(f"`{c}`" for c in changed) if changed else ""),
            "package": str(Path(wamp_cli.__file__).resolve().parent)}


def load() -> float:
    try:
        return os.getloadavg()[0]
    except OSError:
        return math.nan


def cpu_seconds() -> float:
    """CPU seconds used so far by this process and its reaped children (the forked helpers and
    pool workers of the solves)."""
    import resource

    return sum(r.ru_utime + r.ru_stime for r in (resource.getrusage(resource.RUSAGE_SELF),
                                                  resource.getrusage(resource.RUSAGE_CHILDREN)))


def summary(cfg: Config, done: dict[str, Section]) -> str:
    lines = []
    if "application" in done:
        h = done["application"].headline
        lines.append(f"- **Application set** (3 vehicles, 41 waypoints, {h['n']} solves): median solve time "
                     f"**{fmt(h['median'], '.2f')} s**, mean {fmt(h['mean'], '.2f')} s, worst {fmt(h['worst'], '.2f')} s; "
                     f"{h['complete']}/{h['n']} valid and complete (paper: mean 2.5 s).")
    if "tsp" in done:
        h = done["tsp"].headline
        parts = [f"{m} {fmt(v['median'], '.4f')}" for m, v in h.items()]
        lines.append(f"- **TSP** (TSPLIB, 40-105 cities): median flown cost / optimal tour: **{', '.join(parts)}** "
                     f"(target: within 1.05 for min and greedy; paper: about 1.2).")
    if "vrptw" in done:
        h = done["vrptw"].headline
        parts = []
        for k in ("ortools", "pyvrp"):
            peer = "OR-Tools" if k == "ortools" else "PyVRP"
            v, w = h["point_ratios"][k], h["ratios"][k]
            if v:
                parts.append(f"WAMP / {peer} median {median(v):.3f} against its point-to-point objective ({len(v)} instances)"
                             + (f", {median(w):.3f} against its routes flown by WAMP ({len(w)})" if w else ""))
        incomplete = [r[0] for r in h["records"] if not (r[2] == "complete" and r[3])]
        lines.append("- **m-VRPTW** (Solomon, same open problem and time limit, objective = sum of last-visit times): " + ("; ".join(parts) if parts else "peers not run")
                     + (f"; WAMP incomplete on {', '.join(incomplete)}" if incomplete else "") + " (> 1: WAMP is worse).")
    if "astar" in done:
        h = done["astar"].headline
        lines.append("- **Unified A\\*** failure % for 1..{} waypoints ({} instances each): **{}**; the planner: {}.".format(
            max(h["fail"]), h["k"], ", ".join(f"{v[0]:.0f}" for v in h["fail"].values()),
            ", ".join(f"{v[1]:.0f}" for v in h["fail"].values())))
    if "scaling" in done:
        h = done["scaling"].headline
        lines.append(f"- **Scaling**: {h['complete']}/{h['rows']} plans valid and complete; "
                     + "; ".join(f"{k} slowest {fmt(v[0], '.2f')} s" for k, v in h["worst"].items()) + ".")
    if "maze" in done:
        h = done["maze"].headline
        if h["ratios"]:
            lines.append(f"- **Maze router**: flown leg cost / cheapest grid path: median {median(h['ratios']):.3f}, "
                         f"range {min(h['ratios']):.3f}-{max(h['ratios']):.3f} over {len(h['ratios'])} legs.")
    if "feedback" in done and done["feedback"].headline:
        h = done["feedback"].headline
        lines.append(f"- **Feedback**: {h['with_failure']}/{h['plans']} solves had a router failure; final objective / "
                     f"surrogate estimate median {fmt(h['acc_median'], '.3f')}.")
    return "\n".join(lines)


def write_document(cfg: Config, done: list[Section], started: str, seconds: float, loads: tuple[float, float],
                   info: dict[str, str], own: float) -> None:
    """`own`: the cores this run kept busy on average (its and its children's CPU seconds
    over its wall-clock seconds)."""
    from wamp_cli.files import write_text_atomic

    by_key = {s.key: s for s in done}
    # The end reading includes this run's own processes (a solve forks a child for the
    # pre-computation and for routing when the other core is idle): only more than the cores
    # this run kept busy on average (its CPU time over its wall time) is others'.
    loaded = loads[0] > 0.5 or loads[1] > own + 0.75
    quick = ("\n> **Quick mode (`--quick`)**: tiny subsets and a 0.5 s time limit, for development and tests. "
             "These numbers mean nothing; `make paper` makes the real document.\n") if cfg.quick else ""
    toc = "\n".join(f"{k + 1}. [{s.title}](#{anchor(s.title)}) ({s.seconds:.0f} s)" for k, s in enumerate(done))
    body = "\n\n".join(f"## {s.title}\n{s.body.rstrip()}\n\n*Section time: {s.seconds:.0f} s.*" for s in done)
    doc = f"""# Results: the paper's experiments

Made by `{PAPER_CMD if (not cfg.quick and cfg.jobs == 1 and cfg.peers and cfg.sections == SECTIONS) else cfg.command}`
(`{cfg.command}`), which writes this file, the figures and the data in `{rel(cfg.fig_dir)}/`,
and plans and generated instances in `{rel(cfg.work)}/` (not kept). Started {started}, took
**{seconds / 60:.1f} min** with {cfg.jobs} job(s).
{quick}
Machine: {info['cpu']}, {info['cores']} cores, Python {info['python']}, commit {info['commit']}.
{"**Measured on a loaded 2-core machine**: " if loaded else ""}load average {loads[0]:.2f} at the start and
{loads[1]:.2f} at the end, against {own:.2f} cores kept busy by this run on average{" (other processes were running), so every time below is noisy and somewhat pessimistic" if loaded else ""}.
Times are wall-clock seconds of the solve call. Every plan is checked by the independent
validator (`wamp validate`'s rules) after a round trip through JSON. Unless a section says
otherwise, a solve is `wamp solve FILE --seed 0 --time-limit {cfg.time_limit:g}` (greedy surrogate,
tabu sequencer, LP timetable), the reference being Kiesel, Burns, Wilt and Ruml (2012),
*Integrating Vehicle Routing and Motion Planning*, section "Evaluation".

## Summary

{summary(cfg, by_key)}

## Contents

{toc}

{body}
"""
    cfg.out.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(cfg.out, doc)


def anchor(title: str) -> str:
    out = []
    for ch in title.lower():
        if ch.isalnum() or ch in "-_":
            out.append(ch)
        elif ch == " ":
            out.append("-")
    return "".join(out)


# ============================================================================ main


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("--quick", action="store_true", help="tiny subsets, 0.5 s time limit (numbers mean nothing)")
    ap.add_argument("--jobs", type=int, default=1, help="worker processes (default 1)")
    ap.add_argument("--sections", default="", help=f"comma-separated subset of {','.join(SECTIONS)}")
    ap.add_argument("--no-peers", action="store_true", help="skip OR-Tools and PyVRP in the vrptw section")
    ap.add_argument("--no-progress", action="store_true", help="no progress bars")
    ap.add_argument("--out", default=str(ROOT / "docs" / "results.md"))
    ap.add_argument("--fig-dir", default=str(ROOT / "docs" / "results"))
    ap.add_argument("--work", default=str(ROOT / "out" / "paper"))
    ap.add_argument("--commit", default=None,
                    help="name the commit under test (for a run from an exported tree without git)")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error("--jobs must be at least 1")
    cfg = make_config(args)
    cfg.fig_dir.mkdir(parents=True, exist_ok=True)
    cfg.work.mkdir(parents=True, exist_ok=True)
    started = datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC")
    load0 = load()
    info = machine(args.commit)
    cpu0 = cpu_seconds()
    t_all = time.perf_counter()
    fns: dict[str, Callable[[], Section]] = {
        "scaling": lambda: sec_scaling(cfg),
        "tsp": lambda: sec_tsp(cfg),
        "vrptw": lambda: sec_vrptw(cfg),
        "application": lambda: sec_application(cfg),
        "maze": lambda: sec_maze(cfg),
        "feedback": lambda: sec_feedback(cfg, done),
        "astar": lambda: sec_astar(cfg),
    }
    done: list[Section] = []
    for key in cfg.sections:
        log(f"== {key}")
        t0 = time.perf_counter()
        sec = fns[key]()
        sec.seconds = time.perf_counter() - t0
        log(f"== {key}: {sec.seconds:.1f} s")
        done.append(sec)
    seconds = time.perf_counter() - t_all
    own = (cpu_seconds() - cpu0) / max(seconds, 1e-9)
    write_document(cfg, done, started, seconds, (load0, load()), info, own)
    log(f"wrote {rel(cfg.out)} and {rel(cfg.fig_dir)}/ in {seconds / 60:.1f} min")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
