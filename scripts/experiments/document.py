"""The document `make paper` writes: the machine, the summary, the sections in order."""

from __future__ import annotations

import math
import os
import platform
import re
import subprocess
from pathlib import Path

from .common import (
    PAPER_CMD,
    ROOT,
    SECTIONS,
    Config,
    Section,
    fmt,
    median,
    rel,
)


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
        if "application" in h:
            a = h["application"]
            lines.append(f"- **Application set** (3 vehicles, 41 waypoints, {a['n']} solves): median solve time "
                         f"**{fmt(a['median'], '.2f')} s**, mean {fmt(a['mean'], '.2f')} s, worst {fmt(a['worst'], '.2f')} s; "
                         f"{a['complete']}/{a['n']} valid and complete (paper: mean 2.5 s).")
        if "mission" in h:
            m = h["mission"]
            lines.append(f"- **Mission set** (the same size, every window closing, {m['n']} solves): median solve time "
                         f"**{fmt(m['median'], '.2f')} s**, mean {fmt(m['mean'], '.2f')} s, worst {fmt(m['worst'], '.2f')} s; "
                         f"{m['complete']}/{m['n']} valid and complete.")
    if "tsp" in done:
        h = done["tsp"].headline
        parts = [f"{m} {fmt(v['median'], '.4f')}" for m, v in h.items()]
        lines.append(f"- **TSP** (TSPLIB, 40-105 cities): median flown cost / optimal tour: **{', '.join(parts)}** "
                     f"(target: within 1.05 for min and greedy; paper: about 1.2).")
    if "tsp-large" in done:
        h = done["tsp-large"].headline
        lines.append(f"- **TSPLIB at scale** (200-1,002 cities): median flown / optimal **{fmt(h['median'], '.4f')}**, "
                     f"worst {fmt(h['max'], '.4f')}, {h['complete']} of {h['n']} complete.")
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
    if "turns" in done:
        h = done["turns"].headline["sizes"]
        lines.append("- **Turn-dominated missions** (plan / best order flown, median and worst): "
                     + "; ".join(f"{n} waypoints {v[0]:.3f}, {v[1]:.3f} ({v[2]}/{v[3]} within {100 * (v[4] - 1):.0f} %)"
                                 for n, v in h.items()) + ".")
    if "scaling" in done:
        h = done["scaling"].headline
        lines.append(f"- **Scaling**: {h['complete']}/{h['rows']} plans valid and complete; "
                     + "; ".join(f"{k} slowest {fmt(v[0], '.2f')} s" for k, v in h["worst"].items()) + ".")
    if "maze" in done:
        h = done["maze"].headline
        if h["ratios"]:
            lines.append(f"- **Maze router**: flown leg cost / cheapest grid path: median {median(h['ratios']):.3f}, "
                         f"range {min(h['ratios']):.3f}-{max(h['ratios']):.3f} over {len(h['ratios'])} legs.")
    if "replan" in done:
        h = done["replan"].headline
        one = [k for k in ("add", "remove", "shift-window") if k in h]
        if one:
            shell = h.get("shell") or {}
            lines.append("- **Re-planning** (application set, one-waypoint edits " + ", ".join(one) + "): median re-plan "
                         + ", ".join(fmt(h[k]["replan_seconds_median"], ".3f") for k in one) + " s in a warm process against "
                         + ", ".join(fmt(h[k]["cold_seconds_median"], ".3f") for k in one) + " s cold; objective / cold "
                         + ", ".join(fmt(h[k]["objective_ratio_median"], ".4f") for k in one)
                         + (("; from the shell " + ", ".join(fmt(shell[k]["replan"], ".2f") for k in one if k in shell)
                             + " s against " + ", ".join(fmt(shell[k]["cold"], ".2f") for k in one if k in shell) + " s")
                            if shell else "") + ".")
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


def splice_document(cfg: Config, done: list[Section], started: str, seconds: float, loads: tuple[float, float],
                    info: dict[str, str], own: float) -> None:
    """Put the sections of this run into the existing document at `cfg.out` in place of those of
    the same title (appended when new), each with a line saying when and how it was re-run; the
    summary's lines for them are replaced the same way. The rest of the document is kept."""
    from wamp_cli.files import write_text_atomic

    old = cfg.out.read_text(encoding="utf-8")
    parts = re.split(r"(?m)^(?=## )", old)
    head, blocks = parts[0], parts[1:]
    note = (f"*This section was re-run at commit {info['commit']} ({started}, `{cfg.command}`; load average "
            f"{loads[0]:.2f} at the start and {loads[1]:.2f} at the end, against {own:.2f} cores kept busy by the "
            f"run; {seconds / 60:.1f} min); the rest of the document is of the commits it names.*")
    by_title = {b.split("\n", 1)[0][3:].strip(): k for k, b in enumerate(blocks)}
    for sec in done:
        block = f"## {sec.title}\n{sec.body.rstrip()}\n\n*Section time: {sec.seconds:.0f} s.*\n\n{note}\n\n"
        if sec.title in by_title:
            blocks[by_title[sec.title]] = block
        else:
            blocks.append(block)
    if "Summary" in by_title:
        fresh = [ln for ln in summary(cfg, {s.key: s for s in done}).split("\n") if ln.startswith("- **")]
        lines = blocks[by_title["Summary"]].split("\n")
        for ln in fresh:
            name = ln.split("**")[1]
            at = next((k for k, old_ln in enumerate(lines) if old_ln.startswith(f"- **{name}**")), None)
            ln = ln.replace(f"- **{name}**", f"- **{name}** (re-run at {info['commit']})", 1)
            if at is None:
                lines.insert(max(k for k, old_ln in enumerate(lines) if old_ln.startswith("- ")) + 1, ln)
            else:
                lines[at] = ln
        blocks[by_title["Summary"]] = "\n".join(lines)
    for k, b in enumerate(blocks):  # one blank line between blocks, as written
        blocks[k] = b.rstrip("\n") + "\n\n"
    write_text_atomic(cfg.out, (head + "".join(blocks)).rstrip("\n") + "\n")
