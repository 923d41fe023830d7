"""``lowthrust porkchop``, ``transfer --launch`` and ``bodies`` through the entry point."""

from __future__ import annotations

import json

import numpy as np
import pytest

from lowthrust_tui import cli
from lowthrust_tui.commands import dated_cli
from lowthrust_tui.engine.dated import dated_transfer
from lowthrust_tui.engine.epochs import mjd2000


def run(argv, capsys):
    code = cli.main(argv)
    out = capsys.readouterr()
    return code, out.out, out.err


def test_launch_ranges():
    assert dated_cli.parse_launches("2028-06-01:2028-06-21:10") == [
        mjd2000("2028-06-01"), mjd2000("2028-06-11"), mjd2000("2028-06-21")]
    assert dated_cli.parse_launches("2028-06-01, 2028-07-01") == [
        mjd2000("2028-06-01"), mjd2000("2028-07-01")]
    for bad in ("2028-06-01:2028-05-01:10", "2028-06-01:2029-01-01:0", "2028-13-01",
                "2000-01-01:2049-01-01:0.01", "", "2028-06-01:2029-06-01:x"):
        with pytest.raises(dated_cli.UsageError):
            dated_cli.parse_launches(bad)


def test_porkchop_json_is_the_engine_grid(capsys):
    code, out, err = run(["porkchop", "--to", "mars", "--launch", "2028-09-01:2028-10-01:30",
                          "--days", "240,300", "--json", "--workers", "1"], capsys)
    assert code == 0 and err == ""
    data = json.loads(out)
    assert data["launches"] == ["2028-09-01", "2028-10-01"]
    J = np.array(data["J"])
    assert J.shape == (2, 2)
    assert J[1, 0] == pytest.approx(dated_transfer("earth", "mars", "2028-10-01", 240.0).J,
                                    rel=1e-6)
    assert "best: launch" in data["best"]


def test_porkchop_text_is_a_heat_map_with_the_minimum_marked(capsys):
    code, out, _ = run(["porkchop", "--to", "mars", "--launch", "2028-08-01:2028-12-01:40",
                        "--days", "200:320:40", "--workers", "1"], capsys)
    assert code == 0
    grid = [line for line in out.splitlines() if line[:4] == "2028"]
    assert len(grid) == 4 and all(len(line.split()[1]) == 4 for line in grid)
    assert out.count("◆") == 2                    # in the grid and in the legend
    assert "\x1b[" not in out                      # not a terminal: plain text
    assert "best: launch" in out and "bands of J / J_min" in out


def test_the_colour_map_marks_bands_and_contour_edges():
    from lowthrust_tui.engine.porkchop_grid import porkchop

    result = porkchop("earth", "mars", ["2028-09-01", "2028-10-01"], [240.0, 300.0],
                      workers=1)
    lines = dated_cli.heat_map(result, color=True)
    assert any("\x1b[48;5;" in line for line in lines)
    assert dated_cli.band_of(1.0, 1.0) == 0 and dated_cli.band_of(100.0, 1.0) == 9
    assert dated_cli.band_of(float("nan"), 1.0) is None


def test_porkchop_csv_rows(capsys):
    code, out, _ = run(["porkchop", "--to", "mars", "--launch", "2028-10-01", "--days",
                        "250", "--csv"], capsys)
    lines = out.strip().splitlines()
    assert code == 0 and lines[0].startswith("launch,T_days,J,") and len(lines) == 2


def test_transfer_with_a_launch_date(capsys):
    code, out, err = run(["transfer", "--to", "mars", "--launch", "2028-10-01", "--days",
                          "250", "--c3", "9", "--json"], capsys)
    assert code == 0 and err == ""
    point = json.loads(out)["points"][0]
    ref = dated_transfer("earth", "mars", "2028-10-01", 250.0, c3=9.0)
    assert point["J"] == pytest.approx(ref.J, rel=1e-9) and point["arrival"] == "2029-06-08"
    code, out, _ = run(["transfer", "--to", "vesta", "--launch", "2030-01-01", "--days",
                        "900"], capsys)
    assert code == 0 and "launch 2030-01-01" in out and "not converged" not in out


