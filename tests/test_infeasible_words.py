"""Infeasible, said plainly (issue 20 item 10): a payload limit is named as one, with the
number that would make the mission work."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lowthrust_tui import analysis, computed, engine, missionfile
from lowthrust_tui.engine import transfers
from tests.test_computed import FakeSolver

# Dawn-like: a 1200-kg spacecraft on a 2-kW power plant (Section V's variation C), with the
# heliocentric phase as own fit constants (no solver here)
DAWN = """\
[mission]
name = "Dawn-like, 2 kW"
duration_days = 1500
target = "orbit"
target_radius_au = 2.36
heliocentric = "rendezvous"
[heliocentric]
J_ref = 20.0
T_ref_days = 1000.0
m = -1.5
Tp_ref_days = 800.0
m_p = 1.0
[departure]
mode = "escape"
[arrival]
mode = "none"
[powerplant]
specific_mass_kg_per_kw = 20
power_kw = 2
[thruster]
efficiency_parameter_km_s = 20
[vehicle]
gross_mass_kg = 1200
"""


def test_too_little_power_for_the_gross_mass_says_so_with_the_largest_gross_mass():
    r = analysis.solve(missionfile.loads(DAWN))
    C = r.variations["C"]
    assert C["feasible"] is False
    reason = C["reason"]
    assert "power" in reason and "too low" in reason and "1,200 kg" in reason, reason
    largest = C["m_0_max_kg"]
    assert f"{largest:,.0f} kg" in reason
    # independent: the engine's own variation C on either side of the limit
    J, T_p = r.trajectory["J"], r.trajectory["T_p_days"]

    def feasible(m0):
        return bool(engine.fixed_power_and_gross_mass(20.0, J, 40.0, m0, 20.0, T_p=T_p)
                    .feasible)

    assert feasible(largest * (1 - 1e-6)) and not feasible(largest * (1 + 1e-4))
    assert 40.0 < largest < 1200.0


def test_the_largest_gross_mass_in_the_engine_matches_a_scan():
    J, T_p = 30.0, 900.0
    top = engine.largest_gross_mass(20.0, J, 40.0, 20.0, T_p=T_p)
    scan = np.geomspace(40.01, 5000.0, 20001)
    ok = engine.fixed_power_and_gross_mass(20.0, J, 40.0, scan, 20.0, T_p=T_p).feasible
    assert top == pytest.approx(scan[ok].max(), rel=1e-3)
    # AM at a fixed a_bar: every gross mass up to 10^4 m_w works (inf), none at a high a_bar
    am = engine.largest_gross_mass(20.0, J, 40.0, 20.0, a_bar=1e-4, mean="AM")
    top_am = engine.fixed_power_and_gross_mass(20.0, J, 40.0, 4e5 * (1 - 1e-9), 20.0,
                                               a_bar=1e-4, mean="AM")
    assert am == math.inf and bool(top_am.feasible)
    assert math.isnan(engine.largest_gross_mass(20.0, J, 40.0, 20.0, a_bar=3e-3, mean="AM"))


#: the real solver's words for a trip time without payload
NO_PAYLOAD = ("no payload at this trip time (best μ_L = -0.1: the power plant is too heavy "
              "for this trip time)")


@pytest.fixture
def no_payload_short(monkeypatch, tmp_path):
    """A constant-thrust solver with no payload below 1540 d (a Uranus rendezvous at 20
    kg/kW, as the real solver answers it)."""
    _short_solver(monkeypatch, tmp_path, NO_PAYLOAD, True)
    yield
    computed.clear_memory_cache()


def _short_solver(monkeypatch, tmp_path, reason: str, flagged: bool):
    """A solver failing below 1530 d with ``reason``, flagged as a payload limit or not."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    computed.clear_memory_cache()
    solver = FakeSolver(converge=lambda T: np.asarray(T) >= 1530.0)  # nodes 1333, 1540 d

    def call(origin, target, kind, T_days, thrust="variable", **_):
        out = solver(origin, target, kind, T_days, thrust)
        out.reason = np.where(out.converged, "", reason)
        out.no_payload = ~np.asarray(out.converged) & flagged
        return out

    monkeypatch.setattr(transfers, "heliocentric_table", call, raising=False)


URANUS = """\
[mission]
duration_days = {days}
target = "uranus"
heliocentric = "rendezvous"
[heliocentric]
source = "computed"
thrust = "constant"
[arrival]
mode = "none"
[powerplant]
specific_mass_kg_per_kw = 20
"""


@pytest.mark.parametrize("days", [1400.0, 900.0])
def test_a_payload_limit_of_the_computed_transfer_is_named(no_payload_short, days):
    r = analysis.solve(missionfile.loads(URANUS.format(days=days)))
    assert not math.isfinite(r.trajectory["J"])
    words = " ".join(r.warnings)
    assert "no payload below T_H = 1540 d at α_w = 20 kg/kW" in words, words
    assert "converged only" not in words and "did not converge" not in words


@pytest.mark.parametrize("reason, flagged, limit", [
    (NO_PAYLOAD, True, True),
    # the flag decides, not the words: other words with the flag are a payload limit...
    ("the powerplant outweighs what is left", True, True),
    # ...and the same words without it are a solver failure, said as one
    (NO_PAYLOAD, False, False),
])
def test_the_payload_limit_is_read_from_the_flag_not_the_words(monkeypatch, tmp_path, reason,
                                                                flagged, limit):
    _short_solver(monkeypatch, tmp_path, reason, flagged)
    r = analysis.solve(missionfile.loads(URANUS.format(days=900.0)))
    words = " ".join(r.warnings)
    assert ("no payload below T_H = 1540 d" in words) is limit, words
    assert ("did not converge over" in words) is not limit, words
    computed.clear_memory_cache()
