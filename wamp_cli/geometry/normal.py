"""The standard normal's mass between two points, over arrays, compiled with Numba.

`Field.line_integrals` needs erf and erfc of whole arrays. NumPy has neither; scipy.special
has them, but importing it would add to every `wamp solve`'s start-up, while the solver's
process loads Numba anyway, whose `math.erf` and `math.erfc` are the C library's.
`wamp_cli.geometry.costfield` imports this module only inside `line_integrals`, so the
commands that never integrate lines (`validate`, `check`) do not start Numba.
"""

from __future__ import annotations

import math

import numpy as np

from ..compiled import kernel


@kernel
def _erf_difference(z0, z1, out):
    # erf(z1) - erf(z0), taken where it loses no digits: on the far side of 0 through erfc,
    # whose small values keep their precision where erf's differences of values near 1 would not.
    for k in range(z0.size):
        a, b = z0[k], z1[k]
        if a >= 0.0:
            out[k] = math.erfc(a) - math.erfc(b)
        elif b <= 0.0:
            out[k] = math.erfc(-b) - math.erfc(-a)
        else:
            out[k] = math.erf(b) - math.erf(a)
    return out


def erf_difference(z0: np.ndarray, z1: np.ndarray) -> np.ndarray:
    """erf(z1) - erf(z0) elementwise for two float arrays of the same shape (NaN where either
    is NaN), computed without cancellation where both lie on one side of 0."""
    a = np.ascontiguousarray(z0, dtype=np.float64).ravel()
    b = np.ascontiguousarray(z1, dtype=np.float64).ravel()
    return _erf_difference(a, b, np.empty_like(a)).reshape(np.shape(z0))


KERNELS = (_erf_difference,)


def warm() -> None:
    """Compile (or load) the kernel on a two-element array."""
    erf_difference(np.array([-1.0, 0.5]), np.array([1.0, 2.0]))
