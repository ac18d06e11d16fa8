"""The sequencer against optimal TSPLIB tours (paper, "Evaluating the Scheduler", Figure 3 right)."""

from __future__ import annotations

import math
from typing import Any

from .common import (
    ROOT,
    TSPLIB,
    TSPLIB_LARGE,
    Config,
    Section,
    Solved,
    bench,
    data_link,
    fig_link,
    fmt,
    fresh_dir,
    md_table,
    median,
    new_figure,
    quantiles,
    run_wamp,
    save_figure,
    write_csv,
)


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


def sec_tsp_large(cfg: Config) -> Section:
    """The default planner on TSPLIB's 200-1,002-city instances (issue 15's scale target)."""
    from wamp_cli.generate import read_optima, read_tour, read_tsplib, tour_length

    sec = Section("tsp-large", "The sequencer at scale: TSPLIB instances of 200 to 1,002 cities")
    optima = read_optima(TSPLIB_LARGE / "optima.csv")
    names = list(cfg.tsp_large_names) if cfg.tsp_large_names is not None else list(optima)
    folder = fresh_dir(cfg.work / "tsp-large" / "instances")
    files = [f"instances/tsplib-large/{n}.tsp" for n in names]
    run_wamp(["generate", "tsp", *files, "-o", str(folder)])
    solved = bench(cfg, folder, ("greedy",), 0, cfg.work / "tsp-large" / "plans")
    sec.solved = [("tsp-large", s) for s in solved]
    records, table = [], []
    for s in solved:
        n = s.path.stem
        tour_file = TSPLIB_LARGE / "opt_tours" / f"{n}.opt.tour"
        _, coords, _ = read_tsplib(TSPLIB_LARGE / f"{n}.tsp")
        exact = tour_file.exists()
        o = tour_length(coords, read_tour(tour_file)) if exact else optima[n]
        ok = s.row.valid and s.row.status == "complete"
        flown = s.row.cost / o if ok else math.nan
        tour = closed_tour_length(s.plan) / o if ok and s.plan is not None else math.nan
        stopped = (s.plan.stats or {}).get("stages", {}).get("sequencer", {}).get("stopped", "-") if s.plan else "-"
        records.append((n, len(coords), s.row.status if s.row.valid else "invalid", flown, tour, s.row.seconds, stopped))
        table.append([n, len(coords), f"{o:.1f}" + ("" if exact else " *"), s.row.status if s.row.valid else "invalid",
                      fmt(flown, ".4f"), fmt(tour, ".4f"), f"{s.row.seconds:.1f}", stopped])
    write_csv(cfg.fig_dir / "tsp-large.csv", ["instance", "cities", "status", "flown_over_optimal", "tour_over_optimal",
                                              "seconds", "sequencer_stopped"], records)
    flown = [r[3] for r in records]
    worst = max((x for x in flown if math.isfinite(x)), default=math.nan)
    sec.headline = {"median": median(flown), "max": worst, "complete": sum(math.isfinite(x) for x in flown),
                    "n": len(records)}
    sec.body = f"""
Instances: the {len(names)} TSPLIB instances of `instances/tsplib-large/` ({", ".join(names)}),
converted by `wamp generate tsp` as in the section before. One run each of the default planner
(`wamp solve NAME.yaml --time-limit {cfg.time_limit:g}`: the sequencer `auto`, which is `tour` for
these, seed 0). Columns as before; *stopped* is what ended the sequencer (`work`, or
`time_limit` when the clock cut it). Rows: {data_link(cfg, "tsp-large.csv")}.

{md_table(["instance", "cities", "optimal", "status", "flown / optimal", "tour / optimal", "seconds", "stopped"], table)}

Median flown / optimal {fmt(median(flown), ".4f")}, worst {fmt(worst, ".4f")}, complete
{sec.headline["complete"]} of {len(records)} (targets: median <= 1.03, pr1002 <= 1.08, every plan
complete and valid within the time limit).
"""
    return sec
