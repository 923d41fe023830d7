"""Missions with a computed heliocentric phase (issue 9 item 7): the wiring and the cache.

The solver is replaced by a stand-in that returns a known power law, so that the wiring can be
checked against the same power law given as a file's own fit constants (the path the split
already had); tests/test_computed_solver.py runs the real solver.
"""

from __future__ import annotations

import math
import os
import threading
from types import SimpleNamespace

import numpy as np
import pytest

from lowthrust_tui import analysis, computed, missionfile, schema
from lowthrust_tui.engine import transfers
from lowthrust_tui.engine.budget import SolveCancelled, check_budget, solve_budget
from lowthrust_tui.errors import LowThrustError

# Section VI-A's Saturn flyby fit as the stand-in "computed" curve
J_HAT, T_HAT, M_H, TP_HAT, M_P = 30.230, 600.0, -2.06470, 321.034, 0.887848


class FakeSolver:
    """heliocentric_table(origin, target, kind, T_days, thrust=...) returning a power law."""

    def __init__(self, converge=lambda T: np.ones(np.shape(T), dtype=bool)):
        self.calls: list[tuple] = []
        self.converge = converge

    def __call__(self, origin, target, kind, T_days, thrust="variable"):
        T = np.asarray(T_days, dtype=float)
        self.calls.append((origin, target, kind, thrust, T.copy()))
        ok = self.converge(T)
        J = np.where(ok, J_HAT * (T / T_HAT) ** M_H, np.nan)
        Tp = T.copy() if thrust == "variable" else TP_HAT * (T / T_HAT) ** M_P
        return SimpleNamespace(T_days=T, J=J, T_powered_days=np.where(ok, Tp, np.nan),
                               v_inf_km_s=np.where(ok, 5.0 + T / 1000.0, np.nan),
                               converged=ok, reason=np.where(ok, "", "did not converge"))

    @property
    def points(self) -> int:
        return sum(c[-1].size for c in self.calls)


