"""The instance as index arrays."""

from __future__ import annotations

import math

from wamp_cli.model import Instance
from wamp_cli.numeric import InstanceArrays


def _instance() -> Instance:
    return Instance.model_validate({
        "size": [100, 100],
        "vehicles": [{"id": "a", "start": [1, 1], "heading": 0, "speed": 1, "turn_radius": 1},
                     {"id": "b", "start": [2, 2], "heading": 0, "speed": 1, "turn_radius": 1}],
        "waypoints": [{"id": "w0", "center": [10, 10], "radius": 1, "window": [5, 50]},
                      {"id": "w1", "center": [20, 10], "radius": 1, "forbidden_vehicles": ["b"]},
                      {"id": "w2", "center": [30, 10], "radius": 1, "window": [-3, 200]}],
        "relative": [{"from": "w2", "to": "w0", "min": 1}, {"from": "w0", "to": "w1", "max": 7}],
        "cost": {"base": 1},
    })


def test_ids_become_indices_and_open_bounds_infinities():
    inst = _instance()
    arr = InstanceArrays.of(inst)
    assert arr.window_start.tolist() == [5.0, 0.0, -3.0]
    assert arr.window_end.tolist() == [50.0, math.inf, 200.0]
    assert arr.allowed.tolist() == [[True, True, True], [True, False, True]]
    assert arr.relative() == [(2, 0, 1.0, math.inf), (0, 1, -math.inf, 7.0)]
    assert arr.window_scale == 200.0 and arr.n_relative == 2
    assert InstanceArrays.of(inst) is arr  # made once per instance
    assert InstanceArrays.of(_instance()) is not arr  # an equal but other instance: made again
