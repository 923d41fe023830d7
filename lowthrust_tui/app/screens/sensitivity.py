"""Sensitivity (F10): the CLI's ``lowthrust sweep`` on a screen.

Choose any numeric mission input (from the schema), its range and the number of steps; the
table shows the sizing results (C, μ_w, μ₁, μ_L, m₀, m_L) and J of the chosen system
variation at each value and the plot shows the fractions, C or the masses against it. A
mission flown with real thrusters has no variations: its block is ``thrusters`` (the same
quantities, ΔV in place of J, and the largest payload on the status line: with
``powerplant.power_1au_kw`` the payload against array power). The numbers are
:func:`lowthrust_tui.analysis.sweep_variations` (the engine of ``lowthrust sweep``), the
values are checked as the CLI checks them (:func:`lowthrust_tui.analysis.sweep_values`: the
field's range, a consistent mission). The sweep runs as a job: after
:data:`SHOW_PROGRESS_S` the status line says how far it is, and Esc stops it.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.widgets import DataTable, Input, Label, Select, Static

from lowthrust_tui import schema
from lowthrust_tui.app.jobs import runner
from lowthrust_tui.app.messages import JobDone, JobFailed, JobProgress
from lowthrust_tui.app.screens.base import ViewScreen
from lowthrust_tui.app.widgets.editing import OrderedInput
from lowthrust_tui.app.widgets.footer import QuietFooter
from lowthrust_tui.app.widgets.header import Header
from lowthrust_tui.app.widgets.plot import Line, Mark, StablePlot, draw
from lowthrust_tui.errors import LowThrustError
from lowthrust_tui.quantities import SECTION_TITLES, format_value, quantity

__all__ = ["SensitivityScreen", "numeric_fields"]

#: a sweep taking longer than this [s] shows its progress and can be stopped
SHOW_PROGRESS_S = 0.3
DEFAULT_FIELD = "powerplant.specific_mass_kg_per_kw"
DEFAULT_STEPS = 25
#: the table's columns after the input: (quantity key, format)
COLUMNS = (("C_km_s", ".3f"), ("mu_w", ".5f"), ("mu_1", ".5f"), ("mu_L", ".5f"),
           ("m_0_kg", ",.0f"), ("m_L_kg", ",.0f"))
#: what the plot can show: label -> quantity keys
PLOTS = {"fractions": ("mu_L", "mu_w"), "C": ("C_km_s",), "masses": ("m_0_kg", "m_L_kg")}
PLOT_LABELS = {"fractions": "μ_L, μ_w", "C": "C [km/s]", "masses": "m₀, m_L [kg]"}
#: the table's last column, by block: J, or ΔV for a flown mission (it has no J)
LAST_COLUMN = {"thrusters": ("delta_v_km_s", ".3f")}

HELP = """\
# Sensitivity

Any numeric input of the mission against the sizing results, as `lowthrust sweep` prints
them: choose the **input**, its range (**from**, **to**) and the number of **steps**; the
table gives, for the chosen **variation** (A-D, as the inputs allow), the optimum exhaust
velocity C [km/s], the powerplant fraction μ_w, the terminal fraction μ₁, the net fraction μ_L,
the gross and net masses m₀, m_L [kg] (when a mass is given) and the trajectory
characteristic J [m²/s³]; the plot shows μ_L and μ_w, C or the masses against the input, the
current mission marked ◆. A dash is an infeasible point (e.g. α_w above α_w,max).

A mission flown with real thrusters has no variations: the chooser offers its **flown**
block, the same quantities (C the mean exhaust velocity, μ_w the array and thrusters) with
the ΔV [km/s] in place of J, and the status line gives the largest payload and where. Sweep
the array's power at 1 AU for the payload against array power (each point is flown: a few
seconds each).

The sweep starts on every valid change and runs in the background; a long one shows its
progress and Esc stops it. The range starts at a quarter to three times the current value,
as the command line's. Tab moves between the controls and the table.
"""


@dataclass(frozen=True)
class Swept:
    """A sweep's field ``path``, its ``values`` and {variation: {quantity: array}}."""

    path: str
    values: np.ndarray
    results: dict


def sweep(mission: dict, path: str, values: np.ndarray, progress) -> Swept:
    """Every variation as ``path`` takes ``values`` (in the job's thread)."""
    from lowthrust_tui import analysis

    def point(i: int) -> None:
        progress(i + 1, len(values))

    return Swept(path, values, analysis.sweep_variations(mission, path, values, point))


