"""Plans assembled from flown segments (`assemble.assemble_plan`)."""

from __future__ import annotations

import math

from wamp_cli.assemble import FlownVehicle, assemble_plan
from wamp_cli.geometry import Seg
from wamp_cli.model import Instance
from wamp_cli.validate import validate_plan


def test_pieces_of_no_length_are_left_out_of_the_path():
    inst = Instance.model_validate({
        "size": [100.0, 100.0],
        "vehicles": [{"id": "a", "start": [10.0, 50.0], "heading": 0.0, "speed": 1.0, "turn_radius": 2.0}],
        "waypoints": [{"id": "w", "center": [40.0, 50.0], "radius": 1.0}],
        "cost": {"base": 1.0},
    })  # fmt: skip
    segs = (Seg(10.0, 50.0, 0.0, 0.0), Seg(10.0, 50.0, 0.0, 15.0), Seg(25.0, 50.0, 0.0, 1e-15),
            Seg(25.0, 50.0, 0.0, 15.0))  # fmt: skip
    plan = assemble_plan(inst, [FlownVehicle(segs, (("w", 29.0),))])
    assert [p.length for p in plan.vehicles[0].path] == [15.0, 15.0]
    assert validate_plan(plan) == [] and math.isclose(plan.vehicles[0].cost, 29.0)
    # A vehicle whose only visit is where it starts keeps one piece: its start pose.
    at_start = inst.model_copy(update={"waypoints": (inst.waypoints[0].model_copy(update={"center": (10.0, 50.0)}),)})
    plan = assemble_plan(at_start, [FlownVehicle((Seg(10.0, 50.0, 0.0, 0.0),), (("w", 0.0),))])
    assert len(plan.vehicles[0].path) == 1 and validate_plan(plan) == []
