"""Issue 13 items 4-7 and 9 in the app: undo/redo of every edit, one meaning per key (Esc),
the results' cell cursor, compare with a baseline, notation and exports on every screen."""

from __future__ import annotations

import json

from textual.widgets import DataTable, TabbedContent

from lowthrust_tui import schema
from lowthrust_tui.app import LowThrustApp
from lowthrust_tui.app.screens.dialogs import PathDialog
from lowthrust_tui.app.widgets import CellSelect
from lowthrust_tui.app.widgets.results import ResultHelp, ResultsPanel
from lowthrust_tui.engine import spiral_fits
from lowthrust_tui.quantities import quantity

from .harness import SATURN, SIZE, cell_text, expected_cells, pilot_test, saturn_mission, settle
from .harness import type_into as _type_into
from .test_screens_transfers import cache, fake_table, open_transfers, set_inputs  # noqa: F401

ALPHA = "powerplant.specific_mass_kg_per_kw"


async def _results_match(app, mission) -> None:
    for widget_id, text in expected_cells(mission).items():
        assert cell_text(app, widget_id).split()[0] == text.split()[0], widget_id


def _copying(app) -> list[str]:
    copied: list[str] = []
    app.copy_to_clipboard = copied.append
    return copied


# --- item 5: undo and redo --------------------------------------------------------------


@pilot_test
async def test_a_table_row_from_f7_is_one_undo_step_and_undo_restores_cells_and_results():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await pilot.press("f7")
        await settle(pilot)
        screen = app.screen
        screen.query_one(TabbedContent).active = "tab-iv3"
        await pilot.pause()
        table = screen.query_one("#table-iv3", DataTable)
        table.focus()
        table.move_cursor(row=table.get_row_index("mars-0"))
        await pilot.pause()
        await pilot.press("enter")  # use the row: planet and parking radius at once
        await settle(pilot)
        mars_r = float(spiral_fits()["mars"]["r_p"][0])
        assert app.current_mode == "sizing"
        assert (app.values["departure.planet"], app.values["departure.parking_radius"]) == \
            ("mars", mars_r)
        await pilot.press("ctrl+z")
        await settle(pilot)
        assert app.values["departure.planet"] == "earth"
        assert app.values["departure.parking_radius"] == 1.05
        assert app.screen.query_one("#departure-planet").value == "earth"
        assert app.screen.query_one("#departure-parking_radius").value == "1.05"
        await _results_match(app, saturn_mission())
        await pilot.press("ctrl+y")
        await settle(pilot)
        assert (app.values["departure.planet"], app.values["departure.parking_radius"]) == \
            ("mars", mars_r)
        assert app.screen.query_one("#departure-parking_radius").value == f"{mars_r:.10g}"
        mission = saturn_mission()
        mission["departure"].update(planet="mars", parking_radius=mars_r)
        await _results_match(app, mission)
        await pilot.press("ctrl+z", "ctrl+z")  # the row, then nothing more
        await settle(pilot)
        assert app.values["departure.planet"] == "earth" and not app.session.can_undo


@pilot_test
async def test_use_in_mission_of_a_computed_transfer_is_undone_whole(cache, monkeypatch):  # noqa: F811
    from lowthrust_tui.engine import transfers

    monkeypatch.setattr(transfers, "heliocentric_table", fake_table())
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await open_transfers(pilot)
        await set_inputs(pilot, target="mars", kind="rendezvous")
        await pilot.click("#transfers-use-computed")
        await settle(pilot)
        assert app.current_mode == "sizing"
        assert (app.values["heliocentric.source"], app.values["mission.target"],
                app.values["mission.heliocentric"]) == ("computed", "mars", "rendezvous")
        await pilot.press("ctrl+z")
        await settle(pilot)
        assert (app.values["heliocentric.source"], app.values["mission.target"],
                app.values["mission.heliocentric"]) == ("auto", "saturn", "flyby")
        assert app.screen.query_one("#mission-target").value == "saturn"
        await _results_match(app, saturn_mission())
        await pilot.press("ctrl+y")
        await settle(pilot)
        assert app.values["heliocentric.source"] == "computed"


@pilot_test
async def test_a_choice_is_undone_and_redone_with_its_results():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        select = app.screen.query_one("#options-mean", CellSelect)
        select.focus()
        await pilot.pause()
        select.value = "AM"  # as a pick in the list does
        await settle(pilot)
        assert app.values["options.mean"] == "AM"
        await pilot.press("ctrl+z")
        await settle(pilot)
        assert app.values["options.mean"] == "GM" and select.value == "GM"
        await _results_match(app, saturn_mission())
        await pilot.press("ctrl+shift+z")
        await settle(pilot)
        assert app.values["options.mean"] == "AM" and select.value == "AM"


# --- item 4: one meaning per key ----------------------------------------------------------


