"""Solving a bench's tasks in worker processes, surviving a worker that dies."""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed

from .rows import BenchRow
from .task import Task, message, row_for, run_task


def run_pool(tasks: Sequence[Task], workers: int, done: Callable[[int, BenchRow], None]) -> None:
    """Run the tasks in worker processes. A worker that dies (killed, out of memory, a crash in
    native code) breaks the whole pool and every unfinished task with it; those tasks are then
    run again one at a time in a single worker, so that only the culprit gets the error."""
    lost = pool_round(tasks, range(len(tasks)), workers, done)
    while lost:
        lost = pool_round(tasks, lost, 1, done, one_by_one=True)
        if lost:  # one by one, the first lost task is the one that broke the pool
            culprit, *lost = lost
            done(culprit, row_for(tasks[culprit], error="worker: the worker process died while solving (killed, out of memory, or a crash)"))


def pool_round(
    tasks: Sequence[Task],
    which: Iterable[int],
    workers: int,
    done: Callable[[int, BenchRow], None],
    *,
    one_by_one: bool = False,
) -> list[int]:
    """Run tasks `which`, reporting each row to `done`; return those lost to a broken pool
    (in the given order). `one_by_one` submits a task only when the one before has finished,
    and on a break returns the task that broke it first, with every one not yet run."""
    from concurrent.futures.process import BrokenProcessPool

    which = list(which)
    # Spawned, not forked: the parent may hold threads (rich's refresh, HiGHS) that fork would copy.
    ex = ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"))
    lost: list[int] = []
    try:
        batches = [[i] for i in which] if one_by_one else [which]
        for b, batch in enumerate(batches):
            futures = {ex.submit(run_task, tasks[i]): i for i in batch}
            for fut in as_completed(futures):
                i = futures[fut]
                try:
                    row = fut.result()
                except BrokenProcessPool:
                    lost.append(i)
                    continue
                except Exception as exc:  # e.g. the task or its row could not be pickled
                    row = row_for(tasks[i], error=f"worker: {message(exc)}")
                done(i, row)
            if lost and one_by_one:
                lost += [i for later in batches[b + 1 :] for i in later]
                break
    except BaseException:
        # Interrupted: stop the workers now rather than let them finish their solves.
        # (There is no public way to do this before Python 3.14's terminate_workers.)
        for proc in list((getattr(ex, "_processes", None) or {}).values()):
            proc.terminate()
        ex.shutdown(wait=False, cancel_futures=True)
        raise
    ex.shutdown(wait=True)
    order = {i: k for k, i in enumerate(which)}
    return sorted(lost, key=order.__getitem__)
