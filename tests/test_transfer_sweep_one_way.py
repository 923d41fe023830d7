"""The trip-time sweep is reached one way: ``lowthrust transfer`` and the app's Transfers
screen both call :func:`lowthrust_tui.calculators.transfer_sweep.compute`, which solves
through the result cache (:func:`lowthrust_tui.computed.transfer_rows`)."""

from __future__ import annotations

import json
import math
from types import SimpleNamespace

import numpy as np
import pytest

from lowthrust_tui import cli, computed
from lowthrust_tui.calculators import transfer_sweep
from lowthrust_tui.calculators.transfer_sweep import SweepRequest
from lowthrust_tui.engine import transfers
from lowthrust_tui.errors import LowThrustError


class CountingSweep:
    """heliocentric_table's stand-in: J = 10 (T/300)^-2 m²/s³, a half-turn path; counts
    the trip times it solves."""

    def __init__(self):
        self.solved: list[float] = []

    def __call__(self, origin, target, kind, T_days, thrust="variable", *, alpha_w=5.0,
                 d=20.0, on_result=None, **_):
        r0, r1 = transfers.resolve_radius_au(origin), transfers.resolve_radius_au(target)
        s = np.linspace(0.0, 1.0, 30)
        for i, T in enumerate(np.asarray(T_days, dtype=float)):
            self.solved.append(float(T))
            constant = thrust == "constant"
            res = SimpleNamespace(
                T_days=T, J=10.0 * (T / 300.0) ** -2.0, T_powered_days=0.8 * T,
                v_inf_km_s=0.0, phase_deg=40.0, transfer_angle_deg=180.0, miss_km=0.5,
                miss_m_s=0.0, converged=True, reason="",
                C_km_s=30.0 if constant else math.nan, mu_w=0.3 if constant else math.nan,
                r_au=r0 + (r1 - r0) * s, theta_rad=np.pi * s)
            on_result(i + 1, len(T_days), res)


