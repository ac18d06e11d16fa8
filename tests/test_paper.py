"""`scripts/paper.py --quick`: every section that needs no optional peer writes its part of the
document and its figures (the numbers of quick mode mean nothing; only the shape is checked)."""

from __future__ import annotations

import importlib.util
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PNG = b"\x89PNG\r\n\x1a\n"


def _paper():
    spec = importlib.util.spec_from_file_location("paper", ROOT / "scripts" / "paper.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("paper", mod)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.slow
def test_quick_paper_writes_every_section_and_figure(tmp_path: Path) -> None:
    paper = _paper()
    out, figs, work = tmp_path / "results.md", tmp_path / "results", tmp_path / "work"
    code = paper.main(["--quick", "--no-peers", "--no-progress", "--jobs", "1",
                       "--out", str(out), "--fig-dir", str(figs), "--work", str(work)])
    assert code == 0
    doc = out.read_text(encoding="utf-8")
    titles = re.findall(r"^## (.+)$", doc, flags=re.M)
    assert titles[:2] == ["Summary", "Contents"]
    for word in ("Scaling", "TSP", "m-VRPTW", "application", "Re-planning", "mazes", "feedback", "A\\*", "Turn-dominated"):
        assert any(re.search(word, t) for t in titles[2:]), (word, titles)
    assert len(titles) == 2 + len(paper.SECTIONS)
    assert "Quick mode" in doc and "--quick" in doc
    assert "The peers were not run" in doc
    for name in ("scaling", "tsp", "vrptw", "application", "feedback", "astar"):
        png = figs / f"{name}.png"
        assert png.read_bytes()[:8] == PNG, name
        assert f"results/{name}.png" in doc
        assert (figs / f"{name}.csv").stat().st_size > 0
    assert (figs / "replan.csv").stat().st_size > 0
    mazes = sorted(figs.glob("maze-*.png"))
    assert mazes and all(p.read_bytes()[:8] == PNG for p in mazes)
    assert (figs / "maze.csv").stat().st_size > 0
    # every figure the document links exists
    for link in re.findall(r"\]\((results/[^)]+)\)", doc):
        assert (tmp_path / link).exists(), link
    # each section names the command that made it
    for body in re.split(r"^## ", doc, flags=re.M)[3:]:
        assert "wamp " in body or "paper.py" in body, body[:80]


def test_peer_routes_are_flown_by_wamps_own_stages() -> None:
    """`peers.fly` (how the m-VRPTW comparison flies a peer's routes) drives the planner's
    stages directly: the routes of a WAMP solve come back as a complete, valid plan."""
    from wamp_cli.generate import planted
    from wamp_cli.planner import SolveParams, solve
    from wamp_cli.validate import validate_plan

    spec = importlib.util.spec_from_file_location("peers", ROOT / "scripts" / "peers.py")
    peers = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("peers", peers)  # dataclasses look their module up there
    spec.loader.exec_module(peers)
    inst, _ = planted(2, 8, 0)
    solved = solve(inst, SolveParams(max_iterations=60))
    index = inst.waypoint_index()
    routes = [[index[vis.waypoint] for vis in vp.visits] for vp in solved.vehicles]
    plan, why = peers.fly(inst, routes, 10.0)
    assert why == "" and plan is not None
    assert plan.status == "complete" and validate_plan(plan) == []
    assert [[index[vis.waypoint] for vis in vp.visits] for vp in plan.vehicles] == routes


def test_splice_replaces_only_the_sections_run(tmp_path: Path) -> None:
    paper = _paper()
    out, figs, work = tmp_path / "results.md", tmp_path / "results", tmp_path / "work"
    args = ["--quick", "--no-progress", "--sections", "maze", "--out", str(out), "--fig-dir", str(figs), "--work", str(work)]
    assert paper.main(args) == 0
    doc = out.read_text(encoding="utf-8")
    doc = doc.replace("## The router on mazes", "## Kept from before\n\nAn older section.\n\n## The router on mazes")
    doc = doc.replace("- **Maze router**", "- **Kept**: an older line.\n- **Maze router**")
    out.write_text(doc.replace("flown leg cost / cheapest grid path", "OLD NUMBERS"), encoding="utf-8")
    assert paper.main([*args, "--splice"]) == 0
    new = out.read_text(encoding="utf-8")
    assert "## Kept from before\n\nAn older section." in new and "- **Kept**: an older line." in new
    assert new.count("## The router on mazes") == 1 and "OLD NUMBERS" not in new
    assert "- **Maze router** (re-run at" in new and "This section was re-run at commit" in new
    with pytest.raises(SystemExit):
        paper.main(["--quick", "--splice", "--out", str(tmp_path / "missing.md")])
