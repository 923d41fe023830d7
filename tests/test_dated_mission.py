"""Dated missions: the schema's fields and rules, the split, the launch window, the cache."""

from __future__ import annotations

import datetime

import pytest

from lowthrust_tui import analysis, dated_curves, engine, missionfile, schema
from lowthrust_tui.engine.dated import dated_transfer
from lowthrust_tui.errors import MissionError


@pytest.fixture(autouse=True)
def _own_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    dated_curves.clear_memory_cache()
    yield
    dated_curves.clear_memory_cache()


def mission(**changes) -> dict:
    base = {
        "mission": {"name": "dated", "duration_days": 400.0, "target": "mars",
                    "heliocentric": "rendezvous", "launch": "2028-10-01"},
        "departure": {"mode": "launch", "planet": "earth", "c3_km2_s2": 4.0},
        "arrival": {"mode": "none"},
        "heliocentric": {"thrust": "variable"},
        "powerplant": {"specific_mass_kg_per_kw": 10.0},
    }
    for path, value in changes.items():
        section, key = path.split("__")
        if value is None:
            base[section].pop(key, None)
        else:
            base.setdefault(section, {})[key] = value
    return base


def test_date_fields_read_text_and_toml_dates_and_refuse_the_rest():
    launch = schema.FIELDS_BY_PATH["mission.launch"]
    assert launch.validate("2028-10-01") == "2028-10-01"
    assert launch.validate(datetime.date(2028, 10, 1)) == "2028-10-01"
    for bad in ("2028-13-01", "soon", "2051-01-01", 2028):
        with pytest.raises(schema.FieldError):
            launch.validate(bad)
    window = schema.FIELDS_BY_PATH["mission.launch_window"]
    assert window.validate("2028-06-01, 2029-06-01") == ["2028-06-01", "2029-06-01"]
    with pytest.raises(schema.FieldError, match="before the first"):
        window.validate(["2029-06-01", "2028-06-01"])


def test_mission_files_take_launch_dates_windows_and_target_elements(tmp_path):
    path = tmp_path / "m.toml"
    path.write_text('[mission]\nduration_days = 900.0\ntarget = "elements"\n'
                    'heliocentric = "rendezvous"\nlaunch_window = ["2030-01-01", 2030-06-01]\n'
                    '[departure]\nmode = "launch"\nc3_km2_s2 = 9.0\n[arrival]\nmode = "none"\n'
                    '[target_elements]\nname = "Vesta by hand"\na_au = 2.3616594\ne = 0.0883513\n'
                    'i_deg = 7.14154\nraan_deg = 103.80606\nargp_deg = 151.0156\n'
                    'M_deg = 311.6920605\nepoch = 2021-07-01\n'
                    '[powerplant]\nspecific_mass_kg_per_kw = 10.0\n')
    loaded = missionfile.load(path)
    assert loaded["mission"]["launch_window"] == ["2030-01-01", "2030-06-01"]
    assert loaded["target_elements"]["epoch"] == "2021-07-01"


@pytest.mark.parametrize("changes", [
    {}, {"mission__launch": None, "mission__launch_window": ["2028-06-01", "2029-06-01"]},
    {"mission__target": "vesta", "departure__c3_km2_s2": 0.0},
])
def test_a_dated_mission_is_saved_and_read_back_as_it_was(changes, tmp_path):
    # the round trip of tests/test_missionfile.py draws no dates (its missions are solved)
    given = missionfile.validate(mission(**changes))
    assert missionfile.loads(missionfile.dumps(given)) == given
    path = tmp_path / "m.toml"
    missionfile.save(given, path)
    assert missionfile.load(path) == given


@pytest.mark.parametrize("changes, path", [
    ({"mission__target": "vesta", "mission__launch": None}, "mission.target"),
    ({"mission__launch_window": ["2028-06-01", "2028-09-01"]}, "mission.launch_window"),
    ({"departure__mode": "spiral"}, "departure.c3_km2_s2"),
    ({"mission__target": "orbit", "mission__target_radius_au": 2.8}, "mission.target"),
    ({"mission__target": "vesta", "arrival__mode": "spiral"}, "arrival.mode"),
    ({"mission__target": "elements"}, "target_elements.a_au"),
    ({"mission__launch": "2050-06-01"}, "mission.duration_days"),
    ({"mission__launch": None}, "departure.mode"),
])
def test_the_dated_rules_name_the_field_to_fix(changes, path):
    problems = schema.cross_check(mission(**changes))
    assert path in [p for p, _ in problems]
    with pytest.raises(MissionError):
        analysis.solve(mission(**changes))


def test_a_dated_mission_without_spirals_is_the_dated_transfer_itself():
    report = analysis.solve(mission())
    t = report.trajectory
    single = dated_transfer("earth", "mars", "2028-10-01", 400.0, c3=4.0)
    assert t["J_H"] == pytest.approx(single.J, rel=1e-9) and t["J"] == t["J_H"]
    assert t["launch"] == "2028-10-01" and t["arrival"] == "2029-11-05"
    assert t["T_H_days"] == 400.0 and t["revolutions"] == single.revolutions
    assert "dated" in t["profile"] and t["sources"]["J_H"].startswith("dated:")
    assert report.variations["A"]["feasible"]


