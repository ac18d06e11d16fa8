"""The checked-in JSON Schemas equal the ones the models generate, and describe real files."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from wamp_cli.schema import json_schema

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("kind", ["instance", "plan"])
def test_checked_in_schema_is_current(kind):
    on_disk = json.loads((ROOT / "schemas" / f"{kind}.schema.json").read_text())
    assert on_disk == json_schema(kind), f"run: wamp schema {kind} > schemas/{kind}.schema.json"


def test_schema_forbids_unknown_keys():
    doc = json_schema("instance")
    assert doc["additionalProperties"] is False
    assert all(d.get("additionalProperties") is False for d in doc["$defs"].values() if d.get("type") == "object")
    assert "from" in doc["$defs"]["Relative"]["properties"]


def _shipped(pattern: str) -> list[Path]:
    return sorted(p for p in (ROOT / "instances").rglob(pattern) if not p.name.endswith(".plan.json") or pattern == "*.plan.json")


def test_every_shipped_instance_and_plan_is_valid_under_the_schemas():
    """Editors check files against the shipped schemas: every file the CLI accepts must pass."""
    import jsonschema
    import yaml

    from wamp_cli.files import load_instance, load_plan

    instances = _shipped("*.yaml")
    plans = _shipped("*.plan.json")
    assert len(instances) > 50 and plans
    for kind, paths, load in (("instance", instances, load_instance), ("plan", plans, load_plan)):
        validator = jsonschema.Draft202012Validator(json.loads((ROOT / "schemas" / f"{kind}.schema.json").read_text()))
        for path in paths:
            load(path)  # the CLI accepts it
            doc = yaml.safe_load(path.read_text())
            errors = [e.message for e in validator.iter_errors(doc)]
            assert not errors, (path.name, errors[:3])


def test_a_scalar_sigma_is_valid_under_the_schema_as_in_the_cli():
    import jsonschema

    from wamp_cli.files import instance_from_data

    doc = {"size": [10, 10], "vehicles": [{"id": "a", "start": [1, 1], "heading": 0, "speed": 1, "turn_radius": 1}],
           "cost": {"base": 1, "gaussians": [{"center": [5, 5], "height": 2, "sigma": 1.5}]}}
    validator = jsonschema.Draft202012Validator(json.loads((ROOT / "schemas" / "instance.schema.json").read_text()))
    assert list(validator.iter_errors(doc)) == []
    assert instance_from_data(doc).cost.gaussians[0].sigma == (1.5, 1.5)
    for bad in (0, -1.0, [1.0], [1.0, 0.0], "wide"):
        doc["cost"]["gaussians"][0]["sigma"] = bad
        assert list(validator.iter_errors(doc)), bad
