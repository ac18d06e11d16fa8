"""JSON Schemas of the instance and plan formats, generated from the pydantic models.

`schemas/*.schema.json` are checked-in copies; a test keeps them equal to these.
"""

from __future__ import annotations

from typing import Any

from .model import Instance, Plan

_TITLES = {"instance": "WAMP instance", "plan": "WAMP plan (wamp-plan/1)"}


def json_schema(kind: str) -> dict[str, Any]:
    model = {"instance": Instance, "plan": Plan}[kind]
    doc = model.model_json_schema(by_alias=True, mode="validation")
    doc["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    doc["title"] = _TITLES[kind]
    return doc
