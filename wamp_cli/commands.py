"""The commands of `wamp` (typer), run by `cli.main`. Every `WampError` becomes one line on stderr
and exit 2.

Each command imports what it needs inside its function, so that a command pays only for its
own libraries (`wamp validate` never loads Numba, `wamp schema` not even NumPy), and `wamp
generate` is mounted only when the command line can reach it (`mount_generate`).
"""

from __future__ import annotations

import json
import os
import signal
import time
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING

import typer
from typer._click import exceptions as click_errors  # typer's own click (no public name for it)

from . import __version__
from .errors import ParamError, UsageError, WampError
from .options import PlannerMethod, SequencerMethod, StopRule, Surrogate, TimetableMethod

if TYPE_CHECKING:
    from .model import Instance

# Click's own help layout (rich_markup_mode=None): at 80 columns it wraps the help text and
# never cuts an option's name, and a flag shows no `<bool>`; `-h` is `--help` in every command.
HELP_SETTINGS = {"help_option_names": ["-h", "--help"]}

app = typer.Typer(
    name="wamp",
    help="Waypoint Allocation and Motion Planning for fixed-wing fleets.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    context_settings=HELP_SETTINGS,
)


class OutFormat(StrEnum):
    text = "text"
    json = "json"


class ShowFormat(StrEnum):
    text = "text"
    csv = "csv"
    json = "json"


class PictureFormat(StrEnum):
    png = "png"
    svg = "svg"


class SchemaKind(StrEnum):
    instance = "instance"
    plan = "plan"


