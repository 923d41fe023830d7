"""The main sizing screen: the mission form beside the live results."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.containers import Horizontal
from textual.markup import escape
from textual.screen import Screen
from textual.widgets import Header, Static

from lowthrust_tui import schema
from lowthrust_tui.app.bridge import format_input
from lowthrust_tui.app.widgets import MissionForm, ResultsPanel
from lowthrust_tui.app.widgets.footer import QuietFooter

HELP = """\
## Sizing screen

The left side is the mission, one row per input as in the handbook's input sheets:
symbol, name, value, unit, one-line help (fields marked * are required; a blank optional
field is absent and switches its feature off, e.g. variation B without a powerplant mass).

* **Enter** commits a cell, **Esc** puts back its last committed value, **Tab/Shift+Tab**
  move (leaving a cell commits it). Choices open with Enter or Space.
* **Tab** reaches the results too: the arrows move a cursor over them, **c** copies a value,
  **Enter** explains it (help and equation), **Esc** returns to the form. **ctrl+b** pins the
  results as a baseline: what moved shows its change beside it. **ctrl+z / ctrl+y** undo and
  redo every edit (a table row is one), **ctrl+k** copies and **ctrl+r** exports the results
  with their inputs.
* Results follow every valid keystroke. A refused value is shown in red with the reason and
  the allowed range; the results keep the last good numbers and say **STALE**.

The right side is the sizing: the time split T = T_D + T_H + T_C and the powered time, the
trajectory characteristic J of each phase and in total, and one column per system variation
(A: given α_w; B: fixed power plant m_w; C: given gross mass m₀; D: given net mass m_L).
"""


class SizingScreen(Screen):
    """Forms on the left, results on the right, a message line at the bottom."""

    HELP = HELP

    def __init__(self) -> None:
        super().__init__()
        self._marked: dict[str, str] = {}

    def compose(self) -> ComposeResult:
        yield Header()
        with Horizontal(id="sizing-body"):
            yield MissionForm(self.app.values, id="forms")
            yield ResultsPanel(id="results")
        yield Static("", id="message-line")
        yield QuietFooter()

    def on_mount(self) -> None:
        self.watch(self.app, "revision", self._show_results, init=False)
        self.watch(self.app, "loaded", self._reload, init=False)
        self.watch(self.app, "cell_updates", self._update_cells, init=False)
        self._show_results()
        self.query_one(MissionForm).cell(schema.FIELDS[0]).focus()
        self.call_after_refresh(self.app.first_solve)

    # --- the app's state, shown ----------------------------------------------------------

    def _show_results(self, *_):
        session = self.app.session
        self.query_one(ResultsPanel).show(session.report, session.stale, session.stale_why())
        self._fit_help()
        self._say_focused()
        problem = session.problem
        marks = dict(self.app.invalid)
        if problem is not None and problem.path in schema.FIELDS_BY_PATH:
            marks.setdefault(problem.path, problem.message)
        form = self.query_one(MissionForm)
        for path in set(marks) | set(self._marked):
            if marks.get(path) != self._marked.get(path):
                form.cell(schema.FIELDS_BY_PATH[path]).show_problem(marks.get(path, ""))
        self._marked = marks

    #: symbol + name + value + unit columns (app.tcss) and the narrowest useful help column
    ROW_FIXED, HELP_MIN = 8 + 27 + 17 + 11, 12

    def _fit_help(self) -> None:
        """Hide the help column when the results leave it too narrow to read."""
        form = self.query_one(MissionForm)
        results = self.query_one(ResultsPanel)
        width = results.styles.width.value if results.styles.width else 42
        room = self.size.width - int(width) - 2 - self.ROW_FIXED
        form.set_class(room < self.HELP_MIN, "-no-help")
        # too narrow for symbol + name + value (80 columns with B and C shown): the name
        # and unit columns give way so the values stay on screen
        form.set_class(room < -11, "-narrow")

    def on_resize(self, _event) -> None:
        self._fit_help()

    def _update_cells(self, paths) -> None:
        """Show committed values set from elsewhere (a table row, Esc, undo); the other
        cells keep what was typed. Results never write into a cell."""
        form = self.query_one(MissionForm)
        for path in paths:
            field = schema.FIELDS_BY_PATH[path]
            cell = form.cell(field)
            value = self.app.values.get(path)
            cell.value = value if field.kind == "choice" else format_input(field, value)
            self._marked.pop(path, None)
            cell.show_problem("")

    def _reload(self, *_):
        self.query_one(MissionForm).show_values(self.app.values)
        self._marked = {}
        self._show_results()

    def say(self, text: str) -> None:
        if text != getattr(self, "_said", None):
            self._said = text
            # fixed one-line size: no layout pass (focus moves stay quick)
            self.query_one("#message-line", Static).update(text, layout=False)

    # --- the message line: the focused cell's hint, or why it is refused ------------------

    def _say_focused(self) -> None:
        field = getattr(self.app.focused, "field", None)
        if field is None or self.app.focused.screen is not self:
            return
        why = self.app.invalid.get(field.path)
        self.say(f"[b]{escape(field.label)}[/]: {escape(why)}" if why else self._hint(field))

    def on_descendant_focus(self, event) -> None:
        self._say_focused()

    @staticmethod
    def _hint(field: schema.Field) -> str:
        ref = f" [dim]({escape(field.reference)})[/]" if field.reference else ""
        unit = f" ({escape(field.unit)})" if field.unit else ""
        name = escape(f"{field.symbol} {field.label}".strip())
        allowed = f" Allowed: {escape(field.range_text())}." if field.kind != "str" else ""
        return f"[b]{name}[/]{unit}: {escape(field.help)}{allowed}{ref}"
