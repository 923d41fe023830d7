"""Porkchop (F9): the dated minimum J over launch date × trip time, as ``lowthrust porkchop``.

Choose the bodies, the kind, the launch vehicle's C₃ and the grid (launch dates first, last
and step; trip times from, to and step); Enter in any of them (or ctrl+t) solves the grid as
a job on the app's runner (:func:`lowthrust_tui.calculators.porkchop.compute`: warm-started,
two worker processes for 24 cells or more); the bar shows the cells done, ctrl+x or Esc
cancels. The map is the command's heat map (bands of J / J_min, whose edges are the contour
lines, ◆ the least J); the arrows move a cursor over it and the line under it gives that
cell's launch and arrival dates, trip time, J, arrival V∞ and revolutions; Enter on the map
(or ``u``) uses the cell in the mission (:func:`~lowthrust_tui.calculators.porkchop.
use_values`: the launch date, the trip time as the duration, target, kind, departure mode
'launch' with the C₃) as one undoable edit.

The bodies, kind, C₃ and launch dates come from the mission when the view first opens.
"""

from __future__ import annotations

import datetime as _dt

from rich.style import Style
from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, ScrollableContainer, VerticalScroll
from textual.geometry import Region
from textual.markup import escape
from textual.message import Message
from textual.widget import Widget
from textual.widgets import Input, Label, ProgressBar, Select, Static

from lowthrust_tui import schema
from lowthrust_tui.app.jobs import runner
from lowthrust_tui.app.messages import JobDone, JobFailed, JobProgress, UseValues
from lowthrust_tui.app.screens.base import ViewScreen
from lowthrust_tui.app.widgets.editing import OrderedInput
from lowthrust_tui.app.widgets.footer import QuietFooter
from lowthrust_tui.app.widgets.header import Header
from lowthrust_tui.calculators import porkchop, transfer_sweep
from lowthrust_tui.errors import LowThrustError
from lowthrust_tui.jobs import Cancelled

__all__ = ["PorkchopMap", "PorkchopScreen"]

HELP = """\
# Porkchop (F9)

The dated minimum-J heliocentric transfer (variable thrust, J = ∫a² dt [m²/s³]) between the
real orbits of two bodies (JPL's approximate planet positions, 1800-2050; the small bodies
by their JPL elements) over a grid of **launch dates** × **trip times**, as
`lowthrust porkchop` computes it; a launch vehicle's **C₃** [km²/s²] leaves the body with
that V∞², its direction optimised.

Set the grid and press **Enter** in any field (or **ctrl+t**): the grid is solved in the
background (two processes for 24 cells or more), the bar shows the cells done, **ctrl+x**
or **Esc** cancels. Each cell of the map is its band of J / J_min (0: within 5 % of the
least J ... 9: over 30 times it; the edges between the digits are the contour lines),
◆ the least J, · no converged transfer. The **arrows** move the cursor (PageUp/PageDown,
Home/End by rows); the line under the map gives the cell's launch and arrival, trip time,
J, arrival V∞ and the revolutions of its winding.

**Enter** on the map (or **u**) uses the cell in the mission as one undoable edit:
`mission.launch` (no window), the trip time as `mission.duration_days`, the target and the
kind, variable thrust (the porkchop's, so the mission's J_H is the cell's J), departure from
the origin planet in mode 'launch' with the grid's C₃ (the porkchop's transfer leaves the
body at launch), own [heliocentric] fit constants blanked; at a small body or on a flyby
the arrival mode 'none'. With a capture spiral the duration is shared with it (the time
split). See docs/dated.md.
"""

#: the grid's text inputs, two rows: (id suffix, label before it, width class)
_LAUNCH_ROW = (("launch-from", "Launch dates", "-date"), ("launch-to", "to", "-date"),
               ("launch-step", "every", "-number"))
_TRIP_ROW = (("trip-from", "Trip times", "-number"), ("trip-to", "to", "-number"),
             ("trip-step", "every", "-number"))
_INPUTS = _LAUNCH_ROW + _TRIP_ROW
_DEFAULTS = {"launch-from": "2028-06-01", "launch-to": "2029-06-01", "launch-step": "15",
             "c3": "0"}


