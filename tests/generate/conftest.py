"""Fixtures for the generator tests."""

from __future__ import annotations

import pytest

from ._generate_checks import assert_valid_plan


@pytest.fixture
def check_plan():
    """Assert that a plan is valid and complete (own re-check plus wamp_cli.validate)."""
    return assert_valid_plan
