"""A tiny App that shows one screen (for the Pilot tests, snapshots and looking in tmux).

    python -m tests.app.harness spirals        # or tables, orbit-transfer, offsets, ...
"""

from __future__ import annotations

import asyncio
import functools
import importlib
import sys

from textual.app import App

from lowthrust_tui.app.screens.calculators import CALCULATORS

SCREENS = {
    "tables": "lowthrust_tui.app.screens.tables:TablesScreen",
    "calculators": "lowthrust_tui.app.screens.calculators:CalculatorsScreen",
    **{entry.name: entry.target for entry in CALCULATORS},
}


def screen_class(name: str):
    module, _, cls = SCREENS[name].partition(":")
    return getattr(importlib.import_module(module), cls)


class ScreenTestApp(App):
    """Pushes one screen over an empty base screen; records the messages it receives."""

    TITLE = "lowthrust"

    def __init__(self, factory, **kwargs):
        super().__init__(**kwargs)
        self.factory = factory
        self.received: list = []
        self.dismissed: list = []

    def on_mount(self) -> None:
        self.push_screen(self.factory(), callback=self.dismissed.append)

    def on_use_table_row(self, message) -> None:
        self.received.append(message)


def pilot_test(test):
    """Run an async Pilot test with asyncio (no async pytest plugin is installed)."""

    @functools.wraps(test)
    def run(*args, **kwargs):
        return asyncio.run(test(*args, **kwargs))

    return run


async def settle(pilot) -> None:
    """Let workers finish and their results repaint."""
    for _ in range(100):
        await pilot.pause()
        await pilot.app.workers.wait_for_complete()
        await pilot.pause()
        if not any(w.is_running for w in pilot.app.workers):
            break


async def settle_for_snapshot(pilot) -> None:
    """Settle, and hold the input cursor still so the screenshot is deterministic."""
    from textual.widgets import Input

    await settle(pilot)
    for widget in pilot.app.screen.query(Input):
        widget.cursor_blink = False
    await pilot.pause()


if __name__ == "__main__":
    ScreenTestApp(screen_class(sys.argv[1] if len(sys.argv) > 1 else "spirals")).run()