def test_the_split_with_a_capture_spiral_sums_and_the_surface_is_the_solver():
    """With a capture spiral the split searches T_H over the interpolated surface: the
    phases add up to T, J = J_H + J_C, and the interpolated J_H at the chosen point is the
    dated transfer solved there (1 %)."""
    report = analysis.solve(mission(arrival__mode="spiral", arrival__parking_radius=2.0,
                                    mission__duration_days=600.0))
    t = report.trajectory
    assert t["T_H_days"] + t["T_C_days"] == pytest.approx(600.0)
    assert t["J"] == pytest.approx(t["J_H"] + t["J_C"])
    assert 150.0 <= t["T_H_days"] <= 600.0 and t["T_C_days"] > 0
    exact = dated_transfer("earth", "mars", "2028-10-01", t["T_H_days"], c3=4.0)
    assert t["J_H"] == pytest.approx(exact.J, rel=1e-2)


def test_a_second_solve_of_a_dated_mission_solves_nothing():
    analysis.solve(mission(arrival__mode="spiral", mission__duration_days=500.0))
    dated_curves.clear_memory_cache()                      # from the disk cache
    again = analysis.solve(mission(arrival__mode="spiral", mission__duration_days=500.0))
    assert "; 0 transfers solved" in again.trajectory["sources"]["J_H"]


def test_the_launch_window_chooses_the_date_of_best_payload():
    window = ["2028-08-01", "2028-12-01"]
    m = mission(mission__launch=None, mission__launch_window=window)
    chosen = analysis.solve(m)
    best = chosen.variations["A"]["mu_L"]
    assert window[0] <= chosen.trajectory["launch"] <= window[1]
    for date in ("2028-08-01", "2028-10-01", "2028-12-01"):
        fixed = analysis.solve(mission(mission__launch=date))
        assert fixed.variations["A"]["mu_L"] <= best + 1e-9, date


def test_launch_energy_helps_a_dated_mission():
    low = analysis.solve(mission(departure__c3_km2_s2=0.0)).trajectory["J"]
    high = analysis.solve(mission(departure__c3_km2_s2=16.0)).trajectory["J"]
    assert high < low


def test_a_dated_capture_spiral_between_table_radii_is_marked_as_the_circular_one():
    """The dated split said nothing of the Table IV-3 fit it used between the listed radii
    (the shipped preset captures to 1.2 Mars radii, between 1.05 and 2): the circular
    split marks that phase (analysis._range_warnings), the dated one now does too."""
    words = "capture spiral fit interpolated between Table IV-3 radii"
    dated = analysis.solve(missionfile.load(missionfile.preset_path("mars-orbiter-dated-2028")))
    t = dated.trajectory
    fit = engine.spiral_requirement("mars", 1.2, t["T_C_days"])
    assert fit.interpolated and fit.valid  # interpolated, inside its validity: kept
    assert t["sources"]["J_C"] == "Table IV-3 (Mars, r_p = 1.2)"
    assert t["J_C"] == pytest.approx(float(fit.J), rel=1e-12)
    assert words in dated.warnings
    circular = missionfile.load(missionfile.preset_path("mars-orbiter"))  # J_H computed
    circular["arrival"]["parking_radius"] = 1.2
    assert words in analysis.solve(circular).warnings
    listed = mission(arrival__mode="spiral", arrival__parking_radius=2.0,
                     mission__duration_days=600.0)  # a listed radius: no word
    assert not any("interpolated" in w for w in analysis.solve(listed).warnings)


class _Surface:
    """A stand-in for a dated J_H surface: J_H = B/T_H [m²/s³, days], at any start date."""

    def __init__(self, B):
        self.B, self.listener, self.solved, self.cached = B, None, 0, 0
        self.case = dated_curves.DatedCase("earth", "mars", "rendezvous", "variable", 0.0)

    def values(self, start, T_H):
        return {"J": self.B / T_H, "T_HP": T_H, "v_inf": 0.0, "revolutions": 0}

    def save(self):
        pass


