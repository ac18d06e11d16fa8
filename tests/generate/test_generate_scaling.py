"""The scaling sets: names, sizes, distinct instances, feasible plans."""

from __future__ import annotations

import re

from wamp_cli.files import instance_to_data
from wamp_cli.generate import scaling

from ._generate_checks import roundtrip


def test_default_set(check_plan):
    items = list(scaling(0))
    assert len(items) == 5 * 4 + 5 * 5
    names = [n for n, _, _ in items]
    assert len(set(names)) == len(names)
    assert names[0] == "wp10-v4-s0" and "v16-wp20-s3" in names
    for name, inst, _plan in items:
        assert inst.name == name
        m = re.fullmatch(r"wp(\d+)-v(\d+)-s(\d)|v(\d+)-wp(\d+)-s(\d)", name)
        assert m
        if name.startswith("wp"):
            wp, v = int(m.group(1)), int(m.group(2))
            assert v == 4 and wp in (10, 20, 30, 40)
        else:
            v, wp = int(m.group(4)), int(m.group(5))
            assert wp == 20 and v in (1, 2, 4, 8, 16)
        assert len(inst.vehicles) == v and len(inst.waypoints) == wp
    datas = [repr(instance_to_data(i)) for _, i, _ in items]
    assert len(set(datas)) == len(datas)  # wp20-v4 and v4-wp20 differ too
    for _, inst, plan in items[::4]:
        roundtrip(inst)
        check_plan(plan)


def test_deterministic_and_stable_per_instance():
    a = {n: instance_to_data(i) for n, i, _ in scaling(1, count=2)}
    b = {n: instance_to_data(i) for n, i, _ in scaling(1, count=3, waypoint_counts=(20,))}
    assert a["wp20-v4-s1"] == b["wp20-v4-s1"]  # adding points or instances changes nothing
    assert a["v8-wp20-s0"] == b["v8-wp20-s0"]
    c = {n: instance_to_data(i) for n, i, _ in scaling(2, count=1)}
    assert c["wp10-v4-s0"] != a["wp10-v4-s0"]
