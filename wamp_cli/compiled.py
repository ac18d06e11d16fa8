"""The Numba-compiled kernels, made ready up front so that their one-time costs stay out of solves.

Hot loops run compiled where a measurement showed it pays (docs/design.md): the grid searches
of the pre-computation (`precompute.searches`), the error functions of its line integrals
(`geometry.normal`), the Dubins words (`geometry.dubins`), the route tables and grids, the
STN check, the `greedy` surrogate and the tours' local search of the sequencer
(`sequencer.segments`, `sequencer.grids`, `sequencer.stn`, `sequencer.surrogates`,
`sequencer.tour`, `sequencer.turn_polish`),
and the timetable's legs, LP and turn allowances (`timetable.legs`, `timetable.lp`,
`timetable.turns`). Each of those modules
lists its kernels (`KERNELS`) and warms them (`warm()`: one call on tiny inputs of exactly the
types the solver passes). They cost twice, once each, apart from any solve:

- **compiling**, on the first run on a machine (or after an upgrade). Numba keeps the machine
  code on disk, in `__pycache__` beside the modules (or in the user's cache directory when that
  is read-only), so later processes only load it.
- **setting Numba up** in each process: its imports and the loading of the cached code. A
  long-lived process using the Python API pays it once; every `wamp solve` pays it at start-up.

`load()` warms every module before the pre-computation forks, so the children inherit the
compiled code. The planner calls it first and, when it had to compile, starts the solve's
clock afterwards: the time limit is never spent on compiling.

`skip_blas_check()`, which `wamp solve` calls first, keeps Numba's set-up from importing
scipy.linalg (docs/design.md, "Start-up").
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from types import ModuleType


@dataclass(frozen=True)
class Load:
    seconds: float  # what `load()` took in this process
    compiled: bool  # whether some kernel had to be compiled (no usable disk cache)


def modules() -> list[ModuleType]:
    """The modules that hold compiled kernels, in pipeline order (imported here, not at the top:
    `wamp_cli.compiled` stays cheap to import)."""
    from .geometry import dubins, normal
    from .precompute import searches
    from .sequencer import grids, segments, stn, surrogates, tour, turn_polish
    from .timetable import legs, lp, turns

    return [searches, normal, dubins, segments, grids, stn, surrogates, tour, legs, lp, turns, turn_polish]


def dispatchers() -> list:
    """Every compiled kernel (Numba dispatchers)."""
    return [kernel for module in modules() for kernel in module.KERNELS]


_loaded: list[Load] = []

BLAS = "scipy.linalg.cython_blas"


def skip_blas_check() -> None:
    """Import Numba's array maths with its BLAS check failing, once, in a process that has not
    imported them yet: the check imports scipy.linalg (a quarter of a second of start-up) only
    to offer np.dot and np.linalg to compiled code, and no kernel here calls them. The import
    is blocked for that moment only, so a later `import scipy.linalg` works as ever; Numba code
    of this process's own that calls np.dot would need scipy.linalg imported first. For `wamp
    solve`'s own process, not for the Python API (whose caller's process it is)."""
    if "numba.np.arraymath" in sys.modules or "scipy.linalg" in sys.modules:
        return
    sys.modules[BLAS] = None  # makes `import scipy.linalg.cython_blas` raise ImportError
    try:
        import numba.np.arraymath  # noqa: F401
    finally:
        if BLAS in sys.modules and sys.modules[BLAS] is None:
            del sys.modules[BLAS]


def load() -> Load:
    """Compile or load every kernel in this process. The first call does the work and says what
    it took; later calls do nothing and return Load(0.0, False)."""
    if _loaded:
        return Load(0.0, False)
    t0 = time.perf_counter()
    kernels = dispatchers()
    misses = sum(sum(k.stats.cache_misses.values()) for k in kernels)
    for module in modules():
        module.warm()
    compiled = sum(sum(k.stats.cache_misses.values()) for k in kernels) > misses
    _loaded.append(Load(time.perf_counter() - t0, compiled))
    return _loaded[0]
