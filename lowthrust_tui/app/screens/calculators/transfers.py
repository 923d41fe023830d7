"""Transfers: computed minimum-J heliocentric transfers, a Table IV-1 column for any target.

Origin, target (a planet or a circular orbit in AU), kind, thrust and a range of trip times
in (:class:`~lowthrust_tui.calculators.transfer_sweep.SweepRequest`); Sweep (ctrl+t) runs
:func:`lowthrust_tui.calculators.transfer_sweep.compute` as a job (progress bar, ctrl+x or
Esc cancels within a point, the app stays responsive) and shows J against T (log-log) with
Table IV-1's fit overlaid where it has one, the power-law fit of the sweep with its largest
error, one row per trip time, and the trajectory of the chosen point in the ecliptic plane
with both orbits (equal scale). "Use fit" / "Use computed" put the result into the sizing
form (the fit constants, or ``source = "computed"``). The companion report's coast-linked
transfer and transition region are calculators of their own (8 and 9 on the hub).

The form's own inputs are kept while the app runs (:func:`~.inputs.kept_inputs`); origin,
target, kind and r_T come from the mission.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.markup import escape
from textual.widgets import Button, Input, Label, ProgressBar, Select, Static

from lowthrust_tui import schema
from lowthrust_tui.app.jobs import runner
from lowthrust_tui.app.messages import JobDone, JobFailed, JobProgress, UseValues
from lowthrust_tui.app.screens.base import ViewScreen
from lowthrust_tui.app.screens.calculators.inputs import kept_inputs
from lowthrust_tui.app.widgets.editing import OrderedInput
from lowthrust_tui.app.widgets.footer import QuietFooter
from lowthrust_tui.app.widgets.header import Header
from lowthrust_tui.app.widgets.plot import Line, Mark, StablePlot, draw
from lowthrust_tui.calculators import planet_choices, transfer_sweep
from lowthrust_tui.calculators.transfer_sweep import SweepRequest, parse_case, parse_request
from lowthrust_tui.jobs import Cancelled

__all__ = ["SCREEN_INFO", "SweepRequest", "TransfersScreen", "parse_request"]

SCREEN_INFO = {
    "name": "transfers",
    "title": "Transfers",
    "key": "7",  # its digit on the calculators hub (F8)
    "help": "Computed minimum-J heliocentric transfers between circular orbits for any "
            "target: J against T beside Table IV-1's fit, the power-law fit for a mission "
            "file, the trajectory drawn; 'use in mission' sends it to the sizing form.",
}

HELP = """\
## Transfers

A sweep over trip times T_H of minimum-J heliocentric transfers between coplanar circular
orbits (free phase, the optimum central angle, as Table IV-1 assumes).

* **variable thrust**: power-limited, acceleration unbounded, J = ∫a² dt, T_HP = T_H.
* **constant thrust**: thrust on/off with optimum coast, sized at α_w = 5 kg/kW, d = 20 km/s
  as Table IV-1 was.

