"""Maze instances: walls of costly Gaussians with one cheap gap each."""

from __future__ import annotations

import numpy as np
import pytest

from wamp_cli.errors import UsageError
from wamp_cli.files import instance_to_data
from wamp_cli.generate import maze
from wamp_cli.geometry.costfield import Field

from ._generate_checks import roundtrip


@pytest.mark.parametrize("seed,walls", [(0, 4), (1, 3), (2, 6)])
def test_shape(seed, walls):
    inst = maze(seed, walls=walls)
    assert inst.size == (100.0, 100.0)
    assert len(inst.vehicles) == 1 and 1 <= len(inst.waypoints) <= 2
    xs = sorted({g.center[0] for g in inst.cost.gaussians})
    assert len(xs) == walls
    assert all(g.height >= 50 * inst.cost.base for g in inst.cost.gaussians)
    assert all(g.sigma[1] > g.sigma[0] for g in inst.cost.gaussians)  # elongated along the wall
    v = inst.vehicles[0]
    assert v.start[0] < xs[0]
    assert all(w.center[0] > xs[-1] for w in inst.waypoints)
    assert all(w.window[1] is not None and w.window[1] * v.speed > 3 * inst.size[0]
               for w in inst.waypoints)
    field = Field(inst.cost)
    ys = np.linspace(0, 100, 1001)
    for x in xs:
        rate = field.rate(np.full_like(ys, x), ys)
        assert rate.max() > 40 * inst.cost.base  # a wall
        assert rate.min() < 2 * inst.cost.base  # with a cheap gap
        gap = ys[rate < 2 * inst.cost.base]
        assert gap.max() - gap.min() < 30  # one gap, not an open wall
    roundtrip(inst)


def test_deterministic():
    assert instance_to_data(maze(5)) == instance_to_data(maze(5))
    assert instance_to_data(maze(5)) != instance_to_data(maze(6))
    assert len(maze(0, waypoints=1).waypoints) == 1
    assert len(maze(0, waypoints=2).waypoints) == 2


def test_bad_arguments():
    with pytest.raises(UsageError):
        maze(0, walls=0)
    with pytest.raises(UsageError):
        maze(0, waypoints=3)
    with pytest.raises(UsageError):
        maze(0, size=(20.0, 20.0), walls=10)