@pilot_test
async def test_esc_reverts_an_edited_cell_otherwise_goes_back_on_every_screen():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        app.action_show_help_panel()  # the keys panel
        await pilot.pause()
        await _type_into(pilot, "mission-duration_days", "950", enter=False)
        cell = app.screen.query_one("#mission-duration_days")
        await pilot.press("escape")  # 1: the cell differs from its committed value
        await settle(pilot)
        assert cell.value == "1000" and app.screen.query("HelpPanel")
        await pilot.press("escape")  # 2: nothing to revert: close the keys panel
        await pilot.pause()
        assert not app.screen.query("HelpPanel") and app.focused is cell
        for key in ("f6", "f7", "f8"):  # the other views: Esc goes back to the sizing
            await pilot.press(key)
            await settle(pilot)
            assert app.current_mode != "sizing"
            await pilot.press("escape")
            await settle(pilot)
            assert app.current_mode == "sizing", key
        await pilot.press("f8")
        await settle(pilot)
        await pilot.press("1")  # a calculator over the hub
        await settle(pilot)
        calculator = app.screen
        field = calculator.query_one(f"#{calculator.input_id('T')}")
        field.focus()
        await pilot.pause()
        before = field.value
        await pilot.press("7")
        await settle(pilot)
        assert field.value == "7"
        await pilot.press("escape")  # reverts the edited cell
        await settle(pilot)
        assert field.value == before and app.screen is calculator
        await pilot.press("escape")  # back to the hub
        await settle(pilot)
        assert app.screen is not calculator and app.current_mode == "calculators"
        await pilot.press("escape")  # back to the sizing
        await settle(pilot)
        assert app.current_mode == "sizing"


@pilot_test
async def test_the_keys_are_the_same_on_every_screen():
    ids = {b.id: b.key for b in LowThrustApp.BINDINGS if hasattr(b, "id")}
    assert ids["undo"] == "ctrl+z" and ids["redo"].startswith("ctrl+y")
    assert ids["copy-results"].startswith("ctrl+k") and ids["export"] == "ctrl+r"
    assert ids["pin-baseline"] == "ctrl+b" and ids["back"] == "escape"
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        for key in ("f5", "f6", "f7", "f8"):
            await pilot.press(key)
            await settle(pilot)
            keys = {b.key: b.action for (_, b, enabled, _) in
                    app.screen.active_bindings.values() if enabled}
            for key_name, action in (("ctrl+z", "undo"), ("ctrl+y", "redo"),
                                     ("ctrl+k", "copy_results"), ("ctrl+r", "export")):
                assert keys.get(key_name, "").endswith(action), (key, key_name)


# --- item 6: the results' cell cursor -----------------------------------------------------


@pilot_test
async def test_tab_reaches_the_results_and_the_cursor_moves_copies_and_explains():
    app = LowThrustApp(SATURN)
    copied = _copying(app)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        last = app.screen.query_one(f"#{schema.FIELDS[-1].widget_id}")
        last.focus()
        await pilot.pause()
        await pilot.press("tab")
        await pilot.pause()
        panel = app.screen.query_one(ResultsPanel)
        assert app.focused is panel
        assert panel.cursor_cell() == ("trajectory", "T_D_days")
        rows = panel.grid()
        mu_row = next(i for i, row in enumerate(rows) if row[0] == ("A", "mu_L"))
        await pilot.press(*["down"] * mu_row)
        await pilot.pause()
        assert panel.cursor_cell() == ("A", "mu_L")
        assert panel.cursor_id() == "result-A-mu_L"
        line = str(app.screen.query_one("#message-line").render())
        assert "μ_L net (payload) fraction, A: " + cell_text(app, "result-A-mu_L") in line
        await pilot.press("c")
        await pilot.pause()
        assert copied == [f"{app.report['A']['mu_L']:.10g}"]
        shown = cell_text(app, "result-A-mu_L")
        await pilot.press("enter")
        await pilot.pause()
        assert isinstance(app.screen, ResultHelp)
        text = str(app.screen.query_one("#result-help").render())
        q = quantity("A", "mu_L")
        assert q.help in text and q.equation in text and shown in text
        await pilot.press("escape")
        await pilot.pause()
        assert app.focused is panel
        await pilot.press("right", "up", "home")
        await pilot.pause()
        assert panel.cursor_cell() == ("trajectory", "T_D_days")
        await pilot.press("escape")  # back to the cell the results were reached from
        await pilot.pause()
        assert app.focused is last
        # a click on a value puts the cursor there (the panel takes focus)
        where = panel.sheet.cells["result-A-eta"]
        await pilot.click(panel.sheet, offset=(where.x + where.width - 1, where.y))
        await pilot.pause()
        assert app.focused is panel and panel.cursor_cell() == ("A", "eta")


# --- item 7: compare with a baseline ------------------------------------------------------


