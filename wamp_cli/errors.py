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
