"""Solomon VRPTW files as m-VRPTW instances."""

from __future__ import annotations

from pathlib import Path

import pytest

from wamp_cli.errors import InputError, UsageError
from wamp_cli.generate import read_best_known, read_solomon, vrptw

from ._generate_checks import roundtrip

DATA = Path(__file__).resolve().parents[2] / "instances" / "solomon"


def test_c101():
    inst = vrptw(DATA / "C101.txt", 10)
    assert len(inst.vehicles) == 10 and len(inst.waypoints) == 100
    for v in inst.vehicles:
        # C101 has customers at x = 0: everything moves 5 % of the extent (95 -> 4.75) inside.
        assert v.start == (44.75, 50.0) and v.heading == 0.0 and v.speed == 1.0
        assert 0 < v.turn_radius <= 1e-3 * max(inst.size) + 1e-12
    w = {x.id: x for x in inst.waypoints}
    # first rows of C101: 1 45 68 ... 912 967, 5 42 65 ... 15 67
    assert w["c1"].center == (49.75, 68.0) and w["c1"].window == (912.0, 967.0)
    assert "shifted by [4.75, 0]" in inst.name
    assert min(x.center[0] for x in inst.waypoints) >= 4.75 and min(x.center[1] for x in inst.waypoints) >= 4.75
    assert w["c5"].window == (15.0, 67.0)
    assert all(x.radius == 0.0 for x in inst.waypoints)
    assert inst.relative == () and inst.keepouts == () and inst.cost.gaussians == ()
    assert inst.cost.base == 1.0
    roundtrip(inst)


def test_all_shipped_files_parse():
    files = sorted(DATA.glob("*.txt"))
    assert len(files) == 56
    best = read_best_known(DATA / "best_known.csv")
    assert len(best) == 56 and best["C101"] == (10, 828.94)
    for f in files:
        name, fleet, capacity, rows = read_solomon(f)
        assert name == f.stem and len(rows) == 101 and fleet > 0 and capacity > 0
        inst = vrptw(f, best[name][0])
        assert len(inst.waypoints) == 100


def test_bad_input(tmp_path):
    with pytest.raises(UsageError):
        vrptw(DATA / "C101.txt", 0)
    p = tmp_path / "bad.txt"
    p.write_text("X\n\nVEHICLE\nNUMBER CAPACITY\n 2 10\n\nCUSTOMER\nCUST NO. ...\n 0 1 2\n")
    with pytest.raises(InputError, match="7 numbers"):
        vrptw(p, 1)