def _initial(values: dict) -> dict[str, str]:
    """The controls' values for a mission: its bodies, kind and C₃, its launch date ±90 days
    (or its window), trip times about its target's (Table IV-1's range or 0.6-2 Hohmann
    times, ten steps)."""
    known = {key for _, key in porkchop.bodies()}
    origin = values.get("departure.planet") or "earth"
    origin = origin if origin in known else "earth"
    target = values.get("mission.target")
    if target not in known or target == origin:
        target = "mars" if origin != "mars" else "earth"
    out = dict(_DEFAULTS, origin=origin, target=target,
               kind=values.get("mission.heliocentric") or "rendezvous")
    if values.get("departure.mode") == "launch" and values.get("departure.c3_km2_s2"):
        out["c3"] = f"{float(values['departure.c3_km2_s2']):g}"
    window, launch = values.get("mission.launch_window"), values.get("mission.launch")
    if window:
        out["launch-from"], out["launch-to"] = window[0], window[1]
    elif launch:
        day = _dt.date.fromisoformat(launch)
        first, last = schema.DATE_RANGE
        out["launch-from"] = max(first, (day - _dt.timedelta(days=90)).isoformat())
        out["launch-to"] = min(last, (day + _dt.timedelta(days=90)).isoformat())
    lo, hi = transfer_sweep.default_days(target if target in schema.PLANET_TARGETS
                                         else "ceres")
    hi = min(hi, porkchop.TRIP_DAYS.maximum)   # Pluto's 2 Hohmann times: 33,000 days
    step = max(1.0, round((hi - lo) / 10.0))
    out.update({"trip-from": f"{lo:g}", "trip-to": f"{lo + 10 * step:g}",
                "trip-step": f"{step:g}"})
    return out


class PorkchopMap(Widget, can_focus=True):
    """The heat map with a cell cursor: ``cursor`` (launch row i, trip-time column j)."""

    BINDINGS = [Binding("up", "move(-1, 0)", show=False),
                Binding("down", "move(1, 0)", show=False),
                Binding("left", "move(0, -1)", show=False),
                Binding("right", "move(0, 1)", show=False),
                Binding("pageup", "move(-10, 0)", show=False),
                Binding("pagedown", "move(10, 0)", show=False),
                Binding("home", "move(0, -1000)", show=False),
                Binding("end", "move(0, 1000)", show=False),
                Binding("enter", "use", "Use in mission", show=False)]
    DEFAULT_CSS = """
    PorkchopMap { height: auto; width: auto; }
    PorkchopMap:focus { background-tint: $foreground 5%; }
    """
    #: columns before the first cell (the launch date and two spaces)
    LEFT = 12

    class Moved(Message):
        """The cursor moved, or a new map is shown."""

    class Use(Message):
        """Enter on the map: use the cell under the cursor."""

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.result = None
        self.cursor = (0, 0)

    def show(self, result) -> None:
        """Draw a new porkchop, the cursor on its least J."""
        self.result = result
        self.cursor = result.best() or (0, 0)
        self.refresh(layout=True)
        self.post_message(self.Moved())

    def get_content_width(self, container, viewport) -> int:
        if self.result is None:
            return 46
        return max(self.LEFT + 2 * len(self.result.T_days) + 18, 40)

    def get_content_height(self, container, viewport, width) -> int:
        return 1 if self.result is None else len(self.result.launches) + 1

    def render(self) -> Text:
        result = self.result
        if result is None:
            return Text("No porkchop yet: set the grid, Enter.", style="dim")
        best = result.best()
        J_min = float(result.J[best]) if best is not None else float("nan")
        text = Text(" " * self.LEFT + _axis(result.T_days) + "\n", style="dim")
        for i, launch in enumerate(result.launches):
            text.append(f"{launch}  ")
            for j in range(len(result.T_days)):
                band = porkchop.band_of(float(result.J[i, j]), J_min)
                mark = "◆" if (i, j) == best else ("·" if band is None else str(band))
                style = Style(dim=True) if band is None else Style(
                    bgcolor=f"color({porkchop.PALETTE[band]})", color="black")
                if (i, j) == self.cursor:
                    style += Style(reverse=True, bold=True, underline=self.has_focus)
                text.append(f"{mark} ", style=style)
            text.append("\n")
        text.rstrip()
        return text

    def action_move(self, di: int, dj: int) -> None:
        if self.result is None:
            return
        n, m = self.result.J.shape
        i, j = self.cursor
        self.cursor = (min(max(i + di, 0), n - 1), min(max(j + dj, 0), m - 1))
        self.refresh()
        i, j = self.cursor
        if isinstance(self.parent, ScrollableContainer):  # the cell in view
            self.parent.scroll_to_region(Region(self.LEFT + 2 * j, i + 1, 2, 1),
                                         animate=False, immediate=True)
        self.post_message(self.Moved())

    def action_use(self) -> None:
        self.post_message(self.Use())

    def on_focus(self) -> None:
        self.refresh()

    def on_blur(self) -> None:
        self.refresh()