@app.command()
def solve(
    instance: str = typer.Argument(..., help="Instance file (YAML or JSON), or - for standard input."),
    out: str = typer.Option(
        "-", "-o", "--out", help="Plan file to write: .json, or .yaml/.yml for YAML; - for standard output (JSON)."
    ),
    time_limit: float = typer.Option(10.0, "--time-limit", help="Seconds for the whole run."),
    max_iterations: int | None = typer.Option(
        None, "--max-iterations", help="Sequencer iteration budget and no clock at all, not even the time limit (experiments)."
    ),
    surrogate: Surrogate = typer.Option(Surrogate.GREEDY, "--surrogate", help="Sequencer's estimate of a schedule's cost."),
    seed: int = typer.Option(0, "--seed", help="Random seed."),
    makespan_weight: float | None = typer.Option(
        None, "--makespan-weight", help="Override the instance's objective.makespan_weight (the plan embeds it)."
    ),
    report: str | None = typer.Option(None, "--report", help="Also write the timing report (JSON) here."),
    sequencer: SequencerMethod = typer.Option(
        SequencerMethod.AUTO, "--sequencer",
        help="tabu: the paper's search; pyvrp: PyVRP's search on the VRPTW part, then the tabu search; "
        "tour: 2-opt and Or-opt on each route without windows, then the tabu search; nn: nearest neighbour; "
        "auto: tour for a TSP, pyvrp without relative constraints or makespan weight, else tabu.",
    ),
    effort: float = typer.Option(1.0, "--effort", help="Scales the sequencer's work budget (2: twice the search)."),
    stop: StopRule = typer.Option(
        StopRule.WORK, "--stop", help="work: stop on work done (repeatable); clock: the paper's quarter-second stall."
    ),
    timetable: TimetableMethod = typer.Option(TimetableMethod.LP, "--timetable", help="Final timetable: HiGHS LP or greedy."),
    cell_size: float | None = typer.Option(None, "--cell-size", help="Grid cell size (default: the smallest turn radius)."),
    method: PlannerMethod = typer.Option(
        PlannerMethod.WAMP, "--method", help="wamp: the staged planner; astar: the paper's unified A* baseline."
    ),
    node_limit: int = typer.Option(200_000, "--node-limit", help="Expansion limit of --method astar."),
    previous: str | None = typer.Option(
        None, "--from", help="Re-plan from this earlier plan (of this or an edited instance): its orders seed "
        "the search, and the new plan stays close to it."
    ),
    at: float | None = typer.Option(
        None, "--at", help="With --from: re-plan in flight at this time (the instance's unit): the old plan's "
        "past is kept, the rest planned from where the vehicles are."
    ),
    lost: list[str] = typer.Option(
        [], "--lost", help="With --at: this vehicle flies nothing after the time (repeat for several)."
    ),
    switch_gain: float = typer.Option(
        0.01, "--switch-gain", help="With --from: the surrogate cost share a waypoint's change of vehicle must save "
        "(0.01: 1 % per waypoint moved; 0: any saving)."
    ),
) -> None:
    """Plan who visits what, when, and the route each vehicle flies.

    Exit 0 complete, 1 partial or infeasible (the plan is still written), 2 bad input.
    """
    from . import STARTED, compiled, interrupt
    from .files import (
        PLAN_FORMATS,
        REPORT_FORMATS,
        check_output_path,
        load_instance,
        load_plan,
        output_format,
        plan_to_json,
        plan_to_yaml,
        write_text_atomic,
    )
    from .params import SolveParams, check_cell_size

    global fast_exit
    fast_exit = True
    started = STARTED  # --time-limit counts from the first import: start-up and loading are part of the run
    try:
        params = SolveParams(
            surrogate=surrogate,
            sequencer=sequencer,
            timetable=timetable,
            seed=seed,
            time_limit=time_limit,
            max_iterations=max_iterations,
            makespan_weight=makespan_weight,
            cell_size=cell_size,
            effort=effort,
            stop=stop,
            switch_gain=switch_gain,
        )
    except ParamError as exc:
        raise exc.as_option() from None
    if at is not None and previous is None:
        raise UsageError("--at: re-planning in flight needs the plan being flown (--from OLD.plan.json)")
    if lost and at is None:
        raise UsageError("--lost: needs --at, the time from which the vehicle flies nothing")
    if previous is not None and method is PlannerMethod.ASTAR:
        raise UsageError("--from: re-planning needs --method wamp; the A* baseline plans from scratch")
    check_output_path(out)  # before the solve, not after it
    plan_format = output_format("--out", out, PLAN_FORMATS)
    if report:
        check_output_path(report)
        output_format("--report", report, REPORT_FORMATS)
    if method is PlannerMethod.ASTAR:
        from .astar_baseline import solve_astar

        if node_limit < 1:
            raise UsageError(f"--node-limit: {node_limit} must be positive")
        inst = load_instance(instance)
        _warn_findings(inst)
        # Seconds left of the run (start-up counts), less a little for writing the plan.
        left = max(0.05, time_limit - (time.perf_counter() - started) - 0.2)
        result = solve_astar(inst, node_limit=node_limit, time_limit=left)
        typer.echo(f"astar: {result.status.value}: {result.message}", err=True)
        plan = result.plan
    else:
        try:
            with interrupt.handle_signals():
                inst = load_instance(instance)
                try:
                    check_cell_size(inst, cell_size)
                except ParamError as exc:
                    raise exc.as_option() from None
                old_plan = load_plan(previous) if previous is not None else None
                # The solver (NumPy's heavy users, Numba, the kernels) is imported only now, after
                # the options, the instance and the old plan were read: bad input is answered in
                # start-up time.
                from .planner import solve as run_solver

                _warn_findings(inst)
                if interrupt.requested() is not None:
                    raise interrupt.Interrupted(interrupt.requested(), "loading")
                compiled.skip_blas_check()
                loaded = compiled.load()
                if loaded.compiled:  # the first run on this machine; the time limit starts after it
                    typer.echo(f"wamp: compiled its kernels in {loaded.seconds:.1f} s "
                               "(once for this machine: they are kept on disk)", err=True)
                    started = time.perf_counter()
                if at is not None:
                    from .inflight import solve_in_flight

                    plan = solve_in_flight(inst, old_plan, at, lost, params, started=started)
                else:
                    plan = run_solver(inst, params, started=started, previous=old_plan)
        except interrupt.Interrupted as exc:
            typer.echo(f"error: {exc}; nothing written", err=True)
            raise typer.Exit(128 + exc.signum) from None
    stages = (plan.stats or {}).get("stages", {})
    for warning in stages.get("precompute", {}).get("warnings", []):
        typer.echo(f"warning: {warning}", err=True)
    if stages.get("sequencer", {}).get("stopped") == "time_limit":
        typer.echo("warning: the time limit cut the sequencer's search short, so this plan depends on how fast "
                   "the machine was; a longer --time-limit or a lower --effort makes it repeatable", err=True)
    write_text_atomic(out, plan_to_yaml(plan) if plan_format == "yaml" else plan_to_json(plan))
    if report:
        write_text_atomic(report, json.dumps({"solver": plan.solver, "stats": plan.stats}, indent=1) + "\n")
    n_un = len(plan.unassigned)
    typer.echo(
        f"{plan.status}: cost {plan.cost:.6g}, makespan {plan.makespan:.6g}, objective {plan.objective:.6g}, "
        f"{n_un} unassigned, {plan.stats['seconds']:.2f} s",
        err=True,
    )
    for u in plan.unassigned:
        typer.echo(_unassigned_line(u), err=True)
    if any(w.priority for w in plan.instance.waypoints):
        typer.echo(_priority_line(plan), err=True)
    if method is not PlannerMethod.ASTAR:
        sig = interrupt.requested()
        if sig is not None:
            typer.echo(f"interrupted by {signal.Signals(sig).name}: wrote the best plan found so far", err=True)
            raise typer.Exit(128 + sig)
    raise typer.Exit(0 if plan.status == "complete" else 1)


