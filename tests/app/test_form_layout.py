"""The sizing form at every size, its errors and the unsaved marker (issue 13's form parts).

* 80x24: every field's name whole and its unit visible (the results go under the form);
* the help column is on or off by the terminal's width alone, not by the results' width;
* a refused value's reason in full under its cell, also when the cell is not focused, and
  in one message line that names the field, in the theme's error colour;
* ● in the title as soon as a typed edit changes a value, on every view.
"""

from __future__ import annotations

from textual.color import Color

from lowthrust_tui import schema
from lowthrust_tui.app import LowThrustApp
from lowthrust_tui.app.widgets.form import FieldRow

from .harness import SATURN, SIZE, cell_text, pilot_test, settle, type_into


def _row(app, path: str) -> FieldRow:
    return app.screen.query_one("#forms").rows[path]


def _first_line(row: FieldRow) -> str:
    return str(row.render()).split("\n")[0]


@pilot_test
async def test_at_80x24_every_name_is_whole_and_every_unit_shows():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=(80, 24)) as pilot:
        await settle(pilot)
        assert app.screen.has_class("-stacked")  # the results under the form
        form = app.screen.query_one("#forms")
        assert form.region.width == 80
        for f in schema.FIELDS:
            row = _row(app, f.path)
            line = _first_line(row)
            name = f.label + (" *" if f.required else "")
            assert name in line, (f.path, line)
            assert "…" not in line[:row.columns.value_x], (f.path, line)
            if f.unit:
                assert f.unit in line, (f.path, line)
            # the row lies whole inside its section (a section of fixed height cut rows off)
            section = app.screen.query_one(f"#section-{f.section}")
            assert row.region.height >= 1
            assert section.region.contains_region(row.region), f.path
            cell = app.screen.query_one(f"#{f.widget_id}")
            assert cell.styles.width.value >= 12, f.path
            # the cell sits in the value column, inside the form
            assert cell.region.x - row.region.x == row.columns.value_x
            assert cell.region.right <= form.region.right


@pilot_test
async def test_the_mission_name_cell_is_wider_than_17_where_there_is_room():
    for size in ((80, 24), (120, 40), (200, 60)):
        app = LowThrustApp(SATURN)
        async with app.run_test(size=size) as pilot:
            await settle(pilot)
            width = app.screen.query_one("#mission-name").region.width
            assert width > 17, (size, width)


async def _help_shown(app) -> bool:
    return app.screen.query_one("#forms").columns.help


@pilot_test
async def test_the_help_column_does_not_come_and_go_with_the_results_width():
    # before the fix: help shown in the first frame, gone once variations B-D widened the
    # results panel (120x40); now the terminal's width alone decides
    for size, shown in (((120, 40), False), ((200, 60), True)):
        app = LowThrustApp(SATURN)
        async with app.run_test(size=size) as pilot:
            await settle(pilot)
            assert await _help_shown(app) is shown, size
            width = app.screen.query_one("#results").region.width
            await type_into(pilot, "powerplant-mass_kg", "1000")
            await type_into(pilot, "vehicle-gross_mass_kg", "4000")
            await type_into(pilot, "vehicle-net_mass_kg", "1200")
            assert app.screen.query_one("#results").region.width > width  # B, C, D shown
            assert await _help_shown(app) is shown, size
            line = _first_line(_row(app, "mission.duration_days"))
            field = schema.FIELDS_BY_PATH["mission.duration_days"]
            assert (field.help[:15] in line) is shown, line


