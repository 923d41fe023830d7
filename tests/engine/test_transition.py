"""Sun-planet transition region on arrival (issue 9 item 6, Auelmann & Lane Section 5)."""

import math

import numpy as np
import pytest

from lowthrust_tui.engine import (
    capture_guidance,
    get_planet,
    jacobi_energy,
    linear_constant_steering,
    transition_arrival,
)


@pytest.fixture(scope="module")
def run():
    return transition_arrival()  # the report's case: Mars, alpha = 0.225, K1 = 30, 0.012


def test_report_case_is_captured_inside_the_equal_acceleration_circle(run):
    assert run.converged and run.reason == ""
    # "Capture occurs inside the circle of equal thrust and gravity acceleration"
    assert run.rho_capture < run.rho_equal_accel
    # "the time to reach the planet is shorter" than with a massless planet
    assert run.tau_capture < run.tau_massless_arrival
    assert run.tau_guidance < run.tau_capture < run.tau_end
    # the guidance circularises: small final eccentricity, on the orbit alpha_final fixes
    m = get_planet("mars").mass_ratio
    r0_km = math.sqrt(m * 0.01 / 0.225) * run.r_i_km
    assert run.final_eccentricity < 0.03
    assert run.rho_final_km == pytest.approx(r0_km, rel=0.03)
    assert run.tide_ratio_at_capture < 0.02  # the solar tide left out after capture is small


def test_massless_approach_is_the_closed_form_hill_solution(run):
    # Eqs. (2-23)...(2-26) from rest at the origin, run backwards for tau_approach
    lin = linear_constant_steering(-run.tau_massless_arrival, 0.225, 90.0)
    assert run.xi_massless[0] == pytest.approx(lin.xi, abs=1e-10)
    assert run.eta_massless[0] == pytest.approx(lin.eta, abs=1e-10)
    assert (run.xi_massless[-1], run.eta_massless[-1]) == pytest.approx((0.0, 0.0), abs=1e-10)
    # with the planet the path starts at the same point
    assert (run.xi[0], run.eta[0]) == pytest.approx((lin.xi, lin.eta), abs=1e-10)


def test_jacobi_energy_changes_only_by_the_thrust_work(run):
    # dH/dtau = alpha (xi' cos psi* + eta' sin psi*): along the approach psi* = pi/2, so
    # dH/dtau = alpha eta'; along the guidance before capture thrust opposes the velocity,
    # dH/dtau = -alpha |v|
    for phase, power in ((0, lambda dxi, deta: 0.225 * deta),
                         (1, lambda dxi, deta: -0.225 * np.hypot(dxi, deta))):
        k = run.phase == phase
        t, xi, eta, H = run.tau[k], run.xi[k], run.eta[k], run.H[k]
        dxi, deta = np.gradient(xi, t), np.gradient(eta, t)
        assert np.allclose(
            np.gradient(H, t)[5:-5], power(dxi, deta)[5:-5], rtol=2e-3, atol=1e-6
        )
    # without thrust H is an integral: check on the capture state coasted
    m = run.mass_ratio
    assert jacobi_energy(0.0, 0.01, 0.0, 0.0, m) == pytest.approx(-m / 0.01)


def test_capture_phase_is_the_capture_guidance_law(run):
    # continuous at the hand-over: the capture samples start at the capture state
    k2 = np.flatnonzero(run.phase == 2)
    assert run.H[k2[0]] == pytest.approx(run.H_capture, rel=1e-9)
    assert run.tau[k2[0]] == pytest.approx(run.tau_capture)
    # and the cost is the public capture guidance's for that capture state
    m = run.mass_ratio
    r0 = math.sqrt(m * 0.01 / 0.225)
    cap = capture_guidance(0.01, run.rho_capture / r0, run.phi_capture_deg, 30.0)
    assert run.capture_char_velocity == pytest.approx(cap.char_velocity, rel=1e-12)


def test_failures_are_answers_with_reasons():
    late = transition_arrival(eta_guidance=0.0005)  # guidance started too late
    assert not late.converged and late.reason
    with pytest.raises(ValueError, match="eta_guidance"):
        transition_arrival(eta_guidance=0.05)
    with pytest.raises(ValueError, match="alpha"):
        transition_arrival(alpha=-1.0)
