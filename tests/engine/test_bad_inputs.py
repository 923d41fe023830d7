"""Bad inputs: the engine's public functions with NaN, zero and negative inputs answer (NaN),
they don't hang or raise."""

import math
import signal

import numpy as np
import pytest

from lowthrust_tui import engine


@pytest.fixture
def deadline():
    """Fail (instead of hanging the suite) when a call takes more than 20 s."""
    def expired(*_):
        raise TimeoutError("call did not return within 20 s")
    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(20)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, previous)


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_coast_corrected_escape_with_a_non_finite_rotation_is_nan(deadline, bad):
    c = engine.coast_corrected_escape(0.01, bad, 1.0)
    assert all(math.isnan(v) for v in c.as_dict().values())


def test_coast_corrected_escape_array_with_a_nan_keeps_the_good_points(deadline):
    c = engine.coast_corrected_escape(0.01, np.array([30.0, np.nan]), 1.0)
    good = engine.coast_corrected_escape(0.01, 30.0, 1.0)
    assert c.rotation_deg[0] == pytest.approx(good.rotation_deg)
    assert np.isnan(c.rotation_deg[1])


def test_time_split_refuses_a_powered_time_longer_than_the_travel_time():
    # own fit constants can give T_HP > T_H (e.g. Tp_ref_days > T_ref_days): thrusting
    # longer than the heliocentric leg lasts is not a trajectory
    split = engine.optimum_time_split(
        1000.0, lambda t: 12.0 * (np.asarray(t) / 1000.0) ** -1.5,
        lambda t: 5.0 * np.asarray(t), lambda t: 4.0 * (np.asarray(t) / 100.0) ** -1.0)
    assert not split.feasible
    assert "T_HP" in split.reason
    assert math.isnan(split.J)


def test_time_split_with_built_in_fits_still_feasible():
    r = lambda t: engine.heliocentric_requirement("saturn", "flyby", t)  # noqa: E731
    split = engine.optimum_time_split(
        1000.0, lambda t: r(t).J_H, lambda t: r(t).T_HP,
        lambda t: engine.spiral_requirement("earth", 1.05, t).J)
    assert split.feasible and split.T_HP_days <= split.T_H_days


def test_gross_mass_below_powerplant_mass_says_so():
    c = engine.fixed_power_and_gross_mass(20.0, 17.645, 5750.0, 1000.0, 20.0, T_p=568.47)
    assert not c.feasible and math.isnan(c.mu_L)
    assert "gross mass" in c.reason  # was "invalid input: all inputs must be positive"


def test_perfect_thruster_in_fixed_power_variations_names_d():
    # d = 0 is valid in a mission file ("a perfect thruster"); B-D have no optimum there
    for r in (engine.fixed_power_system(20.0, 17.645, 5750.0, 0.0, T_p=568.47),
              engine.fixed_power_and_gross_mass(20.0, 17.645, 5750.0, 27400.0, 0.0,
                                                T_p=568.47),
              engine.given_powerplant_and_net_mass(20.0, 17.645, 5750.0, 5000.0, 0.0,
                                                   T_p=568.47)):
        assert not r.feasible and "d" in r.reason.split(":")[-1]
        assert "d > 0" in r.reason