@pytest.fixture
def fake(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    computed.clear_memory_cache()
    solver = FakeSolver()
    monkeypatch.setattr(transfers, "heliocentric_table", solver, raising=False)
    yield solver
    computed.clear_memory_cache()


SATURN = """\
[mission]
duration_days = 1000
target = "saturn"
heliocentric = "flyby"
[powerplant]
specific_mass_kg_per_kw = 20
"""
OWN_FIT = (f"[heliocentric]\nJ_ref = {J_HAT}\nT_ref_days = {T_HAT}\nm = {M_H}\n"
           f"Tp_ref_days = {TP_HAT}\nm_p = {M_P}\n")


def solve(text: str, progress=None):
    return analysis.solve(missionfile.loads(text), progress=progress)


def test_computed_split_equals_the_same_curve_given_as_own_fit(fake):
    # PCHIP in log J - log T is exact for a power law: the computed path must give the split
    # the own-fit path gives (Section VI-A: T_H = 884.73 d, J = 17.645)
    own = solve(SATURN + OWN_FIT)
    comp = solve(SATURN + '[heliocentric]\nsource = "computed"\n')
    for key in ("T_D_days", "T_H_days", "T_HP_days", "J_H", "J_D", "J"):
        assert comp.trajectory[key] == pytest.approx(own.trajectory[key], rel=1e-6), key
    assert own.trajectory["T_H_days"] == pytest.approx(884.73, abs=0.01)
    assert comp.variations["A"]["mu_L"] == pytest.approx(own.variations["A"]["mu_L"], rel=1e-6)
    assert comp.trajectory["sources"]["J_H"].startswith("computed: Earth → Saturn flyby, "
                                                        "constant thrust")
    assert comp.trajectory["sources"]["J_D"] == "Table IV-3 (Earth, r_p = 1.05)"
    assert "J_H computed" in comp.trajectory["profile"]
    assert comp.trajectory["v_inf_km_s"] == pytest.approx(5.0 + comp.trajectory["T_H_days"]
                                                          / 1000.0, rel=1e-5)
    assert own.trajectory["sources"]["J_H"].startswith("own fit constants")


def test_the_solver_gets_the_mission_case_and_only_the_range_the_split_needs(fake):
    solve(SATURN.replace('"saturn"', '"mars"').replace('"flyby"', '"rendezvous"')
          + '[heliocentric]\nthrust = "variable"\n[departure]\nplanet = "venus"\n')
    origin, target, kind, thrust, T = fake.calls[0]
    assert (origin, target, kind, thrust) == ("venus", "mars", "rendezvous", "variable")
    assert T.min() < 250.0 < 1000.0 < T.max() < 1000.0 * 10 ** (3 / computed.NODES_PER_DECADE)
    assert T.min() > 250.0 * 10 ** (-3 / computed.NODES_PER_DECADE)


def test_no_planetocentric_phase_solves_a_few_trip_times_around_T(fake):
    solve(SATURN + '[departure]\nmode = "escape"\n[heliocentric]\nsource = "computed"\n')
    T = fake.calls[0][-1]
    assert T.size <= 2 * computed.MARGIN_NODES + 2
    assert T.min() < 1000.0 < T.max()


def test_auto_uses_the_table_where_it_has_the_case_and_computes_otherwise(fake):
    table = solve(SATURN)
    assert table.trajectory["sources"]["J_H"] == "Table IV-1 (Saturn flyby)"
    assert fake.calls == []
    for extra in ('[heliocentric]\nthrust = "variable"\n', '[departure]\nplanet = "mars"\n'):
        r = solve(SATURN + extra)
        assert r.trajectory["sources"]["J_H"].startswith("computed")
    uranus = solve(SATURN.replace('"saturn"', '"uranus"').replace('"flyby"', '"rendezvous"'))
    assert uranus.trajectory["sources"]["J_H"].startswith("computed: Earth → Uranus rendezvous")
    assert math.isfinite(uranus.trajectory["J"])


def test_circular_orbit_target(fake):
    r = solve(SATURN.replace('target = "saturn"', 'target = "orbit"\ntarget_radius_au = 2.8'))
    assert fake.calls[0][1] == 2.8
    assert "2.8 AU orbit" in r.trajectory["sources"]["J_H"]


def test_second_run_reads_the_disk_cache_and_solves_nothing(fake):
    text = SATURN + '[heliocentric]\nsource = "computed"\n'
    first = solve(text)
    n = fake.points
    assert n > 0
    files = list((computed.cache_dir()).glob("heliocentric-*.json"))
    assert len(files) == 1
    assert str(computed.cache_dir()).startswith(os.environ["XDG_CACHE_HOME"])
    solve(text)  # memory
    computed.clear_memory_cache()
    again = solve(text)  # disk
    assert fake.points == n
    assert again.trajectory == first.trajectory
    # a different case is a different file; a longer mission solves only the new trip times
    solve(text.replace("1000", "1100"))
    assert 0 < fake.points - n < 6


def test_cache_key_holds_the_case_and_the_program(fake):
    base = computed._Case("earth", "mars", "rendezvous", "constant", 5.0, 20.0)
    other = computed._Case("earth", "mars", "rendezvous", "constant", 10.0, 20.0)
    fp = computed._fingerprint()
    assert base.digest(fp) != other.digest(fp)
    assert base.digest(fp) != base.digest(fp + "x")
    assert fp.startswith(computed.__version__ + "+")


def test_an_unwritable_cache_is_only_not_kept(fake, monkeypatch, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))  # a file: no directory under it
    r = solve(SATURN + '[heliocentric]\nsource = "computed"\n')
    assert math.isfinite(r.trajectory["J"])


