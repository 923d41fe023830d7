"""One range per quantity: the engine's (engine.ranges) is the schema's and the command line's.

The ranges disagreed between the places that checked them: the escape α was ≤ 10 in a
mission file but ≤ 100 on the command line (``lowthrust escape --alpha 50`` answered what
``[escape_spiral] alpha = 50`` refused), a target radius ≤ 100 AU in the schema but ≤ 200 AU
in the engine, trip times 10-20 000 d in the app but 5-40 000 d in the engine. Then the
thruster's d was ≤ 500 km/s in the spiral and orbit-transfer calculators but ≤ 200 in a file
and the dated solver, the parking radius ≤ 1000 planet radii in the spirals calculator but
≤ 100 in a file, the capture gain K₁ ≤ 1e4 in a file but 0 < K₁ ≤ 1000 in the transition
calculator, and the launch V∞ ≤ 15 km/s but its C3 ≤ 400 km²/s² (20 km/s).
"""

import pytest

from lowthrust_tui import missionfile, schema
from lowthrust_tui.commands import escape as escape_cmd
from lowthrust_tui.engine import ranges
from lowthrust_tui.engine.transfers import check_trip_days, resolve_radius_au
from lowthrust_tui.errors import LowThrustError

#: every schema field whose range is one of the engine's
SCHEMA_FIELDS = {
    "mission.target_radius_au": ranges.ORBIT_RADIUS_AU,
    "powerplant.specific_mass_kg_per_kw": ranges.SPECIFIC_MASS_KG_PER_KW,
    "thruster.efficiency_parameter_km_s": ranges.EFFICIENCY_PARAMETER_KM_S,
    "escape_spiral.alpha": ranges.ESCAPE_ALPHA,
    "capture_guidance.alpha": ranges.CAPTURE_ALPHA,
    "departure.c3_km2_s2": ranges.LAUNCH_C3_KM2_S2,
    "departure.v_inf_km_s": ranges.LAUNCH_V_INF_KM_S,
    "departure.parking_radius": ranges.PARKING_RADIUS_PLANET_RADII,
    "arrival.parking_radius": ranges.PARKING_RADIUS_PLANET_RADII,
    "capture_guidance.K1": ranges.CAPTURE_GAIN_K1,
}


@pytest.mark.parametrize("path", sorted(SCHEMA_FIELDS))
def test_the_schema_reads_the_engine_ranges(path):
    field, rng = schema.FIELDS_BY_PATH[path], SCHEMA_FIELDS[path]
    assert (field.minimum, field.maximum) == (rng.minimum, rng.maximum)
    assert not field.min_exclusive and not field.max_exclusive
    assert field.unit == rng.unit


def test_the_command_line_reads_the_engine_ranges():
    """The escape command's options are the calculators' Params, built from the schema."""
    for params, key, rng in ((escape_cmd.ESCAPE, "alpha", ranges.ESCAPE_ALPHA),
                             (escape_cmd.CAPTURE, "alpha", ranges.CAPTURE_ALPHA)):
        assert (params[key].minimum, params[key].maximum) == (rng.minimum, rng.maximum)
    assert (schema.TRIP_TIME_RANGE.minimum, schema.TRIP_TIME_RANGE.maximum) == (
        ranges.TRIP_TIME_DAYS.minimum, ranges.TRIP_TIME_DAYS.maximum)


def test_the_engine_checks_its_own_ranges_at_their_ends():
    trip, radius = ranges.TRIP_TIME_DAYS, ranges.ORBIT_RADIUS_AU
    assert check_trip_days(trip.minimum) == trip.minimum
    assert check_trip_days(trip.maximum) == trip.maximum
    assert resolve_radius_au(radius.minimum) == radius.minimum
    assert resolve_radius_au(str(radius.maximum)) == radius.maximum
    for value in (trip.minimum * 0.999, trip.maximum * 1.001, float("nan")):
        with pytest.raises(ValueError, match="trip time must be between 5 and 40000 days"):
            check_trip_days(value)
    for value in (radius.minimum * 0.999, radius.maximum * 1.001):
        with pytest.raises(ValueError, match="between 0.05 and 200 AU"):
            resolve_radius_au(value)