def _warn_findings(inst: Instance) -> None:
    """The pre-flight check's findings, as warnings: the solve goes on and plans what it can."""
    from .check import check_instance

    for finding in check_instance(inst):
        typer.echo(f"warning: {finding}", err=True)


@app.command()
def check(
    instance: str = typer.Argument(..., help="Instance file (YAML or JSON), or - for standard input."),
) -> None:
    """Report what in an instance cannot work, or is probably a mistake, without solving.

    One line per finding, naming the field. Exit 0 none, 1 findings, 2 unreadable or invalid.
    """
    from .check import check_instance
    from .files import load_instance

    inst = load_instance(instance)
    findings = check_instance(inst)
    for finding in findings:
        typer.echo(str(finding))
    name = "standard input" if instance == "-" else instance
    if findings:
        typer.echo(f"{name}: {len(findings)} finding{'s' if len(findings) != 1 else ''}", err=True)
        raise typer.Exit(1)
    vehicles, waypoints = len(inst.vehicles), len(inst.waypoints)
    typer.echo(f"ok: {name}: {vehicles} vehicle{'s' if vehicles != 1 else ''}, "
               f"{waypoints} waypoint{'s' if waypoints != 1 else ''}, nothing found", err=True)
    raise typer.Exit(0)


@app.command()
def validate(
    plan: str = typer.Argument(..., help="Plan file (JSON or YAML), or - for standard input."),
    instance: Path | None = typer.Option(None, "--instance", help="Also check the embedded instance equals this file."),
    against: str | None = typer.Option(
        None, "--against", help="Check the plan's routes against this edited instance instead (YAML or JSON, or -)."
    ),
    fmt: OutFormat = typer.Option(OutFormat.text, "--format", help="Report as text or JSON."),
) -> None:
    """Check a plan against every rule of the contract, trusting none of its numbers.

    Exit 0 valid and complete, 1 violations or incomplete, 2 unreadable.
    """
    from .files import load_instance, load_plan
    from .validate import instance_difference, validate_plan

    if against is not None:
        _validate_against(plan, instance, against, fmt)
    p = load_plan(plan)
    if instance is not None:
        other = load_instance(instance)
        diff = instance_difference(p.instance, other)
        if diff:
            raise WampError(f"{plan}: embedded instance differs from {instance}: {diff}")
    violations = validate_plan(p)
    valid = not violations
    complete = p.status == "complete" and valid
    if fmt is OutFormat.json:
        doc = {
            "valid": valid,
            "complete": complete,
            "status": p.status,
            "violations": [v.to_dict() for v in violations],
            "unassigned": [u.model_dump() for u in p.unassigned],
            "unassigned_by_priority": {str(k): n for k, n in _unassigned_by_priority(p).items()},
        }
        typer.echo(json.dumps(doc, indent=1))
    else:
        for v in violations:
            typer.echo(str(v))
        for u in p.unassigned:
            typer.echo(_unassigned_line(u))
        if any(w.priority for w in p.instance.waypoints):
            typer.echo(_priority_line(p))
        if valid:
            typer.echo(f"valid: {p.status}, cost {p.cost:.6g}, makespan {p.makespan:.6g}, objective {p.objective:.6g}")
        else:
            typer.echo(f"invalid: {len(violations)} violation{'s' if len(violations) != 1 else ''}")
    raise typer.Exit(0 if complete else 1)


