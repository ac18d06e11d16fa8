"""Small helpers shared by the generators: argument checks, rounding, YAML text, file names."""

from __future__ import annotations

import math
from collections.abc import Sequence

import yaml

from ..errors import UsageError
from ..files import instance_to_data
from ..model import Instance


def check(cond: bool, message: str) -> None:
    """Raise a one-line UsageError unless `cond`."""
    if not cond:
        raise UsageError(message)


def check_size(size: Sequence[float]) -> tuple[float, float]:
    check(len(size) == 2, f"size: expected two numbers (x_max, y_max), got {list(size)}")
    x, y = float(size[0]), float(size[1])
    check(x > 0 and y > 0 and math.isfinite(x) and math.isfinite(y),
          f"size: {x:g} x {y:g} is not positive and finite")
    return x, y


def check_range(name: str, r: Sequence[float], *, positive: bool = True) -> tuple[float, float]:
    check(len(r) == 2, f"{name}: expected a pair (low, high), got {list(r)}")
    lo, hi = float(r[0]), float(r[1])
    check(math.isfinite(lo) and math.isfinite(hi) and lo <= hi,
          f"{name}: ({lo:g}, {hi:g}) is not an ordered pair of finite numbers")
    if positive:
        check(lo > 0, f"{name}: low end {lo:g} must be above 0")
    return lo, hi


def check_fraction(name: str, x: float) -> float:
    check(0.0 <= x <= 1.0, f"{name}: {x:g} is not a fraction in [0, 1]")
    return float(x)


def quantum(scale: float, digits: int = 4) -> float:
    """A rounding step about `digits` decimal places below the magnitude of `scale`."""
    scale = max(abs(scale), 1e-12)
    return 10.0 ** (math.floor(math.log10(scale)) - digits)


def _decimals(q: float) -> int:
    return max(0, -math.floor(math.log10(q) + 1e-9))


def round_to(x: float, q: float) -> float:
    return round(round(x / q) * q, _decimals(q))


def floor_to(x: float, q: float) -> float:
    """Largest multiple of q at or below x (as a tidy float)."""
    v = round(math.floor(x / q) * q, _decimals(q))
    while v > x:
        v = round(v - q, _decimals(q))
    return v


def ceil_to(x: float, q: float) -> float:
    """Smallest multiple of q at or above x (as a tidy float)."""
    v = round(math.ceil(x / q) * q, _decimals(q))
    while v < x:
        v = round(v + q, _decimals(q))
    return v


def instance_yaml(instance: Instance, *, compact: bool = False) -> str:
    """The instance file text, keys in model order: every default filled in, or with
    `compact` the defaults left out (the same instance once parsed)."""
    if compact:
        data = instance.model_dump(mode="json", by_alias=True, exclude_defaults=True)
    else:
        data = instance_to_data(instance)
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)