MISSION = ('[mission]\nduration_days = 1000\ntarget = "orbit"\ntarget_radius_au = {r}\n'
           'heliocentric = "rendezvous"\n[powerplant]\nspecific_mass_kg_per_kw = 20\n')


@pytest.mark.parametrize("radius, ok", [(0.05, True), (150.0, True), (200.0, True),
                                        (200.5, False), (0.049, False)])
def test_a_mission_file_takes_what_the_engine_solves(radius, ok):
    """150 AU was refused by the file although the engine solves to 200 AU."""
    if ok:
        assert missionfile.loads(MISSION.format(r=radius))["mission"]["target_radius_au"] \
            == radius
        assert resolve_radius_au(radius) == radius
    else:
        with pytest.raises(LowThrustError, match="allowed 0.05 <= value <= 200"):
            missionfile.loads(MISSION.format(r=radius))
        with pytest.raises(ValueError, match="between 0.05 and 200 AU"):
            resolve_radius_au(radius)


def test_escape_alpha_is_refused_alike_on_the_command_line_and_in_a_file(capsys):
    from lowthrust_tui.cli import main

    assert main(["escape", "--alpha", "50"]) == 2
    assert "--alpha must lie in 1e-05 <= value <= 10, got 50" in capsys.readouterr().err
    text = '[mission]\nduration_days = 100\n[escape_spiral]\nalpha = 50\n'
    with pytest.raises(LowThrustError, match="allowed 1e-05 <= value <= 10"):
        missionfile.loads(text)
    assert main(["escape", "--alpha", "10", "--json"]) == 0


def test_the_calculators_read_the_engine_ranges():
    """The Transfers screen and ``lowthrust transfer`` (one calculator), the porkchop and the
    coast-linked transfer take what the solvers take."""
    from lowthrust_tui.calculators import coast_linked, porkchop, transfer_sweep

    def ends(rng):
        return (rng.minimum, rng.maximum)

    assert ends(transfer_sweep.DAYS) == ends(ranges.TRIP_TIME_DAYS)
    assert ends(transfer_sweep.RADIUS) == ends(coast_linked.RADIUS) == ends(
        ranges.ORBIT_RADIUS_AU)
    assert ends(porkchop.C3) == ends(ranges.LAUNCH_C3_KM2_S2)
    assert ends(porkchop.ALPHA_W) == ends(ranges.SPECIFIC_MASS_KG_PER_KW)
    assert ends(porkchop.D) == ends(ranges.EFFICIENCY_PARAMETER_KM_S)
    # a cell goes into the mission: the solver's shortest trip, the longest mission
    assert ends(porkchop.TRIP_DAYS) == (ranges.TRIP_TIME_DAYS.minimum, schema.FIELDS_BY_PATH[
        "mission.duration_days"].maximum)


def _calculator_params():
    from lowthrust_tui.calculators import capture, orbit_transfer, spirals, transition
    from lowthrust_tui.calculators.base import params_by_key

    table = {name: params_by_key(module.PARAMS) for name, module in (
        ("spirals", spirals), ("orbit_transfer", orbit_transfer),
        ("transition", transition), ("capture", capture))}
    return {
        "spirals.d": (table["spirals"]["d"], ranges.EFFICIENCY_PARAMETER_KM_S),
        "spirals.r_p": (table["spirals"]["r_p"], ranges.PARKING_RADIUS_PLANET_RADII),
        "orbit_transfer.d": (table["orbit_transfer"]["d"], ranges.EFFICIENCY_PARAMETER_KM_S),
        "orbit_transfer.alpha_w": (table["orbit_transfer"]["alpha_w"],
                                   ranges.SPECIFIC_MASS_KG_PER_KW),
        "transition.K1": (table["transition"]["K1"], ranges.CAPTURE_GAIN_K1),
        "capture.K1": (table["capture"]["K1"], ranges.CAPTURE_GAIN_K1),
    }


