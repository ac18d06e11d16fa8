"""One exception tree for everything wamp reports to a user.

The command line turns each of these into one line on standard error and an exit code;
a traceback reaching a user is a bug.
"""

from __future__ import annotations


class WampError(Exception):
    """Base of every error wamp raises on purpose."""

    exit_code = 2


class InputError(WampError):
    """A file could not be read or parsed (missing, binary, truncated, bad YAML/JSON)."""


class InstanceError(WampError):
    """An instance breaks a rule of the contract. The message names field, value and rule."""


class OutputError(WampError):
    """A file could not be written (a folder at that path, a file where a folder should be, no
    permission, a full disk)."""


class PlanError(WampError):
    """A plan file is structurally malformed (not a rule violation, which the validator lists)."""


class UsageError(WampError):
    """A command-line option has a bad value."""


class ParamError(UsageError, ValueError):
    """A parameter with a bad value: names the parameter, the value and the rule it breaks.

    Raised by the parameter classes (`SolveParams`, `SequencerParams`, `BenchParams`, ...),
    which name their fields; the command line names the option instead (`as_option`). Also a
    `ValueError`, as a bad argument is in Python.
    """

    def __init__(self, field: str, value: object, rule: str):
        self.field, self.value, self.rule = field, value, rule
        super().__init__(f"{field}: {value!r} {rule}")

    def as_option(self) -> UsageError:
        """The same error as the command line tells it: `--time-limit: -1.0 must be ...`."""
        return UsageError(f"--{self.field.replace('_', '-')}: {self.value!r} {self.rule}")
