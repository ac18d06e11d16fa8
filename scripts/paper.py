"""`make paper`: the experiments of Kiesel et al. (2012), "Evaluation", as one command.

Writes `docs/results.md` and, under `docs/results/`, every figure (PNG) and the raw numbers
behind each table (CSV). Every table and figure says the command and the seeds that made it.

    .venv/bin/python scripts/paper.py [--quick] [--jobs N] [--sections scaling,tsp,...]
        [--splice] [--no-peers] [--out docs/results.md] [--fig-dir docs/results] [--work out/paper]

With `--sections` alone the document holds only those sections; with `--splice` as well they
replace their namesakes (and their summary lines) in the existing document, each marked with
the commit, date, command and load of the re-run, and the rest is kept.

Sections (paper section in brackets):

- `scaling`     waypoint and vehicle scaling for the min, greedy and lp surrogates [Scaling
                Behavior, Figure 3 left and centre]
- `tsp`         the sequencer against optimal TSPLIB tours, min / greedy / nearest neighbour
- `tsp-large`   the default planner on TSPLIB's 200-1,002-city instances
                [Evaluating the Scheduler, Figure 3 right]
- `vrptw`       the m-VRPTW reduction of Solomon instances beside OR-Tools and PyVRP (the
                optional `bench` extra; see scripts/peers.py) [Relations to Other Problems]
- `application` the application-sized sets, `instances/application/` and `instances/mission/`:
                mean, median and worst solve time [Application]
- `replan`      re-planning from a plan and in flight against cold solves, on the
                application set with scripted edits (issue 17)
- `maze`        the router on mazes: pictures and each leg against the cheapest grid path
                [Evaluating the Router, Figure 1d]
- `feedback`    how often routing failed and fed back; final objective against the
                sequencer's surrogate estimate [When Routing Fails]; uses the plans of the
                sections above that ran in the same invocation
- `astar`       the unified A* baseline's failure rate for 1..6 waypoints beside the planner
                [A Single Unified A* Search, Figure 1c]
- `turns`       turn-dominated missions: the plan against the best visiting order the router
                flies (every order up to 8 waypoints, a 60 s search beyond)

`--quick` runs tiny subsets with a 0.5 s time limit (for development and tests/test_paper.py);
its numbers mean nothing. `--jobs N` solves in N worker processes (timings are then only
comparable between runs with the same N). Plans and generated instances go to `--work`.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path

HERE = Path(__file__).resolve().parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

from experiments.application import sec_application  # noqa: E402
from experiments.astar import sec_astar  # noqa: E402
from experiments.common import (  # noqa: E402
    ROOT,
    SECTIONS,
    Config,
    Section,
    log,
    rel,
)
from experiments.document import cpu_seconds, load, machine, splice_document, write_document  # noqa: E402
from experiments.feedback import sec_feedback  # noqa: E402
from experiments.maze import sec_maze  # noqa: E402
from experiments.replan import sec_replan  # noqa: E402
from experiments.scaling import sec_scaling  # noqa: E402
from experiments.tsp import sec_tsp, sec_tsp_large  # noqa: E402
from experiments.turns import sec_turns  # noqa: E402
from experiments.vrptw import sec_vrptw  # noqa: E402


def make_config(args: argparse.Namespace) -> Config:
    from wamp_cli.generate import read_best_known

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
            tsp_names=("eil51",), tsp_seeds=(0,), tsp_methods=("greedy", "nn"), tsp_large_names=("kroA200",),
            vrptw_names=("R101",),
            app_count=1, mission_count=1, app_seeds=(0,),
            maze_count=1,
            astar_k=1, astar_max_n=2, astar_node_limit=20_000,
            turns_sizes=(4, 10), turns_count=1, turns_long_count=1, turns_search_seconds=1.0,
        )
    return Config(
        **common, time_limit=10.0,
        scaling_per_point=5, scaling_names=None, scaling_surrogates=("min", "greedy", "lp"),
        tsp_names=None, tsp_seeds=(0, 1), tsp_methods=("min", "greedy", "nn"), tsp_large_names=None,
        vrptw_names=tuple(read_best_known(ROOT / "instances" / "solomon" / "best_known.csv")),  # all 56
        app_count=10, mission_count=None, app_seeds=(0, 1, 2),
        maze_count=3,
        astar_k=10, astar_max_n=6, astar_node_limit=200_000,
        turns_sizes=(4, 5, 6, 7, 8, 10, 20, 30), turns_count=5, turns_long_count=3, turns_search_seconds=60.0,
    )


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
    ap.add_argument("--splice", action="store_true",
                    help="with --sections: replace only those sections (and their summary lines) in the existing --out")
    ap.add_argument("--commit", default=None,
                    help="name the commit under test (for a run from an exported tree without git)")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error("--jobs must be at least 1")
    if args.splice and not (args.sections and Path(args.out).is_file()):
        ap.error("--splice needs --sections and an existing --out document")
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
        "tsp-large": lambda: sec_tsp_large(cfg),
        "vrptw": lambda: sec_vrptw(cfg),
        "application": lambda: sec_application(cfg),
        "maze": lambda: sec_maze(cfg),
        "replan": lambda: sec_replan(cfg),
        "feedback": lambda: sec_feedback(cfg, done),
        "astar": lambda: sec_astar(cfg),
        "turns": lambda: sec_turns(cfg),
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
    (splice_document if args.splice else write_document)(cfg, done, started, seconds, (load0, load()), info, own)
    log(f"wrote {rel(cfg.out)} and {rel(cfg.fig_dir)}/ in {seconds / 60:.1f} min")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