def _installed(monkeypatch, tmp_path, fake):
    """``fake`` as the solver, with an empty cache; forgotten again after the test."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    computed.clear_memory_cache()
    monkeypatch.setattr(transfers, "heliocentric_table", fake)
    yield fake
    computed.clear_memory_cache()


@pytest.fixture
def sweep(monkeypatch, tmp_path):
    yield from _installed(monkeypatch, tmp_path, CountingSweep())


def test_the_command_and_the_screen_share_one_computation_and_its_cache(sweep, capsys):
    assert cli.main(["transfer", "--to", "jupiter", "--days", "400,500,600", "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert len(sweep.solved) == 3
    # the app's request for the same case: nothing solved again, the same rows
    result = transfer_sweep.compute(SweepRequest("earth", "jupiter", "rendezvous", "variable",
                                                 (400.0, 500.0, 600.0)))
    assert len(sweep.solved) == 3
    assert printed["points"] == json.loads(json.dumps(result.payload()["points"]))
    assert printed["fit"] == pytest.approx(result.fit.as_dict())
    # the J beside Table IV-1's, and a path for each point (the screen's plot)
    assert result.rows[1]["J_table_iv1"] > 0 and all(p is not None for p in result.paths)
    assert result.J == pytest.approx(10.0 * (np.array([400.0, 500.0, 600.0]) / 300.0) ** -2)


def test_a_later_sweep_solves_only_the_trip_times_not_solved_before(sweep):
    request = SweepRequest("earth", "mars", "rendezvous", "variable", (200.0, 300.0))
    transfer_sweep.compute(request)
    wider = transfer_sweep.compute(SweepRequest("earth", "mars", "rendezvous", "variable",
                                                (200.0, 300.0, 450.0)))
    assert sweep.solved == [200.0, 300.0, 450.0]
    assert wider.converged.all() and len(wider.rows) == 3


def test_a_new_process_solves_again_for_the_paths_but_the_command_line_does_not(sweep):
    request = SweepRequest("earth", "mars", "rendezvous", "variable", (200.0, 300.0))
    transfer_sweep.compute(request)
    computed.clear_memory_cache()  # as a new process: the disk cache stays, paths do not
    rows = computed.transfer_rows("earth", "mars", "rendezvous", [200.0, 300.0])
    assert len(sweep.solved) == 2 and all(r["converged"] for r in rows)
    again = transfer_sweep.compute(request)  # the screen draws each path: solved again
    assert len(sweep.solved) == 4 and all(p is not None for p in again.paths)


def test_constant_thrust_rows_carry_the_payload_at_their_sizing(sweep):
    result = transfer_sweep.compute(SweepRequest("earth", "mars", "rendezvous", "constant",
                                                 (300.0,), alpha_w=10.0, d=25.0))
    row = result.rows[0]
    # μ_L = 1/(1 + α_w J/2000/(η μ_w)) - μ_w with η = 1/(1 + (d/C)²) (Sec. II Eqs. 1-2)
    eta = 1.0 / (1.0 + (25.0 / 30.0) ** 2)
    assert row["mu_L"] == pytest.approx(1.0 / (1.0 + 10.0 * 10.0 / 2000.0 / (eta * 0.3)) - 0.3)
    assert result.payload()["alpha_w_kg_per_kw"] == 10.0
    variable = transfer_sweep.compute(SweepRequest("earth", "mars", "rendezvous", "variable",
                                                   (300.0,)))
    assert "mu_L" not in variable.rows[0] and "C_km_s" not in variable.rows[0]


@pytest.mark.parametrize("request_, words", [
    (SweepRequest("earth", "mars", "rendezvous", "variable", (3.0,)), "between 5 and 40000"),
    (SweepRequest("earth", "mars", "sideways", "variable", (300.0,)), "kind must be"),
    (SweepRequest("earth", "250", "flyby", "variable", (300.0,)), "200"),
    (SweepRequest("earth", "mars", "flyby", "constant", (300.0,), alpha_w=5000.0), "alpha_w"),
    (SweepRequest("earth", "mars", "flyby", "variable", (300.0,), phase_deg=400.0), "phase"),
    (SweepRequest("earth", "mars", "flyby", "variable", ()), "at least one trip time"),
])
def test_a_refused_request_is_said_before_anything_is_solved(sweep, request_, words):
    with pytest.raises(LowThrustError, match=words):
        transfer_sweep.compute(request_)
    assert sweep.solved == []


def test_the_screen_takes_the_trip_times_and_radii_the_solver_takes():
    # (the ranges themselves: tests/test_ranges.py) 6 d and a 150 AU orbit were refused
    request = transfer_sweep.parse_request("earth", "orbit", "150", "flyby", "variable", "6",
                                           "30000", "2")
    assert request.T_days == pytest.approx((6.0, 30000.0)) and request.target == 150.0


class OnceOutOfTime(CountingSweep):
    """The first solve of 300 d stops at its time budget (a loaded machine); later ones
    converge."""

    def __call__(self, origin, target, kind, T_days, thrust="variable", *, on_result=None,
                 **kwargs):
        first = 300.0 not in self.solved

        def report(i, n, res):
            if res.T_days == 300.0 and first:
                res = SimpleNamespace(**{**vars(res), "J": math.nan, "converged": False,
                                         "reason": "stopped at its time budget of 60 s",
                                         "timed_out": True})
            on_result(i, n, res)

        super().__call__(origin, target, kind, T_days, thrust, on_result=report, **kwargs)
        T = np.asarray(T_days, dtype=float)
        ok = ~((T == 300.0) & first)
        return SimpleNamespace(T_days=T, J=np.where(ok, 10.0 * (T / 300.0) ** -2.0, math.nan),
                               T_powered_days=0.8 * T, v_inf_km_s=np.zeros_like(T),
                               converged=ok, reason=np.where(ok, "", "stopped"),
                               timed_out=~ok)


@pytest.fixture
def loaded(monkeypatch, tmp_path):
    yield from _installed(monkeypatch, tmp_path, OnceOutOfTime())


def test_a_transfer_stopped_at_its_time_budget_is_answered_but_not_cached(loaded):
    first = computed.transfer_rows("earth", "mars", "rendezvous", [200.0, 300.0])
    assert [r["converged"] for r in first] == [True, False]
    assert first[1]["reason"] == "stopped at its time budget of 60 s"
    computed.clear_memory_cache()  # a new process, on an idle machine: 300 d solved again
    again = computed.transfer_rows("earth", "mars", "rendezvous", [200.0, 300.0])
    assert loaded.solved == [200.0, 300.0, 300.0]
    assert [r["converged"] for r in again] == [True, True]


def test_a_curve_node_stopped_at_its_time_budget_is_solved_again_next_time(monkeypatch,
                                                                           tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    computed.clear_memory_cache()
    calls: list[np.ndarray] = []

    def table(origin, target, kind, T_days, thrust="variable", *, on_result=None, **_):
        T = np.asarray(T_days, dtype=float)
        calls.append(T)
        # the first sweep's middle node stops at its time budget (a loaded machine)
        spent = np.arange(T.size) == T.size // 2 if len(calls) == 1 else np.zeros(T.size, bool)
        J = np.where(spent, math.nan, 10.0 * (T / 300.0) ** -2.0)
        return SimpleNamespace(T_days=T, J=J, T_powered_days=np.where(spent, math.nan, T),
                               v_inf_km_s=np.zeros_like(T), converged=~spent,
                               reason=np.where(spent, "stopped at its time budget of 60 s", ""),
                               timed_out=spent)

    monkeypatch.setattr(transfers, "heliocentric_table", table)
    curve = computed.computed_curve("earth", "mars", "rendezvous", 250.0, 350.0)
    assert [f.reason for f in curve.failed] == ["stopped at its time budget of 60 s"]
    computed.clear_memory_cache()  # a new process, on an idle machine
    again = computed.computed_curve("earth", "mars", "rendezvous", 250.0, 350.0)
    assert again.failed == () and again.solved == 1 and calls[1].size == 1
    computed.clear_memory_cache()
