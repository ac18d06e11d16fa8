"""The second core: forked helpers for pre-computation and routing (Linux only).

The pre-computation's searches and the router's NumPy work hold the GIL, so threads do not help; a child made
by `os.fork` shares every array of the parent for free (copy on write) and needs nothing
pickled to start. Two helpers:

- `forked(child_fn, parent_fn)`: the child computes into arrays of anonymous shared memory
  (`shared_arrays`) while the parent runs `parent_fn` (half the pre-computation's Dijkstra
  searches each).
- `Worker(tasks, fn)`: the child runs `fn` on the tasks in order, skipping those the parent has
  claimed, and streams each result back pickled through a pipe; the parent takes the tasks it
  chooses (`claim`) and collects the child's results (`take`). A task both sides start (a
  claim race) is computed twice, harmlessly: `fn` must be a pure function of its task and of
  what the parent held at the fork, so both copies agree. Routing a round's vehicles uses it.

`can_fork()` says whether forking is worth it here: Linux, two cores or more, and no other
process already keeping them busy. Whether a child ran never changes a result, only how soon
it is ready.
"""

from __future__ import annotations

import fcntl
import functools
import mmap
import os
import pickle
import select
import signal
import struct
import sys
import time
import warnings
from collections.abc import Callable, Sequence
from typing import Any

_HEADER = struct.Struct("<iQ")  # task index, payload bytes
_PR_SET_PDEATHSIG = 1
_PIPE_BYTES = 1 << 20  # a child's results fit without it waiting for the parent to read


def can_fork() -> bool:
    """Fork here? Linux (fork without exec is only safe enough there), 2+ cores, not busy."""
    return sys.platform.startswith("linux") and (os.cpu_count() or 1) >= 2 and not busy()


def busy() -> bool:
    """Is another process already keeping the other cores busy? Then a fork only adds cost.

    Reads how many tasks are runnable right now (`procs_running` of /proc/stat, this process
    included); the one-minute load average, the fallback, lags and counts this process's own
    earlier children.
    """
    cores = os.cpu_count() or 1
    try:
        with open("/proc/stat", "rb") as f:
            for line in f:
                if line.startswith(b"procs_running"):
                    return int(line.split()[1]) > cores - 1
    except (OSError, ValueError, IndexError):  # pragma: no cover - no /proc
        pass
    try:
        return os.getloadavg()[0] > cores - 0.5
    except OSError:  # pragma: no cover
        return False


@functools.cache
def _libc():
    import ctypes

    return ctypes.CDLL(None, use_errno=True)


def _fork() -> int:
    """fork(); in the child, a SIGKILL is asked for when the parent dies (Linux prctl), so a
    child never outlives a parent killed outright."""
    parent = os.getpid()
    _libc()  # loaded here, not in every child
    for stream in (sys.stdout, sys.stderr):  # else a child that flushes prints it again
        try:
            stream.flush()
        except (AttributeError, ValueError, OSError):  # pragma: no cover - closed or replaced
            pass
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # "multi-threaded fork" (3.12+)
        pid = os.fork()
    if pid == 0:
        try:
            _libc().prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
        except (OSError, AttributeError):  # pragma: no cover - no prctl
            pass
        if os.getppid() != parent:  # the parent died before prctl took effect
            os._exit(1)
    return pid


def shared_arrays(specs) -> list:
    """Zeroed NumPy arrays (shapes and dtypes `specs`) in anonymous shared memory: what a
    forked child writes into them, the parent sees. The memory lives as long as the arrays."""
    import numpy as np

    offsets, total = [], 0
    for shape, dtype in specs:
        offsets.append(total)
        size = int(np.prod(shape)) * np.dtype(dtype).itemsize
        total += (size + 7) // 8 * 8
    buf = mmap.mmap(-1, max(total, 8))  # MAP_SHARED | MAP_ANONYMOUS: shared across the fork
    return [
        np.frombuffer(buf, dtype, int(np.prod(shape)), o).reshape(shape)
        for (shape, dtype), o in zip(specs, offsets, strict=True)
    ]


def forked(child_fn, parent_fn):
    """Run `child_fn` in a forked child and `parent_fn` here at the same time.

    The child's results go through memory shared with it (`shared_arrays`); it leaves with
    os._exit, running no Python clean-up. Returns (whether the child succeeded, parent_fn's
    result).
    """
    pid = _fork()
    if pid == 0:  # the child
        code = 1
        try:
            child_fn()
            code = 0
        finally:
            os._exit(code)
    try:
        mine = parent_fn()
    finally:
        _, status = os.waitpid(pid, 0)
    return status == 0, mine


