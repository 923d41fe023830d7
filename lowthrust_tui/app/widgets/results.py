"""The live results panel: trajectory block and one column per system variation.

Every number sits in a Static with id ``result-<variation>-<quantity>`` (quantity names as
in ``lowthrust solve --json``), labelled and formatted by the result schema
(:mod:`lowthrust_tui.quantities`).

The panel is in the Tab order and has a cell cursor (issue 13 item 6): the arrow keys (and
Home/End) move over the values shown, the message line names the value under the cursor,
``c`` or ctrl+c copies it (full precision) to the clipboard, Enter or ``?`` explains it (its
help and equation from the result schema), Esc goes back to the form. With a baseline pinned
(ctrl+b, issue 13 item 7) every value that moved shows its change in % beside it, and a list
under the table gives each change in absolute terms and in %.
"""

from __future__ import annotations

from typing import Any

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.markup import escape
from textual.screen import ModalScreen
from textual.widgets import Label, Static

from lowthrust_tui.quantities import (
    SECTION_TITLES,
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
        self.trajectory_keys = trajectory_keys()
        self.variation_keys = variation_keys()
        self.report: dict | None = None
        self._row = self._col = 0
        self._changes: dict[str, dict] = {}
        self._before_me = None  # the widget focused before the panel (Esc goes back to it)

    def compose(self) -> ComposeResult:
        yield Label("Results", id="results-status", classes="results-title")
        with Vertical(id="trajectory-block"):
            for key in self.trajectory_keys:
                q = quantity("trajectory", key)
                with Horizontal(classes=f"result-row row-trajectory-{key}"):
                    yield Label(q.symbol, classes="result-symbol")
                    yield Static("—", id=f"result-trajectory-{key}", classes="result-value")
                    yield Static("", id=f"delta-trajectory-{key}", classes="result-delta")
                    yield Label(q.unit, classes="result-unit")
                    yield Label(q.label, classes="result-label", markup=False)
        yield Static("", id="result-trajectory-profile", classes="result-note")
        with Horizontal(id="variations"):
            with Vertical(classes="variation-labels"):
                yield Label("", classes="variation-head")
                for key in self.variation_keys:
                    q = quantity("A", key)
                    text = f"{q.symbol} [dim]{q.unit}[/]" if q.unit else q.symbol
                    cell = Label(text, classes=f"result-symbol q-{key}")
                    cell.tooltip = q.label
                    yield cell
            for variation in VARIATIONS:
                with Vertical(classes="variation", id=f"variation-{variation}"):
                    head = Label(variation, classes="variation-head",
                                 id=f"result-{variation}-head")
                    head.tooltip = VARIATION_TITLES[variation]
                    yield head
                    for key in self.variation_keys:
                        yield Static("—", id=f"result-{variation}-{key}",
                                     classes=f"result-value q-{key}")
        yield Static("", id="results-reasons", classes="result-note")
        yield Static("", id="results-warnings", classes="result-note")
        yield Static("", id="results-compare", classes="result-note")

    def on_mount(self) -> None:
        for variation in VARIATIONS[1:]:
            self.query_one(f"#variation-{variation}").display = False
        # widget lookups once: show() runs on every keystroke
        self._by_id = {w.id: w for w in self.query("*") if w.id}
        self._rows = {key: list(self.query(f".q-{key}")) for key in self.variation_keys}
        self._trajectory_rows = {key: self.query_one(f".row-trajectory-{key}")
                                 for key in self.trajectory_keys}
        self._text: dict[str, str] = {}
        self._value_ids = [w.id for w in self.query(".result-value") if w.id]
        self.watch(self.screen, "focused", self._focus_moved, init=False)

    # --- the cell cursor -----------------------------------------------------------------

    def _focus_moved(self, widget) -> None:
        if widget is not None and widget is not self:
            self._before_me = widget

    def grid(self) -> list[list[tuple[str, str]]]:
        """The cells shown, as rows of (section, key): the trajectory block (one column),
        then each quantity across the variations shown."""
        report = self.report or {}
        rows = [[("trajectory", k)] for k in self.trajectory_keys
                if k in report.get("trajectory", {})]
        shown = [v for v in VARIATIONS if report.get(v)]
        for key in self.variation_keys:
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
        self._mark_cursor(None)

    def _mark_cursor(self, widget_id: str | None) -> None:
        for widget in self.query(".-cursor"):
            if widget.id != widget_id:
                widget.remove_class("-cursor")
        if widget_id is not None:
            self._by_id[widget_id].add_class("-cursor")

    def _show_cursor(self) -> None:
        cell = self.cursor_cell()
        if cell is None or not self.has_focus:
            return
        widget_id = f"result-{cell[0]}-{cell[1]}"
        self._mark_cursor(widget_id)
        self.scroll_to_widget(self._by_id[widget_id], animate=False)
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

    def _put(self, widget_id: str, text: str, layout: bool = True) -> Static:
        widget = self._by_id[widget_id]
        old = self._text.get(widget_id)
        if old != text:
            self._text[widget_id] = text
            # a layout (of the whole screen) only when the note's height can change
            widget.update(text, layout=layout and self._height_may_change(widget, old, text))
        return widget

    @staticmethod
    def _height_may_change(widget, old: str | None, new: str) -> bool:
        if old is None or not old or not new:
            return True
        width = widget.content_size.width
        fits = all(len(line) < width for line in (old + "\n" + new).split("\n"))
        return not fits or old.count("\n") != new.count("\n")

    @staticmethod
    def _display(widget, shown: bool) -> None:
        if widget.display != shown:
            widget.display = shown

    def _mark_sources(self, sources: dict) -> None:
        """Say where J_H came from: a computed J_H is marked "computed" (issue 9)."""
        if "J_H" not in self._trajectory_rows:
            return
        source = str(sources.get("J_H", ""))
        label = self._trajectory_rows["J_H"].query_one(".result-label", Label)
        text = quantity("trajectory", "J_H").label
        computed = source.startswith("computed")
        text = f"{text}, computed" if computed else text
        if str(label.content) != text:
            label.update(text)
        cell = self._by_id["result-trajectory-J_H"]
        cell.set_class(computed, "-computed")
        tip = source or None
        if cell.tooltip != tip:
            cell.tooltip = tip

    def _compare(self, report: dict, baseline: dict | None) -> None:
        """The changes from the baseline: % beside the values, absolute and % below."""
        self.set_class(baseline is not None, "-compare")
        changes = {} if baseline is None else {
            f"result-{d['section']}-{d['key']}": d for d in differences(report, baseline)}
        self._changes = changes
        # the trajectory's % column only when a trajectory number moved (the panel stays
        # narrow for a powerplant or thruster what-if)
        self.set_class(any(d["section"] == "trajectory" for d in changes.values()),
                       "-trajectory-changed")
        for widget_id in self._value_ids:
            self._by_id[widget_id].set_class(widget_id in changes, "-changed")
        if baseline is None:
            self._put("results-compare", "")
            return
        lines = ["[b]Changes from the baseline[/] [dim](ctrl+b pins anew; palette: Clear "
                 "baseline)[/]"]
        for d in changes.values():
            q = quantity(d["section"], d["key"])
            where = "" if d["section"] == "trajectory" else f" {d['section']}"
            lines.append(f"{escape(q.symbol)}{where}: {escape(q.format(d['now']))} was "
                         f"{escape(q.format(d['baseline']))}, "
                         f"[b]{escape(change_text(q, d['change'], d['change_pct']))}[/]")
        if not changes:
            lines.append("no change yet: edit an input")
        self._put("results-compare", "\n".join(lines))

    def _pct(self, widget_id: str) -> str:
        """The change in % of a cell from the baseline (6 characters; blank: unchanged)."""
        change = self._changes.get(widget_id)
        return "" if change is None else _pct_text(change["change_pct"], change["change"])

    #: widest the panel gets (the sizing screen lays the form out for it): beyond it the
    #: % beside the variations' values gives way (the list below still has every change)
    MAX_WIDTH = 57

    def _wide_compare(self) -> bool:
        shown = sum(1 for v in VARIATIONS if (self.report or {}).get(v))
        return self.has_class("-compare") and 17 + 17 * shown <= self.MAX_WIDTH

    def _cell_text(self, widget_id: str, text: str) -> str:
        if not self._wide_compare():
            return text
        return f"{text} {self._pct(widget_id):>6}"

    def show(self, report: dict[str, Any] | None, stale: bool, why: str = "") -> None:
        """Display ``report`` (None: nothing yet); ``stale`` greys it and says why."""
        self.set_class(stale, "-stale")
        if stale:
            self._put("results-status",
                      "Results [b]STALE[/]: " + escape(why or "an input is invalid"),
                      layout=False)  # a fixed two-line title
        else:
            self._put("results-status", "Results", layout=False)
        if report is None:
            return
        self.report = report
        self._compare(report, getattr(getattr(self.app, "session", None), "baseline", None))
        trajectory = report.get("trajectory", {})
        for key in self.trajectory_keys:
            cell_id = f"result-trajectory-{key}"
            self._put(cell_id, quantity("trajectory", key).format(trajectory.get(key)),
                      layout=False)
            self._put(f"delta-trajectory-{key}", f"{self._pct(cell_id):>6}", layout=False)
            self._display(self._trajectory_rows[key], key in trajectory)
        self._mark_sources(trajectory.get("sources") or {})
        profile = trajectory.get("profile", "")
        self._put("result-trajectory-profile", f"profile: {escape(profile)}" if profile else "")
        shown = [v for v in VARIATIONS if report.get(v)]
        column = 17 if self._wide_compare() else 10
        self.set_class(column == 17, "-wide-compare")
        width = max(49 if self.has_class("-trajectory-changed") else 42,
                    17 + column * len(shown))
        if self.styles.width is None or self.styles.width.value != width:
            self.styles.width = width
        present = set()
        reasons = []
        for variation in VARIATIONS:
            block = report.get(variation)
            column = self._by_id[f"variation-{variation}"]
            self._display(column, bool(block))
            if not block:
                continue
            feasible = bool(block.get("feasible", True))
            head = self._put(f"result-{variation}-head",
                             variation if feasible else f"{variation} ✗")
            head.set_class(not feasible, "-infeasible")
            reason = block.get("reason", "")
            if not feasible:
                reasons.append(f"[b]{variation}[/] infeasible: {escape(reason)}")
            for key in self.variation_keys:
                if key in block:
                    present.add(key)
                cell_id = f"result-{variation}-{key}"
                cell = self._put(cell_id, self._cell_text(
                    cell_id, quantity(variation, key).format(block.get(key))), layout=False)
                tip = reason if not feasible else None
                if cell.tooltip != tip:
                    cell.tooltip = tip
        for key in self.variation_keys:
            for widget in self._rows[key]:
                self._display(widget, key in present)
        self._put("results-reasons", "\n".join(reasons))
        warnings = report.get("warnings", [])
        self._put("results-warnings", "\n".join(f"[b]⚠[/] {escape(w)}" for w in warnings))
        if self.has_focus:
            self._show_cursor()
