"""A field that cannot change a result says so where it is edited: the focused cell's line
on the sizing screen carries the report's ``no_effect`` (``analysis.field_effect``), the
same words ``lowthrust sweep`` prints beside its rows."""

from __future__ import annotations

from pathlib import Path

from lowthrust_tui import analysis, missionfile
from lowthrust_tui.app import LowThrustApp

from .harness import SIZE, cell_text, pilot_test, settle, type_into

SNAP50 = missionfile.preset_path("saturn-flyby-snap50")


@pilot_test
async def test_the_focused_cell_says_when_it_cannot_change_a_result():
    mission = missionfile.load(SNAP50)
    why = analysis.field_effect(mission, "powerplant.power_kw")
    assert why.startswith("has no effect: the powerplant mass m_w")
    app = LowThrustApp(SNAP50)
    async with app.run_test(size=(200, 40)) as pilot:
        await settle(pilot)
        app.screen.query_one("#powerplant-power_kw").focus()
        await settle(pilot)
        text = cell_text(app, "message-line")
        assert "has no effect: the powerplant mass m_w = 5,750 kg is given" in text
        # a field that changes the results: its plain hint, no such words
        app.screen.query_one("#powerplant-specific_mass_kg_per_kw").focus()
        await settle(pilot)
        assert "no effect" not in cell_text(app, "message-line")
        # the powerplant mass cleared: the power now sets m_w, and says nothing of the kind
        await type_into(pilot, "powerplant-mass_kg", "")
        app.screen.query_one("#powerplant-power_kw").focus()
        await settle(pilot)
        assert "no effect" not in cell_text(app, "message-line")
        assert app.session.report["no_effect"].get("powerplant.power_kw") is None


@pilot_test
async def test_a_field_that_changes_only_variation_a_says_which_it_cannot_change():
    app = LowThrustApp(SNAP50)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        app.screen.query_one("#vehicle-tank_fraction").focus()
        await settle(pilot)
        assert "has no effect on variations B-D" in cell_text(app, "message-line")


@pilot_test
async def test_a_launch_c3_without_a_launch_date_says_so_on_the_message_line():
    path = missionfile.preset_path("mars-orbiter")
    why = analysis.field_effect(missionfile.load(path), "departure.c3_km2_s2")
    assert why.startswith("has no effect: the mission has no launch date")
    app = LowThrustApp(path)
    async with app.run_test(size=(200, 40)) as pilot:
        await settle(pilot)
        app.screen.query_one("#departure-c3_km2_s2").focus()
        await settle(pilot)
        assert "has no effect: the mission has no launch date" in \
            cell_text(app, "message-line").replace("\n", " ")
        assert app.session.report["no_effect"]["departure.c3_km2_s2"] == why


@pilot_test
async def test_a_handbook_cell_of_a_flown_mission_says_it_cannot_change_it():
    """examples/dawn-like.toml is flown with an NSTAR: d, the thruster mass model and the
    mean are the handbook sizing's, which the flown mission does not do; the array's power
    and the duty cycle it reads."""
    path = Path(__file__).parents[2] / "examples" / "dawn-like.toml"
    mission = missionfile.load(path)
    why = analysis.field_effect(mission, "thruster.efficiency_parameter_km_s")
    assert why.startswith("has no effect: the mission is flown with real thrusters "
                          "(thruster.model = 'nstar'): the thruster's own curve")
    app = LowThrustApp(path)
    async with app.run_test(size=(200, 40)) as pilot:
        await settle(pilot)
        assert app.session.report["no_effect"]["thruster.efficiency_parameter_km_s"] == why
        for cell in ("thruster-efficiency_parameter_km_s", "thruster-specific_mass_model",
                     "options-mean", "heliocentric-source"):
            app.screen.query_one(f"#{cell}").focus()
            await settle(pilot)
            text = cell_text(app, "message-line").replace("\n", " ")
            assert "has no effect: the mission is flown with real thrusters (thruster.model "\
                   "= 'nstar')" in text, cell
        for cell in ("powerplant-power_1au_kw", "thruster-duty_cycle",
                     "powerplant-specific_mass_kg_per_kw", "vehicle-gross_mass_kg"):
            app.screen.query_one(f"#{cell}").focus()
            await settle(pilot)
            assert "no effect" not in cell_text(app, "message-line"), cell
