"""Pilot tests of the sizing screen: typing, validation, revert, variations."""

from __future__ import annotations

import copy

import pytest
from textual.widgets import Input

from lowthrust_tui import schema
from lowthrust_tui.app import LowThrustApp
from lowthrust_tui.app.widgets import CellSelect
from lowthrust_tui.app.widgets.results import ResultsPanel

from .harness import (
    SATURN,
    SIZE,
    cell_text,
    expected_cells,
    pilot_test,
    saturn_mission,
    settle,
    type_into,
)


def assert_results_match(app, mission):
    expected = expected_cells(mission)
    assert expected, "analysis produced no result cells"
    for widget_id, text in expected.items():
        assert cell_text(app, widget_id) == text, widget_id


@pilot_test
async def test_every_field_has_its_cell():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        for field in schema.FIELDS:
            cell = app.screen.query_one(f"#{field.widget_id}")
            assert isinstance(cell, CellSelect if field.kind == "choice" else Input), field.path


@pilot_test
async def test_opening_shows_the_engine_numbers():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        assert_results_match(app, saturn_mission())
        assert "STALE" not in cell_text(app, "results-status")


@pilot_test
async def test_typing_a_value_updates_the_results():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        before = cell_text(app, "result-A-mu_L")
        await type_into(pilot, "powerplant-specific_mass_kg_per_kw", "30")
        mission = saturn_mission()
        mission["powerplant"]["specific_mass_kg_per_kw"] = 30.0
        assert_results_match(app, mission)
        assert cell_text(app, "result-A-mu_L") != before
        assert app.values["powerplant.specific_mass_kg_per_kw"] == 30.0
        assert app.dirty


@pilot_test
async def test_results_follow_keystrokes_before_enter():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await type_into(pilot, "mission-duration_days", "1500", enter=False)
        mission = saturn_mission()
        mission["mission"]["duration_days"] = 1500.0
        assert_results_match(app, mission)
        assert app.values["mission.duration_days"] == 1000.0  # not committed yet


@pilot_test
async def test_a_mass_switches_on_variation_b_and_blank_switches_it_off():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        panel = app.screen.query_one(ResultsPanel)
        assert panel.shown_variations() == ["A"] and cell_text(app, "result-B-head") == ""
        await type_into(pilot, "powerplant-mass_kg", "1000")
        assert "B" in panel.shown_variations() and cell_text(app, "result-B-head") == "B"
        mission = saturn_mission()
        mission["powerplant"]["mass_kg"] = 1000.0
        assert_results_match(app, mission)
        await type_into(pilot, "powerplant-mass_kg", "")
        assert "powerplant.mass_kg" not in app.values
        assert "B" not in panel.shown_variations()
        assert_results_match(app, saturn_mission())


@pilot_test
async def test_invalid_input_is_marked_and_results_go_stale():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        good = cell_text(app, "result-A-mu_L")
        report = copy.deepcopy(app.report)
        await type_into(pilot, "powerplant-specific_mass_kg_per_kw", "-5")
        cell = app.screen.query_one("#powerplant-specific_mass_kg_per_kw")
        assert cell.has_class("-invalid")
        field = schema.FIELDS_BY_PATH["powerplant.specific_mass_kg_per_kw"]
        assert field.range_text() in str(cell.tooltip)
        assert field.range_text() in cell_text(app, "message-line")
        assert "STALE" in cell_text(app, "results-status")
        assert cell_text(app, "result-A-mu_L") == good
        assert app.report == report  # the engine never saw -5
        # the title names the field, drawn whole (wrapped if need be, never cut)
        sheet = app.screen.query_one("#results-sheet")
        lines = [line.plain.strip() for line in sheet.lines(sheet.size.width)]
        title = " ".join(lines[:lines.index("")])
        assert title == "Results STALE: Powerplant specific mass"
        assert app.values["powerplant.specific_mass_kg_per_kw"] == 20.0
        await type_into(pilot, "powerplant-specific_mass_kg_per_kw", "abc")
        assert cell.has_class("-invalid")
        assert "must be a number" in str(cell.tooltip)
        # a fix clears the mark and the stale flag
        await type_into(pilot, "powerplant-specific_mass_kg_per_kw", "25")
        assert not cell.has_class("-invalid")
        assert "STALE" not in cell_text(app, "results-status")


