"""Suite-wide settings."""

from __future__ import annotations


def pytest_collection_modifyitems(config, items):
    """The tests marked slow first (keeping the order otherwise): with `-n 2`, a long test that
    starts last keeps one worker busy after the other has run out of work."""
    items.sort(key=lambda item: item.get_closest_marker("slow") is None)
