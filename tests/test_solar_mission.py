"""Solar-electric missions through the analysis: the ideal engine on the array's power (J_eff
in the handbook's sizing) and missions flown with real thrusters."""

from __future__ import annotations

import math
import re

import pytest

from lowthrust_tui import analysis, engine, solar_mission
from lowthrust_tui.errors import MissionError

IDEAL = {
    "mission": {"name": "Mars on an array", "duration_days": 700.0, "target": "mars",
                "heliocentric": "rendezvous"},
    "departure": {"mode": "spiral", "planet": "earth", "parking_radius": 2.0},
    "arrival": {"mode": "spiral", "parking_radius": 2.0},
    "heliocentric": {"thrust": "variable", "source": "computed"},
    "powerplant": {"specific_mass_kg_per_kw": 20.0, "kind": "solar"},
    "thruster": {"efficiency_parameter_km_s": 20.0},
}

FLOWN = {
    "mission": {"name": "Mars on NSTARs", "duration_days": 1500.0, "target": "mars",
                "heliocentric": "rendezvous"},
    "departure": {"mode": "spiral", "planet": "earth", "parking_radius": 1.1},
    "arrival": {"mode": "spiral", "parking_radius": 2.0},
    "powerplant": {"specific_mass_kg_per_kw": 20.0, "kind": "solar", "power_1au_kw": 10.0},
    "thruster": {"model": "nstar", "count": 2.0, "mass_per_thruster_kg": 30.0},
    "vehicle": {"gross_mass_kg": 1500.0},
}


def _copy(mission: dict, **changes) -> dict:
    out = {s: dict(v) for s, v in mission.items()}
    for path, value in changes.items():
        section, key = path.split("__")
        out.setdefault(section, {})[key] = value
    return out


@pytest.fixture(scope="module")
def ideal():
    return analysis.solve(IDEAL)


@pytest.fixture(scope="module")
def flown():
    return analysis.solve(FLOWN)


def test_the_ideal_engine_on_solar_power_takes_J_eff(ideal):
    t = ideal.trajectory
    assert ideal.variations["A"]["feasible"], ideal.warnings
    # the heliocentric J_eff against a direct solve at the split's T_H (PCHIP between nodes)
    direct = engine.solar_J_transfer("earth", "mars", t["T_H_days"], kind="rendezvous")
    assert t["J_H"] == pytest.approx(direct.J, rel=1e-3)
    # a spiral stays at its planet: J_eff = J / s there
    s_mars = engine.solar_power_fraction(engine.get_planet("mars").distance_au)
    table = engine.spiral_requirement("mars", 2.0, t["T_C_days"]).J
    assert t["J_C"] == pytest.approx(table / s_mars, rel=1e-9)
    assert "J_eff" in t["sources"]["J_H"] and "/ s =" in t["sources"]["J_C"]


def test_solar_power_costs_more_than_constant_power_outward(ideal):
    nuclear = analysis.solve(_copy(IDEAL, powerplant__kind="nuclear"))
    assert ideal.trajectory["J"] > nuclear.trajectory["J"]
    assert ideal.variations["A"]["mu_L"] < nuclear.variations["A"]["mu_L"]


def test_a_flown_mission_adds_up(flown):
    legs = [flown.variations[k] for k in ("flight_departure", "flight_heliocentric",
                                          "flight_capture")]
    totals = flown.variations["thrusters"]
    assert totals["feasible"], flown.warnings
    assert totals["propellant_kg"] == pytest.approx(sum(leg["propellant_kg"] for leg in legs))
    assert totals["delta_v_km_s"] == pytest.approx(sum(leg["delta_v_km_s"] for leg in legs))
    t = flown.trajectory
    assert t["T_D_days"] + t["T_H_days"] + t["T_C_days"] == pytest.approx(1500.0)
    assert t["T_C_days"] == pytest.approx(legs[2]["elapsed_days"], abs=0.5)
    # payload: what the propellant, the array (α_w P0) and the thrusters leave
    assert totals["m_L_kg"] == pytest.approx(1500.0 - totals["propellant_kg"]
                                             - 20.0 * 10.0 - 2 * 30.0)
    # the heliocentric leg stays under the ideal engine's bound
    helio = legs[1]
    assert legs[0]["propellant_kg"] > 0 and helio["miss_km"] < 1000.0
    assert 1500.0 - legs[0]["propellant_kg"] - helio["propellant_kg"] < helio["m_final_ideal_kg"]