def test_no_converged_transfer_is_an_infeasible_answer(fake, monkeypatch):
    monkeypatch.setattr(transfers, "heliocentric_table",
                        FakeSolver(converge=lambda T: np.zeros(T.shape, dtype=bool)))
    r = solve(SATURN + '[heliocentric]\nsource = "computed"\n')
    assert not r.variations["A"]["feasible"]
    assert any("did not converge" in w for w in r.warnings)
    assert math.isnan(r.trajectory["J"])


def test_partly_converged_range_is_used_and_said(fake, monkeypatch):
    monkeypatch.setattr(transfers, "heliocentric_table",
                        FakeSolver(converge=lambda T: T > 400.0))
    r = solve(SATURN + '[heliocentric]\nsource = "computed"\n')
    assert math.isfinite(r.trajectory["J"])
    assert any("did not converge" in w for w in r.warnings)


def test_interpolation_between_nodes_of_a_curved_curve(fake):
    # J = Ĵ (T/T̂)^m (1 + 0.3 ln(T/T̂)^2) is not a power law: PCHIP between 16-per-decade
    # nodes must still be within 0.05 % of it at the midpoints
    def curved(T):
        x = np.log(T / T_HAT)
        return J_HAT * np.exp(M_H * x) * (1.0 + 0.3 * x * x)

    k = computed.grid_nodes(200.0, 2000.0, margin=0)
    T = 10 ** (k / computed.NODES_PER_DECADE)
    curve = computed.ComputedCurve(T_days=T, J=curved(T), T_powered_days=T,
                                   v_inf_km_s=np.zeros_like(T))
    mid = np.sqrt(T[1:] * T[:-1])
    assert np.max(np.abs(curve.J_H(mid) / curved(mid) - 1.0)) < 5e-4
    assert math.isnan(curve.J_H(T[0] * 0.9))


def test_schema_targets_cover_the_planet_table():
    from lowthrust_tui.engine import PLANETS

    assert set(schema.TARGETS) == {p.casefold() for p in PLANETS if p != "Sun"} | {"orbit"} | \
        set(schema.SMALL_BODY_TARGETS)
    for problem in (
        {"mission": {"target": "earth"}},
        {"mission": {"target": "mars", "target_radius_au": 2.0}},
        {"heliocentric": {"source": "computed", "J_ref": 1.0}},
    ):
        assert schema.cross_check(problem), problem


class SizedSolver(FakeSolver):
    """The stand-in with the real solver's keywords: αw, d and per-point ``on_result``.

    J scales as αw^0.1 d^0.05 (any dependence will do): the split must see the mission's own.
    """

    def __call__(self, origin, target, kind, T_days, thrust="variable", *, alpha_w=5.0,
                 d=20.0, progress=None, on_result=None):
        self.sizing = getattr(self, "sizing", []) + [(alpha_w, d)]
        out = super().__call__(origin, target, kind, T_days, thrust)
        scale = (alpha_w / 5.0) ** 0.1 * (max(d, 1e-9) / 20.0) ** 0.05
        out.J = out.J * scale
        for i, T in enumerate(out.T_days):
            if on_result is not None:
                on_result(i + 1, out.T_days.size, SimpleNamespace(
                    T_days=T, J=out.J[i], T_powered_days=out.T_powered_days[i],
                    v_inf_km_s=out.v_inf_km_s[i], converged=out.converged[i],
                    reason=str(out.reason[i])))
        return out


@pytest.fixture
def sized(fake, monkeypatch):
    solver = SizedSolver()
    monkeypatch.setattr(transfers, "heliocentric_table", solver)
    return solver


CONSTANT = SATURN + '[heliocentric]\nsource = "computed"\nthrust = "constant"\n'


