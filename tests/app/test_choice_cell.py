"""The sizing form's choice cell: one widget, its list built on first open (issue 10 item 3),
every key acting in the order typed, also while the list opens (issue 10 item 1).

What the user does is checked against what the app committed (``app.values``), not only
against the cell.
"""

from __future__ import annotations

import pytest
from textual.color import Color
from textual.widgets import OptionList
from textual.widgets.select import InvalidSelectValueError

from lowthrust_tui import schema
from lowthrust_tui.app import LowThrustApp
from lowthrust_tui.app.widgets import CellSelect, MissionForm
from lowthrust_tui.app.widgets.editing import ChoiceList

from .harness import SATURN, SIZE, pilot_test, settle
from .test_keystrokes import burst
from .test_snapshots import settle as settle_still

TARGET = schema.FIELDS_BY_PATH["mission.target"]
CHOICES = [f for f in schema.FIELDS if f.kind == "choice"]
#: the rows the target's open list shows at 120x40 (a page: pageup / pagedown move by it)
PAGE = min(len(TARGET.choices), CellSelect.MAX_ROWS)
LAST = len(TARGET.choices) - 1


async def focused_cell(pilot, field: schema.Field = TARGET) -> CellSelect:
    await settle(pilot)
    cell = pilot.app.screen.query_one(f"#{field.widget_id}", CellSelect)
    cell.focus()
    await settle(pilot)
    return cell


def shown_list(cell: CellSelect) -> ChoiceList:
    (options,) = cell.query(ChoiceList)
    assert options.display and cell.expanded
    return options


def label(cell: CellSelect) -> str:
    return str(cell.render()).rsplit(" ", 2)[0].strip()


@pilot_test
async def test_choice_cells_are_one_widget_each_and_build_no_list_at_start():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        cells = list(app.screen.query(CellSelect))
        assert sorted(c.field.path for c in cells) == sorted(f.path for f in CHOICES)
        for cell in cells:
            assert list(cell.children) == [] and not cell.expanded, cell.field.path
            assert label(cell) == schema.choice_label(app.values[cell.field.path])
            assert cell.tooltip == cell.field.help
        assert not app.screen.query(OptionList)


@pilot_test
async def test_every_label_of_every_open_list_is_one_line_beside_its_scrollbar():
    """A label wrapped onto a second line (the list one column short once its scrollbar
    showed) made the scroll range, and so the thumb, differ from run to run."""
    app = LowThrustApp(SATURN)
    async with app.run_test(size=(80, 24)) as pilot:
        for field in CHOICES:
            cell = await focused_cell(pilot, field)
            await pilot.press("enter")
            await settle(pilot)
            options = shown_list(cell)
            assert options.virtual_size.height == options.option_count, field.path
            assert options.scrollable_content_region.width >= max(
                len(text) for text in cell.choice_labels), field.path
            await pilot.press("escape")
            await settle(pilot)


@pilot_test
async def test_keys_open_move_and_pick_and_escape_closes_without_a_change():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        cell = await focused_cell(pilot)
        start = TARGET.choices.index(app.values[TARGET.path])
        await pilot.press("enter")
        options = shown_list(cell)
        assert options.highlighted == start and "▲" in str(cell.render())
        await pilot.press("down", "down", "up")
        assert options.highlighted == start + 1
        await pilot.press("escape")
        await settle(pilot)
        assert not cell.expanded and not options.display
        assert cell.value == app.values[TARGET.path] == TARGET.choices[start]
        assert app.focused is cell
        for keys, index in ((("home",), 0), (("end",), LAST),
                            (("home", "pagedown"), min(PAGE, LAST)),
                            (("end", "pageup"), max(LAST - PAGE, 0)),
                            (("home", "down", "down"), 2)):
            await pilot.press("space", *keys)
            assert shown_list(cell).highlighted == index, keys
            await pilot.press("space")
            await settle(pilot)
            assert not cell.expanded
            assert cell.value == app.values[TARGET.path] == TARGET.choices[index], keys
            assert label(cell) == schema.choice_label(TARGET.choices[index])
        assert len(cell.query(ChoiceList)) == 1  # built once, shown again


@pytest.mark.parametrize("key", ["up", "down"])
@pilot_test
async def test_up_and_down_open_the_closed_list_without_moving(key):
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        cell = await focused_cell(pilot)
        await pilot.press(key)
        assert shown_list(cell).highlighted == cell.index
        assert cell.value == app.values[TARGET.path]


