"""Mission files as a hostile user writes them (issue 11), built from the schema.

In process: :func:`missionfile.loads` either returns a mission or raises
:class:`MissionFileError` (one line); a mission it returns is always answered by
:func:`analysis.solve` (feasible numbers that are physically possible, or a reason) and
rendered in every format. Through the command line: ``lowthrust solve FILE`` keeps the rule
of :mod:`.rule`. Strategies: :mod:`.strategies`.
"""

from __future__ import annotations

import json
import math
import warnings

from hypothesis import given
from hypothesis import strategies as st

from lowthrust_tui import analysis, missionfile, report

from .rule import fuzz_settings, run_in_process, tally
from .strategies import hostile_documents, mutated_missions, to_toml, valid_missions


def _check_answer(result: dict) -> None:
    """Every variation: numbers a real vehicle can have, or infeasible with a reason."""
    for name in ("A", "B", "C", "D"):
        block = result.get(name)
        if block is None:
            continue
        if not block["feasible"]:
            assert block["reason"], (name, block)
            continue
        assert 0.0 < block["mu_L"] < 1.0 and 0.0 < block["mu_w"] < 1.0, (name, block)
        assert 0.0 < block["C_km_s"] < math.inf and 0.0 < block["eta"] <= 1.0, (name, block)
        assert block["mu_L"] + block["mu_w"] <= block["mu_1"] * (1 + 1e-9), (name, block)


def _solve_quietly(mission: dict) -> dict:
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # ...but not any other warning
        warnings.simplefilter("ignore", RuntimeWarning)  # the CLI hides these (tested there)
        return analysis.solve(mission).to_dict()


@fuzz_settings(15)
@given(valid_missions())
def test_every_valid_mission_is_answered(user):
    tally("valid-missions")
    mission = missionfile.validate(user)
    result = _solve_quietly(mission)
    _check_answer(result)
    for fmt in ("text", "markdown", "csv"):
        assert report.render(result, fmt)
    json.loads(report.render(result, "json"),
               parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))


@fuzz_settings(25)
@given(mutated_missions())
def test_mutated_missions_load_or_refuse_in_one_line(user):
    tally("mutated-missions")
    text = to_toml(user)
    try:
        mission = missionfile.loads(text, "fuzz.toml")
    except missionfile.MissionFileError as exc:
        assert "\n" not in str(exc) and str(exc).startswith("fuzz.toml")
        return
    _check_answer(_solve_quietly(mission))


@fuzz_settings(40)
@given(hostile_documents())
def test_hostile_files_keep_the_cli_rule(tmp_path_factory, data):
    tally("hostile-files")
    path = tmp_path_factory.mktemp("fuzz") / "mission.toml"
    path.write_bytes(data)
    run = run_in_process(["solve", str(path), "--json"]).check()
    if run.code == 0:
        _check_answer(json.loads(run.out))


@fuzz_settings(20)
@given(valid_missions(), st.sampled_from(["GM", "AM"]))
def test_save_load_of_any_valid_mission_is_exact(tmp_path_factory, user, mean):
    tally("saves")
    user.setdefault("options", {})["mean"] = mean
    mission = missionfile.validate(user)
    path = tmp_path_factory.mktemp("save") / "m.toml"
    missionfile.save(mission, path)
    assert missionfile.load(path) == mission
    assert not [p for p in path.parent.iterdir() if p.name.endswith(".tmp")]