def test_constant_thrust_curve_is_sized_at_the_missions_alpha_w_and_d(sized):
    r20 = solve(CONSTANT + "[thruster]\nefficiency_parameter_km_s = 25\n")
    assert sized.sizing == [(20.0, 25.0)]
    assert "sized at α_w = 20 kg/kW, d = 25 km/s" in r20.trajectory["sources"]["J_H"]
    # the same mission at another αw: a new curve (its own cache entry), and a new split
    r10 = solve(CONSTANT.replace("specific_mass_kg_per_kw = 20", "specific_mass_kg_per_kw = 10")
                + "[thruster]\nefficiency_parameter_km_s = 25\n")
    assert sized.sizing[-1] == (10.0, 25.0)
    assert r10.trajectory["J_H"] != pytest.approx(r20.trajectory["J_H"], rel=1e-3)
    assert len(list(computed.cache_dir().glob("heliocentric-*.json"))) == 2
    # variable thrust does not depend on αw or d: one curve serves every αw
    solve(SATURN + '[heliocentric]\nsource = "computed"\nthrust = "variable"\n')
    assert len(sized.sizing) == 3


def test_split_cache_re_splits_when_alpha_w_moves_a_constant_thrust_curve(sized):
    cache: dict = {}
    m = missionfile.loads(CONSTANT)
    first = analysis.solve(m, split_cache=cache)
    m["powerplant"]["specific_mass_kg_per_kw"] = 12.0
    second = analysis.solve(m, split_cache=cache)
    assert sized.sizing[-1][0] == 12.0
    assert second.trajectory["J_H"] != pytest.approx(first.trajectory["J_H"], rel=1e-3)
    # and the αw sweep (Figs. VI-3/VI-4) re-splits per value instead of reusing one split
    out = analysis.sweep(missionfile.loads(CONSTANT), "powerplant.specific_mass_kg_per_kw",
                         [8.0, 16.0])
    assert out["J"][0] != pytest.approx(out["J"][1], rel=1e-3)


def test_a_cold_curve_reports_progress_and_a_cached_one_does_not(sized):
    seen = []
    solve(CONSTANT, progress=lambda done, total, what: seen.append((done, total, what)))
    total = seen[0][1]
    assert [s[0] for s in seen] == list(range(total + 1))
    assert seen[0][2] == "Earth → Saturn flyby, constant thrust"
    seen.clear()
    solve(CONSTANT, progress=lambda *a: seen.append(a))
    assert seen == []


def test_cancel_keeps_the_nodes_solved_and_the_next_run_goes_on_from_them(sized):
    stop = threading.Event()

    def cancel_after_3(done, total, what):
        if done == 3:
            stop.set()
        check_budget()  # where the app's job runner stops a cancelled solve

    with solve_budget(cancel=stop), pytest.raises(SolveCancelled):
        solve(CONSTANT, progress=cancel_after_3)
    asked = sized.points
    computed.clear_memory_cache()  # the three solved nodes are on disk too
    seen = []
    full = solve(CONSTANT, progress=lambda done, total, what: seen.append(total))
    assert seen[0] == asked - 3
    assert math.isfinite(full.trajectory["J"])


def test_a_curve_that_cannot_be_had_is_one_of_the_error_family():
    assert issubclass(computed.CurveUnavailable, LowThrustError)


def test_a_curve_converged_only_beyond_the_mission_is_an_answer_not_a_crash(monkeypatch,
                                                                          tmp_path):
    # only trip times longer than T converge (the grid's margin nodes above T): no T_H fits
    # the mission; the plots' duration sweep met this (Uranus rendezvous) and crashed
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    computed.clear_memory_cache()
    monkeypatch.setattr(transfers, "heliocentric_table", FakeSolver(lambda T: T > 1000.0),
                        raising=False)
    try:
        report = solve(SATURN + '[heliocentric]\nsource = "computed"\n')
    finally:
        computed.clear_memory_cache()
    assert not report.variations["A"]["feasible"]
    assert math.isnan(report.trajectory["J"]) and math.isnan(report.trajectory["T_H_days"])
    why = [w for w in report.warnings if "converged only at T_H = " in w]
    assert len(why) == 1 and why[0].endswith("none of 250-1000 d"), report.warnings