The left plot is J_H [m²/s³] against T_H [days] on log-log axes, with Table IV-1's fit
(dashed range) where the handbook has the target and mode. The right plot is the chosen
point's path (●) in the ecliptic plane with the departure and target orbits, equal scale;
**[** and **]** step through the points. **ctrl+t** (or Sweep) runs, **ctrl+x** cancels.
**Use fit** puts Ĵ_H, T̂_H, m_H, T̂_HP, m_HP (and the sweep's target, kind and thrust) into
the mission's [heliocentric] section; **Use computed** sets source = "computed" with the
target, kind and thrust shown in the form (the split then solves and caches the curve
itself).

The coast-linked transfer (Auelmann & Lane, Section 2) and the transition region on arrival
(Section 5) are calculators of their own: 8 and 9 on the calculators screen (F8).

The form's inputs are kept while the app runs; origin, target, kind and r_T come from the
mission each time the screen opens.
"""

_ORIGINS = tuple((label, name) for name, label in planet_choices())
_TARGETS = _ORIGINS + (("Circular orbit (AU)", "orbit"),)
#: inputs the mission sets each time the screen opens (not kept)
_FROM_MISSION = frozenset({"transfers-origin", "transfers-target", "transfers-radius",
                           "transfers-kind", "transfers-thrust"})


class TransfersScreen(ViewScreen):
    """Form and sweep on the left, J(T) and the trajectory on the right."""

    HELP = HELP
    BINDINGS = [
        Binding("ctrl+t", "run", "Sweep", tooltip="Run the sweep", id="transfers-run"),
        # priority over the inputs' cut, only while a sweep runs (check_action)
        Binding("ctrl+x", "cancel", "Cancel", tooltip="Cancel the sweep", priority=True,
                id="transfers-cancel"),
        Binding("escape", "close", "Back", tooltip="Cancel what runs, else close",
                id="transfers-close"),
        Binding("left_square_bracket", "step(-1)", "Prev point", show=False),
        Binding("right_square_bracket", "step(1)", "Next point", show=False),
    ]
    DEFAULT_CSS = """
    TransfersScreen #transfers-body { height: 1fr; }
    TransfersScreen #transfers-left { width: 48; min-width: 38; }
    TransfersScreen .transfers-row { height: 1; margin: 0 0 1 0; }
    TransfersScreen .transfers-row Label { width: 12; padding: 0 1 0 1; }
    TransfersScreen .transfers-row Input, TransfersScreen .transfers-row Select { width: 1fr; }
    TransfersScreen .transfers-buttons { height: 1; margin: 0 0 1 1; }
    TransfersScreen .transfers-buttons Button { min-width: 8; width: 1fr; margin: 0 1 0 0; }
    TransfersScreen #transfers-progress { height: 1; margin: 0 1; }
    TransfersScreen #transfers-status { height: auto; padding: 0 1; }
    TransfersScreen #transfers-table { height: auto; padding: 0 1; }
    TransfersScreen #transfers-plots { width: 1fr; }
    TransfersScreen #transfers-plot-J { height: 1fr; min-height: 8; }
    TransfersScreen #transfers-plot-path { height: 1fr; min-height: 8; }
    TransfersScreen.-narrow #transfers-left { width: 40; }
    """

    def __init__(self) -> None:
        super().__init__()
        self._table = None
        self._request: SweepRequest | None = None
        self._point = 0
        self._kept: dict = {}
        self._sized_by = "the mission's"  # whose αw and d a constant-thrust sweep is at

    # --- layout --------------------------------------------------------------------------

    def _opening_case(self) -> tuple[dict, str, str, float, float]:
        """(mission values, origin, target, T from, T to) the screen opens on: the
        mission's case, the T range around its own T_H unless one was
        typed for this same case (kept), else the target's."""
        view = getattr(self.app, "view", None)
        mission = dict(view.values) if view is not None else {}
        origin = mission.get("departure.planet", "earth")
        target = mission.get("mission.target", "mars")
        if target == origin:
            target = "mars" if origin != "mars" else "earth"
        self._kept = kept = kept_inputs(self.app, SCREEN_INFO["name"])
        around = self._mission_T_H(target)
        days_for = (target, None if around is None else round(around))
        if kept.get("days-for") != days_for:  # typed for another case: the defaults
            for key in ("transfers-from", "transfers-to"):
                kept.pop(key, None)
        kept["days-for"] = days_for
        self._days_target = target
        lo, hi = self._days_for(target)
        return mission, origin, target, lo, hi

    def _mission_T_H(self, target: str) -> float | None:
        """The heliocentric time [days] of the mission's results when they are for this
        target (None otherwise, or when there are none)."""
        view = getattr(self.app, "view", None)
        report = (view.report if view is not None else None) or {}
        echo = report.get("mission") or {}
        T_H = (report.get("trajectory") or {}).get("T_H_days")
        if echo.get("mission.target") != target or not isinstance(T_H, int | float):
            return None
        return float(T_H) if math.isfinite(T_H) and T_H > 0 else None

    def _days_for(self, target: str) -> tuple[float, float]:
        """The default range for ``target``: around the mission's T_H, else the target's."""
        around = self._mission_T_H(target)
        return transfer_sweep.default_days(target) if around is None else \
            transfer_sweep.days_around(around)

    def compose(self) -> ComposeResult:
        mission, origin, target, lo, hi = self._opening_case()
        kept = self._kept

        def text(wid: str, default: str) -> str:
            value = kept.get(f"transfers-{wid}")
            return value if isinstance(value, str) else default

        def cell(wid: str, value: str) -> OrderedInput:  # keys in the order typed
            return OrderedInput(value, compact=True, id=f"transfers-{wid}")

        thrusts = (("Variable", "variable"), ("Constant", "constant"))
        yield Header()
        with Horizontal(id="transfers-body"):
            with VerticalScroll(id="transfers-left"):
                yield from self._row("Origin", Select(_ORIGINS, value=origin, allow_blank=False,
                                                      compact=True, id="transfers-origin"))
                yield from self._row("Target", Select(_TARGETS, value=target, allow_blank=False,
                                                      compact=True, id="transfers-target"))
                yield from self._row("r_T  AU", cell("radius", str(
                    mission.get("mission.target_radius_au") or 2.8)))
                yield from self._row("Kind", Select(
                    (("Rendezvous", "rendezvous"), ("Flyby", "flyby")), allow_blank=False,
                    value=mission.get("mission.heliocentric", "rendezvous"),
                    compact=True, id="transfers-kind"))
                yield from self._row("Thrust", Select(  # the mission's
                    thrusts, value=mission.get("heliocentric.thrust") or schema.FIELDS_BY_PATH[
                        "heliocentric.thrust"].default,
                    allow_blank=False, compact=True, id="transfers-thrust"))
                yield from self._row("T from  d", cell("from", text("from", f"{lo:g}")))
                yield from self._row("T to  d", cell("to", text("to", f"{hi:g}")))
                yield from self._row("Points", cell("points", text("points", "12")))
                with Horizontal(classes="transfers-buttons"):
                    yield Button("Sweep", id="transfers-go", variant="primary", compact=True)
                    yield Button("Cancel", id="transfers-stop", disabled=True, compact=True)
                with Horizontal(classes="transfers-buttons"):
                    yield Button("Use fit", id="transfers-use-fit", disabled=True, compact=True)
                    yield Button("Use computed", id="transfers-use-computed", compact=True)
                yield ProgressBar(total=1, show_eta=False, id="transfers-progress")
                yield Static("Set the case and press Sweep (ctrl+t).", id="transfers-status")
                yield Static("", id="transfers-table")
            with Vertical(id="transfers-plots"):
                yield StablePlot(id="transfers-plot-J")
                yield StablePlot(id="transfers-plot-path")
        yield QuietFooter()

    @staticmethod
    def _row(text: str, widget) -> ComposeResult:
        with Horizontal(classes="transfers-row"):
            yield Label(text)
            yield widget

    def on_mount(self) -> None:
        self.sub_title = "Transfers"
        self._radius_shown()
        self._draw()

    def on_resize(self, event) -> None:
        self.set_class(event.size.width < 100, "-narrow")
        self.call_after_refresh(self._show_table)  # the pane's new width
        self._draw()

    # --- the form ------------------------------------------------------------------------

    def _value(self, wid: str):
        widget = self.query_one(f"#transfers-{wid}")
        return widget.value

    def _radius_shown(self) -> None:
        self.query_one("#transfers-radius").parent.display = self._value("target") == "orbit"

    @on(Input.Changed)
    @on(Select.Changed)
    def _keep(self, event) -> None:
        """Keep what was typed or chosen (the mission's own fields excepted)."""
        wid = event.control.id or ""
        if wid.startswith("transfers-") and wid not in _FROM_MISSION:
            self._kept[wid] = event.value

    @on(Select.Changed, "#transfers-target")
    def _target_changed(self, event: Select.Changed) -> None:
        self._radius_shown()
        if event.value == self._days_target:  # the opening value: keep the kept T range
            return
        self._days_target = event.value
        self._kept["days-for"] = (event.value, None)
        if isinstance(event.value, str) and event.value != "orbit":
            lo, hi = self._days_for(event.value)  # the mission's own range when back on it
            self.query_one("#transfers-from", Input).value = f"{lo:g}"
            self.query_one("#transfers-to", Input).value = f"{hi:g}"

    def request(self) -> SweepRequest:
        """The form as a :class:`SweepRequest` (a LowThrustError says why not); constant
        thrust sized at the mission's αw and d, as its computed curve is."""
        request = parse_request(*(self._value(k) for k in (
            "origin", "target", "radius", "kind", "thrust", "from", "to", "points")))
        if request.thrust != "constant":
            return request
        view = getattr(self.app, "view", None)
        alpha_w, d, self._sized_by = transfer_sweep.mission_sizing(
            view.values if view is not None else {})
        return replace(request, alpha_w=alpha_w, d=d)

    def _case_words(self, req: SweepRequest, bold: bool = False) -> str:
        """``Earth → Mars rendezvous, constant thrust sized at ...`` (markup escaped; the
        bodies in bold with ``bold``)."""
        bodies = f"{escape(req.origin_name)} → {escape(req.target_name)}"
        words = f"{f'[b]{bodies}[/]' if bold else bodies} {req.kind}, {req.thrust} thrust"
        if req.thrust == "constant":
            words += (f" sized at α_w = {req.alpha_w:g} kg/kW, d = {req.d:.4g} km/s "
                      f"({self._sized_by})")
        return words

    def say(self, text: str) -> None:
        self.query_one("#transfers-status", Static).update(text)

    # --- the sweep -----------------------------------------------------------------------

    @on(Button.Pressed, "#transfers-go")
    def action_run(self) -> None:
        try:
            request = self.request()
        except ValueError as exc:
            self.say(f"[b]Refused[/]: {escape(str(exc))}")
            return
        bar = self.query_one("#transfers-progress", ProgressBar)
        bar.update(total=len(request.T_days), progress=0)
        self.query_one("#transfers-stop", Button).disabled = False
        self.say(f"Sweeping {len(request.T_days)} trip times: {self._case_words(request)}…")
        job = runner(self.app).start(self, "transfers", transfer_sweep.compute, request)
        job.request = request  # a running sweep of this screen is superseded
        self.call_after_refresh(self.refresh_bindings)

    @on(Button.Pressed, "#transfers-stop")
    def action_cancel(self) -> None:
        if runner(self.app).cancel(self, "transfers"):
            self.say("Cancelling the sweep…")

    def on_descendant_focus(self, event) -> None:
        if isinstance(event.widget, Input):  # what Esc puts back (as the calculators do)
            self._entered = (event.widget, event.widget.value)

    def action_close(self) -> None:
        """Esc: put back the text a cell held on arrival when it was edited; else cancel a
        sweep under way; else back to the calculators."""
        cell, text = getattr(self, "_entered", (None, None))
        if cell is not None and self.app.focused is cell and cell.value != text:
            cell.value = text
            return
        if self.sweeping():
            self.action_cancel()
        elif self.is_current and len(self.app.screen_stack) > 1:
            self.dismiss()

    def sweeping(self) -> bool:
        """A sweep is running (and not cancelled)."""
        return runner(self.app).running(self, "transfers")

    def check_action(self, action: str, parameters) -> bool | None:
        if action == "cancel":
            return self.sweeping()
        return True

    def job_progress(self, message: JobProgress) -> None:
        self.query_one("#transfers-progress", ProgressBar).update(
            total=message.total, progress=message.done)

    def job_failed(self, message: JobFailed) -> None:
        why = "cancelled" if isinstance(message.error, Cancelled) else str(message.error)
        self._ended()
        self.say(f"[b]Sweep {escape(why)}[/]"
                 + ("; the last results stay." if self._table is not None else "."))

    def job_done(self, message: JobDone) -> None:
        self._ended()
        done = len(message.job.request.T_days)
        self.query_one("#transfers-progress", ProgressBar).update(total=done, progress=done)
        self._table, self._request = message.result, message.job.request
        good = np.flatnonzero(np.asarray(self._table.converged))
        self._point = int(good[len(good) // 2]) if good.size else 0
        self.query_one("#transfers-use-fit", Button).disabled = not transfer_sweep.fit_ok(
            self._table.fit)
        self._show()

    def _ended(self) -> None:
        self.query_one("#transfers-stop", Button).disabled = True
        self.call_after_refresh(self.refresh_bindings)

    def action_step(self, step: int) -> None:
        if self._table is not None:
            self._point = (self._point + step) % len(self._table.T_days)
            self._show()

    # --- results -------------------------------------------------------------------------

    def _show(self) -> None:
        t, req = self._table, self._request
        fit = t.fit
        n_ok = int(np.count_nonzero(t.converged))
        lines = [f"{self._case_words(req, bold=True)}: {n_ok} of {len(t.T_days)} converged"]
        if transfer_sweep.fit_ok(fit):
            lines.append(f"fit Ĵ_H = {fit.J_ref:.5g} m²/s³, T̂_H = {fit.T_ref_days:.5g} d, "
                         f"m_H = {fit.m:.5f}; T̂_HP = {fit.Tp_ref_days:.5g} d, "
                         f"m_HP = {fit.m_p:.5f}; max error J {100 * fit.max_err_J:.2f} %, "
                         f"T_HP {100 * fit.max_err_Tp:.2f} %")
        else:
            lines.append(f"no fit: {escape(getattr(fit, 'reason', '') or 'too few points')}")
        self.say("\n".join(lines))
        self._show_table()
        self._draw()

    def _show_table(self) -> None:
        """One row per trip time, as wide as the pane allows: 41 cells (every column),
        else without the departure phase φ (θ wrapped at 120 columns)."""
        t = self._table
        if t is None:
            return
        table = self.query_one("#transfers-table", Static)
        width = table.content_region.width or 44
        phase = width >= 41
        rows = ["[b]  T_H d  J m²/s³ T_HP d V∞ km/s" + ("   φ°" if phase else "") + "   θ°[/]"]
        for i, row in enumerate(t.rows):  # one row of the sweep each
            mark = "●" if i == self._point else " "
            T = row["T_days"]
            if row["converged"]:
                rows.append(f"{mark}{T:6.0f} {row['J']:8.4g} {row['T_powered_days']:6.0f} "
                            f"{row['v_inf_km_s']:7.3f}"
                            + (f" {row['phase_deg']:4.0f}" if phase else "")
                            + f" {row['transfer_angle_deg']:4.0f}")
            else:
                rows.append(f"{mark}{T:6.0f}  — {escape(str(row['reason']))[:width - 10]}")
        rows.append("[dim]" + ("φ departure phase, " if phase else "")
                    + "θ transfer angle\n[ ] step ●[/]")
        table.update("\n".join(rows))

    def _draw(self) -> None:
        """J_H against T_H (log-log, round ticks): the computed sweep, the point shown and,
        where it has the case, Table IV-1's fit; then the path."""
        data = transfer_sweep.J_plot(self._table, self._request, self._point)
        #: what the J plot shows (for tests and help)
        self.series: list[str] = list(data["series"])
        items: list[Line | Mark] = [Line(label, x, y)
                                    for label, (x, y) in data["series"].items()]
        if data["point"] is not None:
            # the point shown, beside the computed curve (its colour)
            items.insert(1, Mark(*data["point"]))
        logs = self._table is not None
        draw(self.query_one("#transfers-plot-J", StablePlot), items,
             title="J_H against T_H (log-log)", xlabel="T_H [days]", ylabel="J_H [m²/s³]",
             xlog=logs, ylog=logs)
        self._draw_path()

    def _draw_path(self) -> None:
        """The transfer in the ecliptic plane at equal scale, with both circular orbits."""
        data = transfer_sweep.path_plot(self._table, self._point)
        items: list[Line | Mark] = [Line(label, x, y)
                                    for label, (x, y) in data["orbits"].items()]
        if data["path"] is not None:
            items.append(Line(*data["path"]))
            items.append(Mark(*data["end"]))
        if self._table is not None:
            items.append(Mark(0.0, 0.0, "Sun", marker="☉"))
        draw(self.query_one("#transfers-plot-path", StablePlot), items,
             title="path in the ecliptic plane (equal scale)", xlabel="x [AU]",
             ylabel="y [AU]", equal=True)

    # --- into the mission ----------------------------------------------------------------

    @on(Button.Pressed, "#transfers-use-fit")
    def use_fit(self) -> None:
        """The sweep's fit into the mission (one edit, undone whole by ctrl+z)."""
        if self._table is None or not transfer_sweep.fit_ok(self._table.fit):
            self.say("No fit to use yet: run a sweep with at least two converged points.")
            return
        self.app.post_message(UseValues(transfer_sweep.fit_values(self._table,
                                                                  self._request)))

    @on(Button.Pressed, "#transfers-use-computed")
    def use_computed(self) -> None:
        """``source = "computed"`` with the form's case as it is now (origin, target, kind
        and thrust, as the form shows them, not those of the last sweep) into the mission
        (one edit); the mission solves it itself."""
        try:
            req = parse_case(*(self._value(k) for k in (
                "origin", "target", "radius", "kind", "thrust")))
        except ValueError as exc:
            self.say(f"[b]Refused[/]: {escape(str(exc))}")
            return
        self.app.post_message(UseValues(transfer_sweep.computed_values(req)))