def test_bodies_lists_planets_and_small_bodies_with_sources(capsys):
    code, out, _ = run(["bodies"], capsys)
    assert code == 0 and "Vesta" in out and "JPL ELEMENTS.NUMBR" in out and "Standish" in out
    code, out, _ = run(["bodies", "--json"], capsys)
    assert {row["key"] for row in json.loads(out)} >= {"earth", "vesta", "67p", "9p"}


@pytest.mark.parametrize("argv, fragment", [
    (["porkchop", "--to", "vulcan", "--launch", "2030-01-01", "--days", "200"],
     "unknown body"),
    (["porkchop", "--to", "mars", "--launch", "2060-01-01", "--days", "200"],
     "--launch: out of range: allowed 1800-01-01 to 2050-12-31"),
    (["porkchop", "--to", "mars", "--launch", "2030-01-01", "--days", "200", "--c3", "-1"],
     "--c3: out of range: allowed 0 <= value <= 225"),
    (["porkchop", "--to", "earth", "--launch", "2030-01-01", "--days", "200"],
     "the departure body"),
    (["porkchop", "--to", "mars", "--launch", "2000-01-01:2049-01-01:1", "--days", "200"],
     "at most"),
    (["porkchop", "--to", "mars", "--launch", "2030-01-01", "--days", "200",
      "--workers", "0"], "--workers"),
    (["transfer", "--to", "mars", "--launch", "2030-01-01", "--days", "200",
      "--phase-deg", "3"], "--phase-deg"),
    (["transfer", "--to", "mars", "--launch", "2030-01-01,2030-02-01", "--days", "200"],
     "one date"),
    (["transfer", "--to", "mars", "--launch", "soon", "--days", "200"], "not a date"),
])
def test_bad_dated_options_are_one_line_exit_2(argv, fragment, capsys):
    code, out, err = run(argv, capsys)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and fragment in err


def test_the_command_computes_the_calculators_request(monkeypatch, capsys):
    """``lowthrust porkchop`` is the app's porkchop: its options make the request
    ``calculators.porkchop.parse_request`` makes of the same grid, and its cells are
    ``calculators.porkchop.compute``'s (the dated solver a closed-form stand-in)."""
    from lowthrust_tui.calculators import porkchop
    from tests.app import fake_dated

    fake_dated.install(monkeypatch)
    asked = []
    compute = porkchop.compute
    monkeypatch.setattr(porkchop, "compute",
                        lambda request, progress=None: asked.append(request) or compute(
                            request, progress))
    code, out, err = run(["porkchop", "--to", "mars", "--launch", "2028-09-01:2028-10-01:30",
                          "--days", "240:300:60", "--c3", "4", "--json"], capsys)
    assert code == 0 and err == ""
    request = porkchop.parse_request("earth", "mars", "rendezvous", "4", "2028-09-01",
                                     "2028-10-01", "30", "240", "300", "60")
    assert asked == [porkchop.make_request(
        "earth", "mars", "rendezvous", 4.0, [mjd2000(t) for t in request.launches],
        request.T_days)]
    result = compute(request)
    data = json.loads(out)
    assert data["launches"] == result.launches and data["T_days"] == result.T_days.tolist()
    assert data["J"] == result.J.tolist() and data["converged"] == result.converged.tolist()
    assert data["thrust"] == "variable" and data["c3_km2_s2"] == 4.0


def test_the_command_refuses_the_trip_times_the_app_refuses(capsys):
    """A cell goes into the mission (duration at most 20000 days): the command refuses a
    25000-day trip time as the app's form does, in the same words."""
    from lowthrust_tui.calculators import porkchop
    from lowthrust_tui.errors import LowThrustError

    with pytest.raises(LowThrustError) as app:
        porkchop.parse_request("earth", "mars", "rendezvous", "0", "2000-01-01",
                               "2000-01-01", "1", "200", "25000", "100")
    assert app.value.path == "trip to"
    code, out, err = run(["porkchop", "--to", "mars", "--launch", "2000-01-01", "--days",
                          "200,25000"], capsys)
    assert code == 2 and out == ""
    assert err == f"lowthrust porkchop: --days: {app.value.message}\n"
    assert "at most 20000 days" in err
