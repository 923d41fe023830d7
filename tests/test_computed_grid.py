"""The computed curve's trip-time grid stays inside the solver's range (issue 21 items 6, 8).

A 20-day spiral mission searched T_H down to 5 d, and the grid's margin nodes below it made
the solver refuse the whole curve ("trip time must be between 5 and 40000 days, got
3.65174", a value nobody typed). The grid is clipped to the solver's range; a narrower range
keeps its answer with a warning; a split at the edge of the range says which edge it is.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from lowthrust_tui import analysis, computed, missionfile
from lowthrust_tui.engine import transfers
from tests.test_computed import FakeSolver


class RangedSolver(FakeSolver):
    """The power law of FakeSolver, refusing trip times outside 5-40000 d as the real one."""

    def __call__(self, origin, target, kind, T_days, thrust="variable"):
        T = np.asarray(T_days, dtype=float)
        if np.any((T < 5.0) | (T > 40000.0)):
            bad = T[(T < 5.0) | (T > 40000.0)][0]
            raise ValueError(f"trip time must be between 5 and 40000 days, got {bad:g}")
        return super().__call__(origin, target, kind, T, thrust)


@pytest.fixture
def ranged(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    computed.clear_memory_cache()
    solver = RangedSolver()
    monkeypatch.setattr(transfers, "heliocentric_table", solver, raising=False)
    yield solver
    computed.clear_memory_cache()


MARS = """\
[mission]
duration_days = {days}
target = "orbit"
target_radius_au = {radius}
heliocentric = "rendezvous"
[heliocentric]
source = "computed"
thrust = "variable"
[arrival]
mode = "none"
[powerplant]
specific_mass_kg_per_kw = 20
"""


def _solve(days, radius=1.0001):
    return analysis.solve(missionfile.loads(MARS.format(days=days, radius=radius)))


def test_the_grid_never_asks_the_solver_for_a_trip_time_outside_its_range(ranged):
    curve = computed.computed_curve("earth", "mars", "rendezvous", 5.0, 20.0)
    asked = np.concatenate([c[-1] for c in ranged.calls])
    assert asked.min() >= 5.0 and 5.0 <= curve.T_min_days < 5.0 * 10 ** (1 / 16)
    assert curve.T_max_days > 20.0
    high = computed.computed_curve("earth", "mars", "rendezvous", 30000.0, 40000.0)
    assert 40000.0 * 10 ** (-1 / 16) < high.T_max_days <= 40000.0
    assert np.concatenate([c[-1] for c in ranged.calls]).max() <= 40000.0


@pytest.mark.parametrize("days", [20.0, 25.0, 40.0, 60.0])
def test_a_short_spiral_mission_is_answered_not_refused(ranged, days):
    r = _solve(days)
    text = " ".join(r.warnings)
    assert "must be between" not in text and "no trajectory" not in str(r.variations)
    assert math.isfinite(r.trajectory["J"]) and r.trajectory["T_H_days"] >= 5.0


def test_a_split_clipped_by_the_solver_range_says_so(ranged):
    r = _solve(10.0)  # searched from 2.5 d: the solver starts at 5 d
    assert math.isfinite(r.trajectory["J"]) and r.trajectory["T_H_days"] >= 5.0
    assert any("5 d" in w and "solver" in w for w in r.warnings), r.warnings
    assert not any("solver" in w for w in _solve(40.0).warnings)


def test_an_optimum_at_the_edge_says_which_edge(ranged, monkeypatch):
    # a target whose J keeps falling as T_H shortens would sit at the lower edge; with the
    # power law (J falls with T_H) the optimum is at the longest T_H, so no edge warning
    r = _solve(300.0)
    assert not any("shortest" in w for w in r.warnings)
    # converged only from 150 d: the edge is where the solver stopped converging
    ranged.converge = lambda T: np.asarray(T) >= 150.0
    computed.clear_memory_cache()
    text = MARS.format(days=300.0, radius=1.0001).replace('[arrival]\nmode = "none"\n', "")
    text += "[arrival]\nmode = \"spiral\"\nparking_radius = 5.0\n"
    text = text.replace('target = "orbit"\ntarget_radius_au = 1.0001', 'target = "jupiter"')
    r = analysis.solve(missionfile.loads(text))
    # answered where it converged, the failed trip times said (the edge words: below)
    assert r.trajectory["T_H_days"] >= 150.0
    assert any("no answer at" in w and "did not converge" in w for w in r.warnings), r.warnings


@pytest.mark.parametrize(("edge", "failed", "words"), [
    # the range's own edge, even with shorter trip times that failed (they were not searched):
    # the case that said "at the shortest converged computed trip time" before
    (100.0, ((50.0, "did not converge"),), "the shortest trip time searched (100.0 d)"),
    (100.0, (), "the shortest trip time searched (100.0 d)"),
    # above the range's edge with failures below it: where the solver stopped converging
    (150.0, ((120.0, "did not converge"),), "the shortest converged computed trip time (150.0 d"),
    # above the range's edge and nothing failed: the solver's grid (its 5 d) ends there
    (5.0, (), "the shortest trip time of the solver's grid (5.0 d; it takes 5 d and longer)"),
])
def test_the_edge_words_name_the_edge_the_optimum_is_at(edge, failed, words):
    from types import SimpleNamespace

    searched = 100.0 if edge >= 100.0 else 2.5
    curve = SimpleNamespace(failed=tuple(computed.FailedNode(*node) for node in failed))
    assert analysis._edge_words(edge, searched, curve).startswith(words)
