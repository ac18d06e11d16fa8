"""wamp: Waypoint Allocation and Motion Planning for fixed-wing fleets.

Python API: `wamp_cli.solve(instance, **options) -> Plan`, `wamp_cli.load_instance(path)`,
`wamp_cli.validate_plan(plan) -> list[Violation]`.
"""

import time
from typing import Any

__version__ = "0.1.0"

# When this process began to matter: `wamp solve --time-limit` counts its imports and loading.
STARTED = time.perf_counter()

_LAZY = {
    "solve": ("planner", "solve"),
    "SolveParams": ("planner", "SolveParams"),
    "load_instance": ("files", "load_instance"),
    "load_plan": ("files", "load_plan"),
    "validate_plan": ("validate", "validate_plan"),
    "Instance": ("model", "Instance"),
    "Plan": ("model", "Plan"),
}

__all__ = ["__version__", *_LAZY]


def __getattr__(name: str) -> Any:
    # Lazy, so `import wamp_cli` stays cheap for the command line.
    if name in _LAZY:
        from importlib import import_module

        module, attr = _LAZY[name]
        return getattr(import_module(f"wamp_cli.{module}"), attr)
    raise AttributeError(f"module 'wamp_cli' has no attribute {name!r}")
