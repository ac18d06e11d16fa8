"""The `wamp` entry point: runs the command line of `wamp_cli.commands`.

Cheap to import, so that `wamp --version` answers at once: it is told here, without typer,
which with the app it builds takes a few tenths of a second (docs/design.md). Every other
command line goes to `commands.run`; `wamp_cli.cli.app` is the typer app, imported on first use.
"""

from __future__ import annotations

import os
import sys

from . import __version__


def main() -> None:
    """Entry point: run the command line, turning our errors into one line and an exit code.

    After `wamp solve` the process ends with `os._exit`, once standard output and error are
    flushed: its files were written and closed (atomically) before, its forked children are
    gone, and Python's own teardown of the loaded modules (Numba's compiler among them) took
    a noticeable part of a second (docs/design.md). Other commands (`wamp bench`'s worker
    pool, say) exit normally.
    """
    argv = sys.argv[1:]
    if argv == ["--version"]:  # what the app's own --version prints
        print(__version__)
        sys.exit(0)
    from . import commands

    code = commands.run(argv)
    if not commands.fast_exit:
        sys.exit(code)
    for stream in (sys.stdout, sys.stderr):
        try:
            if stream is not None:
                stream.flush()
        except (OSError, ValueError):  # a reader that went away, or a closed stream
            pass
    os._exit(code)


def __getattr__(name: str) -> object:
    # `wamp_cli.cli.app`, the whole typer app (`generate` mounted), for CliRunner and other
    # callers of the app itself; imported on first use, so that importing this module stays cheap.
    if name == "app":
        from . import commands

        commands.mount_generate()
        return commands.app
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
