"""Inputs that change nothing say so (issue 20 item 5): ``analysis.field_effect`` names why a
field cannot change any result of this mission, for ``sweep`` and for the form."""

from __future__ import annotations

import math

import pytest

from lowthrust_tui import analysis, missionfile, schema

from .test_solar_mission import IDEAL as SOLAR_IDEAL  # the ideal thruster on a solar array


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


def _mission(name: str) -> dict:
    return _with(SOLAR_IDEAL) if name == "solar-ideal" else _preset(name)


@pytest.mark.parametrize("preset", ["saturn-flyby-snap50", "jupiter-flyby-given-net-mass",
                                    "saturn-rendezvous-high-thrust-escape", "solar-ideal"])
def test_every_field_said_inert_is_inert_by_a_solve(preset):
    m = _mission(preset)
    base = _numbers(analysis.solve(m))
    inert = analysis.inert_fields(m)
    assert inert, "nothing found"
    for path, why in inert.items():
        field = schema.FIELDS_BY_PATH[path]
        if path.split(".")[0] in schema.CALCULATOR_SECTIONS.values():
            continue
        section, key = path.split(".")
        new = _trial_value(field, m.get(section, {}).get(key, field.default))
        trial = _with(m, {section: {key: new}})
        if new is None or schema.cross_check(trial):
            continue
        assert _numbers(analysis.solve(trial)) == pytest.approx(base, rel=1e-12,
                                                                 nan_ok=True), (path, why)


def _results(report) -> dict:
    """Everything a report answers (its inputs' echo and its no_effect left out)."""
    return {k: v for k, v in report.to_dict().items() if k not in ("mission", "no_effect")}


def _trial_value(field, value):
    """Another value of a float or choice field, or None."""
    if field.kind == "float":
        return _other_value(field, value if value else 1.0)
    if field.kind == "choice":
        others = [c for c in field.choices if c != value]
        return others[-1] if others else None
    return None


@pytest.mark.slow
@pytest.mark.parametrize("name", ["saturn-flyby-snap50", "solar-ideal"])
def test_every_field_that_changes_nothing_says_so(name):
    """The converse of the test above: each float or choice field changed in turn, and a
    field whose change leaves every answer the same must be said to have no effect (the
    real thrusters' and the solar array's fields on the ideal thruster, a solar array's decay
    under the ideal engine's J_eff, an element target's orbit for a planet were not)."""
    m = _mission(name)
    base = _results(analysis.solve(m))
    inert = analysis.inert_fields(m, partial=True)
    silent = []
    for field in schema.FILE_FIELDS:
        section, key = field.path.split(".")
        if field.path in inert or section in schema.CALCULATOR_SECTIONS.values():
            continue
        new = _trial_value(field, m.get(section, {}).get(key, field.default))
        trial = _with(m, {section: {key: new}})
        if new is None or schema.cross_check(trial):
            continue
        if _results(analysis.solve(trial)) == base:
            silent.append(field.path)
    assert silent == []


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


# --- missions flown with real thrusters -------------------------------------------------

#: Dawn's spacecraft (one NSTAR on a 10-kW array, 1218 kg, launched at 3.3 km/s) to Mars in
#: 800 days: a flown mission that converges in about two seconds
FLOWN = {
    "mission": {"name": "Dawn-like to Mars", "duration_days": 800.0, "target": "mars",
                "heliocentric": "rendezvous"},
    "departure": {"mode": "escape", "planet": "earth", "v_inf_km_s": 3.3},
    "arrival": {"mode": "none"},
    "powerplant": {"specific_mass_kg_per_kw": 10.0, "kind": "solar", "power_1au_kw": 10.0},
    "thruster": {"model": "nstar", "count": 1.0, "duty_cycle": 0.95},
    "vehicle": {"gross_mass_kg": 1218.0},
}
#: the handbook's inputs a flown mission may carry: its own fit constants, an efficiency
#: table, a powerplant mass and power, a net mass
_HANDBOOK_INPUTS = (
    {"departure": {"J_ref": 1.0, "T_ref_days": 100.0, "m": -1.0},
     "arrival": {"J_ref": 1.0, "T_ref_days": 100.0, "m": -1.0},
     "heliocentric": {"J_ref": 10.0, "T_ref_days": 500.0, "m": -1.0, "Tp_ref_days": 400.0,
                      "m_p": 1.0},
     "thruster": {"efficiency_table_C_km_s": [20.0, 40.0, 80.0],
                  "efficiency_table_eta": [0.5, 0.7, 0.8]},
     "powerplant": {"mass_kg": 100.0, "power_kw": 10.0}, "vehicle": {"net_mass_kg": 500.0}},
)
FLOWN_HEAD = "has no effect: the mission is flown with real thrusters (thruster.model = "


def _with(mission: dict, *edits: dict) -> dict:
    out = {s: dict(v) for s, v in mission.items()}
    for edit in edits:
        for section, values in edit.items():
            out.setdefault(section, {}).update(values)
    return out


def _results(report) -> str:
    """Every result of a report (not the inputs echoed, not the notes on them), exactly."""
    import json

    from lowthrust_tui.quantities import json_safe

    d = report.to_dict()
    return json.dumps(json_safe({k: v for k, v in d.items()
                                 if k not in ("mission", "no_effect")}), sort_keys=True)


def _others(field, value) -> list:
    """Valid values of ``field`` other than ``value``."""
    if field.kind == "float":
        return [_other_value(field, value if value else 1.0)]
    if field.kind == "floats":
        return [[x * 1.1 for x in value] if value else [1.0, 2.0, 3.0]]
    if field.kind == "choice":
        return [c for c in field.choices if c != value]
    if field.kind == "date":
        return ["2031-06-01" if value else "2030-01-01"]
    if field.kind == "dates":
        return [["2030-01-01", "2030-03-01"]]
    return [f"{value} (renamed)"]


