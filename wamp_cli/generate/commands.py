"""`wamp generate KIND ... -o DIR`: write instance sets (YAML) and, for planted sets, their plans.

Every file is written atomically; one line per file goes to standard output. Bad options raise
`UsageError` (the main CLI turns it into exit code 2).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated

import typer

from ..errors import UsageError
from ..files import plan_to_json, write_text_atomic
from ..model import Instance, Plan
from .application import application_with_plan
from .common import check, instance_yaml
from .maze import maze as make_maze
from .planted import planted as make_planted
from .scaling import VEHICLE_COUNTS, WAYPOINT_COUNTS
from .scaling import scaling as make_scaling
from .tsp import tsp as make_tsp
from .vrptw import vrptw as make_vrptw

app = typer.Typer(
    help="Write deterministic instance sets: planted (feasible, with a plan), application, "
    "scaling, tsp (TSPLIB), vrptw (Solomon), maze.",
    no_args_is_help=True,
    add_completion=False,
    rich_markup_mode=None,  # as the main app's (wamp_cli/commands.py): readable at 80 columns
)

Out = Annotated[Path, typer.Option("--out", "-o", help="Folder to write into (created if missing).")]
Seed = Annotated[int, typer.Option("--seed", help="Base seed; the same seed writes the same files.")]


def _out_dir(out: Path) -> Path:
    check(not out.exists() or out.is_dir(), f"--out: {out} exists and is not a folder")
    return out


def _write(out: Path, name: str, instance: Instance, plan: Plan | None = None, *,
           compact: bool = False) -> None:
    check("/" not in name and name not in ("", ".", ".."), f"name: {name!r} is not a file name")
    path = out / f"{name}.yaml"
    write_text_atomic(path, instance_yaml(instance, compact=compact))
    typer.echo(f"wrote {path}")
    if plan is not None:
        ppath = out / f"{name}.plan.json"
        write_text_atomic(ppath, plan_to_json(plan))
        typer.echo(f"wrote {ppath}")


def _count(count: int) -> int:
    check(count >= 1, f"--count: {count} must be at least 1")
    return count


@app.command("planted")
def planted_cmd(
    out: Out,
    seed: Seed = 0,
    count: Annotated[int, typer.Option(help="Instances to write, seeds SEED .. SEED+COUNT-1.")] = 1,
    vehicles: Annotated[int, typer.Option(help="Vehicles.")] = 3,
    waypoints: Annotated[int, typer.Option(help="Waypoints.")] = 20,
    size: Annotated[tuple[float, float], typer.Option(metavar="X_MAX Y_MAX", help="Map x_max y_max.")] = (200.0, 200.0),
    slack: Annotated[float, typer.Option(help="Window width scale, x the planted makespan.")] = 0.25,
    exact_fraction: Annotated[float, typer.Option(help="Share of exact relative constraints.")] = 0.3,
    keepouts: Annotated[int, typer.Option(help="Keep-out triangles.")] = 2,
    gaussians: Annotated[int, typer.Option(help="Cost Gaussians.")] = 6,
    relative: Annotated[int, typer.Option(help="Relative constraints.")] = 4,
    heading_ranges: Annotated[bool, typer.Option(help="Give some waypoints heading ranges.")] = True,
    forbidden: Annotated[bool, typer.Option(help="Give some waypoints forbidden vehicles.")] = True,
    tight_fraction: Annotated[float, typer.Option(help="Share of tight windows.")] = 0.2,
    open_windows: Annotated[bool, typer.Option(
        help="Let some windows stay open or never close (--no-open-windows: every window closes).")] = True,
    gaussian_height: Annotated[tuple[float, float], typer.Option(
        metavar="LO HI", help="Range of the Gaussians' heights (the base cost rate is 1).")] = (2.0, 20.0),
    gaussian_sigma: Annotated[tuple[float, float], typer.Option(
        metavar="LO HI", help="Range of the Gaussians' sigmas, as a fraction of the map side.")] = (0.03, 0.15),
    makespan_weight: Annotated[float, typer.Option(help="Objective makespan weight.")] = 0.0,
    name: Annotated[str | None, typer.Option(help="File and instance name (only with --count 1).")] = None,
    prefix: Annotated[str | None, typer.Option(
        help="Name files and instances PREFIX-sSEED (default planted-vV-wpW-sSEED).")] = None,
    compact: Annotated[
        bool, typer.Option(help="Leave default values out of the YAML (easier to read).")
    ] = False,
) -> None:
    """Feasible-by-construction instances, each with the plan that proves it (NAME.plan.json)."""
    _count(count)
    check(name is None or count == 1, "--name: only with --count 1")
    check(name is None or prefix is None, "--prefix: not with --name")
    out = _out_dir(out)
    for s in range(seed, seed + count):
        inst, plan = make_planted(
            vehicles, waypoints, s, size=size, slack=slack, exact_fraction=exact_fraction,
            keepouts=keepouts, gaussians=gaussians, heading_ranges=heading_ranges,
            forbidden=forbidden, relative=relative, tight_fraction=tight_fraction,
            open_windows=open_windows, gaussian_height=gaussian_height, gaussian_sigma=gaussian_sigma,
            makespan_weight=makespan_weight, name=f"{prefix}-s{s}" if prefix else name,
        )
        _write(out, inst.name or f"planted-s{s}", inst, plan, compact=compact)


@app.command("application")
def application_cmd(
    out: Out,
    seed: Seed = 0,
    count: Annotated[int, typer.Option(help="Instances, seeds SEED .. SEED+COUNT-1.")] = 10,
    vehicles: Annotated[int, typer.Option(help="Vehicles.")] = 3,
    waypoints: Annotated[int, typer.Option(help="Waypoints.")] = 41,
    size: Annotated[float, typer.Option(help="Map side (square map).")] = 200.0,
    with_plans: Annotated[bool, typer.Option(help="Also write the planted plans.")] = False,
) -> None:
    """Application-like instances (200x200 mi, 3 vehicles, 41 waypoints): application-sN.yaml.

    Other sizes (`--vehicles 16 --waypoints 200 --size 500`, the large instance) are named
    application-vV-wpW-sizeS-sN.yaml.
    """
    _count(count)
    if not (math.isfinite(size) and 0 < size <= 1e6):
        raise UsageError(f"--size: {size} must be a positive map side of at most 1e6")
    out = _out_dir(out)
    default = (vehicles, waypoints, size) == (3, 41, 200.0)
    for s in range(seed, seed + count):
        inst, plan = application_with_plan(s, size=(size, size), vehicles=vehicles, waypoints=waypoints)
        name = f"application-s{s}" if default else f"application-v{vehicles}-wp{waypoints}-size{size:g}-s{s}"
        _write(out, name, inst, plan if with_plans else None)


@app.command("scaling")
def scaling_cmd(
    out: Out,
    seed: Seed = 0,
    count: Annotated[int, typer.Option(help="Instances per point.")] = 5,
    waypoint_counts: Annotated[
        str, typer.Option(help="Waypoint-scaling points (4 vehicles), comma separated.")
    ] = ",".join(map(str, WAYPOINT_COUNTS)),
    vehicle_counts: Annotated[
        str, typer.Option(help="Vehicle-scaling points (20 waypoints), comma separated.")
    ] = ",".join(map(str, VEHICLE_COUNTS)),
    with_plans: Annotated[bool, typer.Option(help="Also write the planted plans.")] = False,
) -> None:
    """The paper's scaling sets: wpN-v4-sI.yaml and vN-wp20-sI.yaml."""
    _count(count)
    out = _out_dir(out)
    for name, inst, plan in make_scaling(
        seed, count=count, waypoint_counts=_ints("--waypoint-counts", waypoint_counts),
        vehicle_counts=_ints("--vehicle-counts", vehicle_counts),
    ):
        _write(out, name, inst, plan if with_plans else None)


