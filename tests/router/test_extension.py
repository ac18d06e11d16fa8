"""Extension to the scheduled time (paper, "Extending a Route"): loops and S-bumps."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wamp_cli.geometry.costfield import Field
from wamp_cli.geometry.keepout import segment_hits_triangle
from wamp_cli.geometry.segments import Pose
from wamp_cli.model import CostField, Gaussian, Instance, Vehicle
from wamp_cli.router.extension import bump_alpha, bump_extra, extend
from wamp_cli.router.pieces import Clearance, end_pose, rechain

R = 1.2
TWO_PI_R = 2.0 * math.pi * R


def inst(keepouts=()) -> Instance:
    return Instance(
        size=(100.0, 100.0),
        vehicles=(Vehicle(id="a", start=(10.0, 50.0), heading=0.0, speed=100.0, turn_radius=R),),
        cost=CostField(base=1.0, gaussians=(Gaussian(center=(30.0, 55.0), height=10.0,
                                                     sigma=(5.0, 5.0)),)),
        keepouts=tuple(keepouts),
    )


START = Pose(10.0, 50.0, 0.0)
LEG = [(0, 0.0, 20.0), (1, R, R * 1.0), (0, 0.0, 15.0), (-1, 2 * R, 2 * R * 0.5), (0, 0.0, 5.0)]


def check(pieces, start, want_len, instance):
    segs = rechain(start, pieces)
    total = sum(s.length for s in segs)
    assert total == pytest.approx(want_len, rel=1e-9, abs=0)
    assert abs(total - want_len) <= 1e-9 * want_len
    for a, b in zip(segs, segs[1:], strict=False):
        e = end_pose(Pose(a.x, a.y, a.theta), [a])
        assert math.hypot(e.x - b.x, e.y - b.y) <= 1e-9
        assert abs(math.remainder(e.theta - b.theta, 2 * math.pi)) <= 1e-9
    for s in segs:
        if s.k:
            assert s.radius >= R * (1 - 1e-9)
        for tri in instance.keepouts:
            assert not segment_hits_triangle(s, tri, 0.0)
    return segs


@pytest.mark.parametrize("extra", [1e-7, 1e-3, 0.1, 1.0, 3.0, TWO_PI_R * 0.999, TWO_PI_R,
                                   TWO_PI_R * 1.001, 10.0, 2.5 * TWO_PI_R, 100.0, 5000.0])
def test_extension_is_exact_and_keeps_the_end_pose(extra):
    instance = inst()
    clr = Clearance(instance, 1e-3)
    fld = Field(instance.cost)
    base_len = sum(p[2] for p in LEG)
    out = extend(list(LEG), START, extra, R, clr, fld)
    assert out is not None
    segs = check(out, START, base_len + extra, instance)
    e0 = end_pose(START, rechain(START, LEG))
    e1 = end_pose(START, segs)
    assert math.hypot(e0.x - e1.x, e0.y - e1.y) <= 1e-9
    assert abs(math.remainder(e0.theta - e1.theta, 2 * math.pi)) <= 1e-9


def test_loops_avoid_keepouts_and_cost():
    # A keep-out right beside the whole first line: loops must go elsewhere or the other side.
    instance = inst(keepouts=[((10.0, 50.5), (28.0, 50.5), (19.0, 58.0))])
    clr = Clearance(instance, 1e-3)
    out = extend(list(LEG), START, 3 * TWO_PI_R, R, clr, Field(instance.cost))
    assert out is not None
    check(out, START, sum(p[2] for p in LEG) + 3 * TWO_PI_R, instance)


def test_loops_prefer_cheap_places():
    instance = inst()
    fld = Field(instance.cost)
    out = extend([(0, 0.0, 40.0)], START, 2 * TWO_PI_R, R, Clearance(instance, 1e-3), fld)
    segs = rechain(START, out)
    loops = [s for s in segs if s.k]
    cx, cy = loops[0].center()
    assert fld.rate(np.array([cx]), np.array([cy]))[0] < 1.05  # away from the Gaussian at x=30


def test_no_room_for_a_small_extra():
    # Only arcs (no straight piece): a small extra cannot be flown, a loop's worth can.
    instance = inst()
    clr = Clearance(instance, 1e-3)
    arcs = [(1, R, R * 1.0), (-1, R, R * 2.0)]
    assert extend(arcs, START, 0.5, R, clr, Field(instance.cost)) is None
    out = extend(arcs, START, TWO_PI_R, R, clr, Field(instance.cost))
    assert out is not None
    check(out, START, R * 3.0 + TWO_PI_R, instance)


def test_stay_put_leg_loops():
    instance = inst()
    out = extend([], START, 1.5 * TWO_PI_R, R, Clearance(instance, 1e-3), Field(instance.cost))
    assert out is not None
    check(out, START, 1.5 * TWO_PI_R, instance)


@pytest.mark.parametrize("extra", [1e-12, 1e-6, 0.01, 1.0, 2.0 * math.pi, 12.0])
def test_bump_alpha_inverts(extra):
    a = bump_alpha(extra, 1.0)
    assert 0 < a < math.pi
    assert bump_extra(a, 1.0) == pytest.approx(extra, rel=1e-13)


def test_stretch_lengthens_a_leg_of_arcs_only():
    # Three arcs, no straight piece and less than a loop to add: neither a loop nor an S-bump
    # fits; re-flying a span as a Dubins word of a larger radius does, exactly.
    instance = inst()
    clr = Clearance(instance, 1e-3)
    arcs = [(1, R, R * 2.0), (-1, R, R * 2.5), (1, R, R * 1.5)]
    extra = 5.0
    assert extra < TWO_PI_R
    assert extend(arcs, START, extra, R, clr, Field(instance.cost), stretches=False) is None
    out = extend(arcs, START, extra, R, clr, Field(instance.cost))
    assert out is not None
    segs = check(out, START, R * 6.0 + extra, instance)
    e0 = end_pose(START, rechain(START, arcs))
    e1 = end_pose(START, segs)
    assert math.hypot(e0.x - e1.x, e0.y - e1.y) <= 1e-9
    assert abs(math.remainder(e0.theta - e1.theta, 2 * math.pi)) <= 1e-9
    assert any(s.k and s.radius > R * (1 + 1e-6) for s in segs)  # the stretched span