def numeric_fields() -> list[schema.Field]:
    """The inputs a sweep can vary: every single-number field of the schema."""
    return [f for f in schema.FIELDS if f.kind == "float"]


def field_label(field: schema.Field) -> str:
    """``α_w  powerplant specific mass [kg/kW]`` for the input chooser."""
    unit = f" [{field.unit}]" if field.unit else ""
    symbol = f"{field.symbol}  " if field.symbol else ""
    return f"{symbol}{field.label}{unit}"


def default_range(field: schema.Field, mission: dict) -> tuple[float, float]:
    """A quarter to three times the current value (the CLI's default), inside the range."""
    current = mission.get(field.section, {}).get(field.key, field.default)
    current = float(current) if current else 1.0
    lo, hi = current / 4.0, current * 3.0
    if field.minimum is not None:
        lo = max(lo, field.minimum * (1.0001 if field.min_exclusive else 1.0) or 1e-6)
    if field.maximum is not None:
        hi = min(hi, field.maximum * (0.9999 if field.max_exclusive else 1.0))
    return float(f"{lo:.3g}"), float(f"{hi:.3g}")


class SensitivityScreen(ViewScreen):
    """Controls on top, the table and the plot below, a status line between."""

    HELP = HELP
    BINDINGS = [
        Binding("escape", "cancel", "Cancel", id="sensitivity-cancel",
                tooltip="Stop the sweep under way"),
    ]
    HORIZONTAL_BREAKPOINTS = [(0, "-narrow"), (170, "-wide")]
    DEFAULT_CSS = """
    SensitivityScreen #sens-controls { height: auto; padding: 0 1; }
    SensitivityScreen .sens-row { height: 1; }
    SensitivityScreen .sens-label { width: auto; padding: 0 1 0 0; color: $text-muted; }
    SensitivityScreen #sens-field { width: 1fr; max-width: 64; }
    SensitivityScreen #sens-variation { width: 1fr; max-width: 60; }
    SensitivityScreen #sens-plot-choice { width: 20; }
    SensitivityScreen .sens-number { width: 12; margin-right: 2; }
    SensitivityScreen #sens-steps { width: 6; }
    SensitivityScreen #sens-status { height: 1; padding: 0 1; text-wrap: nowrap;
                                     text-overflow: ellipsis; }
    SensitivityScreen #sens-status.-error { color: $text-error; }
    SensitivityScreen #sens-body { height: 1fr; }
    SensitivityScreen #sens-table { width: 88; height: 1fr; }
    SensitivityScreen #sens-chart { width: 1fr; height: 1fr; }
    SensitivityScreen.-narrow #sens-body { layout: vertical; }
    SensitivityScreen.-narrow #sens-table { width: 100%; }
    """

    def __init__(self) -> None:
        super().__init__()
        self._progress: float | None = None
        self._started = 0.0
        self._result: Swept | None = None
        self._ranged = False
        self._swept_for: tuple | None = None
        self._fields = {f.path: f for f in numeric_fields()}
        #: what the plot shows: {quantity key: (values swept, the quantity there)}
        self.plotted: dict[str, tuple[np.ndarray, np.ndarray]] = {}

    def compose(self) -> ComposeResult:
        yield Header()
        with Vertical(id="sens-controls"):
            with Horizontal(classes="sens-row"):
                yield Label("Input", classes="sens-label")
                yield Select([(field_label(f), f.path) for f in self._fields.values()],
                             value=DEFAULT_FIELD, allow_blank=False, compact=True,
                             id="sens-field")
            with Horizontal(classes="sens-row"):
                yield Label("from", classes="sens-label")
                yield OrderedInput(id="sens-from", compact=True, classes="sens-number")
                yield Label("to", classes="sens-label")
                yield OrderedInput(id="sens-to", compact=True, classes="sens-number")
                yield Label("steps", classes="sens-label")
                yield OrderedInput(str(DEFAULT_STEPS), id="sens-steps", compact=True,
                                   type="integer")
                yield Label(" plot", classes="sens-label")
                yield Select([(label, key) for key, label in PLOT_LABELS.items()],
                             value="fractions", allow_blank=False, compact=True,
                             id="sens-plot-choice")
            with Horizontal(classes="sens-row"):
                yield Label("Variation", classes="sens-label")
                yield Select([(SECTION_TITLES["A"], "A")], value="A", allow_blank=False,
                             compact=True, id="sens-variation")
        yield Static("", id="sens-status")
        with Horizontal(id="sens-body"):
            yield DataTable(id="sens-table", zebra_stripes=True, cursor_type="row")
            yield StablePlot(id="sens-chart")
        yield QuietFooter()

    def on_screen_resume(self) -> None:
        self._mission_changed()

    def view_changed(self, view) -> None:
        if not self._ranged:  # the first view: the default range around its value
            self._ranged = True
            self._set_range(DEFAULT_FIELD)
        self._mission_changed()

    # ------------------------------------------------------------------ inputs
    def _mission(self) -> dict:
        return self.view.shown_mission()

    def _set_range(self, path: str) -> None:
        lo, hi = default_range(self._fields[path], self._mission())
        with self.prevent(Input.Changed):
            self.query_one("#sens-from", Input).value = f"{lo:g}"
            self.query_one("#sens-to", Input).value = f"{hi:g}"

    def _variations(self) -> None:
        """The variation chooser offers the blocks the sweep gives for what the mission
        reports (A-D, or a flown mission's ``thrusters``)."""
        from lowthrust_tui.analysis import SWEEP_BLOCKS

        report = self.view.report or {}
        shown = [v for v in SWEEP_BLOCKS if v in report] or ["A"]
        select = self.query_one("#sens-variation", Select)
        current = select.value if select.value in shown else shown[0]
        options = [(SECTION_TITLES[v], v) for v in shown]
        if [v for _, v in options] != list(getattr(self, "_offered", [])):
            self._offered = shown
            with self.prevent(Select.Changed):
                select.set_options(options)
                select.value = current

    def _mission_changed(self) -> None:
        if not self.is_current or self.view.report is None:
            return
        self._variations()
        self._start()

    @on(Select.Changed, "#sens-field")
    def _field_changed(self, event: Select.Changed) -> None:
        event.stop()
        self._set_range(str(event.value))
        self._start()

    @on(Input.Changed)
    def _number_changed(self, event: Input.Changed) -> None:
        event.stop()
        self._start()

    @on(Select.Changed, "#sens-variation")
    @on(Select.Changed, "#sens-plot-choice")
    def _view_changed(self, event: Select.Changed) -> None:
        event.stop()
        self._show()

    def _request(self) -> tuple[str, list[float]]:
        """The field and its values, checked as ``lowthrust sweep`` checks them."""
        from lowthrust_tui import analysis

        path = str(self.query_one("#sens-field", Select).value)
        texts = {name: self.query_one(f"#sens-{name}", Input).value.strip()
                 for name in ("from", "to", "steps")}
        numbers = {}
        for name, text in texts.items():
            try:
                numbers[name] = schema.parse_number(text)
            except ValueError:
                raise LowThrustError(f"{name}: a number is needed, not {text!r}") from None
        if not numbers["steps"].is_integer():
            raise LowThrustError(f"steps: a whole number is needed, not {texts['steps']!r}")
        return path, analysis.sweep_values(self._fields[path], self._mission(),
                                           start=numbers["from"], stop=numbers["to"],
                                           steps=int(numbers["steps"]))

    # ------------------------------------------------------------------ sweeping
    def _start(self) -> None:
        status = self.query_one("#sens-status", Static)
        try:
            path, values = self._request()
        except LowThrustError as error:
            status.update(f"Not swept: {error}")
            status.add_class("-error")
            return
        status.remove_class("-error")
        key = (path, tuple(values), id(self.view.report))
        if key == self._swept_for:
            return
        self._swept_for = key
        self._progress = 0.0
        self._started = time.monotonic()
        status.update("")
        self.set_timer(SHOW_PROGRESS_S, self._show_progress)
        self.refresh_bindings()
        runner(self.app).start(self, "sweep", sweep, self._mission(), path,
                            np.asarray(values, dtype=float))

    def _show_progress(self) -> None:
        if self._progress is not None and self.is_attached:
            self.query_one("#sens-status", Static).update(
                f"Sweeping… {100 * self._progress:.0f} % (Esc stops)")

    def job_progress(self, message: JobProgress) -> None:
        if self._progress is not None:
            self._progress = message.done / max(message.total, 1)
            if time.monotonic() - self._started >= SHOW_PROGRESS_S:
                self._show_progress()

    def job_done(self, message: JobDone) -> None:
        self._progress = None
        self.refresh_bindings()
        self._result = message.result
        self._show()

    def job_failed(self, message: JobFailed) -> None:
        self._progress = None
        self.refresh_bindings()
        self.query_one("#sens-status", Static).update(f"Not swept: {message.error}")

    def check_action(self, action: str, parameters) -> bool | None:
        if action == "cancel":
            return self._progress is not None
        return True

    def action_cancel(self) -> None:
        """Esc: stop the sweep; the last table and plot stay."""
        runner(self.app).stop(self, "sweep")
        self._progress = None
        self._swept_for = None
        self.query_one("#sens-status", Static).update(
            "Sweep stopped (change an input to sweep again)")
        self.refresh_bindings()

    # ------------------------------------------------------------------ showing
    def _show(self) -> None:
        result = self._result
        if result is None:
            return
        field = self._fields[result.path]
        variation = str(self.query_one("#sens-variation", Select).value)
        block = result.results.get(variation, {})
        last, last_format = LAST_COLUMN.get(variation, ("J", ".4f"))
        source = result.results.get("trajectory", {}) if last == "J" else block
        last_values = source.get(last, np.full(result.values.shape, np.nan))
        table = self.query_one("#sens-table", DataTable)
        table.clear(columns=True)
        head = f"{field.symbol or field.key}" + (f" [{field.unit}]" if field.unit else "")
        table.add_column(Text(head), key="x")
        for key in (*(k for k, _ in COLUMNS), last):
            q = quantity(variation, key)
            table.add_column(Text(q.symbol + (f" [{q.unit}]" if q.unit else ""),
                                  justify="right"), key=key)
        for i, x in enumerate(result.values):
            cells = [Text(f"{x:.6g}", justify="right")]
            for key, fmt in COLUMNS:
                values = block.get(key)
                cells.append(Text(format_value(values[i] if values is not None else None, fmt),
                                  justify="right"))
            cells.append(Text(format_value(last_values[i], last_format), justify="right"))
            table.add_row(*cells)
        self._plot(field, variation, result, block)
        self.query_one("#sens-status", Static).update(self._summary(field, variation, result))

    @staticmethod
    def _summary(field, variation: str, result: Swept) -> str:
        """The status line: how many points are feasible, over what range; for a flown
        mission its largest payload and where (:func:`lowthrust_tui.analysis.sweep_optimum`,
        as ``lowthrust sweep`` prints it)."""
        from lowthrust_tui import analysis

        block = result.results.get(variation, {})
        feasible = int(np.isfinite(block.get("mu_L", np.array([np.nan]))).sum())
        unit = f" {field.unit}" if field.unit else ""
        name = field.symbol or field.key
        what = "Flown with real thrusters" if variation == "thrusters" else \
            f"Variation {variation}"
        text = (f"{what}: {feasible} of {len(result.values)} points feasible ({name} = "
                f"{result.values[0]:g}…{result.values[-1]:g}{unit}; — = infeasible)")
        best = analysis.sweep_optimum(result.values, result.results) \
            if variation == "thrusters" else None
        if best and np.isfinite(best["m_L_kg"]):
            text += (f"; largest payload m_L = {best['m_L_kg']:,.1f} kg at {name} = "
                     f"{best['value']:.4g}{unit}")
        return text

    def _plot(self, field, variation: str, result: Swept, block: dict) -> None:
        choice = str(self.query_one("#sens-plot-choice", Select).value)
        report = self.view.report or {}
        here = report.get("mission", {}).get(field.path)
        point = report.get(variation, {})
        items: list = []
        self.plotted = {}
        nan = np.full(result.values.shape, np.nan)  # a block the sweep did not give: no line
        for key in PLOTS.get(choice, PLOTS["fractions"]):
            self.plotted[key] = (result.values, np.asarray(block.get(key, nan), dtype=float))
            items.append(Line(quantity(variation, key).symbol, *self.plotted[key]))
            items.append(Mark(here, point.get(key), marker="◆"))
        xlabel = f"{field.symbol or field.key}" + (f" [{field.unit}]" if field.unit else "")
        which = "flown" if variation == "thrusters" else variation
        draw(self.query_one("#sens-chart", StablePlot), items, xlabel=xlabel,
             title=f"{PLOT_LABELS[choice]} vs {field.symbol or field.label} ({which})")