def _axis(T_days) -> str:
    """Trip-time labels over the columns (each column that has room for its label)."""
    row = [" "] * (2 * len(T_days) + 6)
    last = -10
    for j, T in enumerate(T_days):
        label = f"{T:g}"
        if 2 * j - last >= 2 and 2 * j + len(label) <= len(row):
            row[2 * j:2 * j + len(label)] = label
            last = 2 * j + len(label)
    return "".join(row).rstrip() + "  trip [d] →"


class PorkchopScreen(ViewScreen):
    """The grid's controls on top, the bar and the status line, the map and its cell."""

    HELP = HELP
    BINDINGS = [
        Binding("ctrl+t", "compute", "Compute", id="porkchop-compute",
                tooltip="Solve the grid (Enter in a field does too)"),
        Binding("ctrl+x", "cancel", "Cancel", id="porkchop-cancel", priority=True,
                tooltip="Stop the porkchop under way"),
        Binding("escape", "close", "Back", id="porkchop-close",
                tooltip="Cancel the porkchop under way, else back to the sizing"),
        Binding("u", "use", "Use in mission", id="porkchop-use",
                tooltip="The cell's launch date, trip time, target and kind into the mission"),
    ]
    DEFAULT_CSS = """
    PorkchopScreen #pork-controls { height: auto; padding: 0 1; }
    PorkchopScreen .pork-row { height: 1; }
    PorkchopScreen .pork-row Label { width: auto; padding: 0 1 0 0; color: $text-muted; }
    PorkchopScreen .pork-row Label.-gap { padding: 0 1 0 1; }
    PorkchopScreen .pork-row Label.-first { width: 13; }
    PorkchopScreen .pork-row Select { width: 18; }
    PorkchopScreen .pork-row #pork-kind { width: 14; margin-left: 1; }
    PorkchopScreen .pork-row Input.-date { width: 11; }
    PorkchopScreen .pork-row Input.-number { width: 6; }
    PorkchopScreen #pork-progress { height: 1; padding: 0 1; }
    PorkchopScreen #pork-status { height: auto; padding: 0 1; }
    PorkchopScreen #pork-status.-error { color: $text-error; }
    PorkchopScreen #pork-scroll { height: 1fr; padding: 0 1; overflow-x: auto; }
    PorkchopScreen #pork-cell { height: auto; padding: 0 1; background: $boost; }
    """

    def __init__(self) -> None:
        super().__init__()
        self._request: porkchop.PorkchopRequest | None = None
        self._result = None

    def compose(self) -> ComposeResult:
        view = getattr(self.app, "view", None)
        start = _initial(dict(view.values) if view is not None else {})
        bodies = list(porkchop.bodies())
        yield Header()
        with VerticalScroll(id="pork-controls"):
            with Horizontal(classes="pork-row"):
                yield Label("From")
                yield Select(bodies, value=start["origin"], allow_blank=False, compact=True,
                             id="pork-from")
                yield Label("to", classes="-gap")
                yield Select(bodies, value=start["target"], allow_blank=False, compact=True,
                             id="pork-to")
                yield Select([(k, k) for k in porkchop.KINDS], value=start["kind"],
                             allow_blank=False, compact=True, id="pork-kind")
                yield Label("C₃ [km²/s²]", classes="-gap", markup=False)
                yield OrderedInput(start["c3"], compact=True, id="pork-c3",
                                   classes="-number")
            for row in (_LAUNCH_ROW, _TRIP_ROW):
                with Horizontal(classes="pork-row"):
                    for name, label, css in row:
                        yield Label(label, classes="-first" if name.endswith("from")
                                    else "-gap", markup=False)
                        yield OrderedInput(start[name], compact=True, id=f"pork-{name}",
                                           classes=css)
                    yield Label("days", classes="-gap")
        yield ProgressBar(total=1, show_eta=False, id="pork-progress")
        yield Static("Set the grid and press Enter (or ctrl+t) to compute.", id="pork-status")
        with VerticalScroll(id="pork-scroll"):
            yield PorkchopMap(id="pork-map")
        yield Static("", id="pork-cell")
        yield QuietFooter()

    def on_mount(self) -> None:
        self.sub_title = "Porkchop"
        self.query_one("#pork-from", Select).focus()

    # --- the grid ------------------------------------------------------------------------

    def request(self) -> porkchop.PorkchopRequest:
        """The controls as a request (a LowThrustError names the control that is wrong)."""
        def text(name: str) -> str:
            return self.query_one(f"#pork-{name}", Input).value

        def choice(name: str) -> str:
            return str(self.query_one(f"#pork-{name}", Select).value)

        return porkchop.parse_request(choice("from"), choice("to"), choice("kind"),
                                      text("c3"), *(text(name) for name, _, _ in _INPUTS))

    def say(self, text: str, error: bool = False) -> None:
        status = self.query_one("#pork-status", Static)
        status.update(text)
        status.set_class(error, "-error")

    @on(Input.Submitted)
    def _submitted(self, event: Input.Submitted) -> None:
        event.stop()
        self.action_compute()

    def action_compute(self) -> None:
        try:
            request = self.request()
        except LowThrustError as exc:
            self.say(f"[b]Not computed[/]: {escape(str(exc))}", error=True)
            return
        self.query_one("#pork-progress", ProgressBar).update(total=request.cells, progress=0)
        self.say(f"Solving {request.cells} cells: {escape(schema.choice_label(request.origin))}"
                 f" → {escape(schema.choice_label(request.target))} {request.kind}, "
                 f"C₃ = {request.c3_km2_s2:g} km²/s²… (ctrl+x or Esc cancels)")
        job = runner(self.app).start(self, "porkchop", porkchop.compute, request)
        job.request = request
        self.call_after_refresh(self.refresh_bindings)

    def running(self) -> bool:
        """A porkchop is being solved (and not cancelled)."""
        return runner(self.app).running(self, "porkchop")

    def action_cancel(self) -> None:
        if runner(self.app).cancel(self, "porkchop"):
            self.say("Cancelling the porkchop…")

    def action_close(self) -> None:
        """Esc: cancel the porkchop under way, else back to the sizing view."""
        if self.running():
            self.action_cancel()
        elif hasattr(self.app, "action_show_screen"):     # the app: its sizing view
            self.app.action_show_screen("sizing")
        elif self.is_current and len(self.app.screen_stack) > 1:
            self.dismiss()

    def check_action(self, action: str, parameters) -> bool | None:
        if action == "cancel":
            return self.running()
        if action == "use":
            return self._result is not None
        return True

    def job_progress(self, message: JobProgress) -> None:
        self.query_one("#pork-progress", ProgressBar).update(total=message.total,
                                                             progress=message.done)

    def job_failed(self, message: JobFailed) -> None:
        cancelled = isinstance(message.error, Cancelled)
        why = "cancelled" if cancelled else str(message.error)
        kept = "; the last map stays." if self._result is not None else "."
        self.say(f"[b]Porkchop {escape(why)}[/]{kept}", error=not cancelled)
        self.refresh_bindings()

    def job_done(self, message: JobDone) -> None:
        result, self._request = message.result, message.job.request
        self._result = result
        cells = result.J.size
        self.query_one("#pork-progress", ProgressBar).update(total=cells, progress=cells)
        self.say(f"{escape(result.origin)} → {escape(result.target)} {result.kind}, "
                 f"C₃ = {result.c3_km2_s2:g} km²/s²: {int(result.converged.sum())} of {cells} "
                 f"cells in {result.elapsed_s:.1f} s ({result.workers} process"
                 f"{'es' if result.workers > 1 else ''}). {porkchop.bands_text()}")
        chart = self.query_one("#pork-map", PorkchopMap)
        chart.show(result)
        chart.focus()
        self.refresh_bindings()

    # --- the cell ------------------------------------------------------------------------

    def on_porkchop_map_moved(self, message: PorkchopMap.Moved) -> None:
        chart = self.query_one("#pork-map", PorkchopMap)
        if chart.result is not None:
            line = porkchop.cell_text(chart.result, *chart.cursor)
            self.query_one("#pork-cell", Static).update(f"{escape(line)}   [dim](Enter: use "
                                                        "in mission)[/]")

    def on_porkchop_map_use(self, message: PorkchopMap.Use) -> None:
        self.action_use()

    def action_use(self) -> None:
        """The cell under the cursor into the mission (one edit; the app shows the sizing)."""
        chart = self.query_one("#pork-map", PorkchopMap)
        if self._result is None or self._request is None:
            return
        view = getattr(self.app, "view", None)
        try:
            values = porkchop.use_values(self._request, self._result, *chart.cursor,
                                         dict(view.values) if view is not None else {})
        except LowThrustError as exc:
            self.notify(str(exc), severity="warning")
            return
        self.post_message(UseValues(values))
