"""Mission files with a computed heliocentric phase through the real transfer solver
(issue 11, release mode only: ``benchmarks/fuzz.py --real-solver --count N``).

CI replaces the solver by a power law (:mod:`.conftest`); this module keeps it: valid
missions from :func:`.strategies.valid_missions`, their heliocentric J forced to
``source = "computed"`` (any target, flyby or rendezvous, constant or variable thrust), go
through ``lowthrust solve FILE --json`` in process with a cold cache. The rule of
:mod:`.rule` holds, except that the CPU time of each run is recorded (``rule.SECONDS``) and
reported rather than failed on: a cold constant-thrust curve costs about a minute by design
(benchmarks/bench_computed_mission.py), which this mode measures.
"""

from __future__ import annotations

import json
import os

import pytest
from hypothesis import given
from hypothesis import strategies as st

from lowthrust_tui import schema

from . import rule
from .conftest import REAL_SOLVER
from .rule import fuzz_settings, run_in_process, tally
from .strategies import make_consistent, to_toml, valid_missions

pytestmark = pytest.mark.skipif(not REAL_SOLVER, reason="release mode: --real-solver")


@st.composite
def computed_missions(draw) -> dict:
    """A valid mission whose heliocentric phase the solver computes."""
    mission = draw(valid_missions())
    mission.setdefault("mission", {})["kind"] = "interplanetary"  # a heliocentric phase
    helio = mission.setdefault("heliocentric", {})
    for key in schema.FIT_GROUPS["heliocentric"]:  # no own fit: the solver's curve
        helio.pop(key, None)
    helio["source"] = "computed"
    helio["thrust"] = draw(st.sampled_from(["constant", "variable"]))
    mission = make_consistent(mission)
    mission.setdefault("heliocentric", {})["source"] = "computed"
    return mission


@fuzz_settings(3)
@given(computed_missions())
def test_computed_missions_keep_the_rule_with_the_real_solver(tmp_path_factory, mission):
    tally("computed-missions")
    path = tmp_path_factory.mktemp("computed") / "mission.toml"
    path.write_text(to_toml(mission), encoding="utf-8")
    run = run_in_process(["solve", str(path), "--json"])
    row = (run.seconds, run.code, str(mission.get("mission", {}).get("target")),
           mission["heliocentric"]["thrust"], run.err.strip()[:100])
    rule.SECONDS.append(row)
    if os.environ.get("LOWTHRUST_FUZZ_LOG"):  # long runs report as they go
        with open(os.environ["LOWTHRUST_FUZZ_LOG"], "a", encoding="utf-8") as handle:
            handle.write("computed\t" + "\t".join(map(str, row)) + "\n")
    bad = [p for p in run.problems() if not p.endswith("s of CPU")]
    assert not bad, f"{'; '.join(bad)}\n{to_toml(mission)}\nstderr: {run.err[-2000:]}"
    if run.code == 0:
        json.loads(run.out)