def test_every_flown_number_is_described(flown):
    from lowthrust_tui.quantities import QUANTITIES

    out = flown.to_dict()
    for section in (*solar_mission.SECTIONS, "trajectory"):
        for key, value in out[section].items():
            if isinstance(value, float):
                assert (section, key) in QUANTITIES, (section, key)


def test_throughput_beyond_the_qualified_is_warned(flown):
    totals = flown.variations["thrusters"]
    assert totals["throughput_kg"] > totals["qualified_throughput_kg"] == 235.0
    assert any("beyond its published 235 kg" in w for w in flown.warnings)


def test_real_thrusters_need_the_array_and_the_launch_mass():
    bad = _copy(FLOWN)
    bad["powerplant"].pop("power_1au_kw")
    with pytest.raises(MissionError, match="power_1au_kw"):
        analysis.solve(bad)
    with pytest.raises(MissionError, match="whole number"):
        analysis.solve(_copy(FLOWN, thruster__count=1.5))
    with pytest.raises(MissionError, match="departure.mode = 'escape'"):
        analysis.solve(_copy(FLOWN, departure__v_inf_km_s=3.0))


def test_payload_against_array_power_and_its_optimum():
    launch = _copy(FLOWN, departure__mode="escape", departure__v_inf_km_s=2.0,
                   arrival__mode="none", mission__duration_days=600.0)
    values = [8.0, 11.0, 16.0]
    out = analysis.sweep(launch, "powerplant.power_1au_kw", values)
    m_L = out["m_L_kg"]
    assert all(math.isfinite(x) for x in m_L)
    best_P, best_m = solar_mission.payload_optimum(values, m_L)
    assert best_m >= max(m_L) - 1e-9 and values[0] <= best_P <= values[-1]


def test_the_spirals_fly_on_the_power_at_their_planet_and_the_thruster_curve(flown):
    """Item 5: the departure spiral gets the array's power at Earth's distance, the capture
    spiral P0 s(r) at Mars's; each runs the NSTAR curve at its share of that power."""
    P0 = FLOWN["powerplant"]["power_1au_kw"]
    s = {p: engine.solar_power_fraction(engine.get_planet(p).distance_au) for p in
         ("earth", "mars")}
    assert s["earth"] == pytest.approx(1.0, abs=1e-4)   # the table's Earth: 1.000001 AU
    for leg, power_kw in (("flight_departure", P0 * s["earth"]),
                          ("flight_capture", P0 * s["mars"])):
        spiral = flown.variations[leg]
        assert spiral["power_kw"] == pytest.approx(power_kw, rel=1e-9), leg
        n = spiral["n_operating"]
        top = engine.electric_thruster("nstar").max_power_kw   # capped at its maximum
        one = engine.thruster_performance("nstar", min(power_kw / n, top))
        assert spiral["thrust_mN"] == pytest.approx(n * one.thrust_mN, rel=1e-9), leg
        assert spiral["isp_s"] == pytest.approx(one.isp_s, rel=1e-9), leg
    # Mars's weaker sunlight: less thrust than at Earth
    assert (flown.variations["flight_capture"]["thrust_mN"]
            < flown.variations["flight_departure"]["thrust_mN"])