class Worker:
    """A forked child working through `tasks` in order; the parent claims the ones it does.

    Claims live in shared memory, one byte per task and side. The child skips a task the
    parent claimed and marks each one it starts; `claim(i)` succeeds unless the child has
    started task i. The child ignores SIGINT and SIGTERM (the terminal sends them to the whole
    process group): the parent decides when to stop, and `close` kills the child.
    """

    FIRST = -1  # the index under which the result of `first` arrives

    def __init__(self, tasks: Sequence[Any], fn: Callable[[Any], Any], first: Callable[[], Any] | None = None):
        """`first`, when given, runs in the child before any task; its result arrives (through
        `take` and `drain`) under the index `Worker.FIRST`."""
        self.n = len(tasks)
        self._claims = mmap.mmap(-1, max(2 * self.n, 1))  # [parent's..., child's...]
        self._done: dict[int, Any] = {}
        self._buf = b""
        self._eof = False
        r, w = os.pipe()
        try:
            fcntl.fcntl(w, fcntl.F_SETPIPE_SZ, _PIPE_BYTES)
        except (OSError, AttributeError):  # pragma: no cover - older kernels keep 64 KiB
            pass
        try:
            pid = _fork()
        except OSError:
            os.close(r)
            os.close(w)
            raise
        if pid == 0:  # the child
            code = 1
            try:
                os.close(r)
                signal.signal(signal.SIGINT, signal.SIG_IGN)
                signal.signal(signal.SIGTERM, signal.SIG_IGN)

                def send(i: int, result: Any) -> None:
                    data = pickle.dumps(result, protocol=pickle.HIGHEST_PROTOCOL)
                    view = memoryview(_HEADER.pack(i, len(data)) + data)
                    while view:
                        view = view[os.write(w, view):]

                if first is not None:
                    send(self.FIRST, first())
                for i, task in enumerate(tasks):
                    if self._claims[i]:
                        continue
                    self._claims[self.n + i] = 1
                    send(i, fn(task))
                code = 0
            finally:
                os._exit(code)
        os.close(w)
        self.pid, self._r = pid, r

    def claim(self, i: int) -> bool:
        """Take task i here, unless the child has started it (then `take` it)."""
        if not 0 <= i < self.n:
            raise IndexError(f"no task {i} to claim (0..{self.n - 1})")
        if self._claims[self.n + i]:
            return False
        self._claims[i] = 1
        return True

    def take(self, i: int, deadline: float | None = None, stop: Callable[[], bool] | None = None):
        """The child's result for task i: (True, result), or (False, None) when the child died
        first, the `time.perf_counter()` deadline passed, or `stop()` said so (checked every
        50 ms)."""
        while i not in self._done:
            if self._eof:
                return False, None
            wait = 0.05
            if deadline is not None:
                wait = min(wait, deadline - time.perf_counter())
            if (stop is not None and stop()) or wait <= 0.0:
                self.drain_pipe()  # what has arrived still counts
                if i in self._done:
                    break
                return False, None
            ready, _, _ = select.select([self._r], [], [], wait)
            if ready:
                self._read()
        return True, self._done.pop(i)

    def drain_pipe(self) -> None:
        """Read whatever the child has written so far, without waiting."""
        while not self._eof and select.select([self._r], [], [], 0)[0]:
            self._read()

    def drain(self) -> dict[int, Any]:
        """The results that have arrived so far, by task, without waiting (then forgotten
        here: `take` will not see them)."""
        self.drain_pipe()
        out, self._done = self._done, {}
        return out

    @property
    def dead(self) -> bool:
        """The child has gone (its pipe is closed): what it had not sent will not come."""
        return self._eof

    def _read(self) -> None:
        chunk = os.read(self._r, 1 << 20)
        if not chunk:
            self._eof = True
            return
        self._buf += chunk
        while len(self._buf) >= _HEADER.size:
            i, size = _HEADER.unpack_from(self._buf)
            if len(self._buf) < _HEADER.size + size:
                break
            payload = self._buf[_HEADER.size : _HEADER.size + size]
            self._buf = self._buf[_HEADER.size + size :]
            self._done[i] = pickle.loads(payload)

    def close(self) -> None:
        """Stop the child (if still working) and reap it; idempotent."""
        if self._r < 0:
            return
        try:
            os.kill(self.pid, signal.SIGKILL)
        except ProcessLookupError:  # pragma: no cover - already gone
            pass
        try:
            os.waitpid(self.pid, 0)
        except ChildProcessError:  # pragma: no cover - reaped elsewhere (SIGCHLD ignored)
            pass
        finally:
            os.close(self._r)
            self._r = -1
            self._claims.close()

    def __enter__(self) -> Worker:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
