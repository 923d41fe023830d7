"""The Transfers tool, three calculators: the sweep (progress, cancel, plots, use in
mission), the coast-linked transfer and the transition region."""

from __future__ import annotations

import threading
import time
from types import SimpleNamespace

import numpy as np
import pytest
from textual.widgets import Input, ProgressBar, Static

from lowthrust_tui import calculators, computed
from lowthrust_tui.app import LowThrustApp
from lowthrust_tui.app.jobs import runner
from lowthrust_tui.app.screens.calculators import CALCULATORS
from lowthrust_tui.app.screens.calculators.coast_linked import CoastLinkedScreen
from lowthrust_tui.app.screens.calculators.transfers import TransfersScreen, parse_request
from lowthrust_tui.app.screens.calculators.transition import TransitionScreen
from lowthrust_tui.engine import transfers

from .conftest import SATURN, SIZE, pilot_test, settle
from .harness import type_into


def fake_table(delay=0.0, started: threading.Event | None = None):
    """A deterministic stand-in for heliocentric_table (J ∝ T^-2, a half-turn path): each
    point reported through ``on_result`` as the real sweep does."""
    def table(origin, target, kind, T_days, thrust="variable", *, progress=None,
              on_result=None, **_):
        T = np.asarray(T_days, dtype=float)
        r0, r1 = transfers.resolve_radius_au(origin), transfers.resolve_radius_au(target)
        J = 10.0 * (T / 300.0) ** -2.0
        for i in range(T.size):
            if started is not None:
                started.set()
            time.sleep(delay)
            s = np.linspace(0.0, 1.0, 50)
            res = SimpleNamespace(T_days=T[i], J=J[i], T_powered_days=T[i], v_inf_km_s=0.0,
                                  phase_deg=40.0, transfer_angle_deg=180.0, miss_km=1.0,
                                  miss_m_s=0.0, converged=True, reason="",
                                  r_au=r0 + (r1 - r0) * s, theta_rad=np.pi * s)
            if on_result is not None:
                on_result(i + 1, T.size, res)
            if progress is not None:
                progress(i + 1, T.size)
        return SimpleNamespace(T_days=T, J=J, T_powered_days=T.copy(),
                               v_inf_km_s=np.zeros_like(T), converged=np.ones(T.shape, bool),
                               reason=("",) * T.size)
    return table


