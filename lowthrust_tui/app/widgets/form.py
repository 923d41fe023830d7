"""The mission form, generated from :mod:`lowthrust_tui.schema`.

One row per field, as in the handbook's input sheets: symbol, name, value, unit, help. A
section is one widget (:class:`FormSection`) that draws its title and its rows' text
(:class:`FieldRow`, not a widget) and holds the rows' cells as its only children, each
placed over its row's value column: numbers and text are :class:`CellInput`, choices
:class:`CellSelect`; each cell's id is the field's ``widget_id``. A refused value's reason is
drawn in full under its cell, in the theme's error colour, whether or not the cell has
focus. The column widths (:class:`Columns`) follow the form's width; whether the help column
shows is decided by the terminal's width alone (:func:`help_fits`), so it does not come and
go as the results panel widens.

The form only reports what the user does (messages below, posted straight to the app, which
handles them: no bubbling through five queues per keystroke); the app owns the committed
values.
(One widget per section instead of six per row keeps the start-up and every restyle
cheap.)
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass
from typing import Any

from rich.cells import cell_len
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.content import Content
from textual.geometry import Region, Size
from textual.reactive import Reactive, reactive
from textual.widget import Widget
from textual.widgets import Input
from textual.widgets.input import Selection

from lowthrust_tui import schema
from lowthrust_tui.app.messages import CellCommitted, CellEdited, CellReverted
from lowthrust_tui.app.widgets.editing import OrderedInput, OrderedSelect, fit

NUMERIC = ("float", "floats")
#: the class Input's ``compact`` reactive toggles
COMPACT = "-textual-compact"


__all__ = ["CellCommitted", "CellEdited", "CellInput", "CellReverted", "CellSelect",
           "Columns", "FieldRow", "FormSection", "MissionForm", "format_input", "help_fits"]


def format_input(field: schema.Field, value: Any) -> str:
    """A committed value as its cell shows it (blank for absent)."""
    if value is None:
        return ""
    if field.kind == "float":
        return f"{float(value):.10g}"
    if field.kind == "floats":
        return ", ".join(f"{float(v):.10g}" for v in value)
    if field.kind == "dates" and isinstance(value, list | tuple):
        return ", ".join(str(v) for v in value)
    return str(value)


# --- column widths -------------------------------------------------------------------------


def _name(f: schema.Field) -> str:
    return f.label + (" *" if f.required else "")


#: the widest symbol, name and unit (+1 column of space each): labels are never cut when
#: the form has room for them
SYMBOL_W = max(cell_len(f.symbol) for f in schema.FIELDS) + 2
NAME_W = max(cell_len(_name(f)) for f in schema.FIELDS) + 1
UNIT_W = max(cell_len(f.unit) for f in schema.FIELDS) + 1
VALUE_MIN, VALUE_W, VALUE_MAX = 12, 20, 32
NAME_MIN, HELP_MIN = 14, 20


@dataclass(frozen=True)
class Columns:
    """Column widths of a row (cells), for a form ``width`` columns wide.

    The name column gets its full width first (down to ``NAME_MIN``), then the value; the
    help column takes what is left when ``help`` is on, else the value takes up to
    ``VALUE_MAX``.
    """

    symbol: int
    name: int
    value: int
    unit: int
    help: bool

    @classmethod
    def fit(cls, width: int, help: bool) -> Columns:
        rest = max(0, width - SYMBOL_W - UNIT_W)
        name = max(NAME_MIN, min(NAME_W, rest - VALUE_MIN))
        if help and rest - name - VALUE_W >= HELP_MIN:
            spare = rest - name - VALUE_W - HELP_MIN
            value = VALUE_W + min(VALUE_MAX - VALUE_W, spare // 3)
        else:
            help = False
            value = max(VALUE_MIN, min(VALUE_MAX, rest - name))
        return cls(SYMBOL_W, name, value, UNIT_W, help)

    @property
    def value_x(self) -> int:
        return self.symbol + self.name


def help_fits(form_width: int) -> bool:
    """Whether a form ``form_width`` wide (its narrowest, for this terminal) shows help."""
    return Columns.fit(form_width, True).help


# --- cells ---------------------------------------------------------------------------------


class CellInput(OrderedInput):
    """A number or text cell. Enter commits, Esc reverts, leaving the cell commits."""

    BINDINGS = [Binding("escape", "revert", "Revert cell", show=False, id="revert-cell")]

    #: compact from the start, its class given to the constructor: Input's reactive,
    #: defaulting to False, restyles each cell twice before it is even mounted
    compact = reactive(True, toggle_class=COMPACT)

    def __init__(self, field: schema.Field, value: Any, text: str | None = None) -> None:
        """``text``: what the cell shows instead of ``value`` (a file's refused value)."""
        # validate_on=(): the session validates each keystroke once and the screen sets
        # -invalid; Input's own validation would restyle the cell on every key
        super().__init__(format_input(field, value) if text is None else text,
                         id=field.widget_id, validate_on=(),
                         placeholder="—" if not field.required else "",
                         select_on_focus=True, compact=True, classes=COMPACT)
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
        self.app.post_message(CellReverted(self.field))

    def _report(self, cls) -> None:
        self.app.post_message(cls(self.field, self.value))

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
        _show_problem(self, why)


class CellSelect(OrderedSelect):
    """A choice cell, one widget (its list is built when first opened); picking commits."""

    def __init__(self, field: schema.Field, value: Any, text: str | None = None) -> None:
        """``text`` (a file's refused choice) can't be shown: the default is, marked. A
        value among the field's ``extra_choices`` (a dated mission's small-body target)
        joins the list."""
        listed = field.choices + tuple(c for c in field.extra_choices if c == value)
        super().__init__([(schema.choice_label(c), c) for c in listed],
                         value=value or field.default, id=field.widget_id)
        self.field = field
        self.tooltip = field.help

    def _check(self, value: Any) -> Any:
        field = getattr(self, "field", None)
        if field is not None and value in field.extra_choices and \
                value not in self.choice_values:
            self.choice_labels.append(schema.choice_label(value))
            self.choice_values.append(value)
            if self._list is not None:      # built before: rebuilt with it when next opened
                self._list.remove()
                self._list = None
        return super()._check(value)

    def on_ordered_select_changed(self, event: OrderedSelect.Changed) -> None:
        event.stop()
        self.app.post_message(CellCommitted(self.field, str(event.value)))

    def show_problem(self, why: str) -> None:
        """Mark the cell invalid (or clear it when ``why`` is empty)."""
        _show_problem(self, why)


def _show_problem(cell: CellInput | CellSelect, why: str) -> None:
    cell.set_class(bool(why), "-invalid")
    cell.tooltip = f"{why}\n\n{cell.field.help}" if why else cell.field.help
    row = getattr(cell, "row", None)
    if row is not None:
        row.set_error(why)


# --- rows and the form ---------------------------------------------------------------------


class FieldRow:
    """symbol | name | [cell] | unit | help, and under it the cell's error in full.

    Not a widget: its section (:class:`FormSection`) draws the row's text, and the cell is
    a child of the section placed over the value column (a widget per row was a
    sixth of the start-up).
    """

    def __init__(self, field: schema.Field, value: Any, columns: Columns,
                 text: str | None = None) -> None:
        self.field = field
        self.value = value
        self.error = ""
        self.section: FormSection | None = None
        self.cell = (CellSelect if field.kind == "choice" else CellInput)(field, value, text)
        self.cell.row = self
        self.set_columns(columns)

    @property
    def width(self) -> int:
        section = self.section
        return (section.size.width if section is not None else 0) or 80

    def set_columns(self, columns: Columns) -> None:
        """New column widths; the section then places its cells again (``place_cells``)."""
        self.columns = columns
        self.cell.styles.width = columns.value

    def set_error(self, why: str) -> None:
        """Show ``why`` under the cell ('' clears it)."""
        if why != self.error:
            self.error = why
            if self.section is not None:
                self.section.place_cells()

    def error_lines(self, width: int | None = None) -> list[str]:
        """The error wrapped to the row's width, under the name column."""
        if not self.error:
            return []
        room = max(10, (self.width if width is None else width) - self.columns.symbol - 2)
        return textwrap.wrap(self.error, room) or [self.error]

    @property
    def height(self) -> int:
        return 1 + len(self.error_lines())

    @property
    def region(self) -> Region:
        """Where the row is on screen (its section's region, at the row's lines)."""
        section = self.section
        if section is None or not section.is_mounted:
            return Region(0, 0, 0, 0)
        top = section.row_top(self)
        return Region(section.region.x, section.region.y + top, section.region.width,
                      self.height)

    def render(self) -> Content:
        f, c = self.field, self.columns
        parts: list = [(fit(" " + f.symbol, c.symbol), "$text-accent"),
                       fit(_name(f), c.name), " " * c.value,
                       (fit(" " + f.unit, c.unit), "$foreground-muted")]
        if c.help:
            room = self.width - c.symbol - c.name - c.value - c.unit
            if room > 0:
                parts.append((fit(" " + f.help, room).rstrip(), "$foreground-muted"))
        for line in self.error_lines():
            parts += ["\n" + " " * c.symbol, (f"✗ {line}", "$error")]
        return Content.assemble(*parts)


class FormSection(Widget):
    """One schema section: its title and rows drawn as text, its cells as its children."""

    DEFAULT_CSS = """
    FormSection { height: auto; width: 100%; layout: vertical; }
    FormSection > CellInput, FormSection > CellSelect { height: 1; }
    """

    def __init__(self, section: str, rows: list[FieldRow], first: bool) -> None:
        super().__init__(id=f"section-{section}", classes="form-section")
        self.title = schema.SECTION_TITLES.get(section, section)
        self.rows = rows
        self.first = first
        self._cell_rows = {id(row.cell): row for row in rows}
        for row in rows:
            row.section = self
        self.place_cells(refresh=False)

    def compose(self) -> ComposeResult:
        yield from (row.cell for row in self.rows)

    @property
    def title_lines(self) -> int:
        return 1 if self.first else 2  # a blank line between sections

    def row_top(self, row: FieldRow) -> int:
        top = self.title_lines
        for other in self.rows:
            if other is row:
                return top
            top += other.height
        raise ValueError(row.field.path)

    def place_cells(self, refresh: bool = True) -> None:
        """Each cell in its row's value column, the rows' errors (lines) between them."""
        for number, row in enumerate(self.rows):
            margin = (self.title_lines if number == 0 else 0, 0, len(row.error_lines()),
                      row.columns.value_x)
            if row.cell.styles.margin != margin:
                row.cell.styles.margin = margin
        if refresh:
            self.refresh(layout=True)

    def on_resize(self, _event) -> None:
        if any(row.error for row in self.rows):
            self.place_cells()  # the errors wrap to the new width

    def on_descendant_focus(self, _event) -> None:
        self.refresh()  # the focused row is highlighted

    def on_descendant_blur(self, _event) -> None:
        self.refresh()

    def on_click(self, event) -> None:
        """A click on a row's text puts the cursor in its cell."""
        y = event.y - self.title_lines
        for row in self.rows:
            if 0 <= y < row.height:
                row.cell.focus()
                return
            y -= row.height

    def render(self) -> Content:
        lines: list[Content] = [Content("")] if not self.first else []
        lines.append(Content.assemble(" ", (self.title, "bold underline $text-accent")))
        focused = self.screen.focused if self.is_mounted else None
        for row in self.rows:
            text = row.render()
            if focused is row.cell:
                text = text.stylize_before("on $boost")
            lines.append(text)
        return Content("\n").join(lines)


class MissionForm(VerticalScroll, can_focus=False):
    """Every schema section with its rows, in schema order."""

    DEFAULT_CSS = """
    MissionForm .form-section { height: auto; }
    """

    def __init__(self, values: dict[str, Any], width: int = 80, help: bool = False,
                 texts: dict[str, str] | None = None, **kwargs) -> None:
        """``texts``: {path: text} shown instead of the value (a file's refused values)."""
        super().__init__(**kwargs)
        self.values = values
        self.texts = dict(texts or {})
        self.columns = Columns.fit(width, help)
        self.help_on = help
        self.rows: dict[str, FieldRow] = {}

    def compose(self) -> ComposeResult:
        # one widget per section: it draws its rows, its cells are its only children; a
        # keystroke repaints its own section, not all 44 rows
        for number, section in enumerate(schema.SECTIONS):
            rows = [FieldRow(f, self.values.get(f.path), self.columns,
                             self.texts.get(f.path)) for f in schema.section_fields(section)]
            self.rows.update((row.field.path, row) for row in rows)
            yield FormSection(section, rows, first=number == 0)

    def fit(self, width: int, help: bool) -> None:
        """Lay the columns out for a form content ``width`` wide; ``help``: show help."""
        columns = Columns.fit(width, help)
        self.help_on = help
        if columns != self.columns:
            self.columns = columns
            for row in self.rows.values():
                row.set_columns(columns)
            for section in self.query(FormSection):
                section.place_cells()

    def on_resize(self, event) -> None:
        self.fit(self.scrollable_content_region.width, self.help_on)

    def cell(self, field: schema.Field) -> CellInput | CellSelect:
        return self.rows[field.path].cell

    def show_values(self, values: dict[str, Any], texts: dict[str, str] | None = None
                    ) -> None:
        """Put committed values back in every cell (after opening a file); ``texts``: the
        file's text of the cells it refused."""
        self.values = values
        texts = texts or {}
        for f in schema.FIELDS:
            cell = self.cell(f)
            value = values.get(f.path)
            if isinstance(cell, CellSelect):
                cell.value = value or f.default
            else:
                cell.value = texts.get(f.path, format_input(f, value))
            cell.show_problem("")