@pilot_test
async def test_a_pinned_baseline_shows_the_differences_and_survives_edits_not_opening(tmp_path):
    other = tmp_path / "other.toml"
    other.write_text(SATURN.read_text())
    app = LowThrustApp(SATURN)
    copied = _copying(app)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        before = app.report
        await pilot.press("ctrl+b")
        await settle(pilot)
        assert app.session.baseline is before
        await _type_into(pilot, "powerplant-specific_mass_kg_per_kw", "25")
        now = app.report
        change = now["A"]["mu_L"] - before["A"]["mu_L"]
        pct = 100 * change / before["A"]["mu_L"]
        cell = cell_text(app, "result-A-mu_L")
        assert cell.startswith(f"{now['A']['mu_L']:.5f}") and f"{pct:+.0f}%" in cell
        assert cell_text(app, "result-trajectory-J").strip() == f"{now['trajectory']['J']:.4f}"
        listed = cell_text(app, "results-compare")
        assert f"μ_L A: {now['A']['mu_L']:.5f} was {before['A']['mu_L']:.5f}, " \
               f"{change:+.5f} ({pct:+.1f} %)" in listed
        await pilot.press("ctrl+k")  # the copy carries the comparison
        await pilot.pause()
        assert "## Compared with the baseline" in copied[-1]
        await pilot.press("ctrl+z")  # undo keeps the baseline: no change left
        await settle(pilot)
        assert app.session.baseline is before
        assert "no change yet" in cell_text(app, "results-compare")
        app.open_path(other)
        await settle(pilot)
        assert app.session.baseline is None and cell_text(app, "results-compare") == ""
        await pilot.press("ctrl+b")
        await settle(pilot)
        app.action_clear_baseline()
        await settle(pilot)
        assert app.session.baseline is None
        titles = {c.title for c in app.get_system_commands(app.screen)}
        assert {"Pin baseline", "Clear baseline"} <= titles


# --- item 9: notation, names, exports on every screen -------------------------------------


@pilot_test
async def test_a_calculator_copies_and_exports_its_own_results(tmp_path):
    app = LowThrustApp(SATURN)
    copied = _copying(app)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await pilot.press("f8")
        await settle(pilot)
        await pilot.press("1")
        await settle(pilot)
        screen = app.screen
        await pilot.press("ctrl+k")
        await pilot.pause()
        text = copied[-1]
        assert text.startswith(f"# {screen.TITLE_TEXT}") and "## Inputs" in text
        assert "Saturn flyby" not in text
        for param in screen.PARAMS:
            assert f"| {param.label} | {param.symbol} |" in text
        await pilot.press("ctrl+r")
        await pilot.pause()
        assert isinstance(app.screen, PathDialog)
        assert app.screen.value.endswith(f"{screen.NAME}-results.md")
        await pilot.press("escape")
        await pilot.pause()
        assert app.export_to(tmp_path / "calc.json")
        data = json.loads((tmp_path / "calc.json").read_text())
        assert data["mission"] == {"calculator": screen.TITLE_TEXT, **screen.values}
        column = screen.COLUMNS[0][0]
        shown = [q for q in screen.QUANTITIES if getattr(q, "key", None) in data[column]]
        assert shown
        for q in shown:
            assert f"{data[column][q.key]:.{q.digits}g}" == screen.cell_text(q.key, column)


@pilot_test
async def test_variation_d_shows_the_given_net_mass_and_planets_read_as_names(tmp_path):
    app = LowThrustApp("jupiter-flyby-given-net-mass")
    copied = _copying(app)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        D = app.report["D"]
        assert D["m_L_kg"] == app.values["vehicle.net_mass_kg"]
        assert D["m_L_kg"] == __import__("pytest").approx(D["mu_L"] * D["m_0_kg"], rel=1e-9)
        assert cell_text(app, "result-D-m_L_kg") == f"{app.values['vehicle.net_mass_kg']:,.0f}"
        target = app.screen.query_one("#mission-target", CellSelect)
        assert target.value == "jupiter"
        assert str(target.render()).split() == ["Jupiter", "▼"]
        await pilot.press("ctrl+k")
        await pilot.pause()
        assert "| Target |  | Jupiter |  |" in copied[-1]
        assert app.save_to(tmp_path / "m.toml")
        assert 'target = "jupiter"' in (tmp_path / "m.toml").read_text()


# --- the look: the cursor and the baseline at 80x24 and 120x40 ----------------------------


def _snapshot_cursor_and_baseline(snap_compare, size):
    from textual.widgets import Input

    async def run_before(pilot):
        app = pilot.app
        await settle(pilot)
        await pilot.press("ctrl+b")
        await _type_into(pilot, "powerplant-specific_mass_kg_per_kw", "25")
        app.clear_notifications()
        panel = app.screen.query_one(ResultsPanel)
        panel.focus()
        await pilot.pause()
        rows = panel.grid()
        await pilot.press(*["down"] * next(i for i, r in enumerate(rows) if r[0][1] == "mu_L"))
        for widget in app.screen.query(Input):
            widget.cursor_blink = False
        await settle(pilot)

    assert snap_compare(LowThrustApp(SATURN), terminal_size=size, run_before=run_before)


def test_snapshot_results_cursor_and_baseline_120x40(snap_compare):
    _snapshot_cursor_and_baseline(snap_compare, (120, 40))


def test_snapshot_results_cursor_and_baseline_80x24(snap_compare):
    _snapshot_cursor_and_baseline(snap_compare, (80, 24))
