"""HiGHS, the timetable's LP solver, through its own Python interface (`highspy`).

One `Highs` object per process (a forked child makes its own): silent, on one thread, and
cleared before every model so that a solve depends on its LP alone. This is the only solver
state wamp keeps between calls. `scipy.optimize.linprog` would hide it, but spends most of a
small solve checking and converting its arguments (docs/design.md).
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator

import highspy
import numpy as np

from ..stages import TimetableStatus


@contextlib.contextmanager
def _stdout_to_devnull() -> Iterator[None]:
    """File descriptor 1 points at /dev/null meanwhile (C code's prints go nowhere).

    Python's own buffered output is not flushed here: nothing in Python writes meanwhile, and
    in a forked child a flush would print the parent's pending output a second time."""
    try:
        saved = os.dup(1)
    except OSError:  # pragma: no cover - no descriptor 1 at all
        yield
        return
    try:
        with open(os.devnull, "wb") as null:
            os.dup2(null.fileno(), 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


_SOLVER: dict[int, highspy.Highs] = {}  # one HiGHS instance per process (forked children too)


def _highs() -> highspy.Highs:
    """This process's HiGHS: silent, on one thread (no worker threads to lose in a fork).

    HiGHS prints its banner when a `Highs` is made, before any option can be set, and `wamp
    solve -o -` writes the plan to standard output: so it is made with descriptor 1 on
    /dev/null.
    """
    h = _SOLVER.get(os.getpid())
    if h is None:
        _SOLVER.clear()
        _OPTIONS.clear()
        with _stdout_to_devnull():
            h = highspy.Highs()
            h.setOptionValue("output_flag", False)
        h.setOptionValue("threads", 1)
        h.setOptionValue("dual_feasibility_tolerance", 1e-9)
        _SOLVER[os.getpid()] = h
    return h


def run_highs(
    c: np.ndarray, lb: np.ndarray, ub: np.ndarray, row_upper: np.ndarray, a_start: np.ndarray,
    a_index: np.ndarray, a_value: np.ndarray, primal_tol: float, presolve: bool = True,
) -> tuple[TimetableStatus, np.ndarray, str]:
    """min c.x subject to A x <= row_upper and lb <= x <= ub, A column-wise (a_start has one
    entry per column and a last one, int32 like a_index)."""
    n, m = len(c), len(row_upper)
    h = _highs()
    h.clearModel()  # no basis carried over from the last LP: a solve depends on its LP alone
    _option(h, "primal_feasibility_tolerance", primal_tol)
    _option(h, "presolve", "choose" if presolve else "off")  # "choose": HiGHS's default
    status = h.passModel(n, m, len(a_value), _COLWISE, _MINIMIZE, 0.0, c, lb, ub, np.full(m, -highspy.kHighsInf),
                         row_upper, a_start, a_index, a_value, np.zeros(n, np.int32))  # fmt: skip; all continuous
    if status == highspy.HighsStatus.kError:  # pragma: no cover - a malformed model
        return TimetableStatus.ERROR, np.zeros(0), "HiGHS rejected the model"
    h.run()
    status = h.getModelStatus()
    if status == highspy.HighsModelStatus.kOptimal:
        return TimetableStatus.OPTIMAL, np.asarray(h.getSolution().col_value, dtype=float), "Optimal"
    message = h.modelStatusToString(status)
    if status in (highspy.HighsModelStatus.kInfeasible, highspy.HighsModelStatus.kUnboundedOrInfeasible):
        # Every variable with a negative price is bounded, so the LP is never unbounded.
        return TimetableStatus.INFEASIBLE, np.zeros(0), message
    return TimetableStatus.ERROR, np.zeros(0), message


_COLWISE = int(highspy.MatrixFormat.kColwise)
_MINIMIZE = int(highspy.ObjSense.kMinimize)
_OPTIONS: dict[str, object] = {}  # the options last set on this process's HiGHS (`_highs`)


def _option(h: highspy.Highs, name: str, value: object) -> None:
    """Set an option of this process's HiGHS unless it already has that value."""
    if _OPTIONS.get(name) != value:
        h.setOptionValue(name, value)
        _OPTIONS[name] = value
