"""Plots (F6), the Sensitivity screen (F10) and the shared plot helper (issue 13 item 8), and
the layout of F6/F7/F8 and the calculators at 80x24 (item 1)."""

from __future__ import annotations

import asyncio
import math
import re
import time
from pathlib import Path

import numpy as np
import pytest
from rich.cells import cell_len
from textual.app import App
from textual.widgets import DataTable, Input, OptionList, Select, Static, Tab

from lowthrust_tui import analysis, missionfile
from lowthrust_tui.app import LowThrustApp
from lowthrust_tui.app.screens.calculators import CALCULATORS
from lowthrust_tui.app.screens.calculators.base import CalculatorScreen
from lowthrust_tui.app.screens.calculators.offsets import OffsetsScreen
from lowthrust_tui.app.widgets.plot import Line, StablePlot, draw, nice_ticks, tick_labels
from lowthrust_tui.calculators import Quantity, escape, offsets
from lowthrust_tui.quantities import format_value

from .harness import SATURN, pilot_test, saturn_mission, settle

ALPHA = "powerplant.specific_mass_kg_per_kw"
BRAILLE = re.compile("[\u2801-\u28ff]")


# ---------------------------------------------------------------------------- ticks

@pytest.mark.parametrize(("lo", "hi", "most"), [
    (1.0, 48.1, 6), (0.013, 0.82, 5), (-25.0, 93.0, 7), (590.7, 2500.0, 5), (1e-5, 3e-4, 4),
    (-1.0, 1.0, 3), (123456.0, 987654.0, 8), (0.30279, 0.30281, 4),
])
def test_ticks_are_round_steps_inside_the_range(lo, hi, most):
    ticks = nice_ticks(lo, hi, most)
    assert 2 <= len(ticks) <= most
    assert ticks[0] >= lo - 1e-12 * abs(lo) and ticks[-1] <= hi + 1e-12 * abs(hi)
    steps = np.diff(ticks)
    assert np.allclose(steps, steps[0])
    mantissa = steps[0] / 10 ** math.floor(math.log10(steps[0]))
    assert min(abs(mantissa - m) for m in (1, 2, 5, 10)) < 1e-9
    # every tick a whole multiple of the step; labels distinct
    assert np.allclose(ticks / steps[0], np.round(ticks / steps[0]))
    assert len(set(tick_labels(ticks))) == len(ticks)


class PlotApp(App):
    def compose(self):
        yield StablePlot(id="p")


def _canvas(text: str) -> tuple[list[str], list[str]]:
    """(header lines above the frame, rows inside it)."""
    lines = text.split("\n")
    top = next(i for i, line in enumerate(lines) if "┌" in line)
    return lines[:top], lines[top + 1:]


@pilot_test
async def test_equal_scale_draws_a_circle_round_and_the_legend_off_the_data():
    app = PlotApp()
    async with app.run_test(size=(90, 30)) as pilot:
        plot = app.query_one(StablePlot)
        t = np.linspace(0.0, 2 * np.pi, 3000)
        # an ellipse-prone case: x range 10 times wider than tall before equal scaling
        draw(plot, [Line("orbit", 5 + np.cos(t), np.sin(t)), Line("guide", [0, 10], [0, 0])],
             title="path", xlabel="x [r]", ylabel="y [r]", equal=True)
        await pilot.pause()
        header, body = _canvas(str(plot.render()))
        circle_rows = [row for row in body if BRAILLE.search(row.replace("⠒", ""))]
        assert "orbit" in header[0] and "guide" in header[0] and "y [r]" in header[0]
        assert not any("orbit" in row for row in body)  # no legend over the data
        cols = [j for row in circle_rows for j, c in enumerate(row) if BRAILLE.match(c)
                and c != "⠒"]
        assert cols
        height = len(circle_rows)
        width = max(cols) - min(cols) + 1
        # a cell is twice as tall as wide: a circle spans twice as many columns as rows
        assert width / height == pytest.approx(2.0, rel=0.15)