#: keys -> the choice picked: a value, or a move from the start value
@pytest.mark.parametrize("keys, picked", [
    (["enter", "down", "down", "up", "enter"], +1),
    (["enter", "end", "pageup", "down", "enter"], TARGET.choices[max(LAST - PAGE, 0) + 1]),
    (["space", "pagedown", "enter"], +PAGE),  # from Saturn, a page down (the small bodies)
    (["enter", "j", "u", "enter"], "jupiter"),  # typed text finds a label
    (["enter", "m", "a", "r", "enter"], "mars"),
    (["enter", "down", "escape"], 0),
])
@pilot_test
async def test_keys_typed_while_the_list_opens_act_in_order(keys, picked):
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        cell = await focused_cell(pilot)
        start = cell.index
        await burst(pilot, keys)  # the list is built while these wait
        await settle(pilot)
        expected = picked if isinstance(picked, str) else TARGET.choices[start + picked]
        assert not cell.expanded
        assert cell.value == app.values[TARGET.path] == expected


@pilot_test
async def test_keys_after_tab_reach_the_next_cell_and_the_pick_before_it_stays():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        cell = await focused_cell(pilot)
        start = cell.index
        await burst(pilot, ["enter", "up", "enter", "tab", "2", ".", "5"])
        await settle(pilot)
        radius = app.screen.query_one("#mission-target_radius_au")
        assert app.focused is radius and radius.value == "2.5"
        assert cell.value == app.values[TARGET.path] == TARGET.choices[start - 1]
        await burst(pilot, ["shift+tab", "enter", "down", "tab"])  # Tab closes the list
        await settle(pilot)
        assert not cell.expanded and app.focused is radius
        assert cell.value == TARGET.choices[start - 1]


@pilot_test
async def test_a_click_opens_the_list_and_a_click_on_an_option_picks_it():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        cell = app.screen.query_one(f"#{TARGET.widget_id}", CellSelect)
        assert app.focused is not cell
        await pilot.click(cell)
        await settle(pilot)
        options = shown_list(cell)
        assert app.focused is cell
        assert options.region.y == cell.region.bottom  # under the cell
        await pilot.click(options, offset=(1, 3))
        await settle(pilot)
        assert not cell.expanded
        assert cell.value == app.values[TARGET.path] == TARGET.choices[3]
        await pilot.click(cell)
        assert shown_list(cell).highlighted == 3
        await pilot.click(cell)  # a second click closes it
        assert not cell.expanded and cell.value == TARGET.choices[3]


@pilot_test
async def test_a_value_set_from_code_shows_and_commits_and_undo_puts_it_back():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        cell = app.screen.query_one("#options-mean", CellSelect)
        assert cell.value == app.values["options.mean"] == "GM"
        cell.value = "AM"
        await settle(pilot)
        assert label(cell) == "AM" and app.values["options.mean"] == "AM"
        with pytest.raises(InvalidSelectValueError):
            cell.value = "XM"
        assert cell.value == "AM"
        generation = app.session.generation
        cell.value = "AM"  # the same value: nothing to commit
        await settle(pilot)
        assert app.session.generation == generation
        cell.focus()
        await pilot.press("ctrl+z")
        await settle(pilot)
        assert cell.value == app.values["options.mean"] == "GM" and label(cell) == "GM"


@pilot_test
async def test_a_refused_choice_is_marked_in_the_error_colour_and_cleared():
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        cell = await focused_cell(pilot, schema.FIELDS_BY_PATH["arrival.mode"])
        error = Color.parse(app.theme_variables["error"])
        await pilot.press("enter", "down", "enter")  # spiral capture on a flyby
        await settle(pilot)
        assert app.values["arrival.mode"] == "spiral"
        assert cell.has_class("-invalid") and cell.styles.background == error
        assert app.problem is not None and app.problem.path == "arrival.mode"
        await pilot.press("enter", "up", "enter")
        await settle(pilot)
        assert not cell.has_class("-invalid") and cell.styles.background != error


