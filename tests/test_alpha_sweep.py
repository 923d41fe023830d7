"""A sweep over α_w of a computed constant-thrust mission shares one curve (issue 20 item 11).

The constant-thrust J_H(T_H) is sized at α_w, and it moves only a few per cent over α_w
5-40 kg/kW: the curve at the mission's α_w and a few trip times solved at α_w/4 and 2 α_w
give every α_w of a sweep (:func:`lowthrust_tui.computed.alpha_shifted_curve`). The
interpolation error is measured here against direct solves of the real solver (slow: a few
dozen constant-thrust solves).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from lowthrust_tui import analysis, computed, missionfile
from lowthrust_tui.engine import transfers

pytestmark = pytest.mark.slow

JUPITER = """\
[mission]
name = "Jupiter rendezvous, constant thrust"
duration_days = 800
target = "jupiter"
heliocentric = "rendezvous"
[heliocentric]
source = "computed"
thrust = "constant"
[departure]
mode = "escape"
[arrival]
mode = "none"
[powerplant]
specific_mass_kg_per_kw = 20
[thruster]
efficiency_parameter_km_s = 20
"""


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("XDG_CACHE_HOME", str(tmp_path_factory.mktemp("alpha-cache")))
        computed.clear_memory_cache()
        yield
    computed.clear_memory_cache()


def _direct(T, alpha):
    return transfers.min_J_transfer("earth", "jupiter", T, kind="rendezvous", thrust="constant",
                                    alpha_w=alpha, d=20.0)


def test_the_shifted_curve_is_within_half_a_percent_of_direct_solves(cache):
    shifted = {a: computed.alpha_shifted_curve("earth", "jupiter", "rendezvous", 800.0, 800.0,
                                               alpha_w=a, alpha_ref=20.0, d=20.0)
               for a in (2.5, 10.0, 30.0)}
    nodes = list(shifted[10.0].T_days)
    # the short end (steepest), a trip time between two correction nodes, the middle
    between = [t for t in nodes[computed.SHORT_END:-1]
               if round(16 * math.log10(t)) % computed.CORRECTION_STEP]
    assert between, nodes
    worst, checked = 0.0, 0
    for T in (nodes[1], between[0], nodes[-2]):
        for alpha, curve in shifted.items():
            direct = _direct(float(T), alpha)
            if not direct.converged:  # no payload at this α_w and trip time
                assert "no payload" in direct.reason and direct.no_payload
                continue
            checked += 1
            worst = max(worst, abs(curve.J_H(T) / direct.J - 1))
            assert curve.T_HP(T) == pytest.approx(direct.T_powered_days, rel=0.01)
    assert checked >= 7 and worst <= computed.ALPHA_INTERPOLATION_ERROR, worst


def test_a_sweep_over_alpha_w_solves_only_the_correction_nodes_and_matches_a_solve(
        monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "own-cache"))
    computed.clear_memory_cache()
    mission = missionfile.loads(JUPITER)
    base = analysis.solve(mission)  # the mission itself: its own curve, exact
    assert math.isfinite(base.trajectory["J"])
    calls = []
    real = transfers.heliocentric_table

    def counting(*args, **kwargs):
        calls.append(np.size(args[3]))
        return real(*args, **kwargs)

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(transfers, "heliocentric_table", counting)
        values = [8.0, 12.0, 16.0, 24.0, 28.0, 32.0]
        out = analysis.sweep_variations(mission, "powerplant.specific_mass_kg_per_kw", values)
    solved = sum(calls)
    curve = computed.computed_curve("earth", "jupiter", "rendezvous", 800.0, 800.0,
                                    thrust="constant", alpha_w=20.0, d=20.0)
    # the correction trip times at two or three α_w, not a curve per value (6 x the nodes)
    assert 0 < solved <= 3 * (curve.T_days.size // 2 + computed.SHORT_END + 1), solved
    assert solved < len(values) * curve.T_days.size
    # one value against the exact solve at that α_w (its own curve)
    exact = analysis.solve({**mission, "powerplant": {"specific_mass_kg_per_kw": 12.0}})
    assert out["A"]["mu_L"][1] == pytest.approx(exact.variations["A"]["mu_L"], rel=0.005)
    assert out["trajectory"]["J"][1] == pytest.approx(exact.trajectory["J"],
                                                      rel=computed.ALPHA_INTERPOLATION_ERROR)
