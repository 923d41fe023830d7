"""Whole-mission analysis end to end: Section VI-A from the mission description."""

import math

import numpy as np
import pytest

from lowthrust_tui.analysis import MissionError, solve, sweep
from lowthrust_tui.engine import constant_thrust_optimum, spiral_requirement
from lowthrust_tui.engine.mission import PowerLaw

SATURN_VI_A = {
    "mission": {"name": "Saturn flyby", "duration_days": 1000.0, "target": "saturn",
                "heliocentric": "flyby"},
    "departure": {"mode": "spiral", "planet": "earth", "parking_radius": 1.05},
    "powerplant": {"specific_mass_kg_per_kw": 20.0, "mass_kg": 5750.0, "power_kw": 300.0},
    "thruster": {"efficiency_parameter_km_s": 20.0},
}


def test_section_vi_a_end_to_end():
    """The handbook's printed numbers, to the digits it prints."""
    r = solve(SATURN_VI_A).to_dict()
    t, a = r["trajectory"], r["A"]
    assert t["T_H_days"] == pytest.approx(884.73, abs=0.005)
    assert t["T_HP_days"] == pytest.approx(453.20, abs=0.005)
    assert t["T_D_days"] == pytest.approx(115.27, abs=0.005)
    assert t["T_p_days"] == pytest.approx(568.47, abs=0.01)
    assert t["J_H"] == pytest.approx(13.558, abs=5e-4)
    assert t["J_D"] == pytest.approx(4.0865, abs=5e-4)
    assert t["J"] == pytest.approx(17.645, abs=5e-4)
    assert a["mu_L"] == pytest.approx(0.30279, abs=5e-6)
    assert a["C_km_s"] == pytest.approx(56.268, abs=5e-4)
    assert a["mu_1"] == pytest.approx(0.59607, abs=5e-6)
    assert a["eta"] == pytest.approx(0.88783, abs=5e-6)
    assert a["mu_w"] == pytest.approx(0.29328, abs=5e-6)
    assert a["alpha_w_max"] == pytest.approx(48.054, abs=5e-4)
    # "m_0 = 5750/0.293 = 19600 kg" and "m_L = 0.303 (19600) = 5940 kg", printed to 3 figures
    assert a["m_0_kg"] == pytest.approx(19600, rel=0.0025)
    assert a["m_L_kg"] == pytest.approx(5940, rel=0.0025)
    assert any("19.2 kg/kW" in w for w in r["warnings"])


def test_time_split_uses_the_tables_it_names():
    """The departure J is Table IV-3's Earth 1.05-radii fit at the optimum T_D."""
    r = solve(SATURN_VI_A).to_dict()["trajectory"]
    assert r["J_D"] == pytest.approx(float(spiral_requirement("earth", 1.05, r["T_D_days"]).J))
    own = PowerLaw(13.588, 30.0, -0.89256)(r["T_D_days"])
    assert r["J_D"] == pytest.approx(float(own), rel=1e-9)


def test_variation_a_is_the_closed_form_of_the_split():
    r = solve(SATURN_VI_A).to_dict()
    ref = constant_thrust_optimum(20.0, r["trajectory"]["J"], r["trajectory"]["T_p_days"], 20.0)
    assert r["A"]["C_km_s"] == pytest.approx(ref.C, rel=1e-12)


def test_own_fit_constants_replace_the_tables():
    mission = {**SATURN_VI_A,
               "heliocentric": {"J_ref": 30.230, "T_ref_days": 600.0, "m": -2.06470,
                                "Tp_ref_days": 321.034, "m_p": 0.887848},
               "departure": {"mode": "spiral", "planet": "earth", "parking_radius": 1.05,
                             "J_ref": 13.588, "T_ref_days": 30.0, "m": -0.89256}}
    mine = solve(mission).to_dict()["trajectory"]
    built_in = solve(SATURN_VI_A).to_dict()["trajectory"]
    for key in ("T_H_days", "T_D_days", "J"):
        assert mine[key] == pytest.approx(built_in[key], rel=1e-9)


