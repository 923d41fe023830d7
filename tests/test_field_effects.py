"""Inputs that change nothing say so (issue 20 item 5): ``analysis.field_effect`` names why a
field cannot change any result of this mission, for ``sweep`` and for the form."""

from __future__ import annotations

import math

import pytest

from lowthrust_tui import analysis, missionfile, schema


def _preset(name):
    return missionfile.load(missionfile.preset_path(name))


def test_the_power_of_a_power_system_given_by_mass_changes_nothing():
    m = _preset("saturn-flyby-snap50")
    why = analysis.field_effect(m, "powerplant.power_kw")
    assert "no effect" in why and "mass_kg" in why and "5,750 kg" in why
    del m["powerplant"]["mass_kg"]
    assert analysis.field_effect(m, "powerplant.power_kw") == ""  # now it sets m_w


@pytest.mark.parametrize("edit,path,words", [
    ({"powerplant": {"mass_kg": None, "power_kw": None}}, "vehicle.gross_mass_kg",
     "powerplant"),
    ({"arrival": {"mode": "none"}}, "arrival.parking_radius", "arrival.mode"),
    ({"departure": {"mode": "escape"}}, "departure.parking_radius", "departure.mode"),
    ({}, "mission.target_radius_au", "target"),
    ({"thruster": {"efficiency_table_C_km_s": [20.0, 40.0, 80.0],
                   "efficiency_table_eta": [0.5, 0.7, 0.8]}},
     "thruster.efficiency_parameter_km_s", "efficiency table"),
    ({}, "approach.E1", "calculator"),
])
def test_fields_that_cannot_change_a_result(edit, path, words):
    m = _preset("saturn-flyby-snap50")
    for section, values in edit.items():
        for key, value in values.items():
            if value is None:
                m[section].pop(key, None)
            else:
                m.setdefault(section, {})[key] = value
    why = analysis.field_effect(m, path)
    assert "no effect" in why and words in why, why


def _numbers(report) -> list[float]:
    d = report.to_dict()
    out = [d["trajectory"][k] for k in ("J", "T_p_days")]
    for v in "ABCD":
        if v in d and d[v].get("feasible"):
            out += [d[v][k] for k in ("C_km_s", "mu_L", "mu_w") if k in d[v]]
            out += [d[v].get("m_0_kg", math.nan)]
    return out


def _other_value(field, value):
    lo = field.minimum if field.minimum is not None else 0.0
    hi = field.maximum if field.maximum is not None else 2 * abs(value) + 10
    candidate = value * 1.37 if value else (lo + hi) / 3
    return min(max(candidate, lo * 1.01 + 1e-9), hi * 0.99)


@pytest.mark.parametrize("preset", ["saturn-flyby-snap50", "jupiter-flyby-given-net-mass",
                                    "saturn-rendezvous-high-thrust-escape"])
def test_every_field_said_inert_is_inert_by_a_solve(preset):
    m = _preset(preset)
    base = _numbers(analysis.solve(m))
    inert = analysis.inert_fields(m)
    assert inert, "nothing found"
    for path, why in inert.items():
        field = schema.FIELDS_BY_PATH[path]
        if field.kind != "float" or path.split(".")[0] in schema.CALCULATOR_SECTIONS.values():
            continue
        section, key = path.split(".")
        value = m.get(section, {}).get(key, field.default)
        trial = {s: dict(v) for s, v in m.items()}
        trial.setdefault(section, {})[key] = _other_value(field, value if value else 1.0)
        if schema.cross_check(trial):
            continue
        assert _numbers(analysis.solve(trial)) == pytest.approx(base, rel=1e-12,
                                                                 nan_ok=True), (path, why)


def test_a_field_that_changes_only_variation_a_says_which_it_cannot_change():
    m = _preset("saturn-flyby-snap50")
    why = analysis.field_effect(m, "vehicle.tank_fraction")
    assert why.startswith("has no effect on variations B-D") and "Eq. 2" in why
    assert "vehicle.tank_fraction" not in analysis.inert_fields(m)
    assert "vehicle.tank_fraction" in analysis.inert_fields(m, partial=True)
    # by a solve: B and C stay, A moves
    trial = {s: dict(v) for s, v in m.items()}
    trial["vehicle"]["tank_fraction"] = 0.9
    a, b = analysis.solve(m), analysis.solve(trial)
    assert b.variations["B"]["mu_L"] == a.variations["B"]["mu_L"]
    assert b.variations["C"]["mu_L"] == a.variations["C"]["mu_L"]
    assert b.variations["A"]["mu_L"] != a.variations["A"]["mu_L"]
    assert analysis.solve(m).to_dict()["no_effect"]["vehicle.tank_fraction"] == why


def test_a_launch_c3_without_a_launch_date_changes_nothing_and_says_so():
    """``sweep --field departure.c3_km2_s2`` on a mission without a launch date gave the same
    rows with no reason: the C3 acts only on a dated mission with departure.mode = 'launch'
    (dated_mission._surface); the ideal engine never reads departure.v_inf_km_s."""
    m = _preset("mars-orbiter")
    why = analysis.field_effect(m, "departure.c3_km2_s2")
    assert why.startswith("has no effect: the mission has no launch date") and \
        "mission.launch" in why and "departure.mode = 'launch'" in why
    assert analysis.inert_fields(m)["departure.c3_km2_s2"] == why
    base = _numbers(analysis.solve(m))
    for c3 in (0.0, 9.0):
        trial = {s: dict(v) for s, v in m.items()}
        trial["departure"]["c3_km2_s2"] = c3
        assert _numbers(analysis.solve(trial)) == pytest.approx(base, rel=1e-12, nan_ok=True)
    assert "no launch vehicle" in analysis.field_effect(
        _preset("earth-orbit-raising-synchronous"), "departure.c3_km2_s2")
    assert "thruster.model = 'ideal'" in analysis.field_effect(m, "departure.v_inf_km_s")
    flown = {**m, "thruster": {**m.get("thruster", {}), "model": "nstar"}}
    assert analysis.field_effect(flown, "departure.v_inf_km_s") == ""


def test_a_launch_c3_on_a_dated_mission_acts_only_with_a_launch_vehicle():
    dated = _preset("mars-orbiter-dated-2028")  # C3 = 4 km²/s², mode 'launch': it acts
    assert analysis.field_effect(dated, "departure.c3_km2_s2") == ""
    assert "departure.c3_km2_s2" not in analysis.inert_fields(dated)
    spiral = {**dated, "departure": {"mode": "spiral", "planet": "earth"}}
    assert analysis.field_effect(spiral, "departure.c3_km2_s2") == (
        "has no effect: departure.mode = 'spiral' has no launch vehicle (departure.mode = "
        "'launch' has)")
    # flown with real thrusters, the dated launch's C3 gives the V∞ (V∞ = √C3), and the
    # file's departure.v_inf_km_s is the one that changes nothing
    flown = {**dated, "thruster": {"model": "nstar"}}
    assert analysis.field_effect(flown, "departure.c3_km2_s2") == ""
    assert "gives the V∞ (V∞ = √C3)" in analysis.field_effect(flown, "departure.v_inf_km_s")
