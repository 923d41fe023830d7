"""Sun-planet transition region on arrival (issue 9 item 6, Auelmann & Lane Section 5)."""

import math

import numpy as np
import pytest

from lowthrust_tui.engine import (
    capture_guidance,
    capture_steering,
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
    # the two-body capture guidance from that capture state is reported beside it
    m = run.mass_ratio
    r0 = math.sqrt(m * 0.01 / 0.225)
    cap = capture_guidance(0.01, run.rho_capture / r0, run.phi_capture_deg, 30.0)
    assert run.capture_char_velocity_two_body == pytest.approx(cap.char_velocity, rel=1e-12)
    # the solar tide (1.2 % of the planet's gravity at capture, falling as rho^3) moves the
    # capture's cost by a fraction of that
    assert run.capture_char_velocity == pytest.approx(cap.char_velocity, rel=0.3 * 0.012)
    assert run.capture_char_velocity != pytest.approx(cap.char_velocity, rel=1e-5)
    # it ends on the final circular orbit's energy
    assert run.rho_final_km == pytest.approx(r0 * run.r_i_km, rel=0.03)


def test_whole_path_is_in_eq_5_1_jacobi_energy_changes_only_by_thrust_work():
    # dH/dtau = alpha (xi' cos psi* + eta' sin psi*) on every phase, the capture one too (it
    # used to be flown about the planet alone, where H of Eq. 5-2 is not the integral);
    # velocities by finite differences of the samples: the capture spiral's ~27 final
    # revolutions need many
    run = transition_arrival(n_points=8000)
    m = run.mass_ratio
    law = capture_steering(m, math.sqrt(m * 0.01 / 0.225), 30.0)
    for phase in (0, 1, 2):
        k = run.phase == phase
        t, xi, eta, H = run.tau[k], run.xi[k], run.eta[k], run.H[k]
        dxi, deta = np.gradient(xi, t, edge_order=2), np.gradient(eta, t, edge_order=2)
        if phase == 0:
            psi = np.full(t.shape, 0.5 * math.pi)
        elif phase == 1:
            psi = np.arctan2(-deta, -dxi)
        else:
            psi = np.array([law(s) for s in zip(xi, eta, dxi, deta, strict=True)])
        power = 0.225 * (dxi * np.cos(psi) + deta * np.sin(psi))
        dH = np.gradient(H, t, edge_order=2)
        scale = np.max(np.abs(power))
        assert np.max(np.abs(dH - power)[5:-5]) < 3e-3 * scale, phase


def test_jacobi_energy_is_conserved_with_thrust_off_from_every_phase(run):
    # the model of the whole path (Eq. 5-1, tide and rotation) coasted from states of each
    # phase: H stays constant to the integration's accuracy
    from scipy.integrate import solve_ivp

    from lowthrust_tui.engine.transition import _hill_rhs

    m = run.mass_ratio
    rhs = _hill_rhs(0.0, m, lambda s: 0.0)
    for phase in (0, 1, 2):
        i = np.flatnonzero(run.phase == phase)[len(np.flatnonzero(run.phase == phase)) // 2]
        t = run.tau[i - 1:i + 2]
        xi, eta = run.xi[i - 1:i + 2], run.eta[i - 1:i + 2]
        state = [xi[1], eta[1], (xi[2] - xi[0]) / (t[2] - t[0]), (eta[2] - eta[0]) / (t[2] - t[0])]
        sol = solve_ivp(rhs, (0.0, 0.05), state, method="DOP853", rtol=1e-12, atol=1e-15,
                        dense_output=True)
        H = jacobi_energy(*sol.sol(np.linspace(0.0, 0.05, 200)), m)
        assert np.ptp(H) < 1e-9 * np.max(np.abs(H)), phase


def test_capture_phase_matches_a_direct_inertial_integration(run):
    # the same physics written independently: planet-centred, non-rotating axes (the Hill
    # frame turns at n = 1), gravity -m R/|R|^3, the Sun's tide 3 (R.x)x - R with x the
    # Sun-planet direction, and the capture law on the inertial state; rotated into the
    # Hill frame it must give the capture phase's path
    from scipy.integrate import solve_ivp

    from lowthrust_tui.engine.capture import guidance_steering

    m = run.mass_ratio
    r0 = math.sqrt(m * 0.01 / 0.225)
    law = guidance_steering("linear", 30.0)
    k = np.flatnonzero(run.phase == 2)
    t = run.tau[k]
    t0 = t[0]
    # the capture state, in inertial axes that coincide with the Hill axes at tau = 0
    xi, eta, dxi, deta = run.state_capture
    assert (xi, eta) == (run.xi[k[0]], run.eta[k[0]])
    c, s = math.cos(t0), math.sin(t0)
    vx, vy = dxi - eta, deta + xi
    Y0 = [c * xi - s * eta, s * xi + c * eta, c * vx - s * vy, s * vx + c * vy]

    def rhs(tau, Y):
        X, Yp, VX, VY = Y
        R = math.hypot(X, Yp)
        ux, uy = math.cos(tau), math.sin(tau)
        proj = X * ux + Yp * uy
        h = X * VY - Yp * VX
        phi = math.atan2(abs(h), X * VX + Yp * VY)
        beta = law(math.hypot(VX, VY) / math.sqrt(m / r0), phi, R / r0)
        psi = math.atan2(VY, VX) - (beta if h >= 0 else -beta)
        return [VX, VY, -m * X / R**3 + 3 * proj * ux - X + 0.225 * math.cos(psi),
                -m * Yp / R**3 + 3 * proj * uy - Yp + 0.225 * math.sin(psi)]

    sol = solve_ivp(rhs, (t0, t[-1]), Y0, method="DOP853", rtol=1e-12, atol=1e-15,
                    dense_output=True)
    X, Yp = sol.sol(t)[:2]
    xi_d, eta_d = np.cos(t) * X + np.sin(t) * Yp, -np.sin(t) * X + np.cos(t) * Yp
    rho = np.hypot(run.xi[k], run.eta[k])
    # agreement to the integrators' accuracy, far below the tide's effect on the path
    assert np.max(np.hypot(xi_d - run.xi[k], eta_d - run.eta[k]) / rho) < 1e-7


def test_failures_are_answers_with_reasons():
    late = transition_arrival(eta_guidance=0.0005)  # guidance started too late
    assert not late.converged and late.reason
    with pytest.raises(ValueError, match="eta_guidance"):
        transition_arrival(eta_guidance=0.05)
    with pytest.raises(ValueError, match="alpha"):
        transition_arrival(alpha=-1.0)