@pilot_test
async def test_fixed_y_range_keeps_the_one_percent_guides_in_sight():
    values = {p.key: p.default for p in OffsetsScreen.PARAMS}
    result = offsets.compute(values)
    plot_data = result.plot
    lo, hi = plot_data["ylim"]
    assert lo < -1 < 1 < hi
    worst = max(np.nanmax(np.abs(y)) for y in plot_data["series"].values())
    assert worst > hi  # the fit errors do leave a ±1 %-readable axis
    app = PlotApp()
    async with app.run_test(size=(90, 24)) as pilot:
        plot = app.query_one(StablePlot)
        draw(plot, [Line(k, plot_data["x"], y) for k, y in plot_data["series"].items()],
             ylim=plot_data["ylim"])
        await pilot.pause()
        _, body = _canvas(str(plot.render()))
        labels = [row.split("┤")[0].strip() for row in body if "┤" in row]
        assert {"-2", "0", "2"} <= set(labels)
        # the two guides: full-width runs of the same braille dots
        guides = [row for row in body if re.search("[⠒⠤⠉⣀]{40,}", row)]
        assert len(guides) >= 2


# ---------------------------------------------------------------------------- F6


def _all_variations(tmp_path):
    path = tmp_path / "all.toml"
    path.write_text(SATURN.read_text().replace(
        "specific_mass_kg_per_kw = 20.0",
        "specific_mass_kg_per_kw = 20.0\nmass_kg = 1000.0").replace(
        "[options]", "[vehicle]\ngross_mass_kg = 4000.0\nnet_mass_kg = 1200.0\n\n[options]"))
    return path


@pilot_test
async def test_every_variation_is_shown_on_the_plots_screen(tmp_path):
    path = _all_variations(tmp_path)
    app = LowThrustApp(path)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        await pilot.press("f6")
        await settle(pilot)
        screen = app.screen
        assert screen.available() == ["A", "B", "C", "D"]
        mission = missionfile.load(path)
        for variation in ("B", "C", "D", "A"):
            await pilot.press("v")
            await pilot.pause()
            assert screen.variation == variation
            status = str(screen.query_one("#plots-status", Static).render())
            assert analysis.VARIATION_TITLES[variation].split(". ")[1] in status
            x, curves = screen._curves[ALPHA]
            expected = analysis.sweep_variations(mission, ALPHA, x)[variation]
            np.testing.assert_allclose(curves["mu_L"], expected["mu_L"], rtol=1e-12)
            np.testing.assert_allclose(curves["C_km_s"], expected["C_km_s"], rtol=1e-12)
        await pilot.press("V")
        assert screen.variation == "D"


# ---------------------------------------------------------------------------- F10


async def _open_sensitivity(pilot):
    await settle(pilot)
    await pilot.press("f10")
    await settle(pilot)
    return pilot.app.screen


@pilot_test
async def test_sensitivity_table_is_the_sweep_of_the_chosen_input():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=(120, 40)) as pilot:
        screen = await _open_sensitivity(pilot)
        assert type(screen).__name__ == "SensitivityScreen"
        screen.query_one("#sens-field", Select).value = "mission.duration_days"
        await settle(pilot)
        for name, text in (("from", "600"), ("to", "1400"), ("steps", "5")):
            screen.query_one(f"#sens-{name}", Input).value = text
            await settle(pilot)
        table = screen.query_one("#sens-table", DataTable)
        assert table.row_count == 5
        values = [600.0, 800.0, 1000.0, 1200.0, 1400.0]
        expected = analysis.sweep_variations(saturn_mission(), "mission.duration_days", values)
        for i, T in enumerate(values):
            row = [str(c) for c in table.get_row_at(i)]
            assert float(row[0]) == T
            # 600 d has no payload since auto computes outside Table IV-1's range: "—"
            assert row[1] == format_value(expected['A']['C_km_s'][i], ".3f")
            assert row[4] == format_value(expected['A']['mu_L'][i], ".5f")
            assert row[-1] == format_value(expected['trajectory']['J'][i], ".4f")
        # a bad range is one clear line, the table stays
        screen.query_one("#sens-from", Input).value = "-5"
        await settle(pilot)
        status = str(screen.query_one("#sens-status", Static).render())
        assert status.startswith("Not swept:") and "duration" in status.lower()
        assert table.row_count == 5


