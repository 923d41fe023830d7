"""``lowthrust sweep``: each row equals a full solve of the mission with that one value."""

import json

import pytest

from lowthrust_tui import missionfile
from lowthrust_tui.analysis import solve
from lowthrust_tui.cli import main


def test_sweep_rows_equal_single_solves(capsys):
    assert main(["sweep", "saturn-flyby-snap50", "--values", "10,20,60", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    mission = missionfile.load(missionfile.resolve("saturn-flyby-snap50"))
    for row in out["rows"]:
        trial = {s: dict(v) for s, v in mission.items()}
        trial["powerplant"]["specific_mass_kg_per_kw"] = row[0]
        a = solve(trial).to_dict()["A"]
        if a["feasible"]:
            assert row[3] == pytest.approx(a["mu_L"], rel=1e-12)
            assert row[1] == pytest.approx(a["C_km_s"], rel=1e-12)
        else:  # beyond alpha_w,max = 48.05 kg/kW: no payload, shown as null
            assert row[0] > 48.05 and row[3] is None


def test_sweep_over_duration_csv(capsys):
    assert main(["sweep", "saturn-flyby-snap50", "--field", "mission.duration_days",
                 "--from", "800", "--to", "1200", "--steps", "3", "--csv"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[0].startswith("mission.duration_days,C_km_s")
    assert len(lines) == 4


@pytest.mark.parametrize("argv", [
    ["sweep", "saturn-flyby-snap50", "--field", "mission.target"],
    ["sweep", "saturn-flyby-snap50", "--values", "5,abc"],
    ["sweep", "saturn-flyby-snap50", "--values", "-5"],
    ["sweep", "saturn-flyby-snap50", "--steps", "1"],
])
def test_sweep_bad_arguments_exit_2(argv, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
