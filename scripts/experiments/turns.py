"""Turn-dominated missions: the plan against the best visiting orders the router flies."""

from __future__ import annotations

import statistics
from typing import Any

from .common import Config, Section, data_link, md_table, median, pmap, write_csv

# Seeds 1000 W + SEED_OFFSET + k: not those the turn-aware polish was developed on (offset 0).
SEED_OFFSET = 100


def turns_task(args: tuple[int, int, float, int]) -> dict[str, Any]:
    """One instance of scripts/turns_bench.py, measured by its `measure`."""
    from turns_bench import measure

    n, seed, seconds, search_seed = args
    return measure(n, seed, seconds, search_seed)


def sec_turns(cfg: Config) -> Section:
    from turns_bench import EXACT_UP_TO, PRUNE_SLACK, TIME_LIMIT

    sec = Section("turns", "Turn-dominated missions: the plan against the best order flown")
    tasks = [(n, 1000 * n + SEED_OFFSET + k, cfg.turns_search_seconds, SEED_OFFSET + k) for n in cfg.turns_sizes
             for k in range(cfg.turns_count if n <= EXACT_UP_TO else cfg.turns_long_count)]  # fmt: skip
    res = pmap(turns_task, tasks, cfg.jobs)
    write_csv(cfg.fig_dir / "turns.csv", list(res[0].keys()), [list(r.values()) for r in res])
    table, headline = [], {}
    for n in cfg.turns_sizes:
        rs = [r for r in res if r["waypoints"] == n]
        ratios = [r["ratio"] for r in rs]
        target = 1.03 if n <= EXACT_UP_TO else 1.05
        ok = sum(r["status"] == "complete" and r["valid"] for r in rs)
        within = sum(x <= target for x in ratios)
        headline[n] = (median(ratios), max(ratios), within, len(rs), target)
        table.append([n, len(rs), rs[0]["reference"], f"{ok}/{len(rs)}", f"{median(ratios):.4f}", f"{max(ratios):.4f}",
                      f"{within}/{len(rs)} within {100 * (target - 1):.0f} %",
                      f"{statistics.median(r['solve_s'] for r in rs):.2f}",
                      f"{statistics.fmean(r['alternatives'] for r in rs):.1f}",
                      f"{statistics.median(r['flown'] for r in rs):.0f}"])  # fmt: skip
    sec.headline = {"sizes": headline}
    long_n = [n for n in cfg.turns_sizes if n > EXACT_UP_TO]
    sec.body = f"""
Instances (`scripts/turns_bench.py`'s `instance(W, seed)`, seeds 1000 W + {SEED_OFFSET} + k, which
the turn-aware polish was not developed on): one vehicle
(speed 1, turn radius 1), W waypoint circles of radius 0.25 each 2 to 4 turn radii from an
earlier one and at least 2 from every other, any heading, no windows, a uniform field: an open
route whose cost is its length, decided mostly by its turns. Each is solved once with the
defaults (as `wamp solve FILE --seed 0 --time-limit {TIME_LIMIT:g}`) and validated. The reference is the best order as
the planner's own timetable and router fly it (with their feedback, validated, as the m-VRPTW
section flies the peers' routes): up to {EXACT_UP_TO} waypoints the best of every order (a branch
and bound over flown prefixes; a prefix more than {100 * PRUNE_SLACK:g} % above the best order so far
is not extended, which agreed with brute force on all ten 4- and 5-waypoint instances), beyond
that the best a search on flown costs finds in {cfg.turns_search_seconds:g} s from the plan's own
order{" (sizes " + ", ".join(map(str, long_n)) + ")" if long_n else ""}. The plan's own order,
flown the same way, is a candidate too, so a ratio is at least 1.
Command: `.venv/bin/python scripts/turns_bench.py --sizes {",".join(map(str, cfg.turns_sizes))}
--count {cfg.turns_count} --seed {SEED_OFFSET} --search-seconds {cfg.turns_search_seconds:g}` (the larger sizes here take
{cfg.turns_long_count} instances each). Rows: {data_link(cfg, "turns.csv")}.

{md_table(["waypoints", "instances", "reference", "complete and valid", "plan / best: median", "worst",
           "target", "median solve (s)", "runners-up flown (mean)", "orders flown for the reference (median)"], table)}
"""
    return sec
