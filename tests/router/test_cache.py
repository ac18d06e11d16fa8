"""The router's leg cache."""

from __future__ import annotations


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
