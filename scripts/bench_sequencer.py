"""Sequencer on TSPLIB instances: tour length / optimum and seconds, medians over seeds.

Paper, "Evaluating the Scheduler": TSP instances as WAMP instances for one vehicle with a tiny
turn radius, comparing the min (M) and greedy (G) surrogates with nearest neighbour (NN); the
paper's sequencer was about 20 % above optimal. Here the estimates are exact Euclidean
distances (uniform cost 1, speed 1), so the sequencer's cost is the tour length. The vehicle
starts at the file's first city and a final `return` waypoint on it is forced last by relative
constraints from every other city (as `wamp generate tsp` does). Ratios are against the optimal
tour's Euclidean length when an `.opt.tour` file exists, else against optima.csv (which rounds
each edge to an integer, so the ratio is approximate).

    .venv/bin/python scripts/bench_sequencer.py [--time-limit 3] [--stall 0.25,3] [--seeds 3]

Each stall setting is one block: 0.25 s is the paper's stopping rule (a quarter second without a
new incumbent), a stall as long as the time limit uses the whole time.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from wamp_cli.model import Instance  # noqa: E402
from wamp_cli.sequencer import SequencerParams, sequence  # noqa: E402
from wamp_cli.stages import Estimates, Grid  # noqa: E402

TSPLIB = Path(__file__).resolve().parents[1] / "instances" / "tsplib"
DEFAULT = ("eil51", "berlin52", "kroA100")


def read_coords(path: Path) -> list[tuple[float, float]]:
    out, inside = [], False
    for line in path.read_text().splitlines():
        line = line.strip()
        if line.startswith("NODE_COORD_SECTION"):
            inside = True
            continue
        if not inside or not line:
            continue
        if line == "EOF":
            break
        _, x, y = line.split()[:3]
        out.append((float(x), float(y)))
    return out


def read_tour(path: Path) -> list[int]:
    tour, inside = [], False
    for line in path.read_text().splitlines():
        line = line.strip()
        if line.startswith("TOUR_SECTION"):
            inside = True
            continue
        if inside:
            if line in ("-1", "EOF"):
                break
            tour += [int(t) - 1 for t in line.split() if t != "-1"]
    return tour


def optimum(name: str, pts: np.ndarray) -> tuple[float, bool]:
    """(optimal length, exact): the .opt.tour's Euclidean length, else optima.csv."""
    tour_file = TSPLIB / "opt_tours" / f"{name}.opt.tour"
    if tour_file.exists():
        t = read_tour(tour_file)
        return float(sum(np.hypot(*(pts[a] - pts[b])) for a, b in zip(t, t[1:] + t[:1], strict=True))), True
    for line in (TSPLIB / "optima.csv").read_text().splitlines()[1:]:
        n, v = line.split(",")[:2]
        if n == name:
            return float(v), False
    raise SystemExit(f"no optimum known for {name}")


def tsp_case(pts: np.ndarray) -> tuple[Instance, Estimates]:
    """One vehicle at city 0; waypoints: cities 1.., then `return` at city 0, forced last."""
    shift = 1.0 - pts.min(axis=0)
    p = pts + shift
    size = float(p.max()) + 1.0
    W = len(p)  # len(p) - 1 cities plus the return
    wps = [{"id": f"c{i + 1}", "center": list(p[i]), "radius": 0.0} for i in range(1, len(p))]
    wps.append({"id": "return", "center": list(p[0]), "radius": 0.0})
    inst = Instance.model_validate(
        {
            "size": [size, size],
            "vehicles": [{"id": "v1", "start": list(p[0]), "heading": 0.0, "speed": 1.0, "turn_radius": 1e-3}],
            "waypoints": wps,
            "relative": [{"from": w["id"], "to": "return", "min": 0.0} for w in wps[:-1]],
            "cost": {"base": 1.0},
        }
    )
    nodes = np.vstack([p[:1], p[1:], p[:1]])  # start, cities 1.., return
    targets = nodes[1:]
    d = np.hypot(nodes[:, None, 0] - targets[None, :, 0], nodes[:, None, 1] - targets[None, :, 1])
    grid = Grid(cell=1.0, nx=1, ny=1, cost=np.ones((1, 1)), blocked=np.zeros((1, 1), dtype=bool))
    est = Estimates(
        grid=grid, speeds=np.ones(1), n_vehicles=1, n_waypoints=W,
        fast_len=d, fast_int=d, cheap_len=d, cheap_int=d,
        dist_to=np.zeros((W, 1)), cost_to=np.zeros((W, 1)),
        goal_cells=tuple(np.zeros(1, dtype=np.intp) for _ in range(W)),
    )
    return inst, est


def tour_length(est: Estimates, route: tuple[int, ...]) -> float:
    total, prev = 0.0, 0
    for j in route:
        total += float(est.fast_len[prev, j])
        prev = 1 + j
    return total


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("names", nargs="*", default=list(DEFAULT))
    ap.add_argument("--time-limit", type=float, default=3.0)
    ap.add_argument("--stall", default="0.25,3", help="stall_seconds values, comma separated")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--no-strong", action="store_true", help="the paper's five moves only")
    ap.add_argument("--methods", default="min,greedy,nn")
    ap.add_argument("--start", choices=("auto", "warm", "cold"), default="auto",
                    help="tabu search from nearest-neighbour routes (warm), an empty schedule (cold, the paper), "
                         "or the default rule (auto)")
    args = ap.parse_args()
    for stall in (float(x) for x in args.stall.split(",")):
        print(f"time limit {args.time_limit:g} s, stall {stall:g} s, {args.seeds} seeds, "
              f"strong moves {'off' if args.no_strong else 'on'}, "
              f"start {args.start}")
        print(f"{'instance':10} {'method':7} {'ratio':>7} {'seconds':>8} {'iters':>7}  (medians)")
        for name in args.names:
            run_instance(name, args, stall)
        print()


def run_instance(name: str, args: argparse.Namespace, stall: float) -> None:
    pts = np.array(read_coords(TSPLIB / f"{name}.tsp"))
    opt, exact = optimum(name, pts)
    inst, est = tsp_case(pts)
    for method in args.methods.split(","):
        ratios, secs, iters = [], [], []
        for seed in range(args.seeds):
            params = SequencerParams(
                surrogate="min" if method == "nn" else method,
                method="nn" if method == "nn" else "tabu",
                seed=seed, time_limit=args.time_limit, stall_seconds=stall,
                strong_moves=not args.no_strong, warm_start={'auto': None, 'warm': True, 'cold': False}[args.start],
            )
            t0 = time.perf_counter()
            res = sequence(inst, est, params=params)
            secs.append(time.perf_counter() - t0)
            assert not res.assignment.unassigned, res.assignment.unassigned
            route = res.assignment.routes[0]
            assert route[-1] == len(pts) - 1, "return is not last"
            ratios.append(tour_length(est, route) / opt)
            iters.append(res.iterations)
            if method == "nn":
                break  # deterministic
        mark = "" if exact else " (vs rounded optimum)"
        print(f"{name:10} {method:7} {statistics.median(ratios):7.4f} {statistics.median(secs):8.3f} "
              f"{statistics.median(iters):7.0f}{mark}")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
