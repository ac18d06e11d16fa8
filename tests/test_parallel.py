"""The second core: the forked worker's protocol, and plans that do not depend on it."""

from __future__ import annotations

import json
import mmap
import os
import sys
import time
from pathlib import Path

import pytest

from wamp_cli import parallel, planner
from wamp_cli.files import load_instance
from wamp_cli.parallel import Worker
from wamp_cli.planner import SolveParams, solve
from wamp_cli.validate import validate_plan

pytestmark = pytest.mark.skipif(
    not sys.platform.startswith("linux") or (os.cpu_count() or 1) < 2, reason="no fork")

APPLICATION = Path(__file__).parent.parent / "instances" / "application" / "application-s2.yaml"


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


def _plan_text(plan) -> str:
    data = plan.model_dump(mode="json")
    data.pop("stats", None)
    return json.dumps(data, sort_keys=True)


def test_parallel_routing_gives_the_same_plan(monkeypatch):
    """Speculative routing during the sequencer's stall and the forked half of each routing
    round change only who computes what: the plan is the one a single process writes."""
    monkeypatch.setattr(parallel, "busy", lambda: False)  # fork even on a loaded machine
    forks = []

    class Counting(Worker):
        def __init__(self, tasks, fn, first=None):
            forks.append(len(tasks))
            super().__init__(tasks, fn, first=first)

    monkeypatch.setattr(planner, "Worker", Counting)
    inst = load_instance(APPLICATION)
    one = solve(inst, SolveParams(seed=1, max_iterations=300, parallel=False))
    assert forks == []
    two = solve(inst, SolveParams(seed=1, max_iterations=300, parallel=True))
    assert len(forks) >= 2  # at least the speculation and one routing round
    assert validate_plan(two) == []
    assert _plan_text(one) == _plan_text(two)


def test_worker_sends_first_before_any_task():
    order = []
    with Worker([1, 2], lambda x: (x, time.perf_counter()), first=lambda: ("first", time.perf_counter())) as w:
        for i in (Worker.FIRST, 0, 1):
            ok, got = w.take(i, deadline=time.perf_counter() + 10.0)
            assert ok
            order.append(got)
    assert [g[0] for g in order] == ["first", 1, 2]
    assert order[0][1] <= order[1][1] <= order[2][1]


def test_speculated_timetable_is_taken_and_equal(monkeypatch):
    """The timetable a speculating child solved first is used when the sequencer ends on the
    same assignment; it is the timetable this process would solve."""
    monkeypatch.setattr(parallel, "busy", lambda: False)
    taken, solved_here = [], []
    original = planner.Planner._timetable_here_or_ahead
    solve_here = planner.Planner._timetable

    def counting(self, est, asg, bounds):
        solved_here.append(1)
        return solve_here(self, est, asg, bounds)

    def spy(self, est, asg, bounds):
        before = len(solved_here)
        tt = original(self, est, asg, bounds)
        if len(solved_here) == before:  # not solved here: the child's
            taken.append((tt, solve_here(self, est, asg, bounds)))
        return tt

    monkeypatch.setattr(planner.Planner, "_timetable", counting)
    monkeypatch.setattr(planner.Planner, "_timetable_here_or_ahead", spy)
    solve(load_instance(APPLICATION), SolveParams(seed=1, max_iterations=300, parallel=True))
    assert taken, "no speculated timetable was used"
    for ahead, here in taken:
        assert ahead == here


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


def test_cache_version_names_a_vehicles_entries():
    from wamp_cli.geometry.segments import Pose
    from wamp_cli.router import LegCache
    from wamp_cli.router.cache import CachedLeg

    def filled(puts):
        c = LegCache()
        for v, j, length in puts:
            c.put(c.key(v, Pose(1.0, 2.0, 0.5), j, 0.0, 1.0), CachedLeg(((0, 1.0, length),)))
        return c

    a = filled([(0, 1, 2.0), (1, 1, 3.0), (0, 2, 4.0)])
    b = filled([(1, 1, 3.0), (0, 1, 2.0), (0, 2, 4.0), (1, 5, 1.0)])
    assert a.version(0) == b.version(0) != 0  # the same entries of vehicle 0, in the same order
    assert a.version(1) != b.version(1)
    assert filled([(0, 1, 2.0), (0, 2, 4.5)]).version(0) != a.version(0)  # another leg
    assert filled([(0, 2, 4.0), (0, 1, 2.0)]).version(0) != a.version(0)  # another order
    assert LegCache().version(0) == 0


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
        "from wamp_cli.parallel import Worker\n"
        "print('pending line')\n"
        "with Worker([1], lambda t: sys.stdout.flush() or t) as w:\n"
        "    assert w.take(0, deadline=__import__('time').perf_counter() + 30)[0]\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)
    assert out.returncode == 0, out.stderr
    assert out.stdout.count("pending line") == 1


class _Started:
    """A stand-in for a Worker: `claim` fails for the tasks its 'child' has started."""

    def __init__(self, started):
        self.started, self.claimed = set(started), set()

    def claim(self, i):
        if i in self.started:
            return False
        self.claimed.add(i)
        return True


def test_the_parent_takes_the_longest_task_the_child_has_not_started():
    order = [7, 3, 5, 1]  # vehicles, longest route first
    # The child is on the longest vehicle: the parent takes the next longest, then the next...
    w = _Started({0})
    assert list(planner.Planner._claim_order(order, {}, w)) == [(1, True), (2, True), (3, True), (0, False)]
    assert w.claimed == {1, 2, 3}
    # ...unless the child started it meanwhile: then the rest is the child's, in order.
    w = _Started({0})
    got = []
    for i, here in planner.Planner._claim_order(order, {}, w):
        got.append((i, here))
        w.started.update({2, 3})  # the child moved on while the parent flew task 1
    assert got == [(1, True), (0, False), (2, False), (3, False)] and w.claimed == {1}
    # Vehicles already in hand are skipped; without a child, longest first, all here.
    assert list(planner.Planner._claim_order(order, {3: object()}, None)) == [(0, True), (2, True), (3, True)]
