"""The forked worker: its protocol (claims, results, deaths, deadlines)."""

from __future__ import annotations

import mmap
import os
import sys
import time
from pathlib import Path

import pytest

from wamp_cli.parallel.fork import Worker

pytestmark = pytest.mark.skipif(
    not sys.platform.startswith("linux") or (os.cpu_count() or 1) < 2, reason="no fork")

APPLICATION = Path(__file__).parents[2] / "instances" / "application" / "application-s2.yaml"



def test_worker_results_and_claims():
    seen = mmap.mmap(-1, 6)  # which tasks the child computed, shared across the fork

    def slow_square(x: int) -> int:
        seen[x] = 1
        time.sleep(0.05)
        return x * x

    with Worker(list(range(6)), slow_square) as w:
        # The child starts at task 0 and needs ~0.25 s to reach task 5: the parent takes it.
        assert w.claim(5)
        for i in range(5):
            ok, got = w.take(i, deadline=time.perf_counter() + 5.0)
            assert ok and got == i * i
    assert seen[5] == 0 and all(seen[i] for i in range(5))


def test_worker_claim_fails_once_the_child_started():
    with Worker([0.3], lambda s: time.sleep(s) or "done") as w:
        time.sleep(0.1)
        assert not w.claim(0)
        assert w.take(0, deadline=time.perf_counter() + 5.0) == (True, "done")


def test_worker_death_and_deadlines_are_reported():
    def boom(_x):
        raise RuntimeError("child fails")

    with Worker([1], boom) as w:
        ok, got = w.take(0, deadline=time.perf_counter() + 5.0)
        assert (ok, got) == (False, None) and w.dead
    with Worker([5.0], time.sleep) as w:
        t = time.perf_counter()
        ok, _ = w.take(0, deadline=t + 0.1)
        assert not ok and not w.dead and time.perf_counter() - t < 1.0
        stopped = w.take(0, stop=lambda: True)
        assert stopped == (False, None)
    # close() killed the sleeping child: it is reaped, not left behind.
    with pytest.raises(ChildProcessError):
        os.waitpid(w.pid, os.WNOHANG)


def test_worker_sends_first_before_any_task():
    order = []
    with Worker([1, 2], lambda x: (x, time.perf_counter()), first=lambda: ("first", time.perf_counter())) as w:
        for i in (Worker.FIRST, 0, 1):
            ok, got = w.take(i, deadline=time.perf_counter() + 10.0)
            assert ok
            order.append(got)
    assert [g[0] for g in order] == ["first", 1, 2]
    assert order[0][1] <= order[1][1] <= order[2][1]


def test_worker_drain_returns_what_has_arrived_without_waiting():
    with Worker([0.0, 0.0, 5.0], lambda s: time.sleep(s) or s) as w:
        deadline = time.perf_counter() + 5.0
        got: dict = {}
        while len(got) < 2 and time.perf_counter() < deadline:
            got.update(w.drain())
            time.sleep(0.01)
        t = time.perf_counter()
        assert got == {0: 0.0, 1: 0.0}
        assert w.drain() == {} and time.perf_counter() - t < 0.5  # task 2 still sleeping


def test_take_keeps_a_result_that_arrived_before_the_deadline_passed():
    with Worker([0.0], lambda s: time.sleep(s) or "early") as w:
        time.sleep(0.3)  # the result is in the pipe, unread
        assert w.take(0, deadline=time.perf_counter() - 1.0) == (True, "early")


def test_a_child_with_large_results_does_not_wait_for_the_parent():
    with Worker([0, 1, 2], lambda i: bytes(300_000)) as w:  # 900 kB, past a default pipe
        deadline = time.perf_counter() + 5.0
        done = False
        while not done and time.perf_counter() < deadline:
            done = os.waitpid(w.pid, os.WNOHANG)[0] == w.pid
            time.sleep(0.02)
        assert done  # the child finished writing everything and left, nothing read yet
        assert [w.take(i, deadline=time.perf_counter() + 1.0)[1] == bytes(300_000) for i in range(3)] == [True] * 3


def _state(pid: int) -> str | None:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError):
        return None


def test_a_child_does_not_outlive_a_parent_killed_outright():
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # a parent that starts a long task and dies without closing its worker
        try:
            worker = Worker([60.0], time.sleep)
            os.write(w, str(worker.pid).encode())
        finally:
            os._exit(0)
    os.close(w)
    os.waitpid(pid, 0)
    orphan = int(os.read(r, 64))
    os.close(r)
    deadline = time.perf_counter() + 5.0
    while _state(orphan) not in (None, "Z") and time.perf_counter() < deadline:
        time.sleep(0.02)
    assert _state(orphan) in (None, "Z")


def test_a_child_does_not_print_the_parents_pending_output_again(tmp_path):
    """Output the parent has buffered but not written yet is flushed before a fork: a child
    that flushes (as library code may) must not print it a second time."""
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from wamp_cli.parallel.fork import Worker\n"
        "print('pending line')\n"
        "with Worker([1], lambda t: sys.stdout.flush() or t) as w:\n"
        "    assert w.take(0, deadline=__import__('time').perf_counter() + 30)[0]\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)
    assert out.returncode == 0, out.stderr
    assert out.stdout.count("pending line") == 1