def _ints(option: str, text: str) -> list[int]:
    if not text.strip():
        return []
    try:
        vals = [int(t) for t in text.split(",")]
    except ValueError:
        raise UsageError(f"{option}: {text!r} is not a comma-separated list of integers") from None
    check(all(v >= 1 for v in vals), f"{option}: every count must be at least 1")
    return vals


@app.command("tsp")
def tsp_cmd(
    files: Annotated[list[Path], typer.Argument(help="TSPLIB EUC_2D .tsp files.")],
    out: Out,
) -> None:
    """TSPLIB files as one-vehicle closed-tour instances: NAME.yaml per file."""
    out = _out_dir(out)
    for f in files:
        _write(out, f.stem, make_tsp(f))


@app.command("vrptw")
def vrptw_cmd(
    files: Annotated[list[Path], typer.Argument(help="Solomon VRPTW .txt files.")],
    out: Out,
    vehicles: Annotated[int, typer.Option("--vehicles", "-m", help="Vehicles (m of m-VRPTW).")],
) -> None:
    """Solomon files as m-VRPTW instances: NAME-mM.yaml per file."""
    check(vehicles >= 1, f"--vehicles: {vehicles} must be at least 1")
    out = _out_dir(out)
    for f in files:
        _write(out, f"{f.stem}-m{vehicles}", make_vrptw(f, vehicles))


@app.command("maze")
def maze_cmd(
    out: Out,
    seed: Seed = 0,
    count: Annotated[int, typer.Option(help="Instances, seeds SEED .. SEED+COUNT-1.")] = 1,
    walls: Annotated[int, typer.Option(help="Walls of high-cost Gaussians.")] = 4,
    size: Annotated[tuple[float, float], typer.Option(metavar="X_MAX Y_MAX", help="Map x_max y_max.")] = (100.0, 100.0),
) -> None:
    """Router stress mazes: maze-wW-sN.yaml."""
    _count(count)
    out = _out_dir(out)
    for s in range(seed, seed + count):
        _write(out, f"maze-w{walls}-s{s}", make_maze(s, size=size, walls=walls))
