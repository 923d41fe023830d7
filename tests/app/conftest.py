"""Fixtures of the app tests; the helpers live in :mod:`tests.app.harness`."""

from __future__ import annotations

import pytest

from lowthrust_tui.app import LowThrustApp

from .harness import (  # noqa: F401 (re-exported for the tests)
    DATA,
    SATURN,
    SIZE,
    cell_text,
    expected_cells,
    pilot_test,
    saturn_mission,
    settle,
    type_into,
)


@pytest.fixture
def saturn_app():
    return LowThrustApp(SATURN)