def _validate_against(plan: str, instance: Path | None, against: str, fmt: OutFormat) -> None:
    """`wamp validate PLAN --against EDITED`: what the edit broke of the plan's routes."""
    from .against import validate_against
    from .files import load_instance, load_plan

    if instance is not None:
        raise UsageError("--instance and --against cannot be given together: --instance checks that the plan was "
                         "made for FILE, --against checks it on an edited instance")
    if plan == "-" and against == "-":
        raise UsageError("--against: - and PLAN - would both read standard input; give one of them as a file")
    report = validate_against(load_plan(plan), load_instance(against))
    if fmt is OutFormat.json:
        typer.echo(json.dumps(report.to_dict(), indent=1))
        raise typer.Exit(0 if report.complete else 1)
    for edit in report.edits:
        typer.echo(f"edit: {edit}")
    for v in report.violations:
        typer.echo(str(v))
    for u in report.plan.unassigned:
        typer.echo(_unassigned_line(u))
    old, new = report.old, report.new
    numbers = (f"cost {new.cost:.6g} (was {old.cost:.6g}), makespan {new.makespan:.6g} (was {old.makespan:.6g}), "
               f"objective {new.objective:.6g} (was {old.objective:.6g})")
    n, m = len(report.violations), len(report.plan.unassigned)
    if report.complete:
        typer.echo(f"still holds: complete, {numbers}")
    elif report.valid:
        typer.echo(f"holds but incomplete: {m} waypoint{'s' if m != 1 else ''} missing, {numbers}")
    else:
        missing = f", {m} waypoint{'s' if m != 1 else ''} missing" if m else ""
        typer.echo(f"broken: {n} violation{'s' if n != 1 else ''}{missing}, {numbers}")
    if report.before_edit:
        k = len(report.before_edit)
        typer.echo(f"note: the plan already broke {k} rule{'s' if k != 1 else ''} on its own instance "
                   f"(wamp validate {plan} lists them)", err=True)
    raise typer.Exit(0 if report.complete else 1)


