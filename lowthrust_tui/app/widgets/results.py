"""The live results panel: trajectory block and one column per system variation.

The whole panel is drawn by one widget (:class:`ResultsSheet`: ~120 Statics and
Labels were a seventh of the start-up). Each number still has a cell id,
``result-<variation>-<quantity>`` (quantity names as in ``lowthrust solve --json``),
labelled and formatted by the result schema (:mod:`lowthrust_tui.quantities`);
:meth:`ResultsPanel.cell_text` gives what a cell shows.

The panel is in the Tab order and has a cell cursor: the arrow keys (and
Home/End) move over the values shown, a click puts the cursor on a value, the message line
names the value under the cursor, ``c`` or ctrl+c copies it (full precision) to the
clipboard, Enter or ``?`` explains it (its help and equation from the result schema), Esc
goes back to the form. With a baseline pinned (ctrl+b) every value that
moved shows its change in % beside it, and a list under the table gives each change in
absolute terms and in %.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.content import Content
from textual.geometry import Region
from textual.markup import escape
from textual.screen import ModalScreen
from textual.widget import Widget
from textual.widgets import Static

from lowthrust_tui.app.widgets.editing import fit
from lowthrust_tui.quantities import (
    SECTION_TITLES,
    THRUSTER_SECTION_KEYS,
    VARIATION_TITLES,
    VARIATIONS,
    format_value,
    quantity,
    trajectory_keys,
    variation_keys,
)
from lowthrust_tui.report import change_text, differences


class ResultHelp(ModalScreen[None]):
    """What one result is: symbol, name, value, unit, help, equation (Esc, Enter or q)."""

    BINDINGS = [Binding("escape,enter,q,question_mark", "close", "Close", id="result-help-close")]
    DEFAULT_CSS = """
    ResultHelp { align: center middle; }
    ResultHelp > Static { width: 72; max-width: 95%; height: auto; padding: 1 2;
                          border: round $primary; background: $surface; }
    """

    def __init__(self, text: str) -> None:
        super().__init__()
        self.text = text

    def compose(self) -> ComposeResult:
        yield Static(self.text, id="result-help")

    def action_close(self) -> None:
        self.dismiss()


def _pct_text(pct: float | None, change: float) -> str:
    """A change in % in at most 6 characters (beside a value)."""
    if pct is None:
        return "new" if change else ""
    if abs(pct) >= 999.5:
        return "≫" if pct > 0 else "≪"
    return f"{pct:+.0f}%" if abs(pct) >= 9.95 else f"{pct:+.1f}%"


#: column widths [cells]: trajectory symbol, value, change, unit; variation labels, value
SYMBOL_W, VALUE_W, DELTA_W, UNIT_W = 12, 10, 7, 7
LABELS_W, COLUMN_W, WIDE_COLUMN_W = 13, 10, 17

STYLE = {
    "title": "bold", "stale-title": "bold $text-warning", "symbol": "$text-accent",
    "unit": "$foreground-muted", "label": "$foreground-muted", "note": "$foreground-muted",
    "reasons": "$text-error", "warnings": "$text-warning", "head": "bold",
    "infeasible": "bold $text-error", "rule": "$primary-muted", "changed": "$text-accent",
    "stale": "italic $foreground-muted",
    "cursor": "$block-cursor-foreground on $block-cursor-background",
}


@dataclass
class _Cell:
    """Where a value is drawn on the sheet: line, first column, width; its tooltip."""

    y: int
    x: int
    width: int
    tooltip: str | None = None



class _Sheet:
    """The lines of the results sheet being drawn, and where each value is: ``cells``
    (cell id -> its place), ``text`` (cell id -> the text shown, the panel's record)."""

    def __init__(self, panel: ResultsPanel, width: int) -> None:
        self.panel, self.width = panel, width
        self.lines: list[Content] = []
        self.cells: dict[str, _Cell] = {}
        self.text: dict[str, str] = {}
        panel._text = self.text
        self.cursor = panel.cursor_id()

    def value(self, cell_id: str, shown: str, w: int, x: int, tip: str | None = None):
        """A value ``w`` cells wide at column ``x`` of the next line, styled as it stands
        (under the cursor, stale, changed from the baseline)."""
        panel = self.panel
        self.text[cell_id] = shown
        self.cells[cell_id] = _Cell(len(self.lines), x, w, tip)
        style = ("cursor" if cell_id == self.cursor else "stale" if panel.stale
                 else "changed" if cell_id in panel._changes else "")
        return (fit(shown, w, right=True), STYLE.get(style, ""))

    def note(self, cell_id: str, markup: str, style: str) -> None:
        """Lines of text (markup) wrapped to the width, if any."""
        body = Content.from_markup(markup) if markup else Content("")
        self.text[cell_id] = body.plain
        if markup:
            self.lines.extend(body.stylize_before(STYLE[style]).wrap(self.width))

class ResultsSheet(Widget):
    """Draws the panel's lines (one widget for the whole table); sized to their number."""

    DEFAULT_CSS = "ResultsSheet { height: auto; width: 100%; }"

    def __init__(self, panel: ResultsPanel) -> None:
        super().__init__(id="results-sheet")
        self.panel = panel
        self.cells: dict[str, _Cell] = {}
        self._lines: list[Content] = []
        self._width = -1

    def lines(self, width: int) -> list[Content]:
        if width != self._width:
            self._width = width
            self._lines, self.cells = self.panel.draw(width)
        return self._lines

    def redraw(self) -> None:
        """The panel's state changed: draw again (and lay out only if the height did)."""
        before = len(self._lines)
        self._width = -1
        width = self.size.width or self.panel.sheet_width()
        self.lines(width)
        self.refresh(layout=len(self._lines) != before)

    def get_content_height(self, container, viewport, width: int) -> int:
        return len(self.lines(width))

    def render(self) -> Content:
        return Content("\n").join(self.lines(self.size.width))

    def cell_at(self, x: int, y: int) -> str | None:
        for cell_id, cell in self.cells.items():
            if cell.y == y and cell.x <= x < cell.x + cell.width:
                return cell_id
        return None

    def on_mouse_move(self, event) -> None:
        cell_id = self.cell_at(event.x, event.y)
        tip = self.cells[cell_id].tooltip if cell_id else None
        if self.tooltip != tip:
            self.tooltip = tip

    def on_click(self, event) -> None:
        cell_id = self.cell_at(event.x, event.y)
        if cell_id is not None:
            self.panel.put_cursor(cell_id)


#: a mission flown with real thrusters: its columns (report section -> head) and rows
FLOWN_COLUMNS = {"flight_departure": "out", "flight_heliocentric": "transfer",
                 "flight_capture": "in", "thrusters": "total"}
FLOWN_KEYS = list(dict.fromkeys(k for keys in THRUSTER_SECTION_KEYS.values() for k in keys
                                if k not in ("thruster", "count", "power_1au_kw")))


class ResultsPanel(VerticalScroll):
    """Shows a report dict; keeps the last one and marks it stale on request."""

    BINDINGS = [
        Binding("up", "move(-1, 0)", "Up", show=False),
        Binding("down", "move(1, 0)", "Down", show=False),
        Binding("left", "move(0, -1)", "Left", show=False),
        Binding("right", "move(0, 1)", "Right", show=False),
        Binding("home", "move(-999, 0)", "First", show=False),
        Binding("end", "move(999, 0)", "Last", show=False),
        Binding("c,ctrl+c", "copy_cell", "Copy value", id="result-copy",
                tooltip="Copy the value under the cursor to the clipboard"),
        Binding("enter,question_mark", "explain", "Explain", id="result-explain",
                tooltip="The help and equation of the value under the cursor"),
    ]

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.trajectory_keys = [*trajectory_keys(), "delta_v_km_s"]   # ΔV: flown missions
        self.variation_keys = variation_keys()
        self.report: dict | None = None
        self.stale = False
        self.why = ""
        self._row = self._col = 0
        self._changes: dict[str, dict] = {}
        self._text: dict[str, str] = {}  # cell id -> what it shows (plain text)
        self._before_me = None  # the widget focused before the panel (Esc goes back to it)
        self.sheet = ResultsSheet(self)

    def compose(self) -> ComposeResult:
        yield self.sheet

    def on_mount(self) -> None:
        self.watch(self.screen, "focused", self._focus_moved, init=False)

    # --- what the cells show -------------------------------------------------------------

    def cell_text(self, cell_id: str) -> str:
        """What the cell (or note) ``cell_id`` shows, as plain text ('' if not drawn)."""
        self.sheet.lines(self.sheet.size.width or self.sheet_width())
        return self._text.get(cell_id, "")

    def shown_variations(self) -> list[str]:
        """The result columns: the system variations, or for a mission flown with real
        thrusters its legs and totals."""
        report = self.report or {}
        if report.get("thrusters"):
            return [v for v in FLOWN_COLUMNS if report.get(v)]
        return [v for v in VARIATIONS if report.get(v)]

    def _row_keys(self) -> list[str]:
        """The quantities down the columns shown."""
        if (self.report or {}).get("thrusters"):
            return FLOWN_KEYS
        return self.variation_keys

    def cursor_id(self) -> str | None:
        """The id of the cell under the cursor while the panel has focus."""
        cell = self.cursor_cell()
        return None if cell is None or not self.has_focus else f"result-{cell[0]}-{cell[1]}"

    def sheet_width(self) -> int:
        width = self.styles.width.value if self.styles.width is not None else 42
        return max(10, int(width) - 4)  # border, padding, scrollbar

    def _column(self) -> int:
        return WIDE_COLUMN_W if self._wide_compare() else COLUMN_W

    def draw(self, width: int) -> tuple[list[Content], dict[str, _Cell]]:
        """The sheet's lines for ``width`` cells, and where each value is."""
        sheet = _Sheet(self, width)
        if self.stale:  # the reason in full, wrapped (an error is shown whole)
            sheet.note("results-status", f"Results {self.label}: " + escape(
                self.why or "an input is invalid"), "stale-title")
        else:
            sheet.text["results-status"] = "Results"
            sheet.lines.append(Content.styled("Results", STYLE["title"]))
        sheet.lines.append(Content(""))
        self._draw_trajectory(sheet)
        sheet.lines.append(Content(""))
        reasons = self._draw_variations(sheet)
        sheet.lines.append(Content(""))
        sheet.note("results-reasons", "\n".join(reasons), "reasons")
        warnings = (self.report or {}).get("warnings", [])
        sheet.note("results-warnings", "\n".join(f"[b]⚠[/] {escape(w)}" for w in warnings),
                   "warnings")
        sheet.note("results-compare", self._compare_text(), "note")
        return sheet.lines, sheet.cells

    def _draw_trajectory(self, sheet: _Sheet) -> None:
        """The time split and J rows, then the profile."""
        report, width = self.report, sheet.width
        trajectory = (report or {}).get("trajectory", {})
        sources = trajectory.get("sources") or {}
        with_delta = self.has_class("-trajectory-changed")
        for key in self.trajectory_keys:
            if report is not None and key not in trajectory:
                continue
            q = quantity("trajectory", key)
            cell_id = f"result-trajectory-{key}"
            label = q.label
            tip = None
            if key == "J_H" and str(sources.get("J_H", "")).startswith("computed"):
                label, tip = f"{label}, computed", str(sources["J_H"])
            elif key in ("J_D", "J_C") and str(sources.get(key, "")).startswith("integrated"):
                label, tip = f"{label}, integrated", str(sources[key])  # fit not valid there
            sheet.text[f"label-trajectory-{key}"] = label
            parts = [(fit(q.symbol, SYMBOL_W), STYLE["symbol"]),
                     sheet.value(cell_id, q.format(trajectory.get(key)), VALUE_W, SYMBOL_W,
                                 tip)]
            delta = f"{self._pct(cell_id):>6}"
            sheet.text[f"delta-trajectory-{key}"] = delta
            if with_delta:
                parts.append((fit(" " + delta, DELTA_W), STYLE["changed"]))
            used = SYMBOL_W + VALUE_W + (DELTA_W if with_delta else 0)
            parts.append((fit(" " + q.unit, UNIT_W), STYLE["unit"]))
            parts.append((fit(label, max(0, width - used - UNIT_W)), STYLE["label"]))
            sheet.lines.append(Content.assemble(*parts))
        profile = trajectory.get("profile", "")
        sheet.note("result-trajectory-profile",
                   f"profile: {escape(profile)}" if profile else "", "note")

    def _draw_variations(self, sheet: _Sheet) -> list[str]:
        """The variations' header and rows; the infeasible ones' reasons (markup)."""
        report = self.report
        shown = self.shown_variations() if report is not None else ["A"]
        column = self._column()
        heads = [(" " * LABELS_W, "")]
        reasons = []
        for variation in shown:
            block = (report or {}).get(variation) or {}
            feasible = bool(block.get("feasible", True))
            name = FLOWN_COLUMNS.get(variation, variation)
            head = name if feasible else f"{name} ✗"
            sheet.text[f"result-{variation}-head"] = head
            sheet.cells[f"result-{variation}-head"] = _Cell(
                len(sheet.lines), LABELS_W + column * shown.index(variation), column,
                VARIATION_TITLES.get(variation) or SECTION_TITLES[variation])
            heads.append((fit(head, column, right=True),
                          STYLE["head" if feasible else "infeasible"]))
            if not feasible:
                reasons.append(f"[b]{name}[/] infeasible: "
                               f"{escape(str(block.get('reason', '')))}")
        sheet.lines.append(Content.assemble(*heads))
        sheet.lines.append(Content.styled(
            "─" * min(sheet.width, LABELS_W + column * len(shown)), STYLE["rule"]))
        for key in (self._row_keys() if report is not None else self.variation_keys):
            if report is not None and not any(key in report[v] for v in shown):
                continue
            q = quantity("A", key)
            label = fit(f"{q.symbol} {q.unit}" if q.unit else q.symbol, LABELS_W)
            parts = [(label[:len(q.symbol)], STYLE["symbol"]),
                     (label[len(q.symbol):], STYLE["unit"])]
            for number, variation in enumerate(shown):
                block = (report or {}).get(variation) or {}
                cell_id = f"result-{variation}-{key}"
                tip = str(block.get("reason", "")) if block.get("feasible") is False else None
                parts.append(sheet.value(cell_id, self._cell_text(
                    cell_id, quantity(variation, key).format(block.get(key))), column,
                    LABELS_W + column * number, tip or q.label))
            sheet.lines.append(Content.assemble(*parts))
        return reasons

    def _focus_moved(self, widget) -> None:
        if widget is not None and widget is not self:
            self._before_me = widget

    def grid(self) -> list[list[tuple[str, str]]]:
        """The cells shown, as rows of (section, key): the trajectory block (one column),
        then each quantity across the variations shown."""
        report = self.report or {}
        rows = [[("trajectory", k)] for k in self.trajectory_keys
                if k in report.get("trajectory", {})]
        shown = self.shown_variations()
        for key in self._row_keys():
            if any(key in report[v] for v in shown):
                rows.append([(v, key) for v in shown])
        return rows

    def cursor_cell(self) -> tuple[str, str] | None:
        """(section, key) under the cursor, or None when nothing is shown yet."""
        rows = self.grid()
        if not rows:
            return None
        row = rows[min(self._row, len(rows) - 1)]
        return row[min(self._col, len(row) - 1)]

    def action_move(self, rows: int, cols: int) -> None:
        grid = self.grid()
        if not grid:
            return
        self._row = max(0, min(len(grid) - 1, min(self._row, len(grid) - 1) + rows))
        width = len(grid[self._row])
        self._col = max(0, min(width - 1, min(self._col, width - 1) + cols))
        self._show_cursor()

    def on_focus(self, _event) -> None:
        self._show_cursor()

    def on_blur(self, _event) -> None:
        self.sheet.redraw()

    def put_cursor(self, cell_id: str) -> None:
        """A click on a value: the cursor goes there (and the panel takes focus)."""
        for r, row in enumerate(self.grid()):
            for c, (section, key) in enumerate(row):
                if f"result-{section}-{key}" == cell_id:
                    self._row, self._col = r, c
                    if self.has_focus:
                        self._show_cursor()
                    else:
                        self.focus()  # on_focus shows it
                    return

    def _show_cursor(self) -> None:
        cell = self.cursor_cell()
        if cell is None or not self.has_focus:
            return
        self.sheet.redraw()
        where = self.sheet.cells.get(f"result-{cell[0]}-{cell[1]}")
        if where is not None:
            self.scroll_to_region(Region(where.x, where.y, where.width, 1), animate=False,
                                  immediate=True)
        say = getattr(self.screen, "say", None)
        if say is not None:
            say(self._describe(*cell))

    def _value(self, section: str, key: str):
        return ((self.report or {}).get(section) or {}).get(key)

    def _describe(self, section: str, key: str) -> str:
        """The message line for a cell: symbol, name, where, value, change; the keys."""
        q = quantity(section, key)
        where = "" if section == "trajectory" else f", {section}"
        text = (f"[b]{escape(q.symbol)}[/] {escape(q.label)}{where}: "
                f"{escape(q.format(self._value(section, key)))} {escape(q.unit)}".rstrip())
        change = self._changes.get(f"result-{section}-{key}")
        if change is not None:
            text += " [b]" + escape(change_text(q, change["change"], change["change_pct"])) \
                + "[/] from the baseline"
        return text + "  [dim](c copies, Enter explains)[/]"

    def action_copy_cell(self) -> None:
        cell = self.cursor_cell()
        if cell is None:
            return
        value = self._value(*cell)
        q = quantity(*cell)
        text = format_value(value, ".10g")
        self.app.copy_to_clipboard(text)
        where = "" if cell[0] == "trajectory" else f" ({cell[0]})"
        self.app.notify(f"Copied {q.symbol}{where} = {text} {q.unit}".rstrip(), timeout=3)

    def explanation(self, section: str, key: str) -> str:
        """The help screen text of one result (markup)."""
        q = quantity(section, key)
        title = SECTION_TITLES.get(section, section)
        lines = [f"[b]{escape(q.symbol)}[/]  {escape(q.label)}   [dim]{escape(title)}[/]", "",
                 f"Value: [b]{escape(q.format(self._value(section, key)))}[/] "
                 f"{escape(q.unit)}".rstrip()]
        change = self._changes.get(f"result-{section}-{key}")
        if change is not None:
            lines.append(f"Baseline: {escape(q.format(change['baseline']))}, change "
                         f"{escape(change_text(q, change['change'], change['change_pct']))}")
        block = (self.report or {}).get(section) or {}
        if block.get("feasible") is False:
            lines.append(f"[b]Infeasible[/]: {escape(str(block.get('reason', '')))}")
        lines += ["", escape(q.help or "No description."),
                  f"Equation: {escape(q.equation)}" if q.equation else "",
                  f"[dim]key {escape(q.key)} in lowthrust solve --json, section {section}[/]"]
        return "\n".join(line for line in lines if line is not None)

    def action_explain(self) -> None:
        cell = self.cursor_cell()
        if cell is not None:
            self.app.push_screen(ResultHelp(self.explanation(*cell)))

    def action_leave(self) -> None:
        """Esc: back to the cell focused before the results."""
        target = self._before_me
        if target is not None and target.is_attached and target.focusable:
            target.focus()
        else:
            self.screen.focus_next()

    def _compare(self, report: dict, baseline: dict | None) -> None:
        """The changes from the baseline (% beside the values, absolute and % below)."""
        self.set_class(baseline is not None, "-compare")
        self._changes = {} if baseline is None else {
            f"result-{d['section']}-{d['key']}": d for d in differences(report, baseline)}
        # the trajectory's % column only when a trajectory number moved (the panel stays
        # narrow for a powerplant or thruster what-if)
        self.set_class(any(d["section"] == "trajectory" for d in self._changes.values()),
                       "-trajectory-changed")

    def _compare_text(self) -> str:
        """The list of changes under the table (markup; '' without a baseline)."""
        if not self.has_class("-compare"):
            return ""
        lines = ["[b]Changes from the baseline[/] [dim](ctrl+b pins anew; palette: Clear "
                 "baseline)[/]"]
        for d in self._changes.values():
            q = quantity(d["section"], d["key"])
            where = "" if d["section"] == "trajectory" else f" {d['section']}"
            lines.append(f"{escape(q.symbol)}{where}: {escape(q.format(d['now']))} was "
                         f"{escape(q.format(d['baseline']))}, "
                         f"[b]{escape(change_text(q, d['change'], d['change_pct']))}[/]")
        if not self._changes:
            lines.append("no change yet: edit an input")
        return "\n".join(lines)

    def _pct(self, widget_id: str) -> str:
        """The change in % of a cell from the baseline (6 characters; blank: unchanged)."""
        change = self._changes.get(widget_id)
        return "" if change is None else _pct_text(change["change_pct"], change["change"])

    #: widest the panel gets (the sizing screen lays the form out for it): beyond it the
    #: % beside the variations' values gives way (the list below still has every change)
    MAX_WIDTH = 57

    def _wide_compare(self) -> bool:
        shown = len(self.shown_variations())
        return self.has_class("-compare") and 17 + 17 * shown <= self.MAX_WIDTH

    def _cell_text(self, widget_id: str, text: str) -> str:
        if not self._wide_compare():
            return text
        return f"{text} {self._pct(widget_id):>6}"

    #: the word the title says of results greyed (STALE; PENDING while edited inputs solve)
    label = "STALE"

    def show(self, report: dict[str, Any] | None, stale: bool, why: str = "",
             label: str = "STALE", baseline: dict | None = None) -> None:
        """Display ``report`` (None: nothing yet); ``stale`` greys it and says why, after
        ``label``: STALE (an input refused, or the mission can't be solved) or PENDING
        (the results are of earlier inputs; the edited ones are being solved); with a
        ``baseline`` report, every change from it."""
        self.stale, self.why, self.label = stale, why, label
        self.set_class(stale, "-stale")
        if report is not None:
            self.report = report
            self._compare(report, baseline)
            shown = len(self.shown_variations())
            self.set_class(self._wide_compare(), "-wide-compare")
            width = max(49 if self.has_class("-trajectory-changed") else 42,
                        4 + LABELS_W + self._column() * shown)
            if self.styles.width is None or self.styles.width.value != width:
                self.styles.width = width
        self.sheet.redraw()
        if self.has_focus:
            self._show_cursor()
