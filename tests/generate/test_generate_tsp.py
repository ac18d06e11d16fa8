"""TSPLIB files as WAMP instances."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from wamp_cli.errors import InputError
from wamp_cli.files import instance_to_data
from wamp_cli.generate import read_optima, read_tour, read_tsplib, tour_length, tsp

from ._generate_checks import roundtrip

DATA = Path(__file__).resolve().parents[2] / "instances" / "tsplib"


def test_eil51():
    inst = tsp(DATA / "eil51.tsp")
    assert len(inst.vehicles) == 1
    v = inst.vehicles[0]
    assert v.speed == 1.0 and 0 < v.turn_radius <= 1e-3 * max(inst.size) + 1e-12
    assert len(inst.waypoints) == 51
    ids = [w.id for w in inst.waypoints]
    assert ids[-1] == "return" and ids[:-1] == [f"c{i}" for i in range(2, 52)]
    ret = inst.waypoints[-1]
    assert ret.center == v.start and ret.radius == 0.0
    assert all(w.radius == 0.0 and w.window == (0.0, None) for w in inst.waypoints)
    # every other waypoint -> return, min 0: return is last
    assert len(inst.relative) == 50
    assert {r.from_ for r in inst.relative} == set(ids[:-1])
    assert all(r.to == "return" and r.min == 0.0 and r.max is None for r in inst.relative)
    assert inst.cost.base == 1.0 and inst.cost.gaussians == () and inst.keepouts == ()
    # shift: city 1 is (37, 52); cities keep their relative positions
    _, coords, _ = read_tsplib(DATA / "eil51.tsp")
    dx, dy = v.start[0] - 37, v.start[1] - 52
    c2 = inst.waypoints[0].center
    assert c2 == pytest.approx((coords[2][0] + dx, coords[2][1] + dy))
    assert f"[{dx:g}, {dy:g}]" in inst.name
    for w in inst.waypoints:
        assert 0 < w.center[0] < inst.size[0] and 0 < w.center[1] < inst.size[1]
    # heading towards the nearest other city
    near = min((w for w in inst.waypoints[:-1]),
               key=lambda w: math.hypot(w.center[0] - v.start[0], w.center[1] - v.start[1]))
    want = math.degrees(math.atan2(near.center[1] - v.start[1], near.center[0] - v.start[0])) % 360
    assert v.heading == pytest.approx(want)
    roundtrip(inst)
    assert instance_to_data(tsp(DATA / "eil51.tsp")) == instance_to_data(inst)


def test_all_shipped_files_convert_and_optima_match_tours():
    optima = read_optima(DATA / "optima.csv")
    files = sorted(DATA.glob("*.tsp"))
    assert len(files) == 15
    for f in files:
        inst = tsp(f)
        name, coords, _ = read_tsplib(f)
        assert len(inst.waypoints) == len(coords)
        tour_file = DATA / "opt_tours" / f"{name}.opt.tour"
        if tour_file.exists():
            tour = read_tour(tour_file)
            assert sorted(tour) == sorted(coords)
            assert tour_length(coords, tour, rounded=True) == optima[name]


def test_bad_files(tmp_path):
    p = tmp_path / "x.tsp"
    p.write_text("NAME: x\nEDGE_WEIGHT_TYPE: GEO\nNODE_COORD_SECTION\n1 0 0\n2 1 1\nEOF\n")
    with pytest.raises(InputError, match="GEO"):
        tsp(p)
    p.write_text("NAME: x\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 zero\nEOF\n")
    with pytest.raises(InputError, match="line 4"):
        tsp(p)
    with pytest.raises(InputError, match="no such|cannot read"):
        tsp(tmp_path / "missing.tsp")