@app.command()
def show(
    plan: str = typer.Argument(..., help="Plan file (JSON), or - for standard input."),
    fmt: ShowFormat = typer.Option(ShowFormat.text, "--format", help="text (a table per vehicle), csv (a row per visit) or json."),
) -> None:
    """Print each vehicle's itinerary, the unassigned waypoints and a summary of the plan.

    Per visit: time, window, slack, heading, and the length and cost of the leg flown to it,
    recomputed from the path. Exit 0 for a readable plan, 2 unreadable.
    """
    from .files import load_plan
    from .show import as_csv, as_json, as_text, itinerary

    it = itinerary(load_plan(plan))
    if fmt is ShowFormat.csv:
        typer.echo(as_csv(it), nl=False)
        if it.balance.hint:  # a script reads the rows; a person at the terminal still sees it
            typer.echo(f"hint: {it.balance.hint}", err=True)
    elif fmt is ShowFormat.json:
        typer.echo(as_json(it), nl=False)
    else:
        typer.echo(as_text(it), nl=False)
    raise typer.Exit(0)


@app.command()
def bench(
    folder: Path = typer.Argument(..., help="Folder of instances (*.yaml, *.yml, *.json; subfolders are groups)."),
    jobs: int = typer.Option(1, "--jobs", help="Worker processes."),
    time_limit: float = typer.Option(10.0, "--time-limit", help="Seconds per solve."),
    surrogate: list[Surrogate] = typer.Option(
        [Surrogate.GREEDY], "--surrogate", help="Surrogate(s) to run; repeat the option for several."
    ),
    seed: int = typer.Option(0, "--seed", help="Random seed for every solve."),
    max_iterations: int | None = typer.Option(None, "--max-iterations", help="Deterministic iteration budget."),
    out: str | None = typer.Option(None, "--out", help="Results file: .csv or .json."),
    plot: str | None = typer.Option(None, "--plot", help="Time against cost picture: .png or .svg."),
) -> None:
    """Solve and validate every instance in FOLDER, with progress, a summary table and results.

    Exit 0 only when every plan is valid.
    """
    from .bench import (
        BenchParams,
        bench_exit_code,
        check_outputs,
        plot_results,
        print_table,
        run_bench,
        summarize,
        write_results,
    )

    try:
        params = BenchParams(jobs=jobs, time_limit=time_limit, surrogates=tuple(surrogate), seed=seed,
                             max_iterations=max_iterations)  # fmt: skip
    except ParamError as exc:
        raise exc.as_option() from None
    check_outputs(out, plot)  # before any solve, not after minutes of them
    rows = run_bench(folder, params)
    summaries = summarize(rows)
    print_table(rows, summaries)
    if out is not None:
        write_results(rows, summaries, out)
        typer.echo(f"wrote {out}", err=True)
    if plot is not None:
        plot_results(summaries, plot)
        typer.echo(f"wrote {plot}", err=True)
    raise typer.Exit(bench_exit_code(rows))


def _unassigned_by_priority(plan) -> dict[int, int]:
    """Unassigned waypoints per priority of the plan's instance, highest priority first."""
    from .priority import Priorities

    index = plan.instance.waypoint_index()
    left_out = [index[u.waypoint] for u in plan.unassigned if u.waypoint in index]
    return Priorities.of(plan.instance).counts(left_out)


def _priority_line(plan) -> str:
    """`unassigned by priority: 2: 0, 1: 1, 0: 3`, highest priority first."""
    counts = _unassigned_by_priority(plan)
    return "unassigned by priority: " + ", ".join(f"{k}: {n}" for k, n in counts.items())


def _unassigned_line(u) -> str:
    """`unassigned w7: reason`; wamp's own reasons already begin with the waypoint's id."""
    reason = u.reason or "no reason given"
    return f"unassigned {reason}" if reason.startswith(f"{u.waypoint}:") else f"unassigned {u.waypoint}: {reason}"


