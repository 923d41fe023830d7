"""The mission form, generated from :mod:`lowthrust_tui.schema`.

One row per field, as in the handbook's input sheets: symbol, name, value, unit, help.
Numbers and text are :class:`CellInput`, choices :class:`CellSelect`; each cell's id is the
field's ``widget_id``. The form only reports what the user does (messages below); the app
owns the committed values.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, VerticalScroll
from textual.geometry import Size
from textual.message import Message
from textual.reactive import Reactive
from textual.widgets import Input, Label, Select
from textual.widgets.input import Selection

from lowthrust_tui import schema
from lowthrust_tui.app.bridge import format_input
from lowthrust_tui.app.widgets.editing import OrderedInput, OrderedSelect

NUMERIC = ("float", "floats")


@dataclass
class CellEdited(Message):
    """The user typed in a cell: its whole text (the app validates it, once)."""

    field: schema.Field
    text: str


@dataclass
class CellCommitted(Message):
    """Enter, blur or a choice: the cell's text is to become the committed value."""

    field: schema.Field
    text: str


@dataclass
class CellReverted(Message):
    """Esc: put the last committed value back."""

    field: schema.Field


class CellInput(OrderedInput):
    """A number or text cell. Enter commits, Esc reverts, leaving the cell commits."""

    BINDINGS = [Binding("escape", "revert", "Revert cell", show=False, id="revert-cell")]

    def __init__(self, field: schema.Field, value: Any) -> None:
        # validate_on=(): the session validates each keystroke once and the screen sets
        # -invalid; Input's own validation would restyle the cell on every key
        super().__init__(format_input(field, value), id=field.widget_id, validate_on=(),
                         placeholder="—" if not field.required else "",
                         select_on_focus=True, compact=True)
        self.field = field
        self.tooltip = field.help

    def on_mount(self) -> None:
        self.call_after_refresh(self._show_start)

    #: Input sets its virtual size on every change, and Widget's reactive asks for a layout
    #: of the whole screen when it changes. A cell has a fixed size: no layout needed.
    virtual_size: Reactive[Size] = Reactive(Size(0, 0), layout=False)

    def _show_start(self) -> None:
        if not self.has_focus:
            self.cursor_position = 0

    def on_focus(self, event) -> None:
        # select all as Input does, but with the cursor at the start so a long value shows
        # its beginning; typing still replaces the whole value
        # (Input's own focus handler runs after this one: adjust once it has)
        if self.select_on_focus and not event.from_app_focus:
            self.call_next(self._select_from_start)

    def _select_from_start(self) -> None:
        if self.has_focus and self.selection == Selection(0, len(self.value)) and self.value:
            self.selection = Selection(len(self.value), 0)

    def action_revert(self) -> None:
        self.post_message(CellReverted(self.field))

    def _report(self, cls) -> None:
        self.post_message(cls(self.field, self.value))

    def on_input_changed(self, event: Input.Changed) -> None:
        event.stop()
        self._report(CellEdited)

    def on_input_submitted(self, event: Input.Submitted) -> None:
        event.stop()
        self._report(CellCommitted)

    def on_input_blurred(self, event: Input.Blurred) -> None:
        event.stop()
        self.cursor_position = 0
        self._report(CellCommitted)

    def show_problem(self, why: str) -> None:
        """Mark the cell invalid (or clear it when ``why`` is empty)."""
        self.set_class(bool(why), "-invalid")
        self.tooltip = f"{why}\n\n{self.field.help}" if why else self.field.help


class CellSelect(OrderedSelect):
    """A choice cell; picking an option commits it."""

    def __init__(self, field: schema.Field, value: Any) -> None:
        super().__init__([(schema.choice_label(c), c) for c in field.choices],
                         value=value or field.default, id=field.widget_id,
                         allow_blank=False, compact=True)
        self.field = field
        self.tooltip = field.help

    def on_select_changed(self, event: Select.Changed) -> None:
        event.stop()
        self.post_message(CellCommitted(self.field, str(event.value)))

    def show_problem(self, why: str) -> None:
        self.set_class(bool(why), "-invalid")
        self.tooltip = f"{why}\n\n{self.field.help}" if why else self.field.help


class FieldRow(Horizontal):
    """symbol | name | value | unit | help."""

    def __init__(self, field: schema.Field, value: Any) -> None:
        super().__init__(classes="field-row", id=f"row-{field.widget_id}")
        self.field = field
        self.value = value

    def compose(self) -> ComposeResult:
        f = self.field
        yield Label(f.symbol, classes="cell-symbol", markup=False)
        yield Label(f.label + (" *" if f.required else ""), classes="cell-name", markup=False)
        yield CellSelect(f, self.value) if f.kind == "choice" else CellInput(f, self.value)
        yield Label(f.unit, classes="cell-unit", markup=False)
        yield Label(f.help, classes="cell-help", markup=False)


class MissionForm(VerticalScroll, can_focus=False):
    """Every schema section with its rows, in schema order."""

    def __init__(self, values: dict[str, Any], **kwargs) -> None:
        super().__init__(**kwargs)
        self.values = values

    def compose(self) -> ComposeResult:
        for number, section in enumerate(schema.SECTIONS):
            classes = "section-title -first" if number == 0 else "section-title"
            yield Label(schema.SECTION_TITLES.get(section, section), classes=classes,
                        markup=False)
            for f in schema.section_fields(section):
                yield FieldRow(f, self.values.get(f.path))

    def cell(self, field: schema.Field) -> CellInput | CellSelect:
        return self.query_one(f"#{field.widget_id}")

    def show_values(self, values: dict[str, Any]) -> None:
        """Put committed values back in every cell (after opening a file)."""
        self.values = values
        for f in schema.FIELDS:
            cell = self.cell(f)
            value = values.get(f.path)
            if isinstance(cell, CellSelect):
                cell.value = value or f.default
            else:
                cell.value = format_input(f, value)
            cell.show_problem("")