@pilot_test
async def test_the_sensitivity_range_is_read_by_the_one_number_parser():
    # float() and int() took 1_000, other scripts' digits and "inf" steps
    app = LowThrustApp(SATURN)
    async with app.run_test(size=(120, 40)) as pilot:
        screen = await _open_sensitivity(pilot)
        screen.query_one("#sens-field", Select).value = "mission.duration_days"
        await settle(pilot)
        for name, text in (("from", "1_000"), ("to", "１４００"), ("steps", "2.5"),
                           ("steps", "inf")):
            for other, good in (("from", "600"), ("to", "1400"), ("steps", "5")):
                screen.query_one(f"#sens-{other}", Input).value = good
            screen.query_one(f"#sens-{name}", Input).value = text
            await settle(pilot)
            status = str(screen.query_one("#sens-status", Static).render())
            assert status.startswith(f"Not swept: {name}: "), (text, status)
        screen.query_one("#sens-steps", Input).value = " 3 "
        await settle(pilot)
        # three points swept (600 d has no payload: its T_H = 562 d is below Table IV-1's
        # 600-1200 d, where the computed constant-thrust J_H is above the table's fit)
        assert "2 of 3 points feasible" in str(screen.query_one("#sens-status", Static).render())
        assert screen.query_one("#sens-table", DataTable).row_count == 3


@pilot_test
async def test_a_slow_sweep_shows_progress_and_esc_stops_it(monkeypatch):
    real = analysis.sweep_variations

    def slow(mission, path, values, on_point=None):
        def point(i):
            time.sleep(0.05)
            return on_point(i) if on_point else None
        return real(mission, path, values, point)

    monkeypatch.setattr(analysis, "sweep_variations", slow)
    app = LowThrustApp(SATURN)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        await pilot.press("f10")
        screen = app.screen
        screen.query_one("#sens-steps", Input).value = "200"
        await asyncio.sleep(0.8)
        await pilot.pause()
        status = str(screen.query_one("#sens-status", Static).render())
        assert "Sweeping" in status and "%" in status and "Esc" in status
        await pilot.press("escape")
        await pilot.pause()
        assert "stopped" in str(screen.query_one("#sens-status", Static).render())
        await settle(pilot)
        assert screen.query_one("#sens-table", DataTable).row_count != 200
        # the app answers at once afterwards
        await pilot.press("f5")
        await pilot.pause()
        assert app.current_mode == "sizing"


# ---------------------------------------------------------------------------- 80x24


@pilot_test
async def test_nothing_cut_at_80x24_footers_tabs_and_the_calculator_list():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=(80, 24)) as pilot:
        await settle(pilot)
        for key in ("f5", "f6", "f7", "f8", "f10"):
            await pilot.press(key)
            await settle(pilot)
            keys = [k for k in app.screen.query("FooterKey") if k.display]
            shown = {k.key for k in keys}
            assert {"f5", "f6", "f7", "f8", "f10"} <= shown, key
            assert max(k.region.right for k in keys) <= 80
            texts = [str(k.render()) for k in keys]
            assert not any(t.rstrip().endswith(("Tabl", "Calculato")) for t in texts)
            if key == "f7":
                tabs = list(app.screen.query(Tab))
                assert len(tabs) == 6 and max(t.region.right for t in tabs) <= 80
            if key == "f8":
                menu = app.screen.query_one("#calc-menu", OptionList)
                assert menu.option_count == len(CALCULATORS)
                assert menu.region.height >= len(CALCULATORS) + 2  # all in sight


@pilot_test
@pytest.mark.parametrize("entry", [e for e in CALCULATORS if e.name != "transfers"],
                         ids=lambda e: e.name)
async def test_calculator_labels_never_run_into_their_numbers(entry):
    app = LowThrustApp(SATURN)
    async with app.run_test(size=(80, 24)) as pilot:
        await settle(pilot)
        await pilot.press("f8", str(CALCULATORS.index(entry) + 1))
        await settle(pilot)
        screen = app.screen
        assert isinstance(screen, CalculatorScreen)
        column, _ = screen.COLUMNS[0]
        for row in screen.QUANTITIES:
            if not isinstance(row, Quantity):
                continue
            cell = screen.query_one("#" + screen.cell_id(row.key, column))
            label = next(w for w in screen.query("#calc-grid Label")
                         if str(w.content) == row.label)
            assert label.region.right + 2 <= cell.region.x, row.key
            assert label.content_region.width >= cell_len(row.label), row.key


