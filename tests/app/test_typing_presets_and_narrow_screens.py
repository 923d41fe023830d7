"""Saving and quitting with a value still being typed, shipped presets never saved over, and
the values on screen at 80 columns."""

from __future__ import annotations

from lowthrust_tui.app import LowThrustApp
from lowthrust_tui.app.screens.dialogs import UnsavedDialog

from .harness import SATURN, SIZE, pilot_test, settle, type_into


@pilot_test
async def test_ctrl_s_saves_the_value_still_being_typed(tmp_path):
    # typed 800 (valid, results already show it), no Enter, then ctrl+s: the file and the
    # title must agree with the screen
    target = tmp_path / "m.toml"
    target.write_text(SATURN.read_text())
    app = LowThrustApp(target)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await type_into(pilot, "mission-duration_days", "800", enter=False)
        await pilot.press("ctrl+s")
        await settle(pilot)
        assert "duration_days = 800" in target.read_text()
        assert not app.dirty


@pilot_test
async def test_quit_asks_about_a_value_still_being_typed():
    app = LowThrustApp(SATURN)
    exits = []
    app.exit = lambda *a, **k: exits.append(a)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await type_into(pilot, "mission-duration_days", "800", enter=False)
        await pilot.press("ctrl+q")
        await settle(pilot)
        assert isinstance(app.screen, UnsavedDialog)
        assert not exits


@pilot_test
async def test_values_stay_on_screen_at_80_columns():
    # at 80x24 with variations A-C the results panel left the form no room for the value
    # column: names were shown, values not
    app = LowThrustApp(SATURN)
    async with app.run_test(size=(80, 24)) as pilot:
        await settle(pilot)
        form = app.screen.query_one("#forms")
        cell = app.screen.query_one("#mission-duration_days")
        assert cell.region.width >= 8
        assert cell.region.right <= form.region.right


@pilot_test
async def test_a_preset_opened_by_name_is_titled_by_its_name():
    app = LowThrustApp("jupiter-orbiter")
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        assert "— jupiter-orbiter (preset" in app.title


@pilot_test
async def test_the_cli_path_of_a_preset_is_never_saved_over():
    # `lowthrust` and `lowthrust jupiter-orbiter` hand the app the shipped preset's file
    # path (cli._load): ctrl+s must ask for a name, not overwrite the package's preset
    from lowthrust_tui import missionfile

    preset = missionfile.preset_path("jupiter-orbiter")
    before = preset.read_text()
    app = LowThrustApp(str(preset))
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        assert app.path is None
        assert "— jupiter-orbiter (preset" in app.title
        await type_into(pilot, "mission-duration_days", "900")
        await pilot.press("ctrl+s")
        await settle(pilot)
        assert type(app.screen).__name__ == "PathDialog"
    assert preset.read_text() == before


@pilot_test
async def test_opening_a_shipped_preset_file_keeps_it_unsaved():
    from lowthrust_tui import missionfile

    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        assert app.open_path(missionfile.preset_path("uranus-flyby"))
        await settle(pilot)
        assert app.path is None
        assert "— uranus-flyby (preset" in app.title


@pilot_test
async def test_calculator_results_are_on_screen_at_80_columns():
    # at 80x24 the 50-column form left the results 30 columns: names only, no numbers
    from tests.app.harness import ScreenTestApp, screen_class
    from tests.app.harness import settle as settle_screen

    app = ScreenTestApp(screen_class("spirals"))
    async with app.run_test(size=(80, 24)) as pilot:
        await settle_screen(pilot)
        for column in ("melbourne", "breakwell_rauch"):
            cells = [c for c in app.screen.query(".calc-cell") if c.id and column in c.id]
            assert cells, column
            assert all(c.region.width > 0 and c.region.right <= 80 for c in cells[:3])
