"""The import graph of `wamp_cli` follows the pipeline: no cycle, no private name across modules.

Every import statement counts, those inside functions too (a lazy import is still a dependency),
and each module must import cleanly first in a fresh interpreter.
"""

from __future__ import annotations

import ast
import os
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "wamp_cli"


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}
# Libraries the parent of the fresh-interpreter test imports before it forks a child per module.
THIRD_PARTY = ("numpy", "numba", "pydantic", "yaml", "rich", "typer", "highspy", "matplotlib.pyplot", "pyvrp")


def _is_package(name: str) -> bool:
    return MODULES[name].name == "__init__.py"


def _resolve(module: str, level: int, target: str | None) -> str:
    """The absolute name of `from <level dots><target> import ...` inside `module`."""
    if level == 0:
        return target or ""
    base = module.split(".")
    if not _is_package(module):
        base = base[:-1]
    base = base[: len(base) - (level - 1)]
    return ".".join(base + ([target] if target else []))


def _private_module(module: str) -> bool:
    return any(part.startswith("_") and not part.startswith("__") for part in module.split("."))


def _imports(name: str) -> tuple[set[str], list[str]]:
    """The wamp_cli modules `name` imports, and its uses of other modules' private names (a
    private module, one whose name starts with an underscore, counts as a private name)."""
    tree = ast.parse(MODULES[name].read_text(), str(MODULES[name]))
    deps: set[str] = set()
    private: list[str] = []
    aliases: dict[str, str] = {}  # local name -> the wamp_cli module it is bound to
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "wamp_cli":
                    deps.add(a.name)
                    if a.asname:
                        aliases[a.asname] = a.name
        elif isinstance(node, ast.ImportFrom):
            src = _resolve(name, node.level, node.module)
            if src.split(".")[0] != "wamp_cli":
                continue
            for a in node.names:
                sub = f"{src}.{a.name}"
                if sub in MODULES:  # `from pkg import module`
                    deps.add(sub)
                    aliases[a.asname or a.name] = sub
                else:
                    deps.add(src)
                    if a.name.startswith("_") and not a.name.startswith("__") and src != name:
                        private.append(f"{name}: from {src} import {a.name} (line {node.lineno})")
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                and node.value.id in aliases and node.attr.startswith("_") and not node.attr.startswith("__")):
            private.append(f"{name}: {aliases[node.value.id]}.{node.attr} (line {node.lineno})")
    private += [f"{name}: imports the private module {d}" for d in sorted(deps) if _private_module(d) and d != name]
    deps.discard(name)
    deps.discard("wamp_cli")  # the package's __init__ holds only the version and lazy names
    return {d for d in deps if d in MODULES}, private


GRAPH = {name: _imports(name) for name in MODULES}


def _cycle() -> list[str] | None:
    """One import cycle, as a list of modules, or None."""
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    stack: list[str] = []

    def visit(m: str) -> list[str] | None:
        state[m] = 1
        stack.append(m)
        for d in sorted(GRAPH[m][0]):
            if state.get(d) == 1:
                return stack[stack.index(d):] + [d]
            if d not in state and (found := visit(d)):
                return found
        stack.pop()
        state[m] = 2
        return None

    for m in sorted(GRAPH):
        if m not in state and (found := visit(m)):
            return found
    return None


def test_no_import_cycle():
    cycle = _cycle()
    assert cycle is None, " -> ".join(cycle)


def test_no_private_name_from_another_module():
    found = [p for name in sorted(GRAPH) for p in GRAPH[name][1]]
    assert not found, "\n".join(found)


def _outside_uses(path: Path) -> list[str]:
    """Private wamp_cli names a test or script takes: `from wamp_cli.x import _y`, `x._y` on a
    module bound by an import, and imports of private wamp_cli modules."""
    tree = ast.parse(path.read_text(), str(path))
    found: list[str] = []
    aliases: dict[str, str] = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").startswith("wamp_cli"):
            if _private_module(node.module):
                found.append(f"{path.name}: imports the private module {node.module}")
            for a in node.names:
                sub = f"{node.module}.{a.name}"
                if sub in MODULES:
                    aliases[a.asname or a.name] = sub
                elif a.name.startswith("_") and not a.name.startswith("__"):
                    found.append(f"{path.name}:{node.lineno}: from {node.module} import {a.name}")
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("wamp_cli") and a.asname:
                    aliases[a.asname] = a.name
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in aliases
                and node.attr.startswith("_") and not node.attr.startswith("__")):
            found.append(f"{path.name}:{node.lineno}: {aliases[node.value.id]}.{node.attr}")
    return found


