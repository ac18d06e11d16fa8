"""The simple temporal network of the greedy timetable and the diagnosis."""

from __future__ import annotations

import pytest

from wamp_cli.timetable.stn import STN


def test_stn():
    stn = STN(3, 1e-12)
    stn.add(1, 0, -2.0)  # t1 >= 2
    stn.add(0, 2, 5.0)  # t2 <= 5
    stn.add(2, 1, -1.0)  # t2 - t1 >= 1
    assert stn.close()
    assert stn.dist[1, 2] == pytest.approx(3.0)  # t2 - t1 <= 5 - 2
    assert list(stn.earliest()) == pytest.approx([0.0, 2.0, 3.0])
    assert not stn.tighten(2, 1, -3.5)  # t2 - t1 >= 3.5 cannot hold; unchanged
    assert stn.tighten(2, 1, -3.0)
    assert list(stn.earliest()) == pytest.approx([0.0, 2.0, 5.0])
    bad = STN(2, 1e-12)
    bad.add(0, 1, 1.0)
    bad.add(1, 0, -2.0)
    assert not bad.close()
