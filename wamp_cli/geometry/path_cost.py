"""Cost of flying a path: the cost rate integrated along its segments (the contract's cost).

The base rate integrates exactly, each Gaussian exactly along a line (`costfield`) and by
graded Gauss-Legendre between the critical points along an arc (`arc_integral`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from ..model import CostField
from .arc_integral import arc_integral
from .costfield import Field, line_gaussian
from .segments import Seg

# Integrals computed in this process, of the latest cost field only (the values of one field
# mean nothing for another): a solve's assembly and its validator integrate the same written
# segments, and a re-plan the old plan's unchanged ones. Emptied when it grows past MEMO_SIZE.
MEMO_SIZE = 50_000  # about 300 bytes each
_memo_spec: CostField | None = None
_memo: dict[tuple[Seg, float], float] = {}


def _integrals(field: Field) -> dict[tuple[Seg, float], float]:
    """The memo of `field`'s cost field: the shared one when it is the latest field's."""
    global _memo_spec, _memo
    mine = getattr(field, "_integrals", None)
    if mine is None:
        if _memo_spec is None or _memo_spec != field.spec:
            _memo_spec, _memo = field.spec, {}
        mine = field._integrals = _memo
    if len(mine) > MEMO_SIZE:
        mine.clear()
    return mine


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
    memo = _integrals(field)
    got = memo.get((seg, length))
    if got is not None:
        return got
    if seg.k == 0:
        for i in range(field.h.size):
            total += line_gaussian(field, i, seg, length)
    else:
        total += arc_integral(field, seg, length)
    memo[(seg, length)] = total
    return total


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