def _flown_inert_is_inert(base: dict, paths) -> set:
    """Change each of ``paths`` in ``base`` (or in ``base`` with one of the handbook inputs,
    to the first value the file's checks accept) and check the results do not move; the
    paths changed."""
    reference = _results(analysis.solve(base))
    changed = set()
    for path in paths:
        field = schema.FIELDS_BY_PATH[path]
        section, key = path.split(".")
        for extra in ({}, *_HANDBOOK_INPUTS):
            start = _with(base, extra)
            if schema.cross_check(start):
                continue
            here = start.get(section, {}).get(key, field.default)
            trials = [_with(start, {section: {key: v}}) for v in _others(field, here)]
            trial = next((t for t in trials if not schema.cross_check(t)), None)
            if trial is None:
                continue
            assert _results(analysis.solve(start)) == reference, (path, extra)
            assert _results(analysis.solve(trial)) == reference, path
            changed.add(path)
            break
    return changed


def test_every_field_a_flown_mission_does_not_read_says_so_and_changes_nothing():
    """The flown path (solar_mission.solve_thruster_mission) reads no handbook sizing input
    (d, the efficiency table, the thruster mass model, the mean, the fit constants, the
    heliocentric source, the powerplant mass or power, the net mass): each says so, with
    the thruster, and changing it leaves every result as it was (a launch date, window and
    C3 it reads: a dated flight)."""
    inert = {p: why for p, why in analysis.inert_fields(FLOWN).items()
             if why.startswith(FLOWN_HEAD)}
    assert all(why.startswith(FLOWN_HEAD + "'nstar'): ") for why in inert.values())
    handbook = {"thruster.efficiency_parameter_km_s", "thruster.efficiency_table_C_km_s",
                "thruster.efficiency_table_eta", "thruster.specific_mass_model",
                "options.mean", "heliocentric.source", "heliocentric.thrust",
                "heliocentric.J_ref", "heliocentric.m_p", "departure.J_ref", "arrival.m",
                "powerplant.mass_kg", "powerplant.power_kw", "vehicle.net_mass_kg",
                "target_elements.a_au", "thruster.table_power_kw",
                "thruster.thrust_coefficients_mN"}
    assert handbook <= set(inert), handbook - set(inert)
    assert not {"mission.launch", "mission.launch_window", "departure.c3_km2_s2"} & set(inert)
    assert "thruster.model = 'custom'" in inert["thruster.table_isp_s"]
    assert "not the handbook's efficiency η(C)" in inert["thruster.efficiency_parameter_km_s"]
    changed = _flown_inert_is_inert(FLOWN, inert)
    # every one of them changed (target_elements.epoch and the like included)
    assert changed == set(inert), set(inert) - changed
    # the report carries them (the app's message line, the JSON)
    report = analysis.solve(FLOWN).to_dict()
    assert report["no_effect"]["options.mean"] == inert["options.mean"]
    assert set(inert) <= set(report["no_effect"])


def test_a_field_the_flown_mission_reads_is_not_said_to_have_no_effect():
    base = analysis.solve(FLOWN)
    read = ("powerplant.specific_mass_kg_per_kw", "powerplant.power_1au_kw",
            "thruster.duty_cycle", "thruster.count", "thruster.mass_per_thruster_kg",
            "vehicle.gross_mass_kg", "vehicle.tank_fraction", "vehicle.structure_factor",
            "departure.v_inf_km_s", "mission.duration_days", "powerplant.margin")
    for path in read:
        assert analysis.field_effect(FLOWN, path) == "", path
        assert path not in base.no_effect, path
    # and by a solve: the tank fraction (read only by the flown payload) moves it
    tanks = analysis.solve(_with(FLOWN, {"vehicle": {"tank_fraction": 0.9}}))
    assert tanks.variations["thrusters"]["m_L_kg"] < base.variations["thrusters"]["m_L_kg"]
    # the ideal thruster reads them again
    ideal = _with(FLOWN, {"thruster": {"model": "ideal"}})
    assert analysis.field_effect(ideal, "thruster.efficiency_parameter_km_s") == ""
    assert analysis.field_effect(ideal, "options.mean") == ""


@pytest.mark.parametrize("curve,inert,read", [
    ({"table_power_kw": [0.5, 1.0, 1.5, 2.3], "table_thrust_mN": [20.0, 40.0, 60.0, 92.0],
      "table_isp_s": [1900.0, 2500.0, 2900.0, 3100.0]},
     ("thruster.coefficient_order", "thruster.coefficient_power_unit"), "thruster.table_path"),
    ({"thrust_coefficients_mN": [0.0, 40.0], "mass_flow_coefficients_mg_s": [0.5, 1.2],
      "min_power_kw": 0.5, "max_power_kw": 2.3},
     ("thruster.table_path",), "thruster.coefficient_power_unit"),
])
def test_a_custom_thruster_reads_only_its_own_curve(curve, inert, read):
    """A custom thruster given as a table does not read the fit's options, one given as a
    fit the table's path."""
    custom = _with(FLOWN, {"thruster": {"model": "custom", **curve}})
    for path in inert:
        why = analysis.field_effect(custom, path)
        assert why.startswith(FLOWN_HEAD + "'custom'): the custom thruster is "), path
    assert analysis.field_effect(custom, read) == ""
    assert _flown_inert_is_inert(custom, inert) == set(inert)