@pilot_test
async def test_an_error_shows_in_full_beside_its_cell_when_not_focused():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        field = schema.FIELDS_BY_PATH["powerplant.specific_mass_kg_per_kw"]
        await type_into(pilot, field.widget_id, "-5", enter=False)
        await pilot.press("tab")  # focus elsewhere: the error stays in full
        await settle(pilot)
        assert app.focused.id != field.widget_id
        why = app.invalid[field.path]
        assert field.range_text() in why
        row = _row(app, field.path)
        lines = str(row.render()).split("\n")
        assert row.region.height == len(lines) >= 2  # the row grew to hold the reason
        shown = " ".join(line.strip().removeprefix("✗ ") for line in lines[1:])
        assert shown == why
        # the cell and the reason in the theme's error colour
        error = Color.parse(app.get_css_variables()["error"])
        cell = app.screen.query_one(f"#{field.widget_id}")
        assert cell.has_class("-invalid")
        assert cell.styles.background == error
        # fixed: the reason goes, the row is one line again
        await type_into(pilot, field.widget_id, "25")
        assert not row.error and row.region.height == 1


@pilot_test
async def test_one_status_line_names_the_field_in_the_error_colour():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await type_into(pilot, "mission-duration_days", "abc", enter=False)
        await pilot.press("tab")
        await settle(pilot)
        line = app.screen.query_one("#message-line")
        text = cell_text(app, "message-line")
        assert "Mission duration" in text and "must be a number" in text
        assert line.has_class("-error")
        assert line.styles.color == Color.parse(app.get_css_variables()["error"])
        # a second refused field: the line says so, naming the first
        await type_into(pilot, "powerplant-specific_mass_kg_per_kw", "-1", enter=False)
        text = cell_text(app, "message-line")
        assert "Powerplant specific mass" in text and "+1 more" in text
        # all fixed: the focused field's hint again, not in the error colour
        await type_into(pilot, "powerplant-specific_mass_kg_per_kw", "20")
        await type_into(pilot, "mission-duration_days", "1000")
        assert not line.has_class("-error")
        assert "Mission duration" in cell_text(app, "message-line")


@pilot_test
async def test_the_unsaved_marker_shows_as_soon_as_a_typed_edit_changes_a_value():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        assert "●" not in app.title and "saturn.toml" in app.title
        await type_into(pilot, "mission-duration_days", "1100", enter=False)
        assert "●" in app.title  # no Enter yet: the typed value drives the results
        assert app.values["mission.duration_days"] == 1000.0
        await pilot.press("escape")  # back to the saved value: nothing unsaved
        await settle(pilot)
        assert "●" not in app.title
        # a refused text changes no value: no marker
        await type_into(pilot, "mission-duration_days", "abc", enter=False)
        assert "●" not in app.title


@pilot_test
async def test_every_view_keeps_the_file_name_and_the_marker_in_its_title():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await type_into(pilot, "mission-duration_days", "1100")
        for key in ("f6", "f7", "f8", "f5"):
            await pilot.press(key)
            await settle(pilot)
            title = str(app.screen.query_one("HeaderTitle").render())
            assert "saturn.toml ●" in title, (key, title)


@pilot_test
async def test_a_view_shown_again_after_a_theme_change_has_the_new_theme():
    # the first visit to a view skips Textual's CSS refresh of every view; after a theme
    # change a view styled with the old theme must still be refreshed when shown
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await pilot.press("f7")
        await settle(pilot)
        await pilot.press("f5")
        await settle(pilot)
        app.theme = "textual-light"
        await settle(pilot)
        await pilot.press("f7")
        await settle(pilot)
        background = Color.parse(app.get_css_variables()["background"])
        assert app.screen.styles.background == background


@pilot_test
async def test_a_click_on_a_rows_text_puts_the_cursor_in_its_cell_and_the_row_is_lit():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        row = _row(app, "mission.duration_days")
        section = row.section
        # the row's name, left of its cell: not a widget of its own any more
        await pilot.click(section, offset=(row.columns.symbol + 2,
                                           row.region.y - section.region.y))
        await pilot.pause()
        assert app.focused is row.cell
        # the focused cell's row is drawn on the highlight background, the others are not
        lines = section.render().split("\n")
        lit = lines[section.row_top(row)]
        other = lines[section.row_top(_row(app, "mission.target"))]
        assert any("on" in str(span.style) for span in lit.spans)
        assert not any("on" in str(span.style) for span in other.spans)