def test_tests_and_scripts_use_no_private_name_of_wamp_cli():
    root = PACKAGE.parent
    here = Path(__file__).resolve()
    paths = [p for p in sorted((root / "tests").rglob("*.py")) if p != here] + sorted((root / "scripts").rglob("*.py"))
    found = [use for p in paths for use in _outside_uses(p)]
    assert not found, "\n".join(found)


def test_the_walker_sees_function_level_imports_and_private_names(tmp_path):
    """The checks above could pass by seeing nothing: they see a lazy import and a `x._y`."""
    assert "wamp_cli.planner" in GRAPH["wamp_cli.commands"][0]  # imported inside `solve`
    assert "wamp_cli.files" in GRAPH["wamp_cli.commands"][0]
    assert "wamp_cli.commands" in GRAPH["wamp_cli.cli"][0]  # imported inside `main`
    GRAPH["wamp_cli.fake_a"] = ({"wamp_cli.fake_b"}, [])
    GRAPH["wamp_cli.fake_b"] = ({"wamp_cli.fake_a"}, [])
    try:
        assert _cycle() is not None
    finally:
        del GRAPH["wamp_cli.fake_a"], GRAPH["wamp_cli.fake_b"]
    MODULES["wamp_cli.fake"] = tmp_path / "fake.py"
    MODULES["wamp_cli._hidden"] = tmp_path / "_hidden.py"
    MODULES["wamp_cli.fake"].write_text("from .timetable import _x\nfrom . import router\nrouter._y\nfrom ._hidden import z\n")
    try:
        deps, private = _imports("wamp_cli.fake")
    finally:
        del MODULES["wamp_cli.fake"], MODULES["wamp_cli._hidden"]
    assert len(private) == 3 and "wamp_cli.router" in deps, private
    outside = tmp_path / "test_fake.py"
    outside.write_text("from wamp_cli.timetable.lp import _x\nfrom wamp_cli import planner as pl\npl._y\n")
    assert len(_outside_uses(outside)) == 2


def test_every_module_imports_first_in_a_fresh_interpreter():
    """Each module imported alone in a new process (forked from one that has imported nothing
    of wamp_cli), so that no module works only because another was imported before it. The
    parent imports the third-party libraries first, so that each child pays for wamp_cli's
    own modules only; a child still binds every name it uses itself."""
    code = (
        "import os, sys, importlib, traceback\n"
        f"for lib in {THIRD_PARTY!r}:\n"
        "    try:\n"
        "        importlib.import_module(lib)\n"
        "    except ImportError:\n"
        "        pass\n"
        "assert not any(m.startswith('wamp_cli') for m in sys.modules)\n"
        "bad = []\n"
        "for name in sys.argv[1:]:\n"
        "    pid = os.fork()\n"
        "    if pid == 0:\n"
        "        try:\n"
        "            importlib.import_module(name)\n"
        "        except BaseException:\n"
        "            traceback.print_exc()\n"
        "            os._exit(1)\n"
        "        os._exit(0)\n"
        "    if os.waitpid(pid, 0)[1] != 0:\n"
        "        bad.append(name)\n"
        "print(' '.join(bad))\n"
    )
    if not hasattr(os, "fork"):
        pytest.skip("needs os.fork")
    names = sorted(m for m in MODULES if m != "wamp_cli.__main__")  # that one runs the command line
    out = subprocess.run([sys.executable, "-c", code, *names], capture_output=True, text=True,
                         timeout=300, cwd=PACKAGE.parent)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "", f"{out.stdout.strip()} failed to import first:\n{out.stderr[-3000:]}"
