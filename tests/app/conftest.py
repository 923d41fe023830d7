"""Shared helpers for the app tests."""

from __future__ import annotations

import asyncio
import functools
from pathlib import Path

import pytest

from lowthrust_tui import analysis, schema
from lowthrust_tui.app import LowThrustApp
from lowthrust_tui.quantities import QUANTITIES

DATA = Path(__file__).parent / "data"
SATURN = DATA / "saturn.toml"
SIZE = (120, 40)


def pilot_test(test):
    """Run an async Pilot test with asyncio (no async pytest plugin is installed)."""

    @functools.wraps(test)
    def run(*args, **kwargs):
        return asyncio.run(test(*args, **kwargs))

    return run


async def settle(pilot) -> None:
    """Let pending solves finish and their messages repaint the screen."""
    from textual.worker import WorkerCancelled

    app = pilot.app
    for _ in range(50):
        await pilot.pause()
        try:
            await app.workers.wait_for_complete()
        except WorkerCancelled:  # superseded by a newer solve: fine
            pass
        await pilot.pause()
        if not app.workers._workers and not getattr(app, "solving", False):
            break
        await asyncio.sleep(0.02)


async def type_into(pilot, widget_id: str, text: str, enter: bool = True) -> None:
    """Focus a cell, replace its text and (optionally) press Enter."""
    cell = pilot.app.screen.query_one(f"#{widget_id}")
    cell.focus()
    await pilot.pause()
    # all but the last character set directly, the last one typed: the keystroke path is
    # exercised without paying Pilot's ~70 ms per key
    cell.value = text[:-1]
    cell.cursor_position = len(cell.value)
    if text:
        await pilot.press(text[-1])
    if enter:
        await pilot.press("enter")
    await settle(pilot)


def cell_text(app, widget_id: str) -> str:
    return str(app.screen.query_one(f"#{widget_id}").render())


def expected_cells(mission: dict) -> dict[str, str]:
    """What each displayed result cell must say, from analysis.solve directly."""
    report = analysis.solve(mission).to_dict()
    out = {}
    for (block, key), quantity in QUANTITIES.items():
        if block in report and key in report[block]:
            out[f"result-{block}-{key}"] = quantity.format(report[block][key])
    return out


def saturn_mission() -> dict:
    """The test file's mission, read without the app (schema validation only)."""
    import tomllib

    data = tomllib.loads(SATURN.read_text())
    mission = {}
    for section, keys in data.items():
        for key, value in keys.items():
            mission.setdefault(section, {})[key] = schema.FIELDS_BY_PATH[
                f"{section}.{key}"].validate(value)
    return mission


@pytest.fixture
def saturn_app():
    return LowThrustApp(SATURN)
