"""Cost of flying a path: the cost rate integrated along its segments (the contract's cost).

The base rate integrates exactly, each Gaussian exactly along a line (`costfield`) and by
graded Gauss-Legendre between the critical points along an arc (`arc_integral`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from .arc_integral import arc_integral
from .costfield import Field, line_gaussian
from .segments import Seg


def segment_integral(field: Field, seg: Seg, upto: float | None = None) -> float:
    """Line integral of the cost rate along `seg` from its start to arc length `upto`.

    The base rate integrates exactly, each Gaussian exactly along a line and by graded
    Gauss-Legendre between the critical points along an arc.
    """
    length = seg.length if upto is None else min(max(upto, 0.0), seg.length)
    if not length > 0.0:
        return 0.0
    total = field.base * length
    if field.uniform:
        return total
    if seg.k == 0:
        for i in range(field.h.size):
            total += line_gaussian(field, i, seg, length)
        return total
    return total + arc_integral(field, seg, length)


def path_integral(field: Field, segs: Sequence[Seg], upto: float | None = None) -> float:
    """Line integral of the cost rate along consecutive segments, up to arc length `upto`."""
    total = 0.0
    left = math.inf if upto is None else upto
    for seg in segs:
        if left <= 0.0:
            break
        total += segment_integral(field, seg, min(seg.length, left))
        left -= seg.length
    return total


def path_cost(field: Field, segs: Sequence[Seg], speed: float, upto: float | None = None) -> float:
    """The contract's vehicle cost: the line integral up to `upto`, divided once by the speed."""
    return path_integral(field, segs, upto) / speed