def test_variations_appear_with_their_inputs():
    base = solve(SATURN_VI_A).to_dict()
    assert "B" in base and "C" not in base and "D" not in base
    with_gross = {**SATURN_VI_A, "vehicle": {"gross_mass_kg": 27400.0, "net_mass_kg": 5940.0}}
    r = solve(with_gross).to_dict()
    assert {"A", "B", "C", "D"} <= set(r)
    # D given A's own net mass returns (nearly) A's gross mass: the two problems touch there
    a = r["A"]
    d = solve({**SATURN_VI_A, "vehicle": {"net_mass_kg": a["m_L_kg"]}}).to_dict()["D"]
    assert d["m_0_kg"] == pytest.approx(a["m_0_kg"], rel=2e-3)
    assert d["m_0_kg"] >= a["m_0_kg"] * (1 - 1e-9)


def test_infeasible_is_reported_not_raised():
    mission = {**SATURN_VI_A, "powerplant": {"specific_mass_kg_per_kw": 60.0}}
    a = solve(mission).to_dict()["A"]
    assert a["feasible"] is False
    assert "α_w,max = 48.1 kg/kW" in a["reason"]
    assert math.isnan(a["mu_L"])


def test_contradictory_inputs_raise_mission_error():
    mission = {**SATURN_VI_A, "arrival": {"mode": "spiral", "parking_radius": 5.0}}
    with pytest.raises(MissionError, match="rendezvous"):
        solve(mission)


def test_sweep_over_alpha_w_matches_single_solves():
    values = np.array([5.0, 20.0, 40.0])
    out = sweep(SATURN_VI_A, "powerplant.specific_mass_kg_per_kw", values)
    for v, mu_L in zip(values, out["mu_L"]):
        one = {**SATURN_VI_A, "powerplant": {"specific_mass_kg_per_kw": float(v)}}
        assert mu_L == pytest.approx(solve(one).to_dict()["A"]["mu_L"], rel=1e-12)


def test_orbit_transfer_is_self_consistent():
    """Earth 1.05 radii to synchronous: J is Eq. (11) at the optimum C of that J."""
    from lowthrust_tui.engine import orbit_transfer

    mission = {"mission": {"kind": "orbit-transfer", "duration_days": 30.0},
               "departure": {"planet": "earth", "parking_radius": 1.05},
               "arrival": {"parking_radius": 6.63},
               "powerplant": {"specific_mass_kg_per_kw": 10.0}}
    r = solve(mission).to_dict()
    C = r["A"]["C_km_s"]
    assert r["trajectory"]["J"] == pytest.approx(float(orbit_transfer("earth", 1.05, 6.63, 30.0,
                                                                      C).J), rel=1e-8)
    ref = constant_thrust_optimum(10.0, r["trajectory"]["J"], 30.0, 20.0)
    assert C == pytest.approx(ref.C, rel=1e-8)


def test_efficiency_table_is_used_exactly_and_d_fitted_for_the_variations():
    """A tabulated eta(C) drives variation A; B-D get the least-squares d (Section III)."""
    from lowthrust_tui.engine import (
        TabulatedEfficiency,
        constant_thrust_optimum_iterative,
        thruster_efficiency,
    )

    C = [10.0, 20.0, 30.0, 45.0, 60.0, 80.0, 100.0, 150.0]
    eta = [0.9 * thruster_efficiency(c, 18.0) for c in C]  # a thruster peaking at 90 %
    mission = {**SATURN_VI_A, "thruster": {"efficiency_table_C_km_s": C,
                                           "efficiency_table_eta": eta}}
    r = solve(mission).to_dict()
    t = r["trajectory"]
    ref = constant_thrust_optimum_iterative(20.0, t["J"], T_c=t["T_p_days"],
                                            efficiency=TabulatedEfficiency(C, eta))
    assert r["A"]["mu_L"] == pytest.approx(ref.mu_L, rel=1e-12)
    assert r["A"]["mu_L"] < solve(SATURN_VI_A).to_dict()["A"]["mu_L"]  # 90 % costs payload
    assert any("fitted to the efficiency table" in w for w in r["warnings"])
