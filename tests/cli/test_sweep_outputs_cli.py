"""``lowthrust sweep`` as an analyst uses it (issue 20 items 5, 12; issue 21 item 5): a chosen
variation, m₀, m_L and the time split, the warnings, a field that changes nothing said so,
progress on stderr."""

from __future__ import annotations

import csv
import io
import json

import pytest

from lowthrust_tui import analysis, missionfile
from lowthrust_tui.cli import main

SATURN = "saturn-flyby-snap50"


def _run(argv, capsys):
    code = main(argv)
    out = capsys.readouterr()
    return code, out.out, out.err


def _solve_with(path, value):
    mission = missionfile.load(missionfile.resolve(SATURN))
    section, key = path.split(".")
    mission[section][key] = value
    return analysis.solve(mission).to_dict()


@pytest.mark.parametrize("variation", ["A", "B", "C"])
def test_each_variation_row_is_that_variation_of_a_full_solve(variation, capsys):
    code, out, _ = _run(["sweep", SATURN, "--values", "10,20", "--variation", variation,
                         "--json"], capsys)
    assert code == 0
    data = json.loads(out)
    assert data["variation"] == variation
    cols = data["columns"]
    for needed in ("C_km_s", "mu_w", "mu_L", "mu_1", "J", "m_0_kg", "m_L_kg", "T_D_days",
                   "T_H_days", "T_C_days", "T_p_days", "delta_v_km_s"):
        assert needed in cols
    for row in data["rows"]:
        ref = _solve_with("powerplant.specific_mass_kg_per_kw", row[0])
        block = ref[variation]
        assert row[cols.index("mu_L")] == pytest.approx(block["mu_L"], rel=1e-12)
        assert row[cols.index("m_0_kg")] == pytest.approx(block["m_0_kg"], rel=1e-12)
        assert row[cols.index("T_H_days")] == pytest.approx(ref["trajectory"]["T_H_days"])


def test_the_warnings_are_kept(capsys):
    code, out, _ = _run(["sweep", SATURN, "--values", "10,20", "--json"], capsys)
    data = json.loads(out)
    ref = _solve_with("powerplant.specific_mass_kg_per_kw", 10.0)["warnings"]
    assert data["warnings"][0] == ref and ref  # the mass/power note of the preset
    code, out, _ = _run(["sweep", SATURN, "--values", "10,20"], capsys)
    assert "Warnings" in out and "mass/power" in out
    code, out, _ = _run(["sweep", SATURN, "--values", "10,20", "--csv"], capsys)
    rows = list(csv.DictReader(io.StringIO(out)))
    assert "mass/power" in rows[0]["warnings"]


def test_the_column_order_of_older_scripts_is_kept(capsys):
    code, out, _ = _run(["sweep", SATURN, "--values", "20", "--json"], capsys)
    cols = json.loads(out)["columns"]
    assert cols[:6] == ["powerplant.specific_mass_kg_per_kw", "C_km_s", "mu_w", "mu_L",
                        "mu_1", "J"]


def test_a_field_that_changes_nothing_says_so(capsys):
    code, out, err = _run(["sweep", SATURN, "--field", "powerplant.power_kw", "--values",
                           "2,3,4,5"], capsys)
    assert code == 0
    assert "no effect" in out and "mass_kg" in out and "5750" in out.replace(",", "")
    code, out, _ = _run(["sweep", SATURN, "--field", "powerplant.power_kw", "--values",
                         "2,3", "--json"], capsys)
    assert "no effect" in json.loads(out)["no_effect"]
    code, out, _ = _run(["sweep", SATURN, "--values", "10,20", "--json"], capsys)
    assert json.loads(out)["no_effect"] == ""


def test_progress_on_stderr_when_asked_and_silent_when_not(capsys):
    code, out, err = _run(["sweep", SATURN, "--values", "10,20,30", "--progress"], capsys)
    assert code == 0 and "3/3" in err and "values" in err
    code, out, err = _run(["sweep", SATURN, "--values", "10,20,30", "--no-progress"], capsys)
    assert err == ""
    code, out, err = _run(["sweep", SATURN, "--values", "10,20,30"], capsys)
    assert err == ""  # stderr is not a terminal here


def test_a_c3_sweep_without_a_launch_date_says_why_it_changes_nothing(capsys):
    # the rows were the same with only "every row is the same": now the reason
    why = analysis.field_effect(missionfile.load(missionfile.resolve("mars-orbiter")),
                                "departure.c3_km2_s2")
    assert why.startswith("has no effect: the mission has no launch date")
    code, out, _ = _run(["sweep", "mars-orbiter", "--field", "departure.c3_km2_s2",
                         "--values", "0,9"], capsys)
    assert code == 0 and f"Note: departure.c3_km2_s2 {why}" in out
    assert "every row is the same" not in out
    code, out, _ = _run(["sweep", "mars-orbiter", "--field", "departure.c3_km2_s2",
                         "--values", "0,9", "--json"], capsys)
    data = json.loads(out)
    assert data["no_effect"] == why and data["rows"][0][1:] == data["rows"][1][1:]
