"""``lowthrust approach``: parser and handler called directly."""

import argparse
import json
import math

import pytest

from lowthrust_tui.commands import approach as cmd
from lowthrust_tui.engine.approach import approach_impulse, approach_minimum_impulse

MILE_KM = 1.609344


@pytest.fixture()
def parser():
    p = argparse.ArgumentParser(prog="lowthrust")
    sub = p.add_subparsers(dest="command")
    cmd.add_parser(sub)
    return p


def call(parser, capsys, *argv):
    args = parser.parse_args(["approach", *argv])
    code = args.handler(args)
    out, err = capsys.readouterr()
    return code, out, err


def test_normalised_json_fig_2a(parser, capsys):
    code, out, err = call(parser, capsys, "--E1", "0", "--Rp1", "5", "--R", "50", "--json")
    assert code == 0 and err == ""
    data = json.loads(out)
    assert round(data["minimum"]["dV"], 4) == 0.0247
    assert round(data["minimum"]["alpha_2_deg"], 2) == 81.53
    assert data["impulses"] == {}
    assert data["miss_distance"]["dRp_ddV"] < 0


def test_all_directions_json_matches_the_engine(parser, capsys):
    code, out, _ = call(parser, capsys, "--E1", "0", "--Rp1", "0.5", "--R", "100",
                        "--direction", "all", "--json")
    assert code == 0
    data = json.loads(out)
    assert set(data["impulses"]) == {"tangential", "radial", "circumferential", "zero-energy"}
    for name, imp in data["impulses"].items():
        engine = approach_impulse(0.0, 0.5, 100.0, name)
        if engine.feasible:
            assert imp["dV"] == pytest.approx(engine.dV, rel=1e-12)
        else:
            assert imp["dV"] is None and imp["reason"]  # NaN becomes null, with the reason
    assert data["impulses"]["radial"]["feasible"] is False  # Rp1 < 0.99 at R = 100


def test_text_table(parser, capsys):
    code, out, err = call(parser, capsys, "--E1", "0", "--Rp1", "0.5", "--R", "100",
                          "--direction", "all")
    assert code == 0 and err == ""
    assert "minimum" in out and "circumferential" in out
    assert "not possible" in out and "B9" in out  # radial
    assert "transfer ellipse" in out


def test_text_at_the_perigee_shows_appendix_a(parser, capsys):
    code, out, _ = call(parser, capsys, "--E1", "0", "--Rp1", "1.1", "--R", "1.1")
    assert code == 0
    assert "Appendix A" in out and "solution B" in out


def test_dimensional_venus_example(parser, capsys):
    """The report's Venus example with Table I's constants (3750 mi, 6.51 mi/s at the
    surface): E1 = 0.075, Rp1 = 4.5, R = 68.2, v* = 32,750 ft/s."""
    radius = 3750.0 * MILE_KM
    mu = (6.51 * MILE_KM) ** 2 * radius / 2.0
    code, out, err = call(
        parser, capsys,
        "--mu-km3-s2", repr(mu), "--radius-km", repr(radius),
        "--perigee-altitude-km", repr(0.1 * radius),
        "--initial-perigee-radius-km", repr(4.95 * radius),
        "--range-km", repr(75.0 * radius),
        "--v-inf", repr(1.70 * 5280.0), "--speed-unit", "ft/s", "--json",
    )
    assert code == 0 and err == ""
    data = json.loads(out)
    i, d = data["inputs"], data["dimensional"]
    assert round(i["E1"], 3) == 0.075 and round(i["Rp1"], 2) == 4.5 and round(i["R"], 1) == 68.2
    assert d["escape_speed"] == pytest.approx(32750.0, rel=2e-3)
    exact = approach_minimum_impulse(i["E1"], i["Rp1"], i["R"]).dV
    assert d["dv_min"] == pytest.approx(exact * d["escape_speed"], rel=1e-12)
    assert abs(d["dv_min"] / 727.0 - 1.0) < 0.07  # the report's chart-read 727 ft/s


def test_dimensional_text_with_planet(parser, capsys):
    code, out, err = call(parser, capsys, "--planet", "earth", "--perigee-altitude-km", "300",
                          "--initial-perigee-altitude-km", "3000", "--range-km", "500000",
                          "--v-inf", "3")
    assert code == 0 and err == ""
    assert "Earth" in out and "km/s" in out and "km per deg" in out


def test_dimensional_planet_numbers(parser, capsys):
    code, out, _ = call(parser, capsys, "--planet", "Mars", "--perigee-radius-km", "3800",
                        "--initial-perigee-radius-km", "7600", "--range-km", "380000",
                        "--v-inf", "2.5", "--json")
    data = json.loads(out)
    mu, _ = cmd._planet_table()["Mars"]
    v_star = math.sqrt(2 * mu / 3800.0)
    assert data["dimensional"]["escape_speed"] == pytest.approx(v_star, rel=1e-12)
    assert data["inputs"]["E1"] == pytest.approx((2.5 / v_star) ** 2, rel=1e-12)
    assert data["inputs"]["Rp1"] == pytest.approx(2.0) and data["inputs"]["R"] == pytest.approx(100)


