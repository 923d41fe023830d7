"""The main sizing screen: the mission form beside the live results."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.containers import Horizontal
from textual.content import Content
from textual.markup import escape
from textual.widgets import Header, Static

from lowthrust_tui import schema
from lowthrust_tui.app.screens.base import ViewScreen
from lowthrust_tui.app.widgets import MissionForm, ResultsPanel
from lowthrust_tui.app.widgets.footer import QuietFooter
from lowthrust_tui.app.widgets.form import format_input, help_fits
from lowthrust_tui.app.widgets.progress import CurveProgressBar
from lowthrust_tui.quantities import VARIATIONS
from lowthrust_tui.session import SessionView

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


#: under this many columns the results go under the form (80x24: the form keeps its labels)
STACK_BELOW = 110
#: the results panel's width: 42 columns, up to 57 with variations B, C and D (results.py)
RESULTS_W, RESULTS_MAX_W = 42, max(42, 17 + 10 * len(VARIATIONS))
#: the form's padding and scrollbar (app.tcss)
FORM_EDGE = 2
#: room for the field named in the results' title "Results STALE: …" (the narrowest panel);
#: the reason in full is in the message line, wrapped
STALE_ROOM = RESULTS_W - 2 - len("Results STALE: ")
#: the results title while a slow solve for edited inputs runs
PENDING_WHY = "solving the edit…"
#: the message line grows to this many rows for a long error, then cuts
MESSAGE_ROWS = 4


def form_widths(width: int) -> tuple[int, int]:
    """(first, narrowest) content width of the form in a terminal ``width`` wide."""
    if width < STACK_BELOW:
        return width - FORM_EDGE, width - FORM_EDGE
    return width - RESULTS_W - FORM_EDGE, width - RESULTS_MAX_W - FORM_EDGE


class SizingScreen(ViewScreen):
    """Forms on the left, results on the right (under 110 columns: under the form), a
    message line at the bottom; above it, while a cold computed curve is solved, its
    progress bar."""

    HELP = HELP
    #: the terminal size the screen was last laid out for
    _laid_out_at = None

    def __init__(self) -> None:
        super().__init__()
        self._marked: dict[str, str] = {}
        # set before the first styling (a class set later restyles every widget)
        self.set_class(self.app.size.width < STACK_BELOW, "-stacked")

    def compose(self) -> ComposeResult:
        yield Header()
        # the columns are laid out for this terminal before the first frame; whether the
        # help column shows depends on the terminal's width only (it does not come and go
        # as the results panel widens)
        first, narrowest = form_widths(self.app.size.width)
        with Horizontal(id="sizing-body"):
            yield MissionForm(dict(self.app.view.values), width=first,
                              help=help_fits(narrowest), texts=self._refused_texts(),
                              id="forms")
            yield ResultsPanel(id="results")
        yield Static("", id="message-line")
        yield QuietFooter()

    def on_screen_resume(self, event) -> None:
        # Textual restyles a whole screen as it resumes (its own handler runs after this
        # one); the first time, every widget has just been styled as it mounted: a second
        # pass over ~240 widgets is a fifth of the start-up
        if not getattr(self, "_resumed", False):
            self._resumed = True
            event.refresh_styles = False

    def on_mount(self) -> None:
        self.watch(self.app, "loaded", self._reload, init=False)
        self.watch(self.app, "cell_updates", self._update_cells, init=False)
        self.watch(self.app, "solve_progress", self._show_progress, init=False)
        self._form = self.query_one(MissionForm)
        self._form.cell(schema.FIELDS[0]).focus()
        self.call_after_refresh(self.app.first_solve)

    # --- the app's state, shown ----------------------------------------------------------

    def view_changed(self, view: SessionView) -> None:
        pending = view.pending and not view.stale
        shown = (id(view.report), view.stale, view.stale_why(), pending,
                 id(view.baseline))  # a baseline pinned or dropped: redraw too
        if shown != getattr(self, "_shown", None):  # the same results: nothing to redraw
            self._shown = shown
            panel = self.query_one(ResultsPanel)
            if pending:  # results for earlier inputs while the edited ones solve
                panel.show(view.report, True, PENDING_WHY, label="PENDING",
                           baseline=view.baseline)
            else:
                panel.show(view.report, view.stale,
                           view.stale_name(STALE_ROOM) or "see the message line",
                           baseline=view.baseline)
        problem = view.problem
        marks = dict(view.invalid)
        if problem is not None and problem.path in schema.FIELDS_BY_PATH:
            marks.setdefault(problem.path, problem.message)
        form = self._form
        for path in set(marks) | set(self._marked):
            # a file's field the form has no cell for (the solar-electric ones, refused by
            # the file): said on the message line only
            if marks.get(path) != self._marked.get(path) and path in form.rows:
                form.cell(schema.FIELDS_BY_PATH[path]).show_problem(marks.get(path, ""))
        self._marked = marks
        self._say_focused()

    def _show_progress(self, progress) -> None:
        """The cold curve's bar above the message line: put, updated, or removed."""
        bars = self.query(CurveProgressBar)
        if progress is None:
            bars.remove()
        elif bars:
            bars.first().show(progress.done, progress.total, progress.what)
        else:
            self.mount(CurveProgressBar(progress.done, progress.total, progress.what,
                                        id="curve-progress"),
                       before=self.query_one("#message-line"))

    def on_resize(self, event) -> None:
        # Textual tells the screen its size four times as the app starts (the driver, the
        # resume and two idle checks), each forcing a reflow of every widget while the
        # first solve imports scipy; at the size already laid out nothing is to be done
        # (a pending layout runs on the next update anyway): the first frame ~0.1 s sooner
        if event.size == self._laid_out_at and self.is_current:
            event.prevent_default()  # not Screen's own handler: it would lay out again
            return
        self._laid_out_at = event.size
        said = getattr(self, "_said", None)
        if said and said[1]:  # an error: wrapped again for the new width
            line = self.query_one("#message-line", Static)
            line.styles.height = self._message_rows(said[0], line, event.size.width)
        self.set_class(event.size.width < STACK_BELOW, "-stacked")
        self._form.fit(self._form.scrollable_content_region.width,
                       help_fits(form_widths(event.size.width)[1]))

    def _refused_texts(self) -> dict[str, str]:
        """The file's text of the cells it refused (shown, marked, until edited)."""
        view = self.view if self._bound else self.app.view
        return {p: r.text for p, r in view.refused.items()}

    def _update_cells(self, paths) -> None:
        """Show committed values set from elsewhere (a table row, Esc, undo); the other
        cells keep what was typed. Results never write into a cell."""
        form = self._form
        for path in paths:
            if path not in form.rows:
                continue  # no cell in the form for it
            field = schema.FIELDS_BY_PATH[path]
            cell = form.cell(field)
            value = self.view.values.get(path)
            text = self.view.cell_text(path)  # a refusal of the file, put back
            if field.kind == "choice":
                cell.value = value or field.default
            else:
                cell.value = format_input(field, value) if text is None else text
            self._marked.pop(path, None)
            cell.show_problem("")

    def _reload(self, *_):
        self.query_one(MissionForm).show_values(dict(self.view.values),
                                                self._refused_texts())
        self._marked = {}
        self._shown = None
        self.view_changed(self.view)

    def say(self, text: str, error: bool = False) -> None:
        if (text, error) != getattr(self, "_said", None):
            self._said = (text, error)
            line = self.query_one("#message-line", Static)
            # a hint: one row, no layout pass (focus moves stay quick); an error wraps, in
            # full up to MESSAGE_ROWS rows (a new height is laid out again)
            rows = self._message_rows(text, line) if error else 1
            line.set_class(error, "-error")
            if line.styles.height is None or line.styles.height.value != rows:
                line.styles.height = rows
            line.update(text, layout=False)

    def _message_rows(self, text: str, line: Static, width: int | None = None) -> int:
        """Rows the message needs (``width``: the terminal's, else the line's own)."""
        room = line.size.width if width is None else 0
        room = max(10, room or (width or self.app.size.width) - line.styles.gutter.width)
        if len(text) <= room:  # the markup is no shorter than the text shown
            return 1
        return min(MESSAGE_ROWS, len(Content.from_markup(text).wrap(room)))

    # --- the message line: an error naming its field, else the focused cell's hint --------

    def _say_focused(self) -> None:
        focused = self.app.focused
        field = getattr(focused, "field", None)
        if field is not None and focused.screen is not self:
            field = None
        errors = dict(self._marked)
        problem = self.view.problem
        if problem is not None and problem.path not in schema.FIELDS_BY_PATH:
            errors.setdefault(problem.path, problem.message)  # no cell to mark: said here
        if field is not None and field.path in errors:  # the cell being typed in first
            errors = {field.path: errors[field.path], **errors}
        if errors:
            path, why = next(iter(errors.items()))
            more = f" [dim](+{len(errors) - 1} more)[/]" if len(errors) > 1 else ""
            f = schema.FIELDS_BY_PATH.get(path)
            label = f.label if f else path
            name = f"[b]{escape(label)}[/]: " if label else ""
            self.say(f"✗ {name}{escape(why)}{more}", error=True)
        elif field is not None:
            self.say(self._hint(field, self._no_effect(field.path)))

    def on_descendant_focus(self, event) -> None:
        self._say_focused()

    def _no_effect(self, path: str) -> str:
        """Why the field cannot change (some of) the results shown, from the report's
        ``no_effect`` (:func:`lowthrust_tui.analysis.field_effect`), or ""."""
        report = self.view.report if self._bound else self.app.view.report
        return str(((report or {}).get("no_effect") or {}).get(path, ""))

    @staticmethod
    def _hint(field: schema.Field, no_effect: str = "") -> str:
        """The focused cell's line: what it is, its range, its source; first, when it
        cannot change a result of this mission, why (as ``sweep`` says it)."""
        ref = f" [dim]({escape(field.reference)})[/]" if field.reference else ""
        unit = f" ({escape(field.unit)})" if field.unit else ""
        name = escape(f"{field.symbol} {field.label}".strip())
        allowed = f" Allowed: {escape(field.range_text())}." if field.kind != "str" else ""
        inert = f"[$warning]{escape(no_effect)}.[/] " if no_effect else ""
        return f"[b]{name}[/]{unit}: {inert}{escape(field.help)}{allowed}{ref}"
