"""Calculators keep their inputs while the app runs (issue 13 item 4)."""

from __future__ import annotations

from textual.widgets import Input, Select

from lowthrust_tui.app import LowThrustApp
from lowthrust_tui.app.screens.calculators import CALCULATORS

from .harness import SATURN, SIZE, pilot_test, settle


async def _open(pilot, number: int):
    await pilot.press("f8")
    await pilot.pause()
    await pilot.press(str(number))
    await settle(pilot)
    return pilot.app.screen


@pilot_test
async def test_spirals_keep_their_inputs_across_visits_and_views():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        screen = await _open(pilot, 1)
        assert screen.NAME == "spirals"
        field = screen.query_one("#calc-spirals-T", Input)
        assert field.value == "30"  # the default
        field.focus()
        field.value = ""
        await pilot.press("6", "0")
        screen.query_one("#calc-spirals-planet", Select).value = "mars"
        await settle(pilot)
        shown = screen.cell_text("J", "melbourne")
        await pilot.press("escape")  # back to the hub
        await pilot.pause()
        await pilot.press("f5")  # another view, then back
        await settle(pilot)
        again = await _open(pilot, 1)
        assert again is not screen  # a new screen, the same inputs
        assert again.query_one("#calc-spirals-T", Input).value == "60"
        assert again.query_one("#calc-spirals-planet", Select).value == "mars"
        assert again.values["T"] == 60.0 and again.values["planet"] == "mars"
        assert again.cell_text("J", "melbourne") == shown
        # a refused value comes back refused (what was typed is never lost)
        bad = again.query_one("#calc-spirals-C", Input)
        bad.focus()
        bad.value = ""
        await pilot.press("x")
        await settle(pilot)
        await pilot.press("escape")
        await pilot.pause()
        third = await _open(pilot, 1)
        assert third.query_one("#calc-spirals-C", Input).value == "x"
        assert "C" in third.errors
    fresh = LowThrustApp(SATURN)  # a new run starts from the defaults
    async with fresh.run_test(size=SIZE) as pilot:
        await settle(pilot)
        screen = await _open(pilot, 1)
        assert screen.query_one("#calc-spirals-T", Input).value == "30"


@pilot_test
async def test_every_calculator_keeps_an_edited_number():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        for number, entry in enumerate(CALCULATORS, start=1):
            screen = await _open(pilot, number)
            params = [p for p in getattr(screen, "PARAMS", ()) if not p.is_choice]
            if not params:  # a calculator with its own form (transfers)
                await pilot.press("escape")
                continue
            param = params[0]
            field = screen.query_one(f"#calc-{screen.NAME}-{param.key}", Input)
            typed = f"{param.parse(field.value) * 1.5:g}" if field.value else "1"
            field.value = typed
            await settle(pilot)
            await pilot.press("escape")
            await pilot.pause()
            again = await _open(pilot, number)
            assert again.query_one(f"#calc-{screen.NAME}-{param.key}", Input).value == \
                typed, entry.name
            await pilot.press("escape")
            await pilot.pause()
