"""The porkchop calculator (calculators/porkchop.py): the grid a form describes, and a cell
used in a mission flies that cell (the mission's J_H, solved by the analysis, is the cell's
J from the porkchop, both with the real dated solver)."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest

from lowthrust_tui import analysis, dated_curves, missionfile, schema
from lowthrust_tui.calculators import porkchop
from lowthrust_tui.errors import LowThrustError

SATURN = Path(__file__).parent / "app" / "data" / "saturn.toml"


def request(**texts):
    args = {"origin": "earth", "target": "mars", "kind": "rendezvous", "c3_text": "0",
            "launch_from": "2028-09-30", "launch_to": "2028-09-30", "launch_step": "10",
            "trip_from": "300", "trip_to": "350", "trip_step": "50"}
    args.update(texts)
    return porkchop.parse_request(**args)


def test_the_grid_includes_its_last_point_when_the_step_lands_on_it():
    r = request(launch_to="2028-10-20", trip_to="360")
    assert r.launches == ("2028-09-30", "2028-10-10", "2028-10-20")
    assert r.T_days == (300.0, 350.0) and r.cells == 6
    assert request(launch_step="0.5", launch_to="2028-10-01").launches == (
        "2028-09-30", "2028-10-01")  # half-day steps: each date once


@pytest.mark.parametrize("texts, path, words", [
    ({"target": "earth"}, "to", "the departure body"),
    ({"target": "sedna"}, "to", "no body"),
    ({"kind": "orbit"}, "kind", "rendezvous, flyby"),
    ({"c3_text": "-1"}, "C3", "0"),
    ({"c3_text": "x"}, "C3", "number"),
    ({"launch_from": "2028-13-01"}, "launch from", "a date"),
    ({"launch_to": "2028-01-01"}, "launch to", "before the first"),
    ({"launch_to": "1799-01-01"}, "launch to", "1800-01-01"),
    ({"launch_step": "0"}, "launch step", "0 < value"),
    ({"launch_step": "inf"}, "launch step", "finite"),
    ({"trip_from": "2"}, "trip from", "5"),
    ({"trip_to": "200"}, "trip to", "below the shortest"),
    ({"trip_step": "-5"}, "trip step", "0 < value"),
    ({"launch_to": "2032-09-30", "launch_step": "1"}, "launch step", "at most 1600"),
    ({"launch_to": "2029-09-30", "launch_step": "1", "trip_step": "10"}, "launch step",
     "366 launch dates × 6 trip times"),
    ({"launch_from": "2050-01-01", "launch_to": "2050-06-01"}, "trip to", "after 2050-12-31"),
])
def test_a_refused_grid_names_the_control(texts, path, words):
    with pytest.raises(LowThrustError) as info:
        request(**texts)
    assert info.value.path == path and words in info.value.message, info.value


@pytest.mark.parametrize("values, path, words", [
    ({"thrust": "impulsive"}, "thrust", "variable, constant"),
    ({"alpha_w": "0"}, "alpha_w", "0.1 <= value <= 1000 kg/kW, got 0"),
    ({"d": "x"}, "d", "number"),
    ({"d": 201.0}, "d", "<= 200 km/s, got 201"),
    ({"workers": "9"}, "workers", "1 to 8"),
    ({"workers": "1.5"}, "workers", "1 to 8"),
    ({"T_days": (300.0, 20001.0)}, "trip times", "at most 20000 days"),
    ({"T_days": ()}, "trip times", "at least one"),
    ({"launches": ("2060-01-01",)}, "launches", "2050-12-31"),
])
def test_the_commands_values_are_checked_by_the_calculator(values, path, words):
    """The values only the command sets (thrust, αw, d, workers, any list of dates or trip
    times) are checked by the calculator, each refusal naming the value."""
    args = {"launches": ("2028-09-30",), "T_days": (300.0,)}
    args.update(values)
    launches, T_days = args.pop("launches"), args.pop("T_days")
    with pytest.raises(LowThrustError) as info:
        porkchop.make_request("earth", "mars", "rendezvous", 0, launches, T_days, **args)
    assert info.value.path == path and words in info.value.message, info.value


def test_compute_solves_the_requests_thrust_and_workers(monkeypatch):
    from lowthrust_tui.engine import porkchop_grid

    calls = []
    monkeypatch.setattr(porkchop_grid, "porkchop", lambda *a, **kw: calls.append((a, kw)))
    r = porkchop.make_request("earth", "mars", "flyby", "4", [10500.5], [300], thrust="Constant",
                              alpha_w="10", d="30", workers="2")
    porkchop.compute(r)
    assert calls == [(("earth", "mars", [10500.5], [300.0]), {
        "kind": "flyby", "c3": 4.0, "thrust": "constant", "alpha_w": 10.0, "d": 30.0,
        "workers": 2, "progress": None})]
    assert request().thrust == "variable" and request().workers is None  # the app's


def test_bands_are_the_commands_and_cover_every_ratio():
    from lowthrust_tui.commands import dated_cli

    assert dated_cli.band_of is porkchop.band_of and dated_cli.BANDS == porkchop.BANDS
    assert [porkchop.band_of(r, 1.0) for r in (1.0, 1.05, 1.06, 2.0, 2.01, 30.0, 31.0)] == [
        0, 0, 1, 4, 5, 8, 9]
    assert porkchop.band_of(5.0, float("nan")) is None


@pytest.fixture
def own_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    dated_curves.clear_memory_cache()
    yield
    dated_curves.clear_memory_cache()


def _with(mission: dict, values: dict) -> dict:
    out = copy.deepcopy(mission)
    for path, value in values.items():
        section, key = path.split(".")
        if value is None:
            out.get(section, {}).pop(key, None)
        else:
            out.setdefault(section, {})[key] = value
    return out


def test_a_cell_used_in_a_mission_is_the_transfer_the_mission_flies(own_cache):
    """The Saturn flyby file (constant thrust, an Earth spiral) takes the Earth-Mars cell
    (2028-09-30, 350 d, C3 = 4): the mission validates and its J_H (the analysis's dated
    split, no spirals left) equals the porkchop's J at that cell."""
    r = request(c3_text="4")
    result = porkchop.compute(r)
    assert result.converged.all()
    base = missionfile.load(SATURN)
    flat = {f"{s}.{k}": v for s, body in base.items() for k, v in body.items()}
    values = porkchop.use_values(r, result, 0, 1, flat)
    mission = missionfile.validate(_with(base, values))
    assert not schema.cross_check(mission)
    assert mission["mission"]["launch"] == "2028-09-30"
    assert mission["mission"]["duration_days"] == 350.0
    report = analysis.solve(mission)
    assert report.trajectory["J_H"] == pytest.approx(float(result.J[0, 1]), rel=1e-6)
    assert report.trajectory["T_H_days"] == pytest.approx(350.0)