@pytest.mark.parametrize(
    "argv, words",
    [
        (["--E1", "abc", "--Rp1", "5", "--R", "50"], "--E1 must be a number"),
        (["--E1", "0", "--Rp1", "5"], "missing --R"),
        (["--E1", "0", "--Rp1", "5", "--R", "4"], "inside the initial perigee"),
        (["--E1", "0", "--Rp1", "5", "--R", "50", "--direction", "sideways"], "--direction"),
        (["--E1", "0", "--Rp1", "5", "--R", "50", "--speed-unit", "mph"], "--speed-unit"),
        (["--E1", "nan", "--Rp1", "5", "--R", "50"], "finite"),
        ([], "give --E1"),
        (["--E1", "0", "--Rp1", "5", "--R", "50", "--planet", "Mars"], "not both"),
        (["--planet", "Vulcan", "--perigee-radius-km", "7000", "--v-inf", "1",
          "--initial-perigee-radius-km", "9000", "--range-km", "1e5"], "unknown planet"),
        (["--planet", "Earth", "--perigee-radius-km", "7000", "--perigee-altitude-km", "600",
          "--v-inf", "1", "--initial-perigee-radius-km", "9000", "--range-km", "1e5"],
         "not both"),
        (["--mu-km3-s2", "398600", "--perigee-altitude-km", "600", "--v-inf", "1",
          "--initial-perigee-radius-km", "9000", "--range-km", "1e5"], "--radius-km"),
        (["--planet", "Earth", "--perigee-radius-km", "7000", "--v-inf", "-1",
          "--initial-perigee-radius-km", "9000", "--range-km", "1e5"], "negative"),
        (["--planet", "Earth", "--perigee-radius-km", "7000",
          "--initial-perigee-radius-km", "9000", "--range-km", "1e5"], "missing --v-inf"),
        (["--mu-km3-s2", "-5", "--perigee-radius-km", "7000", "--v-inf", "1",
          "--initial-perigee-radius-km", "9000", "--range-km", "1e5"], "0.0001 <= value"),
    ],
)
def test_bad_input_is_one_line_and_status_2(parser, capsys, argv, words):
    code, out, err = call(parser, capsys, *argv)
    assert code == 2
    assert out == ""
    assert err.count("\n") == 1 and err.startswith("lowthrust approach: error:")
    assert words in err
    assert "Traceback" not in err


def test_bad_input_with_json_is_still_an_error(parser, capsys):
    code, out, err = call(parser, capsys, "--E1", "-0.3", "--Rp1", "1", "--R", "10", "--json")
    assert code == 2 and out == "" and "apogee" in err


def test_planet_table_has_the_planets():
    table = cmd._planet_table()
    assert {"Venus", "Earth", "Mars"} <= set(table)
    assert all(mu > 0 and r > 0 for mu, r in table.values())


def test_entry_section_earth_example(parser, capsys):
    """Fig. 9's example dimensionally: Earth from Table I (3960 mi, 6.95 mi/s at the surface),
    target perigee 4040 mi, entry at 4050 mi (the report's 40 and 50 mi over a 4000-mi
    Earth), Rp1 = 5, R = 50, parabolic."""
    radius = 3960.0 * MILE_KM
    mu = (6.95 * MILE_KM) ** 2 * radius / 2.0
    rp2 = 4040.0 * MILE_KM
    argv = ["--mu-km3-s2", repr(mu), "--radius-km", repr(radius),
            "--perigee-radius-km", repr(rp2), "--initial-perigee-radius-km", repr(5 * rp2),
            "--range-km", repr(50 * rp2), "--v-inf", "0", "--speed-unit", "ft/s",
            "--entry-altitude-km", repr(90.0 * MILE_KM)]
    code, out, err = call(parser, capsys, *argv, "--json")
    assert code == 0 and err == ""
    d = json.loads(out)
    assert d["entry"]["R_entry"] == pytest.approx(4050.0 / 4040.0, rel=1e-12)
    assert d["dimensional"]["nonentry_dv_error"] == pytest.approx(-0.88, abs=0.02)
    assert d["dimensional"]["miss_km_per_speed_unit"] / MILE_KM == pytest.approx(-11.2, abs=0.1)
    code, out, _ = call(parser, capsys, *argv)
    assert code == 0 and "atmospheric entry" in out and "ft/s" in out


def test_entry_radius_below_the_target_perigee_is_bad_input(parser, capsys):
    code, out, err = call(parser, capsys, "--E1", "0", "--Rp1", "5", "--R", "50",
                          "--R-entry", "0.9")
    assert code == 2 and out == "" and "entry radius" in err
