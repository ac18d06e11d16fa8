"""The Numba-compiled kernels, made ready up front so that their one-time costs stay out of solves.

Five hot loops run compiled, each measured to pay (see its module): the grid searches of the
pre-computation (`dijkstra`), the Dubins words (`geometry.dubins._words`), the `greedy`
surrogate (`sequencer.surrogates._greedy`), the STN check (`sequencer.stn`) and the building of
the timetable LP that the `lp` surrogate solves for every candidate (`timetable._lp_model`). They cost twice,
once each, apart from any solve:

- **compiling**, on the first run on a machine (or after an upgrade): about 10 s for all of
  them. Numba keeps the machine code on disk, in `__pycache__` beside the modules (or in the
  user's cache directory when that is read-only), so later processes only load it.
- **setting Numba up** in each process: about half a second (its imports and the loading of the
  cached code). A long-lived process using the Python API pays it once; every `wamp solve`
  pays it at start-up.

`load()` runs every kernel once on tiny inputs of exactly the types the solver passes (a test
checks that a solve afterwards compiles nothing new), before the pre-computation forks, so the
children inherit the compiled code. The planner calls it first and, when it had to compile,
starts the solve's clock afterwards: the time limit is never spent on compiling.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Load:
    seconds: float  # what `load()` took in this process
    compiled: bool  # whether some kernel had to be compiled (no usable disk cache)


def dispatchers() -> list:
    """Every compiled kernel (Numba dispatchers)."""
    from . import dijkstra, timetable
    from .geometry import dubins
    from .sequencer import stn, surrogates

    return [dijkstra._buckets, dijkstra._heap, dijkstra._unpad, dijkstra._offsets, dijkstra._dense,
            dubins._words, dubins._turn, surrogates._greedy, surrogates._max, surrogates._min,
            surrogates._push_earliest, surrogates._pull_latest, stn._forward, stn._check,
            timetable._route_legs, timetable._lp_model, timetable._objective]  # fmt: skip


_loaded: list[Load] = []


def load() -> Load:
    """Compile or load every kernel in this process. The first call does the work and says what
    it took; later calls do nothing and return Load(0.0, False)."""
    if _loaded:
        return Load(0.0, False)
    _loaded.append(_load())
    return _loaded[0]


def _load() -> Load:
    from . import dijkstra, timetable
    from .geometry import dubins
    from .sequencer import stn, surrogates

    t0 = time.perf_counter()
    kernels = dispatchers()
    misses = sum(sum(k.stats.cache_misses.values()) for k in kernels)
    i8, f8 = np.int64, np.float64
    # Grid searches (the bucket queue, and the heap one for extreme cost fields) and the dense
    # search of the visibility graph.
    out = (np.empty((1, 2)), np.empty((1, 2), np.int32), np.empty((1, 2)))
    for queue in ("auto", "heap"):
        dijkstra.grid_search(np.ones((1, 2), bool), np.ones((1, 2)), 1.0, (np.zeros(1, i8),), np.zeros(1, i8),
                             True, out, queue)  # fmt: skip
    dijkstra.graph_search(np.full((1, 1), np.inf), np.zeros(1, i8))
    dubins.dubins_all_segments(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0)
    # The sequencer's tables: (V, N, N) float64 legs, (N,) windows, waypoint and node indices.
    legs = np.ones((1, 3, 3))
    win = np.array([0.0, 0.0, 10.0])
    surrogates._greedy(np.array([1], i8), 0, win * 0, win, legs, legs, legs * 0, legs, legs, legs, 0.0, 0.0, 1e-9)
    stn._forward(np.array([1], i8), 0, legs, win * 0, win, 1e-9, np.empty(1), np.empty(1))
    rel_i, rel_f = np.zeros(1, np.intp), np.zeros(1, f8)
    stn._check(np.zeros(1, i8), np.array([0, 1], i8), 1, 1, legs, win * 0, win, rel_i, rel_i, rel_f, rel_f,
               1e-9, np.empty(1))  # fmt: skip
    # The timetable LP's legs, model and objective (the `lp` surrogate and the timetable stage).
    tables = (np.ones((2, 1)),) * 4
    arr = timetable._route_legs(np.zeros(1, i8), np.array([0, 1], i8), 1, *tables, np.ones(1), np.ones((1, 2, 1)))
    ints = np.zeros(0, i8)
    arr = timetable._LegArrays(*arr)
    inst = timetable._InstanceArrays(win[:1], win[:1], ints, ints, win[:0], win[:0], 1.0)
    timetable._build_lp(arr, np.zeros(1), inst, 0.0, 1.0)
    timetable._objective(arr.veh, arr.t_min, arr.c_fast, arr.t_cheap, arr.slope, np.ones(1), 0.0, 1.0)
    compiled = sum(sum(k.stats.cache_misses.values()) for k in kernels) > misses
    return Load(time.perf_counter() - t0, compiled)