def test_the_flight_along_its_path_is_the_power_and_the_thruster_curve(flown):
    """Item 6 (the app's plots): leg after leg on the mission's clock, the power is P0 s(r)
    at each point's distance and the thrust and Isp are the NSTAR curve at each operating
    thruster's share of it (the thrust times the throttle)."""
    import numpy as np

    h = analysis.flight_histories(FLOWN)
    t = flown.trajectory
    names = [leg[0] for leg in h["legs"]]
    assert names == ["departure spiral", "heliocentric transfer", "capture spiral"]
    assert all(leg[3] for leg in h["legs"])
    ends = [leg[2] for leg in h["legs"]]
    assert ends[0] == pytest.approx(t["T_D_days"])
    assert ends[1] == pytest.approx(t["T_D_days"] + t["T_H_days"])
    assert ends[2] == pytest.approx(FLOWN["mission"]["duration_days"], abs=0.5)
    assert np.all(np.diff(h["t_days"]) >= 0) and h["t_days"][0] == 0.0
    assert {h["thruster"], h["count"]} == {"nstar", 2}
    s = np.asarray(engine.solar_power_fraction(h["r_au"]), dtype=float)
    np.testing.assert_allclose(h["power_kw"], 10.0 * s, rtol=1e-9)
    top = engine.electric_thruster("nstar").max_power_kw
    firing = np.isfinite(h["isp_s"])
    assert firing.sum() >= 4 and (~firing).sum() >= 1   # it thrusts and it coasts
    for P, n, sigma, F, isp in zip(*(h[k][firing] for k in (
            "power_kw", "n_operating", "throttle", "thrust_mN", "isp_s")), strict=True):
        one = engine.thruster_performance("nstar", min(P / n, top))
        assert F == pytest.approx(n * one.thrust_mN * sigma, rel=1e-9)
        assert isp == pytest.approx(one.isp_s, rel=1e-9)
    # the legs' own figures: the spirals' power and thrust as the results report them
    for leg, i in (("flight_departure", 0), ("flight_capture", -1)):
        assert h["power_kw"][i] == pytest.approx(flown.variations[leg]["power_kw"])
        assert h["thrust_mN"][i] == pytest.approx(flown.variations[leg]["thrust_mN"])


def test_the_ideal_thruster_has_no_flight_to_plot():
    with pytest.raises(MissionError, match="ideal thruster"):
        analysis.flight_histories(_copy(FLOWN, thruster__model="ideal"))


# a dated mission flown with real thrusters: the launch date and the launch vehicle's C3 were
# ignored without a word (the flight was the circular, free-phase one whatever the date)
DATED_FLOWN = {
    "mission": {"name": "Mars on NSTARs, dated", "duration_days": 500.0, "target": "mars",
                "heliocentric": "rendezvous", "launch": "2028-10-01"},
    "departure": {"mode": "launch", "planet": "earth", "c3_km2_s2": 4.0},
    "arrival": {"mode": "none"},
    "powerplant": {"specific_mass_kg_per_kw": 10.0, "kind": "solar", "power_1au_kw": 10.0},
    "thruster": {"model": "nstar", "count": 2.0},
    "vehicle": {"gross_mass_kg": 1000.0},
}


def test_a_dated_flown_mission_flies_the_dated_3d_transfer_from_its_launch_date():
    r = analysis.solve(DATED_FLOWN)
    flight = r.variations["flight_heliocentric"]
    # the same flight asked of the engine directly: Earth on 2028-10-01 to Mars 500 d later,
    # V∞ = √C3 = 2 km/s, on the mission's array and thrusters
    direct = engine.thruster_transfer(
        "earth", "mars", 500.0, launch="2028-10-01", thruster="nstar", count=2,
        power_1au_kw=10.0, m0_kg=1000.0, kind="rendezvous", v_inf_km_s=2.0)
    assert direct.converged and flight["feasible"]
    assert flight["propellant_kg"] == pytest.approx(direct.propellant_kg, rel=1e-9)
    assert "launch 2028-10-01" in r.trajectory["sources"]["J_H"]
    assert "arrival 2030-02-13" in r.trajectory["sources"]["J_H"]
    # another date is another flight (it was the same circular one for every date)
    later = analysis.solve(_copy(DATED_FLOWN, mission__launch="2029-06-01"))
    assert later.variations["flight_heliocentric"]["propellant_kg"] != pytest.approx(
        flight["propellant_kg"], rel=1e-3)