@pytest.fixture
def cache(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    computed.clear_memory_cache()
    yield
    computed.clear_memory_cache()


async def open_transfers(pilot):
    await settle(pilot)
    await pilot.press("f8")
    await pilot.pause()
    await pilot.press("7")
    await pilot.pause()
    assert isinstance(pilot.app.screen, TransfersScreen)
    return pilot.app.screen


async def set_inputs(pilot, **values):
    screen = pilot.app.screen
    for key, value in values.items():
        widget = screen.query_one(f"#transfers-{key}")
        widget.value = value
    await pilot.pause()


async def wait_sweep(pilot, timeout=120.0):
    screen = pilot.app.screen
    start = time.monotonic()
    while time.monotonic() - start < timeout:
        await pilot.pause(0.05)
        if not any(w.group == "job-transfers" and not w.is_finished
                   for w in pilot.app.workers):
            break
    await pilot.pause()
    return str(screen.query_one("#transfers-status", Static).render())


def test_parse_request_refuses_with_one_line():
    for args, words in ((("earth", "mars", "", "rendezvous", "variable", "300", "200", "5"),
                         "above from"),
                        (("earth", "earth", "", "rendezvous", "variable", "200", "300", "5"),
                         "the target is the origin"),
                        (("earth", "orbit", "0", "flyby", "variable", "200", "300", "5"),
                         "target radius"),
                        (("earth", "mars", "", "flyby", "variable", "200", "300", "2.5"),
                         "whole number")):
        with pytest.raises(ValueError, match=words):
            parse_request(*args)
    r = parse_request("earth", "orbit", "2.8", "flyby", "variable", "200", "800", "3")
    assert r.target == 2.8 and r.T_days == pytest.approx((200.0, 400.0, 800.0))


@pilot_test
async def test_real_sweep_shows_fit_rows_and_both_plots(cache):
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        screen = await open_transfers(pilot)
        # variable thrust (the mission's is constant: the calculator opens on it)
        await set_inputs(pilot, target="mars", kind="rendezvous", thrust="variable",
                         **{"from": "200"}, to="400", points="4")
        await pilot.press("ctrl+t")
        status = await wait_sweep(pilot)
        assert "Earth → Mars" in status and "4 of 4 converged" in status
        assert "Ĵ_H" in status and "max error" in status
        table = screen._table
        direct = transfers.min_J_transfer("earth", "mars", float(table.T_days[1]))
        assert table.J[1] == pytest.approx(direct.J, rel=1e-3)
        rows = str(screen.query_one("#transfers-table", Static).render())
        assert f"{table.J[0]:8.4g}".strip() in rows
        bar = screen.query_one("#transfers-progress", ProgressBar)
        assert bar.progress == bar.total == 4
        assert not screen.query_one("#transfers-use-fit").disabled
        await pilot.press("right_square_bracket")
        assert "●" in rows


@pilot_test
async def test_table_iv1_fit_is_overlaid_where_it_has_the_target(cache, monkeypatch):
    monkeypatch.setattr(transfers, "heliocentric_table", fake_table())
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        screen = await open_transfers(pilot)  # Saturn flyby from the mission
        await pilot.press("ctrl+t")
        await wait_sweep(pilot)
        assert screen.series == ["computed", "Table IV-1 fit"]
        await set_inputs(pilot, target="mars")
        await pilot.press("ctrl+t")
        await wait_sweep(pilot)
        assert screen.series == ["computed"]


@pilot_test
async def test_sweep_cancels_between_points_and_the_app_stays_responsive(cache, monkeypatch):
    started = threading.Event()
    monkeypatch.setattr(transfers, "heliocentric_table", fake_table(0.3, started))
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        screen = await open_transfers(pilot)
        await set_inputs(pilot, points="40")
        await pilot.press("ctrl+t")
        for _ in range(100):
            await pilot.pause(0.02)
            if started.is_set():
                break
        # responsive while it runs: typing into the form works
        cell = screen.query_one("#transfers-points", Input)
        cell.focus()
        await pilot.press("end", "backspace", "3")
        assert cell.value == "43"
        assert not screen.query_one("#transfers-stop").disabled
        await pilot.press("ctrl+x")
        status = await wait_sweep(pilot, timeout=10.0)
        assert "cancelled" in status
        bar = screen.query_one("#transfers-progress", ProgressBar)
        assert bar.progress < 40


@pilot_test
async def test_refused_inputs_say_why(cache):
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        screen = await open_transfers(pilot)
        await set_inputs(pilot, points="abc")
        await pilot.press("ctrl+t")
        await pilot.pause()
        assert "points: must be a number" in str(
            screen.query_one("#transfers-status", Static).render())


@pilot_test
async def test_use_computed_sets_the_source_and_sizing_marks_J_H(cache, monkeypatch):
    monkeypatch.setattr(transfers, "heliocentric_table", fake_table())
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await open_transfers(pilot)
        await set_inputs(pilot, target="mars", kind="rendezvous")
        await pilot.click("#transfers-use-computed")
        await settle(pilot)
        assert app.values["heliocentric.source"] == "computed"
        assert app.values["mission.target"] == "mars"
        assert app.values["mission.heliocentric"] == "rendezvous"
        assert app.problem is None
        await pilot.press("f5")
        await settle(pilot)
        panel = app.screen.query_one("#results")
        assert panel.cell_text("label-trajectory-J_H").endswith(", computed")
        assert panel.sheet.cells["result-trajectory-J_H"].tooltip.startswith("computed: ")
        assert app.report["trajectory"]["sources"]["J_H"].startswith("computed: Earth → Mars")


@pilot_test
async def test_use_fit_puts_the_constants_into_the_form(cache, monkeypatch):
    monkeypatch.setattr(transfers, "heliocentric_table", fake_table())
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        screen = await open_transfers(pilot)
        await set_inputs(pilot, target="mars", kind="flyby", **{"from": "150"}, to="600",
                         points="5")
        await pilot.press("ctrl+t")
        await wait_sweep(pilot)
        fit = screen._table.fit
        await pilot.click("#transfers-use-fit")
        await settle(pilot)
        assert app.values["heliocentric.J_ref"] == pytest.approx(fit.J_ref)
        assert app.values["heliocentric.m"] == pytest.approx(-2.0, abs=1e-9)
        assert app.values["heliocentric.m_p"] == pytest.approx(1.0, abs=1e-9)
        assert app.values["mission.target"] == "mars"
        assert app.report["trajectory"]["sources"]["J_H"].startswith("own fit")


def test_transfers_screen_snapshot(snap_compare, monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    monkeypatch.setattr(transfers, "heliocentric_table", fake_table())

    async def run_before(pilot):
        await open_transfers(pilot)
        await set_inputs(pilot, points="6")
        for widget in pilot.app.screen.query(Input):
            widget.cursor_blink = False
        await pilot.press("ctrl+t")
        await wait_sweep(pilot)
        pilot.app.screen.query_one("#transfers-go").focus()
        await pilot.pause()

    assert snap_compare(LowThrustApp(SATURN), terminal_size=SIZE, run_before=run_before)


async def open_calculator(pilot, digit: str):
    """The calculator under ``digit`` on the hub (F8), its first result shown."""
    await settle(pilot)
    await pilot.press("f8")
    await pilot.pause()
    await pilot.press(digit)
    screen = pilot.app.screen
    await wait_computed(pilot, screen)
    return screen


async def wait_computed(pilot, screen, timeout=60.0):
    start = time.monotonic()
    await pilot.pause()
    while time.monotonic() - start < timeout:
        await pilot.pause(0.05)
        if screen._computing is None and not runner(pilot.app).running(screen):
            break
    await pilot.pause()


def test_the_transfers_tool_is_three_calculators():
    names = [entry.name for entry in CALCULATORS]
    assert names[6:9] == ["transfers", "coast-linked", "transition"]
    assert CoastLinkedScreen.CALCULATOR is calculators.coast_linked
    assert TransitionScreen.CALCULATOR is calculators.transition


@pilot_test
async def test_coast_linked_transfer_is_shown_with_its_path(cache):
    from lowthrust_tui.engine import PLANETS
    from lowthrust_tui.engine.coast_linked import coast_linked_transfer

    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        screen = await open_calculator(pilot, "8")
        assert isinstance(screen, CoastLinkedScreen)
        screen.query_one("#calc-coast-linked-target").value = "mars"
        await wait_computed(pilot, screen)
        rho2 = PLANETS["mars"].distance_au / PLANETS["earth"].distance_au
        direct = coast_linked_transfer(rho2, 0.1, "tangential")
        assert direct.feasible
        assert screen.cell_text("rho2") == f"{rho2:.5g}"
        assert screen.cell_text("char_velocity") == f"{direct.char_velocity:.5g}"
        assert screen.cell_text("hohmann") == f"{direct.hohmann:.5g}"
        assert screen.cell_text("theta_2_deg") == f"{direct.theta_2_deg:.5g}"
        chart = screen.query_one("#calc-coast-linked-chart")
        labels = [entry[0] for entry in chart.layout_spec.legend]
        assert {"origin orbit", "target orbit", "burn 1", "coast", "burn 2", "Sun"} <= \
            set(labels)


@pilot_test
async def test_transition_arrival_shows_the_engines_numbers_and_draws(cache):
    from lowthrust_tui.engine.transition import transition_arrival

    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        screen = await open_calculator(pilot, "9")
        assert isinstance(screen, TransitionScreen)
        assert screen.query_one("#calc-transition-alpha", Input).value == "0.225"
        screen.query_one("#calc-transition-alpha", Input).value = "0.25"
        await wait_computed(pilot, screen)
        direct = transition_arrival("mars", 0.25, K1=30.0, eta_guidance=0.012,
                                    tau_approach=0.6, alpha_final=0.01)
        assert direct.converged
        for key in ("rho_capture_km", "capture_char_velocity", "final_eccentricity",
                    "capture_char_velocity_two_body", "H_capture", "tau_capture"):
            assert screen.cell_text(key) == f"{getattr(direct, key):.5g}", key
        chart = screen.query_one("#calc-transition-chart")
        labels = [entry[0] for entry in chart.layout_spec.legend]
        assert labels[:3] == ["approach ψ*=90°", "guidance β=180°", "capture law"]
        screen.query_one("#calc-transition-plot_y").value = "energy"
        await wait_computed(pilot, screen)
        assert chart.layout_spec.extent[2] == pytest.approx(float(np.min(direct.H)),
                                                            rel=1e-6)
        assert "capture law" in str(chart.render())


@pilot_test
async def test_transition_refuses_bad_input_and_reports_a_stop(cache):
    from lowthrust_tui.engine.transition import transition_arrival

    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        screen = await open_calculator(pilot, "9")
        screen.query_one("#calc-transition-alpha_final", Input).value = "1.5"
        await pilot.pause()
        message = screen.query_one("#calc-transition-message", Static)
        assert "out of range" in str(message.render())
        screen.query_one("#calc-transition-alpha_final", Input).value = "0.01"
        screen.query_one("#calc-transition-eta_guidance", Input).value = "0.0005"
        await wait_computed(pilot, screen)
        late = transition_arrival("mars", eta_guidance=0.0005)
        text = str(message.render())
        assert not late.converged and late.reason in text and "Stopped" in text


@pilot_test
async def test_transition_run_can_be_cancelled(cache, monkeypatch):
    from lowthrust_tui.engine import transition as engine_transition
    from lowthrust_tui.engine.budget import check_budget

    real = engine_transition.transition_arrival
    slow_on = threading.Event()

    def slow(*args, **kwargs):
        while slow_on.is_set():  # a solver that honours the budget: stops on a cancel
            check_budget()
            time.sleep(0.01)
        return real(*args, **kwargs)

    monkeypatch.setattr(engine_transition, "transition_arrival", slow)
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        screen = await open_calculator(pilot, "9")
        shown = screen.cell_text("tau_capture")
        slow_on.set()
        screen.query_one("#calc-transition-K1", Input).value = "25"
        await pilot.pause(0.3)
        assert "computing" in screen.query_one("#calc-results").border_title
        await pilot.press("escape")
        await pilot.pause()
        assert "cancelled" in screen.query_one("#calc-results").border_title
        for _ in range(50):  # the job's thread ends at its next budget check
            await pilot.pause(0.02)
            if not runner(app).running(screen):
                break
        assert not [w for w in app.workers if w.group == "job-compute" and not w.is_finished]
        assert screen.cell_text("tau_capture") == shown  # the last result stays


@pilot_test
async def test_transfers_inputs_are_kept_across_visits(cache):
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        first = await open_transfers(pilot)
        typed = {"from": "333", "to": "4444", "points": "7", "thrust": "constant"}
        await set_inputs(pilot, **typed)
        cell = first.query_one("#transfers-points", Input)
        cell.focus()
        await pilot.pause()
        await pilot.press("end", "9")
        assert cell.value == "79"
        await pilot.press("escape")  # Esc first puts back the edited cell
        await pilot.pause()
        assert cell.value == "7" and app.screen is first
        await pilot.press("escape")  # back to the hub: the screen is gone
        await pilot.pause()
        assert not isinstance(app.screen, TransfersScreen)
        await pilot.press("f5")  # another view, then back
        await settle(pilot)
        screen = await open_transfers(pilot)
        assert screen is not first  # a new screen, the same inputs
        for key, value in typed.items():
            assert screen.query_one(f"#transfers-{key}").value == value, key
        # the mission's own fields still come from the mission
        assert screen.query_one("#transfers-target").value == app.values["mission.target"]
        assert screen.query_one("#transfers-kind").value == app.values["mission.heliocentric"]
    fresh = LowThrustApp(SATURN)  # a new run starts from the defaults
    async with fresh.run_test(size=SIZE) as pilot:
        screen = await open_transfers(pilot)
        assert screen.query_one("#transfers-points", Input).value == "12"


def test_transfers_transition_snapshot(snap_compare, monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))

    async def run_before(pilot):
        screen = await open_calculator(pilot, "9")
        for widget in screen.query(Input):
            widget.cursor_blink = False
        await pilot.pause()

    assert snap_compare(LowThrustApp(SATURN), terminal_size=SIZE, run_before=run_before)


@pilot_test
async def test_esc_stops_a_sweep_within_a_second(cache, monkeypatch):
    # a point that takes 6 s, in a solver that honours the engine's budget (as the real
    # ones do): Esc used to wait for the point to end (5.8 s)
    from lowthrust_tui.engine.budget import check_budget

    started = threading.Event()

    def slow_table(origin, target, kind, T_days, thrust="variable", *, progress=None, **_):
        started.set()
        end = time.monotonic() + 6.0
        while time.monotonic() < end:
            check_budget()
            time.sleep(0.01)
        return fake_table()(origin, target, kind, T_days, thrust, progress=progress, **_)

    monkeypatch.setattr(transfers, "heliocentric_table", slow_table)
    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        screen = await open_transfers(pilot)
        screen.query_one("#transfers-go").focus()
        await pilot.press("ctrl+t")
        for _ in range(200):
            await pilot.pause(0.02)
            if started.is_set():
                break
        assert started.is_set()
        start = time.monotonic()
        await pilot.press("escape")
        status = screen.query_one("#transfers-status", Static)
        while "Sweep cancelled" not in str(status.render()):
            await pilot.pause(0.02)
            assert time.monotonic() - start < 10.0, str(status.render())
        took = time.monotonic() - start
        assert took < 1.0, f"Esc took {took:.2f} s"
        assert app.screen is screen  # the first Esc cancels; the screen stays


@pilot_test
async def test_a_constant_thrust_sweep_is_sized_at_the_missions_alpha_w_and_d(cache,
                                                                              monkeypatch):
    # it was sized at Table IV-1's 5 kg/kW and 20 km/s whatever the mission, without a word,
    # while "Use computed" then sized the mission's curve at the mission's own
    sized = []

    def table(origin, target, kind, T_days, thrust="variable", *, alpha_w=5.0, d=20.0,
              **kwargs):
        sized.append((thrust, alpha_w, d))
        return fake_table()(origin, target, kind, T_days, thrust, **kwargs)

    monkeypatch.setattr(transfers, "heliocentric_table", table)
    app = LowThrustApp(SATURN)  # αw = 20 kg/kW, d = 20 km/s
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await type_into(pilot, "thruster-efficiency_parameter_km_s", "31")
        await settle(pilot)
        screen = await open_transfers(pilot)
        await set_inputs(pilot, thrust="constant", **{"from": "800"}, to="1000", points="2")
        await pilot.press("ctrl+t")
        status = await wait_sweep(pilot)
        assert sized == [("constant", 20.0, 31.0)]
        assert "constant thrust sized at α_w = 20 kg/kW, d = 31 km/s (the mission's)" in \
            status.replace("\n", " ")
        assert screen._request.alpha_w == 20.0 and screen._request.d == 31.0
