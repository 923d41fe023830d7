"""Table IV-1 heliocentric power laws."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from lowthrust_tui.engine import heliocentric_requirement
from lowthrust_tui.engine.heliocentric import heliocentric_fits


def test_section_vi_a_saturn_flyby():
    """Section VI-A: T_H = 884.73 d gives J_H = 13.558 m^2/s^3 and T_HP = 453.20 d."""
    r = heliocentric_requirement("Saturn", "flyby", 884.73)
    assert r.J_H == pytest.approx(13.558, abs=5e-4)
    assert r.T_HP == pytest.approx(453.20, abs=0.01)
    assert r.in_range and r.feasible and r.reason == ""


@pytest.mark.parametrize(
    "kind,target",
    [(k, t) for k, fits in heliocentric_fits().items() for t in fits],
)
def test_reference_point_and_log_slopes(kind, target):
    fit = heliocentric_fits()[kind][target]
    r = heliocentric_requirement(target, kind, fit["T_hat_H"])
    assert r.J_H == pytest.approx(fit["J_hat_H"], rel=1e-12)
    assert r.T_HP == pytest.approx(fit["T_hat_HP"], rel=1e-12)
    # log-log slopes by finite difference recover the table's m_H and m_HP (the powered time
    # uses m_HP, not the m_H the text's equation repeats)
    t = np.array([fit["T_min"], fit["T_max"]])
    r2 = heliocentric_requirement(target, kind, t)
    slope_j = math.log(r2.J_H[1] / r2.J_H[0]) / math.log(t[1] / t[0])
    slope_t = math.log(r2.T_HP[1] / r2.T_HP[0]) / math.log(t[1] / t[0])
    assert slope_j == pytest.approx(fit["m_H"], rel=1e-10)
    assert slope_t == pytest.approx(fit["m_HP"], rel=1e-10)
    assert r2.in_range.all()


def test_powered_time_below_travel_time_over_fitted_ranges():
    """Optimal constant-thrust trajectories coast, so T_HP < T_H (Section IV text)."""
    for kind, fits in heliocentric_fits().items():
        for target, fit in fits.items():
            t = np.linspace(fit["T_min"], fit["T_max"], 20)
            r = heliocentric_requirement(target, kind, t)
            assert (r.T_HP < t).all(), (kind, target)
            assert (np.diff(r.J_H) < 0).all()  # longer trips need less J


def test_out_of_range_flagged_but_answered():
    r = heliocentric_requirement("Mercury", "rendezvous", [60.0, 100.0, 250.0])
    assert r.in_range.tolist() == [False, True, False]
    assert np.isfinite(r.J_H).all()


def test_uranus_rendezvous_is_an_answer_not_a_crash():
    r = heliocentric_requirement("uranus", "rendezvous", 1000.0)
    assert not r.feasible and math.isnan(r.J_H) and "Uranus" in r.reason
    assert heliocentric_requirement("Uranus", "flyby", 1000.0).feasible


def test_unknown_names_raise():
    with pytest.raises(ValueError):
        heliocentric_requirement("Pluto", "flyby", 1000.0)
    with pytest.raises(ValueError):
        heliocentric_requirement("Saturn", "orbiter", 1000.0)


def test_nonpositive_time_infeasible():
    r = heliocentric_requirement("Saturn", "flyby", [-1.0, 700.0])
    assert r.feasible.tolist() == [False, True]
    assert "positive" in r.reason


@given(st.lists(st.floats(100.0, 2000.0), min_size=1, max_size=6))
def test_arrays_match_scalars(times):
    arr = heliocentric_requirement("Jupiter", "flyby", times)
    for i, t in enumerate(times):
        s = heliocentric_requirement("Jupiter", "flyby", t)
        assert s.J_H == pytest.approx(arr.J_H[i], rel=1e-14)
        assert s.T_HP == pytest.approx(arr.T_HP[i], rel=1e-14)