def test_escape_series_far_off_is_na_with_the_reason_beside_it():
    from lowthrust_tui.app.screens.calculators.escape import EscapeScreen

    values = {p.key: p.default for p in EscapeScreen.PARAMS}
    cells = escape.compute(values).cells
    assert cells["value-series"] == "n/a" and "invalid" in cells["remark-series"]
    values["alpha"] = 0.5  # where the series holds, a number
    cells = escape.compute(values).cells
    assert cells["value-series"] == pytest.approx(cells["value-char_velocity"], rel=0.01)
    assert "remark-series" not in cells


@pilot_test
async def test_variations_and_sensitivity_are_in_the_command_palette(tmp_path):
    app = LowThrustApp(_all_variations(tmp_path))
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        await pilot.press("f6")
        await settle(pilot)
        commands = {c.title: c for c in app.get_system_commands(app.screen)}
        assert {"Plot variation A", "Plot variation D", "Show Sensitivity"} <= set(commands)
        commands["Plot variation C"].callback()
        assert app.screen.variation == "C"
        commands["Show Sensitivity"].callback()
        await settle(pilot)
        assert app.current_mode == "sensitivity"
        assert "all.toml" in f"{app.title} {app.sub_title}" and not app.screen.sub_title


DAWN = Path(__file__).parents[2] / "examples" / "dawn-like.toml"
POWER = "powerplant.power_1au_kw"


@pilot_test
async def test_a_flown_mission_sweeps_its_payload_against_array_power():
    """F10 on a mission flown with real thrusters offered variation A, which it does not
    have, and drew no curve; ``lowthrust sweep`` gives its ``thrusters`` block (the payload
    against array power). Three points: each is flown."""
    app = LowThrustApp(DAWN)
    async with app.run_test(size=(120, 40)) as pilot:
        screen = await _open_sensitivity(pilot)
        chooser = screen.query_one("#sens-variation", Select)
        assert chooser.value == "thrusters"
        assert [value for _, value in chooser._options if value != Select.BLANK] == \
            ["thrusters"]
        # an invalid step count first, so that no sweep runs until the range is set
        for name, text in (("steps", "1"), ("field", POWER), ("from", "9"), ("to", "11"),
                           ("steps", "3")):
            widget = screen.query_one(f"#sens-{name}")
            widget.value = text
            await pilot.pause()
        await settle(pilot)
        values = [9.0, 10.0, 11.0]
        expected = analysis.sweep_variations(missionfile.load(DAWN), POWER, values)
        flown = expected["thrusters"]
        assert np.isfinite(flown["m_L_kg"]).all() and len(set(flown["m_L_kg"])) == 3
        table = screen.query_one("#sens-table", DataTable)
        assert table.row_count == 3
        heads = [str(c.label) for c in table.columns.values()]
        assert heads == ["P₀ [kW]", "C_m [km/s]", "μ_w", "μ₁", "μ_L", "m₀ [kg]", "m_L [kg]",
                         "ΔV [km/s]"], heads
        for i, P in enumerate(values):
            row = [str(c) for c in table.get_row_at(i)]
            assert float(row[0]) == P
            assert row[1] == format_value(flown["C_km_s"][i], ".3f")
            assert row[2] == format_value(flown["mu_w"][i], ".5f")
            assert row[4] == format_value(flown["mu_L"][i], ".5f")
            assert row[6] == format_value(flown["m_L_kg"][i], ",.0f")
            assert row[7] == format_value(flown["delta_v_km_s"][i], ".3f")
        # the curves drawn are the sweep's numbers
        plot = screen.query_one("#sens-chart", StablePlot)
        for plotted, keys in (("fractions", ("mu_L", "mu_w")), ("masses", ("m_0_kg", "m_L_kg"))):
            screen.query_one("#sens-plot-choice", Select).value = plotted
            await settle(pilot)
            assert set(screen.plotted) == set(keys)
            for key in keys:
                x, y = screen.plotted[key]
                np.testing.assert_array_equal(x, values)
                np.testing.assert_array_equal(y, flown[key], err_msg=key)
            assert plot.layout_spec.extent is not None and BRAILLE.search(str(plot.render()))
            assert "(flown)" in plot.layout_spec.title
        best = analysis.sweep_optimum(values, expected)
        status = str(screen.query_one("#sens-status", Static).render())
        assert status.startswith("Flown with real thrusters: 3 of 3 points feasible")
        assert f"largest payload m_L = {best['m_L_kg']:,.1f} kg at P₀ = " \
               f"{best['value']:.4g} kW" in status, status