@pilot_test
async def test_escape_reverts_to_the_last_committed_value():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await type_into(pilot, "thruster-efficiency_parameter_km_s", "35", enter=False)
        assert cell_text(app, "result-A-mu_L") != expected_cells(saturn_mission())[
            "result-A-mu_L"]
        await pilot.press("escape")
        await settle(pilot)
        cell = app.screen.query_one("#thruster-efficiency_parameter_km_s")
        assert cell.value == "20"
        assert_results_match(app, saturn_mission())
        # also from an invalid state
        await type_into(pilot, "thruster-efficiency_parameter_km_s", "9999", enter=False)
        assert cell.has_class("-invalid")
        await pilot.press("escape")
        await settle(pilot)
        assert cell.value == "20" and not cell.has_class("-invalid")
        assert "STALE" not in cell_text(app, "results-status")
        assert not app.dirty


@pilot_test
async def test_choice_and_cross_check_conflict():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        app.screen.query_one("#arrival-mode", CellSelect).value = "spiral"
        await settle(pilot)
        assert app.values["arrival.mode"] == "spiral"
        assert app.problem is not None and app.problem.path == "arrival.mode"
        assert "STALE" in cell_text(app, "results-status")
        assert app.screen.query_one("#arrival-mode").has_class("-invalid")
        app.screen.query_one("#mission-heliocentric", CellSelect).value = "rendezvous"
        await settle(pilot)
        assert app.problem is None
        mission = saturn_mission()
        mission["arrival"]["mode"] = "spiral"
        mission["mission"]["heliocentric"] = "rendezvous"
        assert_results_match(app, mission)


@pilot_test
async def test_tab_moves_between_cells_and_commits():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        first = app.focused
        assert first.id == schema.FIELDS[0].widget_id
        await pilot.press("tab")
        assert app.focused.id == schema.FIELDS[1].widget_id
        await pilot.press("shift+tab")
        assert app.focused is first
        await type_into(pilot, "mission-duration_days", "1200", enter=False)
        await pilot.press("tab")
        await settle(pilot)
        assert app.values["mission.duration_days"] == 1200.0
        # arriving in a cell selects it: typing replaces the whole value
        await pilot.press("shift+tab")
        await pilot.pause()
        assert app.focused.id == "mission-duration_days"
        await pilot.press("9", "0", "0", "enter")
        await settle(pilot)
        assert app.values["mission.duration_days"] == 900.0


@pytest.mark.slow
@pilot_test
async def test_list_cells_take_comma_separated_numbers():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await type_into(pilot, "thruster-efficiency_table_C_km_s", "30, 20")
        cell = app.screen.query_one("#thruster-efficiency_table_C_km_s")
        assert cell.has_class("-invalid") and "increase" in str(cell.tooltip)
        await type_into(pilot, "thruster-efficiency_table_C_km_s", "20, 40, 60, 80")
        await type_into(pilot, "thruster-efficiency_table_eta", "0.5, 0.7, 0.8, 0.85")
        assert not cell.has_class("-invalid")
        assert app.values["thruster.efficiency_table_C_km_s"] == [20.0, 40.0, 60.0, 80.0]
        mission = saturn_mission()
        mission["thruster"]["efficiency_table_C_km_s"] = [20.0, 40.0, 60.0, 80.0]
        mission["thruster"]["efficiency_table_eta"] = [0.5, 0.7, 0.8, 0.85]
        assert_results_match(app, mission)


@pilot_test
async def test_infeasible_variation_shows_its_reason():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await type_into(pilot, "powerplant-specific_mass_kg_per_kw", "60")
        mission = saturn_mission()
        mission["powerplant"]["specific_mass_kg_per_kw"] = 60.0
        from lowthrust_tui import analysis

        report = analysis.solve(mission).to_dict()
        assert report["A"]["feasible"] is False  # beyond αw,max ≈ 48 kg/kW
        assert_results_match(app, mission)
        assert cell_text(app, "result-A-mu_L") == "—"
        assert report["A"]["reason"] in cell_text(app, "results-reasons")
        assert "✗" in cell_text(app, "result-A-head")
        assert "STALE" not in cell_text(app, "results-status")  # an answer, not an error


@pytest.mark.slow
@pilot_test
async def test_every_preset_opens_and_shows_the_engine_numbers():
    from lowthrust_tui import missionfile

    for preset in missionfile.presets():
        app = LowThrustApp(preset.path)
        async with app.run_test(size=SIZE) as pilot:
            await settle(pilot)
            assert app.problem is None, preset.name
            assert_results_match(app, missionfile.load(preset.path))