@pytest.mark.parametrize("name", sorted(_calculator_params()))
def test_the_calculators_params_read_the_engine_ranges(name):
    """The spirals', orbit transfer's, transition's and capture's forms (and commands) take
    what a mission file takes, both ends included."""
    param, rng = _calculator_params()[name]
    assert (param.minimum, param.maximum) == (rng.minimum, rng.maximum)
    assert not param.min_exclusive and not param.max_exclusive
    assert param.parse(f"{rng.maximum:g}") == rng.maximum
    assert param.parse(f"{rng.minimum:g}") == rng.minimum
    with pytest.raises(ValueError, match="out of range"):
        param.parse(f"{rng.maximum * 1.001:g}")


def test_the_launch_c3_is_the_square_of_the_launch_v_inf():
    """One launch, two spellings: C3 = V∞²."""
    v_inf, c3 = ranges.LAUNCH_V_INF_KM_S, ranges.LAUNCH_C3_KM2_S2
    assert (c3.minimum, c3.maximum) == (v_inf.minimum ** 2, v_inf.maximum ** 2)


@pytest.mark.parametrize("name, rng", [("alpha_w", ranges.SPECIFIC_MASS_KG_PER_KW),
                                       ("d", ranges.EFFICIENCY_PARAMETER_KM_S)])
def test_the_dated_constant_thrust_checks_alpha_w_and_d_at_their_ends(name, rng):
    from lowthrust_tui.engine.dated import _check_thrust

    other = {"alpha_w": 10.0, "d": 20.0}
    for value in (rng.minimum, rng.maximum):
        assert _check_thrust("constant", None, **{**other, name: value}) == "constant"
    for value in (rng.minimum - 0.001, rng.maximum * 1.001, float("nan")):
        with pytest.raises(LowThrustError, match=f"must be {rng.text()}"):
            _check_thrust("constant", None, **{**other, name: value})


def test_the_real_thruster_solver_checks_the_launch_v_inf_at_its_ends():
    from lowthrust_tui.engine.solar_transfers import _check_v_inf

    rng = ranges.LAUNCH_V_INF_KM_S
    assert _check_v_inf(rng.minimum) == rng.minimum
    assert _check_v_inf(rng.maximum) == rng.maximum
    for value in (-1e-9, rng.maximum * 1.001):
        with pytest.raises(ValueError, match="v_inf_km_s must be between 0 and 15 km/s"):
            _check_v_inf(value)


def test_the_transition_solver_checks_the_capture_gain():
    from lowthrust_tui.engine import transition_arrival

    rng = ranges.CAPTURE_GAIN_K1
    for value in (rng.minimum - 1e-9, rng.maximum * 1.001, float("inf")):
        with pytest.raises(ValueError, match="K1 must be between 0 and 1000"):
            transition_arrival(K1=value)
    assert transition_arrival(K1=rng.maximum, n_points=50).K1 == rng.maximum


@pytest.mark.parametrize("c3, T, words", [
    (225.0 * 1.001, 300.0, "C3 must be between 0 and 225 km²/s²"),
    (-1e-9, 300.0, "C3 must be between 0 and 225 km²/s²"),
    (9.0, 40000.0 * 1.001, "trip time must be between 5 and 40000 days"),
    (9.0, 4.99, "trip time must be between 5 and 40000 days"),
])
def test_the_dated_solver_checks_the_same_ranges(c3, T, words):
    from lowthrust_tui.engine import min_J_transfer

    with pytest.raises(LowThrustError, match=words):
        min_J_transfer("earth", "mars", T, launch="2030-01-01", c3=c3)


def test_the_porkchop_grid_checks_the_trip_time_range():
    from lowthrust_tui.engine import porkchop

    with pytest.raises(LowThrustError, match="between 5 and 40000 days"):
        porkchop("earth", "mars", ["2030-01-01"], [200.0, 40001.0])