def test_a_flown_mission_with_a_launch_window_says_it_flies_the_first_date():
    window = _copy(DATED_FLOWN, mission__launch=None,
                   mission__launch_window=["2028-10-01", "2028-12-01"])
    window["mission"].pop("launch")
    r = analysis.solve(window)
    assert any("launch window is not searched" in w and "2028-10-01" in w for w in r.warnings)
    same = analysis.solve(DATED_FLOWN)
    assert r.variations["flight_heliocentric"]["propellant_kg"] == pytest.approx(
        same.variations["flight_heliocentric"]["propellant_kg"], rel=1e-9)


def test_the_source_line_names_the_power_model():
    assert solar_mission.describe_power(IDEAL) == "array s(r) of GMAT/EMTG"
    # a nuclear flown mission was described as flown on the GMAT/EMTG array curve
    nuclear = _copy(FLOWN, powerplant__kind="nuclear")
    assert solar_mission.describe_power(nuclear) == "constant (nuclear) power"


def test_trip_times_the_solar_solver_cannot_answer_are_named_not_a_traceback(monkeypatch):
    """The solar J_eff curve gave its failed trip times as bare tuples, and the split's
    warning about them (``first.T_days``) raised AttributeError: Saturn on an array, whose
    shortest trip times do not converge, ended in a traceback."""
    from collections import OrderedDict
    from dataclasses import replace

    from lowthrust_tui.computed import FailedNode
    from lowthrust_tui.engine import solar_transfers

    real = solar_transfers.solar_J_transfer

    def short_ones_fail(origin, target, T_days, **kwargs):
        res = real(origin, target, T_days, **kwargs)
        return res if T_days > 300.0 else replace(res, converged=False, reason="made to fail")

    monkeypatch.setattr(solar_transfers, "solar_J_transfer", short_ones_fail)
    monkeypatch.setattr(solar_mission, "_CURVES", OrderedDict())
    curve = solar_mission.solar_curve(IDEAL, 150.0, 700.0)
    assert curve.failed and all(isinstance(node, FailedNode) and node.T_days <= 300.0
                                and node.reason == "made to fail" and not node.no_payload
                                for node in curve.failed)
    report = analysis.solve(IDEAL)
    (warning,) = [w for w in report.warnings if w.startswith("computed transfer: no answer")]
    first_days = float(re.search(r"\(at (\d+) d: made to fail; used ", warning).group(1))
    assert first_days <= 300.0


def test_a_decay_the_ideal_engine_does_not_model_is_a_warning_not_silence(ideal):
    """The ideal engine's J_eff weighs by s(r) at launch: a power decay changes no number,
    and the report says it is not modelled (and field_effect that it has no effect)."""
    decaying = analysis.solve(_copy(IDEAL, powerplant__decay_per_year=0.02))
    assert decaying.trajectory["J_H"] == ideal.trajectory["J_H"]
    assert decaying.variations["A"]["mu_L"] == ideal.variations["A"]["mu_L"]
    (warning,) = [w for w in decaying.warnings if "decay" in w]
    assert "2 %/yr" in warning and "not modelled" in warning
    assert not any("decay" in w for w in ideal.warnings)
    assert "powerplant.decay_per_year" in decaying.to_dict()["no_effect"]


def test_a_flown_mission_does_not_refuse_a_table_source_it_never_reads(flown):
    """heliocentric.source = 'table' on a mission flown with real thrusters was refused
    ("Table IV-1 has no circular-orbit targets", or the ideal engine's J_eff wording) though
    the flown path never reads it: now it is kept and said to have no effect."""
    from lowthrust_tui import schema

    for target in ("mars", "orbit"):
        tabled = _copy(FLOWN, heliocentric__source="table", mission__target=target)
        if target == "orbit":
            tabled["mission"]["target_radius_au"] = 1.3
            tabled["arrival"]["mode"] = "none"
        assert schema.cross_check(tabled) == []
        assert analysis.field_effect(tabled, "heliocentric.source").startswith(
            "has no effect: the mission is flown with real thrusters")
    same = analysis.solve(_copy(FLOWN, heliocentric__source="table")).to_dict()
    for key, value in flown.to_dict().items():
        assert key in ("mission", "no_effect") or same[key] == value, key
    ideal = _copy(IDEAL, heliocentric__source="table")
    assert {path for path, _ in schema.cross_check(ideal)} == {"heliocentric.source"}
