"""SIGINT / SIGTERM during a solve: the best plan so far is written, or none is claimed."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from wamp_cli import fly, interrupt
from wamp_cli.files import instance_to_data, load_plan
from wamp_cli.generate import planted
from wamp_cli.planner import SolveParams, solve
from wamp_cli.router import VehicleRoute
from wamp_cli.validate import validate_plan

ROOT = Path(__file__).resolve().parents[1]


def instance_to_json(inst) -> str:
    return json.dumps(instance_to_data(inst))


@pytest.fixture(autouse=True)
def _clear_flag():
    interrupt.reset()
    yield
    interrupt.reset()


def test_interrupt_before_any_plan_raises():
    inst, _ = planted(2, 8, 0)
    interrupt.request(signal.SIGINT)
    with pytest.raises(interrupt.Interrupted, match="no plan had been found yet"):
        solve(inst, SolveParams(max_iterations=50))


def test_interrupt_while_routing_keeps_routed_vehicles(monkeypatch):
    inst, _ = planted(3, 12, 2)  # its first routed vehicle (the longest route) flies
    real = fly.route_vehicle
    calls = []

    def route_then_signal(*args, **kwargs):
        res = real(*args, **kwargs)
        calls.append((args[2], isinstance(res, VehicleRoute)))
        interrupt.request(signal.SIGTERM)  # arrives while the first vehicle is being routed
        return res

    monkeypatch.setattr(fly, "route_vehicle", route_then_signal)
    # One process: a forked router would see (and signal) in its own copy of the flag.
    plan = solve(inst, SolveParams(max_iterations=60, parallel=False))
    assert validate_plan(plan) == []
    routed = [vp.id for vp in plan.vehicles if vp.visits]
    first, flew = calls[0]
    assert flew, "the fixture's first routed vehicle should fly"
    # The first routed vehicle keeps its route; no other was reached.
    assert routed == [inst.vehicles[first].id]
    assert plan.status == "partial"
    assert plan.unassigned and all("interrupted (SIGTERM)" in u.reason for u in plan.unassigned)


def _catches_sigterm(pid: int) -> bool:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("SigCgt:"):
            return bool(int(line.split()[1], 16) >> (signal.SIGTERM - 1) & 1)
    return False


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="needs Linux /proc")
@pytest.mark.parametrize(("sig", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_signal_to_wamp_solve(tmp_path, sig, code):
    # Big enough to be still working when the signal comes (8 vehicles, 80 waypoints).
    inst = tmp_path / "big.json"
    inst.write_text(instance_to_json(planted(8, 80, 4)[0]))
    out = tmp_path / "plan.json"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    proc = subprocess.Popen(
        [sys.executable, "-m", "wamp_cli", "solve", str(inst), "-o", str(out), "--time-limit", "30"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
    )
    # Wait until wamp has installed its handlers (SIGTERM caught: /proc's SigCgt mask), then
    # a little longer so that the solve is under way.
    give_up = time.monotonic() + 60
    while not _catches_sigterm(proc.pid):
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < give_up, "wamp never installed its signal handlers"
        time.sleep(0.02)
    time.sleep(1.0)
    assert proc.poll() is None, proc.communicate()
    sent = time.perf_counter()
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=30)
    answered = time.perf_counter() - sent
    err = err.decode()
    assert proc.returncode == code, err
    assert "Traceback" not in err
    assert answered < 5.0, f"took {answered:.1f} s to answer the signal"
    if out.exists():
        assert "wrote the best plan found so far" in err
        plan = load_plan(out)
        assert validate_plan(plan) == []
        json.loads(out.read_text())  # whole, not torn
    else:
        assert "no plan had been found yet" in err
