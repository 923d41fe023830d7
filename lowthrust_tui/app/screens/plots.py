"""Plots: μL, μw and optimum C against αw (Figs. VI-3, VI-4) and against mission duration.

The curves come from :func:`lowthrust_tui.analysis.sweep` in a thread worker, for the
current mission, with the current point marked; they are redrawn when the mission changes
(on returning to this view) and follow the app's theme. textual-plotext is imported only
when this view is first shown.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from textual import work
from textual.app import ComposeResult
from textual.containers import Grid
from textual.message import Message
from textual.screen import Screen
from textual.widgets import Header, Static
from textual_plotext import PlotextPlot

from lowthrust_tui import schema
from lowthrust_tui.app import bridge
from lowthrust_tui.app.widgets.footer import QuietFooter
from lowthrust_tui.app.widgets.plot import StablePlot

HELP = """\
## Plots

For the current mission (variation A, the given αw):

* **Fig. VI-3 manner**: payload fraction μL and powerplant fraction μw against the
  powerplant specific mass αw, from small αw up to αw,max where the best payload vanishes.
* **Fig. VI-4 manner**: the optimum exhaust velocity C [km/s] against αw.
* The same three against the mission duration T (the time split re-optimised at each T).

The current mission is marked ◆. The curves follow edits made on the sizing screen
(recomputed when this view is shown) and the theme.
"""

ALPHA = "powerplant.specific_mass_kg_per_kw"
DURATION = "mission.duration_days"
POINTS = 48


@dataclass
class SweepDone(Message):
    """Curves for request ``seq``: {path: (x, {quantity: y})}."""

    seq: int
    curves: dict


def alpha_values(report: dict, alpha_w: float) -> np.ndarray:
    """αw from a small value to αw,max (or past the current point)."""
    top = report.get("A", {}).get("alpha_w_max")
    top = float(top) if top is not None and math.isfinite(top) else 2.0 * alpha_w
    top = max(top, 1.1 * alpha_w)
    field = schema.FIELDS_BY_PATH[ALPHA]
    top = min(top, field.maximum)
    return np.linspace(top / POINTS, top, POINTS)


def duration_values(duration: float) -> np.ndarray:
    field = schema.FIELDS_BY_PATH[DURATION]
    return np.geomspace(max(duration / 2.5, 1.0), min(duration * 2.5, field.maximum), POINTS)


class PlotsScreen(Screen):
    """Four plots in a grid and a status line."""

    HELP = HELP

    def __init__(self) -> None:
        super().__init__()
        self._seq = 0
        self._drawn_for = None
        self._curves: dict | None = None

    def compose(self) -> ComposeResult:
        yield Header()
        yield Static("", id="plots-status")
        with Grid(id="plots-grid"):
            yield StablePlot(id="plot-alpha-mu")
            yield StablePlot(id="plot-alpha-C")
            yield StablePlot(id="plot-duration-mu")
            yield StablePlot(id="plot-duration-C")
        yield QuietFooter()

    def on_mount(self) -> None:
        self.watch(self.app, "revision", self._maybe_update, init=False)
        self.app.theme_changed_signal.subscribe(self, lambda _theme: self._draw())
        self._maybe_update()

    def on_screen_resume(self) -> None:
        self._maybe_update()

    def _maybe_update(self, *_):
        app = self.app
        report = app.session.report
        if report is None or not self.is_current:
            return
        stale = f" — STALE: {app.stale_why()}" if app.stale else ""
        if report is self._drawn_for:
            self._status(stale)
            return
        self._drawn_for = report
        self._status(" — computing…" + stale)
        self._seq += 1
        mission = app.session.shown_mission()  # what the results panel shows
        alpha_w = float(mission["powerplant"][ALPHA.split(".")[1]])
        duration = float(mission["mission"]["duration_days"])
        self._sweep(self._seq, mission, alpha_values(report, alpha_w),
                    duration_values(duration))

    def _status(self, extra: str = "") -> None:
        name = self.app.report.get("mission", {}).get("name", "") if self.app.report else ""
        self.query_one("#plots-status", Static).update(f"Variation A for {name}{extra}")

    @work(thread=True, exclusive=True, group="sweep")
    def _sweep(self, seq: int, mission: dict, alphas, durations) -> None:
        curves = {}
        for path, values in ((ALPHA, alphas), (DURATION, durations)):
            try:
                curves[path] = (values, bridge.sweep(mission, path, values))
            except bridge.MissionProblem:
                curves[path] = (values, {})
        self.post_message(SweepDone(seq, curves))

    def on_sweep_done(self, message: SweepDone) -> None:
        if message.seq != self._seq:
            return
        self._curves = message.curves
        self._draw()
        self._status(f" — STALE: {self.app.stale_why()}" if self.app.stale else "")

    def _draw(self) -> None:
        if self._curves is None or self._drawn_for is None:
            return
        report = self._drawn_for
        point = report.get("A", {})
        echo = report.get("mission", {})
        here = {ALPHA: echo.get(ALPHA), DURATION: echo.get(DURATION)}
        labels = {ALPHA: "αw [kg/kW]", DURATION: "T [days]"}
        for path, name in ((ALPHA, "alpha"), (DURATION, "duration")):
            x, ys = self._curves.get(path, (np.array([]), {}))
            self._plot(f"#plot-{name}-mu", x, ys, ("mu_L", "mu_w"), labels[path], here[path],
                       point, "μL, μw vs " + labels[path].split()[0]
                       + (" (Fig. VI-3)" if path == ALPHA else ""))
            self._plot(f"#plot-{name}-C", x, ys, ("C_km_s",), labels[path], here[path],
                       point, "optimum C [km/s] vs " + labels[path].split()[0]
                       + (" (Fig. VI-4)" if path == ALPHA else ""))

    def _plot(self, selector, x, ys, keys, xlabel, x0, point, title) -> None:
        widget = self.query_one(selector, PlotextPlot)
        plt = widget.plt
        plt.clear_data()
        plt.clear_figure()
        plt.title(title)
        plt.xlabel(xlabel)
        for key in keys:
            y = np.asarray(ys.get(key, []), dtype=float)
            good = np.isfinite(y)
            if good.any():
                symbol = bridge.quantity("A", key)[0]
                plt.plot(np.asarray(x)[good].tolist(), y[good].tolist(), label=symbol,
                         marker="braille")
            value = point.get(key)
            if x0 is not None and value is not None and math.isfinite(value):
                plt.scatter([float(x0)], [float(value)], marker="◆")
        widget.refresh()
