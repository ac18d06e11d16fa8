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