@app.command()
def render(
    file: str = typer.Argument(..., help="An instance or a plan (YAML or JSON), or -."),
    out: str = typer.Option(..., "-o", "--out", help="Picture to write: .png or .svg, or - for standard output."),
    fmt: PictureFormat | None = typer.Option(
        None, "--format", help="With -o -: png (the default) or svg. Otherwise the extension decides."
    ),
) -> None:
    """Draw an instance or a plan: cost heat map, keep-outs, waypoints and their constraints,
    starts, and a plan's paths and timeline."""
    from .files import check_output_path, load_any
    from .render import render as draw

    if out != "-":
        suffix = Path(out).suffix.lower()
        if suffix not in {".png", ".svg"}:
            raise UsageError(f"--out: {out!r} must end in .png or .svg, or be - for standard output")
        if fmt is not None and suffix != f".{fmt.value}":
            raise UsageError(f"--format: {fmt.value!r} contradicts --out {out!r}; the extension decides (--format is for -o -)")
    check_output_path(out)
    draw(load_any(file), out, fmt=None if fmt is None else fmt.value)
    if out != "-":
        typer.echo(f"wrote {out}", err=True)


@app.command()
def schema(kind: SchemaKind = typer.Argument(..., help="instance or plan")) -> None:
    """Print the JSON Schema of the instance or the plan format."""
    from .schema import json_schema

    typer.echo(json.dumps(json_schema(kind.value), indent=2))


def mount_generate() -> None:
    """Add `wamp generate` (once). That imports every generator, which no other command uses,
    and NumPy with them, which `wamp schema` does not need either."""
    if any(group.name == "generate" for group in app.registered_groups):
        return
    try:
        from .generate.commands import app as generate_app
    except ImportError:  # pragma: no cover - only while the package is being assembled
        return
    app.add_typer(generate_app, name="generate", help="Write instance sets (deterministic by seed).")


def reaches_generate(argv: list[str]) -> bool:
    """Whether the command line `argv` may need `wamp generate`: unless it runs one of the other
    commands, it may (the root's help lists `generate`, and a mistyped command is answered
    with the nearest names)."""
    others = {info.name or info.callback.__name__ for info in app.registered_commands}
    return not argv or argv[0] not in others


@app.callback(invoke_without_command=True)
def _root(
    version: bool = typer.Option(False, "--version", help="Print the version and exit."),
) -> None:
    if version:
        typer.echo(__version__)
        raise typer.Exit(0)


fast_exit = False  # set by `solve` once it has started: `cli.main` then ends with `os._exit`


def run(argv: list[str]) -> int:
    """Run the command line `argv` (the arguments after `wamp`) and return its exit code, each
    error told in one line."""
    if reaches_generate(argv):
        mount_generate()
    try:
        # Not standalone: --help and Exit return their code; a usage error (a bad option value,
        # a missing argument) comes here as an exception, to be told in one line.
        code = app(args=argv, standalone_mode=False)
        return code if isinstance(code, int) else 0
    except click_errors.NoArgsIsHelpError as exc:  # plain `wamp` or `wamp generate`: the help,
        if exc.format_message().strip():  # on standard output as `wamp -h` prints it
            typer.echo(exc.format_message())
        return exc.exit_code
    except click_errors.ClickException as exc:
        where = f" (see: {exc.ctx.command_path} --help)" if getattr(exc, "ctx", None) is not None else ""
        message = " ".join(exc.format_message().replace("Value error, ", "").split())
        typer.echo(f"error: {message}{where}", err=True)
        return exc.exit_code
    except typer.Abort:
        typer.echo("interrupted", err=True)
        return 130
    except SystemExit as exc:
        if exc.code is None or isinstance(exc.code, int):
            return exc.code or 0
        typer.echo(str(exc.code), err=True)
        return 1
    except WampError as exc:
        typer.echo(f"error: {exc}", err=True)
        return exc.exit_code
    except KeyboardInterrupt:
        typer.echo("interrupted", err=True)
        return 130
    except Exception as exc:  # noqa: BLE001 - the last line of defence against tracebacks
        if os.environ.get("WAMP_DEBUG"):
            raise
        typer.echo(f"internal error: {type(exc).__name__}: {exc} (a bug; WAMP_DEBUG=1 shows the traceback)", err=True)
        return 3
    return 0
