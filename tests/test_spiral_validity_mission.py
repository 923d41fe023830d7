"""A mission whose spiral falls outside Table IV-3's validity is split and sized with the
integrated spiral, the fit shown beside it, marked in every export (issue 20 item 3)."""

from __future__ import annotations

import json
import math

import pytest

from lowthrust_tui import analysis, engine, missionfile, report
from lowthrust_tui.engine.planets import planet_mu_radius


def _jupiter(radius=26.3, days=1000.0):
    m = missionfile.load(missionfile.preset_path("jupiter-orbiter"))
    m["arrival"]["parking_radius"] = radius
    m["mission"]["duration_days"] = days
    return m


def _vc(planet, r_p):
    mu, radius = planet_mu_radius(planet)
    return math.sqrt(mu / (r_p * radius))


def test_a_capture_to_callisto_distance_uses_the_integrated_spiral():
    r = analysis.solve(_jupiter())
    t = r.trajectory
    assert t["sources"]["J_C"].startswith("integrated spiral")
    assert t["sources"]["J_D"] == "Table IV-3 (Earth, r_p = 1.05)"  # valid: kept
    curve = engine.IntegratedSpiralCurve("jupiter", 26.3, "capture",
                                         C_km_s=analysis.SPIRAL_C_KM_S, d_km_s=20.0)
    assert t["J_C"] == pytest.approx(curve(t["T_C_days"]), rel=1e-9)
    fit = engine.spiral_requirement("jupiter", 26.3, t["T_C_days"])
    assert not fit.valid
    assert t["J_C_fit"] == pytest.approx(fit.J, rel=1e-12)
    # the J used buys what a low-thrust spiral at that thrust needs (>= 0.6 V_c; the fit not)
    assert math.sqrt(0.0864 * t["J_C"] * t["T_C_days"]) > 0.6 * _vc("jupiter", 26.3)
    assert t["J"] == pytest.approx(t["J_D"] + t["J_H"] + t["J_C"], rel=1e-12)
    assert any("capture spiral" in w and "outside its validity" in w for w in r.warnings)
    assert not any("extrapolated" in w and "capture" in w for w in r.warnings)


def test_the_split_is_the_optimum_with_the_integrated_curve():
    m = _jupiter()
    t = analysis.solve(m).trajectory
    helio = lambda x: engine.heliocentric_requirement("jupiter", "rendezvous", x)  # noqa: E731
    split = engine.optimum_time_split(
        1000.0, lambda x: helio(x).J_H, lambda x: helio(x).T_HP,
        lambda x: engine.spiral_requirement("earth", 1.05, x).J,
        engine.IntegratedSpiralCurve("jupiter", 26.3, "capture", analysis.SPIRAL_C_KM_S, 20.0))
    assert t["T_C_days"] == pytest.approx(split.T_C_days, rel=1e-6)
    assert t["J"] == pytest.approx(split.J, rel=1e-9)


def test_a_spiral_inside_its_validity_keeps_the_fit_and_no_fit_column():
    r = analysis.solve(missionfile.load(missionfile.preset_path("saturn-flyby-snap50")))
    assert "J_D_fit" not in r.trajectory and "J_C_fit" not in r.trajectory
    assert r.trajectory["J"] == pytest.approx(17.645, abs=5e-4)
    jupiter = analysis.solve(missionfile.load(missionfile.preset_path("jupiter-orbiter")))
    assert jupiter.trajectory["sources"]["J_C"].startswith("Table IV-3")  # 5 radii: holds


def test_every_export_shows_the_fit_beside_the_integrated_spiral():
    d = analysis.solve(_jupiter()).to_dict()
    text = report.render(d, "text")
    assert "J_C,fit" in text and "not used" in text and "outside its validity" in text
    data = json.loads(report.render(d, "json"))
    assert data["trajectory"]["J_C_fit"] > 0
    assert data["trajectory"]["sources"]["J_C"].startswith("integrated spiral")
    csv = report.render(d, "csv")
    assert "trajectory,J_C_fit," in csv
    assert "trajectory,J_C," in csv


def test_a_dated_mission_replaces_an_invalid_capture_fit_too(monkeypatch):
    # the dated split (dated_mission.dated_split) took the Table IV-3 fits as they were: a
    # dated Jupiter orbiter capturing to 26.3 radii used the fit at T_C = 260 d (outside its
    # 30-240 d) without a word. The dated transfers stand in here for a Table IV-1 curve
    # (the real ones: ~20 s of CPU; the split's wiring is what is tested)
    from lowthrust_tui import dated_mission

    def helio(x):
        return engine.heliocentric_requirement("jupiter", "rendezvous", x)

    seen = []

    def dated_split(m, T, J_D, J_C, sources, warnings, payload, progress=None):
        seen.append(J_C)
        sources["J_H"] = "dated: stand-in"
        split = engine.optimum_time_split(T, lambda x: helio(x).J_H, lambda x: helio(x).T_HP,
                                          J_D, J_C)
        return split, {"launch": "2030-01-01"}

    monkeypatch.setattr(dated_mission, "dated_split", dated_split)
    m = _jupiter(days=1600.0)
    m["mission"]["launch"] = "2030-01-01"
    m["departure"] = {"mode": "launch", "planet": "earth", "c3_km2_s2": 4.0}
    r = analysis.solve(m)
    t = r.trajectory
    assert len(seen) == 2 and isinstance(seen[1], engine.IntegratedSpiralCurve)
    assert t["sources"]["J_C"].startswith("integrated spiral")
    assert not engine.spiral_requirement("jupiter", 26.3, t["T_C_days"]).valid
    curve = engine.IntegratedSpiralCurve("jupiter", 26.3, "capture",
                                         C_km_s=analysis.SPIRAL_C_KM_S, d_km_s=20.0)
    assert t["J_C"] == pytest.approx(curve(t["T_C_days"]), rel=1e-9)
    assert t["J_C_fit"] == pytest.approx(
        engine.spiral_requirement("jupiter", 26.3, t["T_C_days"]).J, rel=1e-12)
    assert t["launch"] == "2030-01-01"
    assert any("capture spiral" in w and "outside its validity" in w for w in r.warnings)


@pytest.mark.slow
def test_a_spiral_replaced_on_an_earlier_pass_says_so_and_not_that_the_fit_fails_here():
    """Mercury orbiter captured at 1.5 radii: the first split put T_C = 13.4 d, outside the
    fit's 15-90 d, so the integrated spiral replaced it; with that curve the split moved to
    T_C = 22.4 d, where the fit holds. The warning said the fit was "outside its validity
    at T = 22.4 d (T = 13.4 d outside ...)", contradicting itself."""
    m = missionfile.load(missionfile.preset_path("mercury-orbiter"))
    m["arrival"]["parking_radius"] = 1.5
    r = analysis.solve(m)
    t = r.trajectory
    assert t["sources"]["J_C"].startswith("integrated spiral")
    assert engine.spiral_requirement("mercury", 1.5, t["T_C_days"]).valid  # holds here
    (warning,) = [w for w in r.warnings if w.startswith("capture spiral")]
    assert "kept from an earlier pass of the split" in warning
    assert "outside its validity at" not in warning
    assert f"at T = {t['T_C_days']:.1f} d Table IV-3's fit would give" in warning
    assert f"{t['J_C_fit']:.4g} (not used)" in warning