@pytest.mark.parametrize("size", [(80, 24), (120, 40)])
@pytest.mark.parametrize("path", ["thruster.specific_mass_model", "options.mean"])
@pilot_test
async def test_a_cell_on_the_forms_last_row_opens_its_list_on_screen(path, size):
    """At 80x24 the form's last row has the results under it (the list opens down over
    them); at 120x40 it is the screen's last but two (a long list opens upward)."""
    field = schema.FIELDS_BY_PATH[path]
    app = LowThrustApp(SATURN)
    async with app.run_test(size=size) as pilot:
        cell = await focused_cell(pilot, field)  # focus scrolls it into view
        form = app.screen.query_one(MissionForm)
        form.scroll_to(y=form.scroll_y + cell.region.y - (form.region.bottom - 1),
                       animate=False)
        await settle(pilot)
        assert cell.region.y == form.region.bottom - 1  # the form's last row
        await pilot.press("enter")
        await settle(pilot)
        options = shown_list(cell)
        rows = min(len(field.choices), cell.MAX_ROWS)
        assert app.screen.region.contains_region(options.region)
        assert options.region.height == rows  # every option shown
        below = app.screen.region.bottom - cell.region.bottom
        if below >= rows:
            assert options.region.y == cell.region.bottom
        else:  # upward, over the rows above the cell, not over the cell
            assert options.region.bottom == cell.region.y
        if len(field.choices) > 2:  # two fit over the message line and the footer
            assert (size == (80, 24)) == (below >= rows)
        assert options.region.width >= max(len(schema.choice_label(c)) for c in field.choices)
        await pilot.press("end", "enter")
        await settle(pilot)
        assert cell.value == app.values[path] == field.choices[-1]


@pilot_test
async def test_a_list_opened_while_its_cell_scrolls_into_view_is_placed_on_screen():
    """Tab into a cell under the form's last row, Enter at once: the list is placed where
    the cell ends up."""
    field = schema.FIELDS_BY_PATH["thruster.specific_mass_model"]
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        form = app.screen.query_one(MissionForm)
        before = app.screen.query_one("#thruster-efficiency_table_eta")
        before.focus()
        await settle(pilot)
        form.scroll_to(y=form.scroll_y + before.region.y - (form.region.bottom - 1),
                       animate=False)
        await settle(pilot)
        assert before.region.y == form.region.bottom - 1  # the cell itself is out of view
        await burst(pilot, ["tab", "enter", "end"])
        await settle(pilot)
        cell = app.screen.query_one(f"#{field.widget_id}", CellSelect)
        options = shown_list(cell)
        assert app.focused is cell and options.highlighted == len(field.choices) - 1
        assert app.screen.region.contains_region(options.region)
        assert options.region.height == len(field.choices)
        assert not options.region.overlaps(cell.region)


@pilot_test
async def test_on_a_short_screen_the_list_takes_the_taller_side_and_scrolls():
    field = schema.FIELDS_BY_PATH["mission.target"]
    app = LowThrustApp(SATURN)
    async with app.run_test(size=(120, 14)) as pilot:
        cell = await focused_cell(pilot, field)
        await pilot.press("enter")
        await settle(pilot)
        options = shown_list(cell)
        screen = app.screen.region
        assert screen.contains_region(options.region)
        side = max(screen.bottom - cell.region.bottom, cell.region.y)
        assert options.region.height == side < len(field.choices)
        assert not options.region.overlaps(cell.region)
        await pilot.press("end")
        await settle(pilot)
        assert options.scroll_y > 0  # the last option scrolled into view
        await pilot.press("enter")
        await settle(pilot)
        assert cell.value == app.values[field.path] == field.choices[-1]


#: snapshot -> size and what to do first: a cell id to focus, or keys
SNAPSHOTS = {
    "open-list-80x24": ((80, 24), ["#thruster-specific_mass_model", "enter", "down"]),
    "open-list-120x40": ((120, 40), ["#mission-target", "enter", "down"]),
    "refused-choice-120x40": ((120, 40), ["#arrival-mode", "enter", "down", "enter", "tab"]),
}


@pytest.mark.parametrize("name", list(SNAPSHOTS))
def test_snapshot_choice_cell(snap_compare, name):
    """The list open (long labels whole, the highlight on the option the keys moved to)
    and a refused choice in the error colour."""
    size, steps = SNAPSHOTS[name]

    async def run_before(pilot):
        # the long target list scrolls to its highlight animated, and on a loaded machine the
        # picture caught the scrollbar's thumb mid-way: no animation, the scroll ends at once
        pilot.app.animation_level = "none"
        await settle(pilot)
        for step in steps:
            if step.startswith("#"):
                pilot.app.screen.query_one(step).focus()
            else:
                await pilot.press(step)
            await settle_still(pilot)  # no cursor blinking
        await pilot.wait_for_scheduled_animations()

    assert snap_compare(LowThrustApp(SATURN), terminal_size=size, run_before=run_before)
