"""Arrays in the form the compiled kernels take them."""

from __future__ import annotations

import numpy as np


def flat_contiguous(a: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
    """`a` (float) broadcast to `shape`, flat, C-contiguous and writeable: the type the kernels
    are built for (a read-only or strided array is another type to Numba). No copy where `a` is
    already so."""
    if a.shape != shape:
        out = np.empty(shape)
        np.copyto(out, a)  # broadcasts in C: no read-only view to copy again
        return out.reshape(-1)
    if not (a.dtype == np.float64 and a.flags.c_contiguous and a.flags.writeable):
        a = np.array(a, dtype=np.float64, order="C")
    return a.reshape(-1)
