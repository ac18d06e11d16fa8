"""The command line: its start-up, its help, and the files `wamp solve` writes.

The start-up checks run the command in a fresh interpreter, through the console script's entry
point (`wamp_cli.cli.main`), and look at what that process imported (each command imports only
what it needs): a test process has long imported everything. The help is read in-process.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
import typer

from wamp_cli import __version__, commands

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "instances" / "example.yaml"
EXAMPLE_PLAN = ROOT / "instances" / "example.plan.json"

# Runs `wamp ARGS...`, then prints, as the last line of standard output, its exit code, the
# modules it imported and those of wamp_cli's modules that hold compiled kernels (`KERNELS`).
PROBE = """
import json, sys
sys.argv = ["wamp", *sys.argv[1:]]
from wamp_cli.cli import main
try:
    main()
    code = 0
except SystemExit as exc:
    code = exc.code
kernels = [name for name, m in list(sys.modules.items()) if name.startswith("wamp_cli") and hasattr(m, "KERNELS")]
print(json.dumps({"code": code, "modules": sorted(sys.modules), "kernels": sorted(kernels)}))
"""

# What the solver needs and the other commands do not: Numba (and so the compiled kernels),
# the optional PyVRP, and matplotlib (only `render` and `bench --plot` draw).
SOLVER_ONLY = ("numba", "llvmlite", "pyvrp", "matplotlib")


def run_wamp(*args: str, probe: str = PROBE) -> tuple[int, str, set[str], list[str]]:
    """Exit code, standard output (less the probe's line), imported modules, kernel modules."""
    proc = subprocess.run([sys.executable, "-c", probe, *args], capture_output=True, text=True,
                          timeout=120, cwd=ROOT)  # fmt: skip
    *out, last = proc.stdout.splitlines() or [""]
    assert last.startswith("{"), f"exit {proc.returncode}: {proc.stderr[-2000:]}"
    probe = json.loads(last)
    return probe["code"], "\n".join(out), set(probe["modules"]), probe["kernels"]


def test_version_imports_no_library():
    """`wamp --version` answers before typer, NumPy or pydantic are imported (well under 0.15 s
    from spawn to exit; each of those alone takes about 0.1 s)."""
    code, out, modules, kernels = run_wamp("--version")
    assert (code, out) == (0, __version__)
    loaded = modules & {*SOLVER_ONLY, "typer", "numpy", "pydantic", "scipy", "yaml", "rich"}
    assert not loaded and not kernels, sorted(loaded) + kernels


def test_version_is_what_the_app_prints(capsys):
    """The quick answer of `cli.main` and the app's own --version option agree."""
    assert commands.run(["--version"]) == 0
    assert capsys.readouterr().out == f"{__version__}\n"


@pytest.mark.parametrize("args", [
    ("validate", str(EXAMPLE_PLAN)),
    ("validate", str(EXAMPLE_PLAN), "--instance", str(EXAMPLE), "--format", "json"),
    ("check", str(EXAMPLE)),
    ("show", str(EXAMPLE_PLAN)),
    ("show", str(EXAMPLE_PLAN), "--format", "csv"),
    ("show", str(EXAMPLE_PLAN), "--format", "json"),
])  # fmt: skip
def test_validate_check_and_show_import_no_numba(args):
    code, out, modules, kernels = run_wamp(*args)
    assert code == 0, out
    loaded = modules & set(SOLVER_ONLY)
    assert not loaded and not kernels, sorted(loaded) + kernels


def test_solve_rejects_bad_input_before_it_imports_the_solver(tmp_path):
    """A bad option, instance or old plan is answered in start-up time: the solver is imported
    only once they were read. (Through `commands.run`: `cli.main` ends a solve with `os._exit`.)"""
    probe = PROBE.replace("from wamp_cli.cli import main", "from wamp_cli.commands import run").replace(
        "    main()\n    code = 0", "    code = run(sys.argv[1:])")
    bad = tmp_path / "bad.yaml"
    bad.write_text(EXAMPLE.read_text(encoding="utf-8").replace("size:", "sise:", 1), encoding="utf-8")
    for args in (("solve", str(bad)), ("solve", str(EXAMPLE), "--seed", "-1"),
                 ("solve", str(tmp_path / "missing.yaml")), ("solve", str(EXAMPLE), "--cell-size", "1000"),
                 ("solve", str(EXAMPLE), "--from", str(bad))):  # fmt: skip
        code, _out, modules, kernels = run_wamp(*args, probe=probe)
        assert code == 2, args
        loaded = modules & set(SOLVER_ONLY)
        assert not loaded and not kernels and "wamp_cli.planner" not in modules, (args, sorted(loaded) + kernels)


def test_generate_is_mounted_only_when_the_command_line_can_reach_it():
    code, out, modules, _ = run_wamp("schema", "plan")
    assert code == 0 and "vehicles" in json.loads(out)["properties"]
    assert "wamp_cli.generate" not in modules and "numba" not in modules
    code, out, modules, _ = run_wamp("--help")
    assert code == 0 and "generate" in out and "wamp_cli.generate.commands" in modules
    code, out, _, _ = run_wamp("generate", "--help")
    assert code == 0 and "planted" in out


def test_dash_h_is_help_in_every_command(capsys):
    code, out, modules, _ = run_wamp("-h")
    assert code == 0 and "Usage:" in out and "solve" in out and "generate" in out
    for args in (["solve", "-h"], ["generate", "planted", "-h"], ["generate", "-h"], ["bench", "-h"]):
        assert commands.run(args) == 0, args
        out = capsys.readouterr().out
        assert out.startswith("Usage: ") and f" {args[-2]} " in out, args
        assert "-h, --help" in out
    code, out, _, _ = run_wamp()  # no command at all: the same help, and the exit code of a usage error
    assert code == 2 and out.startswith("Usage: ") and "-h, --help" in out
    code, out, modules, _ = run_wamp("--version")  # still answered before typer is imported
    assert (code, out) == (0, __version__) and "typer" not in modules


def _commands(group, path=()):
    """(command path, click command) of every command of the app, `generate`'s kinds too."""
    for name, command in group.commands.items():
        if hasattr(command, "commands"):  # a group
            yield from _commands(command, (*path, name))
        else:
            yield (*path, name), command


def _app_commands():
    commands.mount_generate()
    return list(_commands(typer.main.get_command(commands.app)))


@pytest.mark.parametrize("path", [p for p, _ in _app_commands()], ids=" ".join)
def test_help_is_readable_at_80_columns(path, capsys, monkeypatch):
    """Every option's name appears whole; no line is wider than the terminal; a flag takes no
    `<bool>` value."""
    monkeypatch.setenv("COLUMNS", "80")
    command = dict(_app_commands())[path]
    assert commands.run([*path, "--help"]) == 0
    out = capsys.readouterr().out
    assert max(len(line) for line in out.splitlines()) <= 80, out
    assert "<bool>" not in out and "…" not in out, out
    for param in command.params:
        for name in (*param.opts, *param.secondary_opts):
            if name.startswith("-"):
                assert re.search(rf"(?<![\w-]){re.escape(name)}(?![\w-])", out), f"{name} is cut: {out}"


def test_solve_writes_the_plan_as_its_extension_says(tmp_path):
    """`-o plan.yaml` writes YAML that `wamp validate` reads; `-o plan.json`, JSON."""
    for name in ("plan.yaml", "plan.json"):
        proc = subprocess.run([sys.executable, "-m", "wamp_cli", "solve", str(EXAMPLE), "-o", str(tmp_path / name),
                               "--max-iterations", "5", "--time-limit", "60"],
                              capture_output=True, text=True, timeout=120, cwd=ROOT)  # fmt: skip
        assert proc.returncode in (0, 1), proc.stderr
    text = (tmp_path / "plan.yaml").read_text()
    assert text.startswith("format: wamp-plan/1\n")
    assert json.loads((tmp_path / "plan.json").read_text())["format"] == "wamp-plan/1"
    from wamp_cli.files import load_plan

    assert load_plan(tmp_path / "plan.yaml").vehicles == load_plan(tmp_path / "plan.json").vehicles
    code, out, _, _ = run_wamp("validate", str(tmp_path / "plan.yaml"), "--instance", str(EXAMPLE))
    assert out.splitlines()[-1].startswith("valid: "), out
