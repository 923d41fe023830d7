"""``lowthrust solve`` end to end on the shipped presets, with the real analysis."""

from __future__ import annotations

import json
import math

import pytest

from lowthrust_tui import cli, missionfile
from lowthrust_tui.quantities import json_safe

PRESETS = missionfile.presets()


def solve_json(capsys, target) -> dict:
    status = cli.main(["solve", str(target), "--json"])
    out, err = capsys.readouterr()
    assert status == 0, err
    return json.loads(out)


def printed(value: float, digits: int):
    """Equal to the handbook's number to the digits it printed (half a unit of the last)."""
    return pytest.approx(value, abs=0.5 * 10.0 ** -digits + 1e-12)


def test_section_vi_a_from_the_saturn_preset(capsys):
    """Handbook Section VI-A: 1000-day Saturn flyby, SNAP-50-type power system."""
    data = solve_json(capsys, "saturn-flyby-snap50")
    trajectory, a = data["trajectory"], data["A"]
    assert trajectory["T_H_days"] == printed(884.73, 2)
    assert trajectory["T_HP_days"] == printed(453.20, 2)
    assert trajectory["T_D_days"] == printed(115.27, 2)
    assert trajectory["J_D"] == printed(4.0865, 4)
    assert trajectory["J_H"] == printed(13.558, 3)
    assert trajectory["J"] == printed(17.645, 3)
    assert a["mean"] == "GM" and a["feasible"] is True
    assert a["mu_L"] == printed(0.30279, 5)
    assert a["C_km_s"] == printed(56.268, 3)
    assert a["mu_w"] == printed(0.29328, 5)
    assert a["mu_1"] == printed(0.59607, 5)
    assert a["eta"] == printed(0.88783, 5)
    assert a["alpha_w_max"] == printed(48.054, 3)
    # m_0 = 5750 / 0.293 = "19600 kg", m_L = 0.303 (19600) = "5940 kg": three figures
    assert a["m_0_kg"] == pytest.approx(19600, abs=50)
    assert a["m_L_kg"] == pytest.approx(5940, abs=5)
    assert a["m_0_kg"] == pytest.approx(5750 / a["mu_w"], rel=1e-12)
    # the power system's own mass/power (19.2 kg/kW) differs from the alpha_w used: warned
    assert any("19.2" in w for w in data["warnings"])
    # variations B and C are there (powerplant mass, gross-mass limit given); D is not
    assert {"B", "C"} <= set(data) and "D" not in data


def test_section_vi_a_text_report(capsys):
    assert cli.main(["solve", "saturn-flyby-snap50"]) == 0
    out = capsys.readouterr().out
    for number in ("884.73", "453.20", "115.27", "17.6450", "0.30279", "56.268", "0.29328"):
        assert number in out


def test_orbit_raising_matches_the_section_iv_example(capsys):
    """Section IV: 1.05 radii -> synchronous orbit, d = 20 km/s: alpha_w/T = 0.832 kg/kW/day
    at zero payload (read off Fig. IV-8 as 3.85, so about three figures)."""
    data = solve_json(capsys, "earth-orbit-raising-synchronous")
    assert data["trajectory"]["T_p_days"] == 30.0
    # Table IV-4 synchronous column at 30 days: J = 8.3333 ... 8.3693 over C = 100 ... 20 km/s
    assert 8.3333 <= data["trajectory"]["J"] <= 8.3693
    assert data["A"]["alpha_w_max"] / 30.0 == pytest.approx(0.832, rel=3e-3)


@pytest.mark.parametrize("preset", PRESETS, ids=[p.name for p in PRESETS])
def test_every_preset_solves(capsys, preset):
    data = solve_json(capsys, preset.path)
    # the echo is flat by key path and carries every value of the file, as in the file
    loaded = missionfile.load(preset.path)
    echo = data["mission"]
    assert all("." in key for key in echo)
    for section, keys in loaded.items():
        for key, value in keys.items():
            assert echo[f"{section}.{key}"] == json_safe(value), f"{section}.{key}"
    for key in ("T_D_days", "T_H_days", "T_C_days", "T_HP_days", "T_p_days", "J_D", "J_H", "J_C",
                "J"):
        value = data["trajectory"][key]
        assert value is not None and math.isfinite(value) and value >= 0
    total = sum(data["trajectory"][k] for k in ("T_D_days", "T_H_days", "T_C_days"))
    mission = missionfile.load(preset.path)["mission"]
    if mission["kind"] == "interplanetary":
        assert total == pytest.approx(mission["duration_days"], rel=1e-9)
    assert data["A"]["feasible"] is True
    assert 0 < data["A"]["mu_L"] < 1
    for fmt in ("--markdown", "--csv"):
        assert cli.main(["solve", str(preset.path), fmt]) == 0
        assert capsys.readouterr().out


def test_variation_d_preset_has_a_minimum_gross_mass(capsys):
    data = solve_json(capsys, "jupiter-flyby-given-net-mass")
    d = data["D"]
    assert d["feasible"] is True and d["mean"] == "AM"
    # the net mass and power plant are given: the gross mass they imply is consistent
    assert d["m_0_kg"] * d["mu_w"] == pytest.approx(3000.0, rel=1e-6)
    assert d["m_0_kg"] * d["mu_L"] == pytest.approx(2500.0, rel=1e-6)