@pytest.mark.parametrize("share", [0.15, 0.04])
def test_the_dated_split_widens_its_search_and_says_when_t_h_is_at_its_edge(share,
                                                                          monkeypatch):
    """J_H = B/T_H with J_C = A/T_C has its optimum at T_H/T = √B/(√A + √B). The dated
    split searched T_H from 0.25 T only and said nothing when the optimum sat there; it
    now widens to 0.08 T as the circular split does, and warns as it does when the
    optimum is still at the edge."""
    from lowthrust_tui import dated_mission

    T, A = 1000.0, 100.0
    B = A * (share / (1 - share)) ** 2
    monkeypatch.setattr(dated_mission, "_surface", lambda m: _Surface(B))
    warnings: list[str] = []
    split, _ = dated_mission.dated_split(mission(arrival__mode="spiral"), T, None,
                                         lambda t: A / t, {}, warnings, payload=None)
    assert split.feasible and split.T_H_days + split.T_C_days == pytest.approx(T)
    edge = [w for w in warnings if "shortest trip time searched" in w]
    if share > 0.08:
        assert split.T_H_days == pytest.approx(share * T, abs=1.0) and not edge
        assert split.J == pytest.approx(B / (share * T) + A / ((1 - share) * T), rel=1e-6)
    else:
        assert split.T_H_days == pytest.approx(0.08 * T, abs=1.0)
        assert edge == [f"the optimum T_H = {split.T_H_days:.1f} d is at the shortest trip "
                        "time searched (80.0 d)"]


def test_a_dated_mission_on_solar_power_takes_j_eff_as_the_circular_one():
    """On solar power the circular split takes J_eff = ∫a²/s dt (solar_mission.solar_curve);
    the dated split took the constant-power J (0.623 m²/s³ for the solar Mars orbiter
    preset against its J_eff 1.153) and said nothing. Now the dated transfers carry the
    array's weight, and the circular split's solar warnings."""
    from lowthrust_tui import solar_mission

    m = mission(powerplant__kind="solar")
    report = analysis.solve(m)
    t = report.trajectory
    power = solar_mission.power_system(analysis._merged(m))
    weighted = dated_transfer("earth", "mars", "2028-10-01", 400.0, c3=4.0, power=power)
    assert t["J_H"] == pytest.approx(weighted.J, rel=1e-9)
    assert weighted.J > 1.2 * dated_transfer("earth", "mars", "2028-10-01", 400.0, c3=4.0).J
    assert "solar-electric J_eff = ∫a²/s dt" in t["sources"]["J_H"]
    constant = analysis.solve(mission(powerplant__kind="solar", heliocentric__thrust="constant"))
    assert constant.trajectory["J_H"] == pytest.approx(weighted.J, rel=1e-9)
    assert "heliocentric.thrust = 'constant' is not used" in " ".join(constant.warnings)
    nuclear = analysis.solve(mission(heliocentric__thrust="constant")).warnings
    assert not any("not used" in w for w in nuclear)


def test_the_inner_orbit_warning_reads_a_dated_target_without_a_traceback():
    from lowthrust_tui import solar_mission

    m = analysis._merged(mission(powerplant__kind="solar", mission__target="vesta"))
    assert solar_mission.inner_orbit_warning(m) == ""  # Vesta: perihelion 2.15 AU
    m = analysis._merged(mission(powerplant__kind="solar", mission__target="elements"))
    m["target_elements"] = {"a_au": 0.4, "e": 0.1}
    assert solar_mission.inner_orbit_warning(m).startswith(
        "the target (perihelion 0.36 AU) lies inside 0.5 AU")
    m["target_elements"]["name"] = "Sun-grazer"
    assert solar_mission.inner_orbit_warning(m).startswith("Sun-grazer (perihelion 0.36 AU)")
    m = analysis._merged(mission(powerplant__kind="solar", mission__target="mercury"))
    assert solar_mission.inner_orbit_warning(m).startswith("Mercury lies inside 0.5 AU")


def test_a_short_dated_split_is_not_widened_below_the_solvers_trip_times(monkeypatch):
    """At T = 80 d, 0.08 T = 6.4 d would put the surface's nodes below the dated solver's
    5 d (a refusal: the whole split infeasible): the search stays at 0.25 T and says so."""
    from lowthrust_tui import dated_mission

    T, A, share = 80.0, 100.0, 0.04
    monkeypatch.setattr(dated_mission, "_surface",
                        lambda m: _Surface(A * (share / (1 - share)) ** 2))
    warnings: list[str] = []
    split, _ = dated_mission.dated_split(mission(arrival__mode="spiral"), T, None,
                                         lambda t: A / t, {}, warnings, payload=None)
    assert split.T_H_days == pytest.approx(0.25 * T, abs=1.0)
    assert warnings == [f"the optimum T_H = {split.T_H_days:.1f} d is at the shortest trip "
                        "time searched (20.0 d)"]


def test_the_heliocentric_source_of_a_dated_mission_changes_nothing_and_says_so():
    m = mission()
    why = analysis.field_effect(m, "heliocentric.source")
    assert why.startswith("has no effect: a dated mission's J_H is the dated transfer")
    assert analysis.solve(m).to_dict()["no_effect"]["heliocentric.source"] == why
    base = analysis.solve(m).trajectory["J"]
    assert analysis.solve(mission(heliocentric__source="computed")).trajectory["J"] == base
    undated = missionfile.load(missionfile.preset_path("mars-orbiter"))
    assert analysis.field_effect(undated, "heliocentric.source") == ""
