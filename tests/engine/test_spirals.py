"""Planetocentric spirals: Table IV-3 fits, Melbourne, Breakwell-Rauch, orbit transfer, Eq. 13."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, minimize_scalar

from lowthrust_tui.engine import (
    PLANETS,
    orbit_transfer,
    spiral_breakwell_rauch,
    spiral_melbourne,
    spiral_requirement,
    zero_payload_limit,
)
from lowthrust_tui.engine.spirals import orbit_transfer_table, spiral_fits


def eta_of(C, d):
    return 1.0 / (1.0 + (d / C) ** 2)


def parking(name, r_p):
    body = PLANETS[name]
    rc = r_p * body.radius
    return math.sqrt(body.mu / rc), body.mu / rc**2


# ----------------------------------------------------------------- Table IV-3 fits


def test_section_vi_a_earth_departure_spiral():
    """Section VI-A: Earth 1.05 radii, T_p = 115.27 d -> J = 4.0865 m^2/s^3."""
    r = spiral_requirement("Earth", 1.05, 115.27)
    assert r.J == pytest.approx(4.0865, rel=1e-4)
    assert r.in_range and not r.interpolated


def test_listed_radii_reproduce_table_and_flags():
    for name, fit in spiral_fits().items():
        r = spiral_requirement(name, np.array(fit["r_p"]), fit["T_hat"])
        np.testing.assert_allclose(r.J, fit["J_hat"], rtol=1e-12)
        np.testing.assert_allclose(r.m, fit["m"], rtol=1e-12)
        assert r.in_range.all() and not r.interpolated.any()
    r = spiral_requirement("Earth", [3.0, 1.0, 25.0], [100.0, 100.0, 100.0])
    assert r.interpolated.tolist() == [True, True, True]
    assert r.in_range.tolist() == [True, False, False]
    r = spiral_requirement("Saturn", 5.0, [29.0, 230.0, 241.0])
    assert r.in_range.tolist() == [False, True, False]  # Saturn's range read as 30..240


def test_interpolation_is_smooth_and_bracketed():
    fit = spiral_fits()["venus"]
    r_p = np.geomspace(fit["r_p"][0], fit["r_p"][-1], 200)
    r = spiral_requirement("Venus", r_p, 60.0)
    assert (np.diff(r.J_hat) < 0).all() and (np.diff(r.m) > 0).all()  # monotone like the table


def test_unknown_planet_raises():
    with pytest.raises(ValueError):
        spiral_requirement("Sun", 2.0, 30.0)


def _refit(name, n=30):
    """Least-squares power law through Breakwell-Rauch optimal J over the fitted time range."""
    fit = spiral_fits()[name]
    t = np.geomspace(fit["T_min"], fit["T_max"], n)
    r_p = np.array(fit["r_p"])
    J = spiral_breakwell_rauch(name, r_p[:, None], t, 50.0, 20.0).J
    x = np.log(t / fit["T_hat"])
    coef = np.array([np.polyfit(x, np.log(row), 1) for row in J])
    return np.exp(coef[:, 1]), coef[:, 0], np.array(fit["J_hat"]), np.array(fit["m"])


def test_table_iv3_earth_is_a_refit_of_breakwell_rauch():
    """Refitting J = J_hat (T/T_hat)^m to our B-R optimal J reproduces Earth's row set closely."""
    j_hat, m, j_tab, m_tab = _refit("earth")
    np.testing.assert_allclose(j_hat, j_tab, rtol=0.01)
    np.testing.assert_allclose(m, m_tab, atol=0.005)


@pytest.mark.parametrize("name", ["mercury", "venus", "mars"])
def test_table_iv3_inner_planets_within_steering_spread(name):
    """Other inner planets: within 5 % (the spread the text gives between steering programs);
    the residual is the 1968 planet constants (see docs/trajectories.md)."""
    j_hat, m, j_tab, m_tab = _refit(name)
    np.testing.assert_allclose(j_hat, j_tab, rtol=0.05)
    np.testing.assert_allclose(m, m_tab, atol=0.01)


def test_table_iv3_earth_at_reference_time_and_across_range():
    """Earth (constants unchanged since 1968): the table's power law follows B-R optimal
    departure within the 5 % the text gives as the spread between steering programs, at the
    reference time for C = 40 and 60 km/s and across 30..240 days."""
    fit = spiral_fits()["earth"]
    for C in (40.0, 60.0):
        br = spiral_breakwell_rauch("Earth", np.array(fit["r_p"]), fit["T_hat"], C, 20.0)
        np.testing.assert_allclose(br.J, fit["J_hat"], rtol=0.05)
    t = np.geomspace(fit["T_min"], fit["T_max"], 12)
    r_p = np.array(fit["r_p"])[:, None]
    br = spiral_breakwell_rauch("Earth", r_p, t, 50.0, 20.0)
    np.testing.assert_allclose(spiral_requirement("Earth", r_p, t).J, br.J, rtol=0.05)


# ----------------------------------------------------------------- Breakwell-Rauch


def _br_scalar(name, r_p, T, C, d, zeta, capture):
    """Eq. (6) solved for mu_w/alpha_w with brentq, mu_1 from Eq. (7)'s mass flow."""
    vc, g = parking(name, r_p)
    eta = eta_of(C, d)

    def mu1_of(mw):
        return 1.0 - 172.8 * eta * mw * T / C**2

    def resid(mw):
        mu1 = mu1_of(mw)
        A = (1 / 500) * (eta / C) * mw / g
        s = 1.0 if capture else mu1
        return math.log(mu1) + (vc / C) * (1 - zeta * (A / s) ** 0.25)

    mw = brentq(resid, 1e-12, C**2 / (172.8 * eta * T) * (1 - 1e-15), xtol=1e-16, rtol=1e-14)
    return mu1_of(mw), mw


@pytest.mark.parametrize("direction", ["departure", "capture"])
@pytest.mark.parametrize("steering,zeta", [("optimal", 1.840), ("tangential", 1.757), (1.7, 1.7)])
def test_breakwell_rauch_against_scalar_root(direction, steering, zeta):
    for name, r_p, T, C in [("Earth", 1.05, 30.0, 50.0), ("Mars", 4.0, 120.0, 30.0),
                            ("Jupiter", 10.0, 200.0, 80.0)]:
        r = spiral_breakwell_rauch(name, r_p, T, C, 20.0, steering=steering, direction=direction)
        mu1, mw = _br_scalar(name, r_p, T, C, 20.0, zeta, direction == "capture")
        assert r.mu_1 == pytest.approx(mu1, rel=1e-10)
        assert r.mu_w_per_alpha_w == pytest.approx(mw, rel=1e-8)
        eta = eta_of(C, 20.0)
        assert r.J == pytest.approx(2000 * eta * mw * (1 - mu1) / mu1, rel=1e-8)
        assert r.a_0 == pytest.approx(2 * eta * mw / C, rel=1e-8)
        a1 = r.a_0 / r.mu_1
        assert r.a_am == pytest.approx(0.5 * (r.a_0 + a1), rel=1e-12)
        # GM acceleration = sqrt(J/T) for constant thrust
        assert r.a_gm == pytest.approx(math.sqrt(r.J / (T * 86400.0)), rel=1e-10)
        # Eq. (5): Delta V_1 = V_c - zeta (a_1 mu_p)^(1/4) at the switch point
        vc, g = parking(name, r_p)
        mu_p = PLANETS[name].mu
        a_switch = (a1 if direction == "departure" else r.a_0) / 1000.0
        assert r.delta_v == pytest.approx(vc - zeta * (a_switch * mu_p) ** 0.25, rel=1e-9)


def test_tangential_zeta_from_integrated_spiral():
    """zeta = 1.757 (tangential): integrate the planar constant-acceleration tangential
    spiral, extrapolate the velocity asymptote v ~ w - w_1 back to v = 0:
    zeta = (V_c - w_1)/(a mu)^(1/4)."""
    A = 1e-3  # thrust acceleration in units of the parking-orbit gravity (mu = r0 = 1)

    def f(t, y):
        x, yy, vx, vy = y
        r, v = math.hypot(x, yy), math.hypot(vx, vy)
        return [vx, vy, -x / r**3 + A * vx / v, -yy / r**3 + A * vy / v]

    r_end = 2000.0 / math.sqrt(A)
    stop = lambda t, y: math.hypot(y[0], y[1]) - r_end  # noqa: E731
    stop.terminal = True
    sol = solve_ivp(f, [0, 1e7], [1, 0, 0, 1], events=stop, rtol=1e-11, atol=1e-12,
                    method="DOP853")
    t_end, y_end = sol.t_events[0][0], sol.y_events[0][0]
    w_1 = A * t_end - math.hypot(y_end[2], y_end[3])
    zeta = (1.0 - w_1) / A**0.25
    assert zeta == pytest.approx(1.757, abs=0.002)


def test_mu_1_and_J_do_not_depend_on_d_but_power_does():
    a = spiral_breakwell_rauch("Earth", 2.0, 60.0, 40.0, 10.0)
    b = spiral_breakwell_rauch("Earth", 2.0, 60.0, 40.0, 30.0)
    assert a.mu_1 == pytest.approx(b.mu_1, rel=1e-12) and a.J == pytest.approx(b.J, rel=1e-10)
    ratio = b.mu_w_per_alpha_w / a.mu_w_per_alpha_w
    assert ratio == pytest.approx(eta_of(40.0, 10.0) / eta_of(40.0, 30.0), rel=1e-10)


@pytest.mark.parametrize("name,r_p", [("Mercury", 1.05), ("Venus", 4.0), ("Earth", 1.05),
                                      ("Earth", 10.0), ("Mars", 1.05)])
def test_J_nearly_independent_of_C(name, r_p):
    """The point of Table IV-2: J barely changes with C (inner planets: < 2 % for C = 20..100)."""
    C = np.linspace(20.0, 100.0, 9)
    for T in (30.0, 120.0, 240.0):
        J = spiral_breakwell_rauch(name, r_p, T, C, 20.0).J
        assert J.max() / J.min() - 1 < 0.02


def test_departure_and_capture_close_for_high_orbits():
    """Departure and capture J differ by less than ~4 % for r_p >= 10 (inner planets)."""
    C = np.linspace(20.0, 100.0, 9)[:, None]
    T = np.array([30.0, 120.0, 240.0])
    for name in ("Venus", "Earth", "Mars"):
        for r_p in (10.0, 20.0):
            dep = spiral_breakwell_rauch(name, r_p, T, C, 20.0)
            cap = spiral_breakwell_rauch(name, r_p, T, C, 20.0, direction="capture")
            assert (np.abs(cap.J / dep.J - 1) < 0.04).all()
            assert (cap.J > dep.J).all()


def test_optimal_vs_tangential_steering():
    """Tangential costs more J; terminal mass fractions differ negligibly (Appendix A)."""
    T = np.geomspace(30.0, 240.0, 6)
    for name in ("Venus", "Earth", "Mars"):
        opt = spiral_breakwell_rauch(name, 1.05 if name != "Venus" else 1.1, T, 50.0, 20.0)
        tan = spiral_breakwell_rauch(name, 1.05 if name != "Venus" else 1.1, T, 50.0, 20.0,
                                     steering="tangential")
        assert (tan.J > opt.J).all() and (tan.J / opt.J - 1 < 0.05).all()
        assert (np.abs(tan.mu_1 - opt.mu_1) < 0.005).all()


def test_bad_options_raise_and_bad_numbers_are_infeasible():
    with pytest.raises(ValueError):
        spiral_breakwell_rauch("Earth", 1.05, 30.0, 50.0, 20.0, steering="sideways")
    with pytest.raises(ValueError):
        spiral_melbourne("Earth", 1.05, 30.0, 50.0, 20.0, direction="inward")
    r = spiral_breakwell_rauch("Earth", 1.05, [30.0, -1.0], 50.0, 20.0)
    assert r.feasible.tolist() == [True, False] and math.isnan(r.J[1]) and r.reason


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.floats(1.05, 30.0), st.floats(10.0, 400.0), st.floats(15.0, 150.0)),
                min_size=1, max_size=5))
def test_arrays_match_scalars(points):
    r_p, T, C = (np.array(v) for v in zip(*points))
    for func in (spiral_breakwell_rauch, spiral_melbourne):
        arr = func("Jupiter", r_p, T, C, 20.0)
        for i in range(len(points)):
            s = func("Jupiter", r_p[i], T[i], C[i], 20.0)
            assert s.mu_1 == pytest.approx(arr.mu_1[i], rel=1e-9)
            assert s.J == pytest.approx(arr.J[i], rel=1e-8)


# ----------------------------------------------------------------- Melbourne


def _melbourne_scalar(name, r_p, T, C, d, p, q, capture):
    """Eqs. (1)-(4) with brentq on Gamma, capture by C -> -C (time from the parking orbit)."""
    vc, g = parking(name, r_p)
    eta = eta_of(C, d)
    Cs = -C if capture else C

    def resid(gamma):  # Eq. (3) for the power per parking-orbit mass, then Eq. (4)
        mw = (1 / 172.8) * (C**2 / eta) * (gamma / T) * (1 - math.exp(-vc / Cs)) * (Cs / C)
        return gamma - (1 - p * ((1 / 500) * (eta / C) * mw / g) ** q)

    gamma = brentq(resid, 1e-9, 1.0, xtol=1e-15)
    ratio = 1 - gamma * (1 - math.exp(-vc / Cs))  # m_end / m_parking (reversed for capture)
    return gamma, (1 / ratio if capture else ratio)


@pytest.mark.parametrize("direction", ["departure", "capture"])
@pytest.mark.parametrize("p", [0.76382, 1.76382])
def test_melbourne_against_scalar_root(direction, p):
    for name, r_p, T, C in [("Mercury", 1.05, 15.0, 40.0), ("Earth", 1.05, 30.0, 50.0),
                            ("Saturn", 5.0, 200.0, 90.0)]:
        r = spiral_melbourne(name, r_p, T, C, 20.0, p=p, direction=direction)
        gamma, mu1 = _melbourne_scalar(name, r_p, T, C, 20.0, p, 0.24323,
                                       direction == "capture")
        assert r.Gamma == pytest.approx(gamma, rel=1e-9)
        assert r.mu_1 == pytest.approx(mu1, rel=1e-10)
        # forward mass flow and rocket equation
        eta = eta_of(C, 20.0)
        assert 1 - r.mu_1 == pytest.approx(172.8 * eta * r.mu_w_per_alpha_w * T / C**2, rel=1e-9)
        assert r.J == pytest.approx(2000 * eta * r.mu_w_per_alpha_w * (1 - r.mu_1) / r.mu_1,
                                    rel=1e-12)
        assert r.a_gm == pytest.approx(math.sqrt(r.J / (T * 86400.0)), rel=1e-10)


def test_melbourne_without_correction_is_the_circular_speed():
    """p = 0 (Gamma = 1): Delta V = V_c exactly (A-5 with r_1 -> infinity)."""
    r = spiral_melbourne("Earth", 1.05, 30.0, 50.0, 20.0, p=0.0)
    assert r.delta_v == pytest.approx(parking("Earth", 1.05)[0], rel=1e-12)


@pytest.mark.parametrize("A0", [1e-2, 3e-3, 1e-3])
def test_melbourne_gamma_matches_integrated_escape(A0):
    """Gamma is fitted to integrated tangential-thrust escapes: integrate one (mu = r0 = 1,
    V_c/C = 0.1) to zero energy and compare the propellant used, 1 - mu_1."""
    C = 10.0

    def f(t, y):
        x, yy, vx, vy, m = y
        r, v, a = math.hypot(x, yy), math.hypot(vx, vy), A0 / m
        return [vx, vy, -x / r**3 + a * vx / v, -yy / r**3 + a * vy / v, -A0 / C]

    energy = lambda t, y: 0.5 * (y[2] ** 2 + y[3] ** 2) - 1 / math.hypot(y[0], y[1])  # noqa: E731
    energy.terminal, energy.direction = True, 1
    sol = solve_ivp(f, [0, 1e5], [1, 0, 0, 1, 1], events=energy, rtol=1e-10, atol=1e-12,
                    method="DOP853")
    used = 1 - sol.y_events[0][0][4]
    gamma = 1 - 0.76382 * A0**0.24323
    assert used == pytest.approx(gamma * (1 - math.exp(-0.1)), rel=0.005)
    # the same escape through the engine, dimensionally: Earth at 1.05 radii, C = 10 V_c, eta = 1,
    # thrusting time = the integrated escape time; the engine must find A_0 and 1 - mu_1 again.
    vc, g = parking("Earth", 1.05)
    rc = 1.05 * PLANETS["Earth"].radius
    T_days = sol.t_events[0][0] * math.sqrt(rc**3 / PLANETS["Earth"].mu) / 86400.0
    r = spiral_melbourne("Earth", 1.05, T_days, 10.0 * vc, 0.0)
    assert 1 - r.mu_1 == pytest.approx(used, rel=0.005)
    assert r.A_parking == pytest.approx(A0, rel=0.03)


def test_matched_melbourne_agrees_with_tangential_breakwell_rauch_in_mass():
    """Appendix A: the p = 1.76382 variant and B-R tangential mass fractions differ only in
    the third decimal place (Mercury, 1.05 radii, d = 20 km/s)."""
    T = np.geomspace(15.0, 90.0, 6)[:, None]
    C = np.array([30.0, 50.0, 80.0])
    mel = spiral_melbourne("Mercury", 1.05, T, C, 20.0, p=1.76382)
    br = spiral_breakwell_rauch("Mercury", 1.05, T, C, 20.0, steering="tangential")
    assert (np.abs(mel.mu_1 - br.mu_1) < 0.005).all()
    plain = spiral_melbourne("Mercury", 1.05, T, C, 20.0)
    assert (plain.J > br.J).all()  # Melbourne without matching gives higher J


def test_gamma_near_0_9_for_advanced_accelerations():
    """Text: Gamma ~ 0.9 for thrust accelerations 1e-5 .. 1e-3 g."""
    for A in (1e-5, 1e-4, 1e-3):
        assert 0.85 < 1 - 0.76382 * A**0.24323 < 0.96


# ----------------------------------------------------------------- orbit transfer


def _table_iv4():
    rows = orbit_transfer_table()
    assert len(rows) == 40
    return rows


#: Earth surface circular speed that reproduces Table IV-4 (least squares over its 108 J values);
#: the modern sqrt(GM/R_eq) is 7.90537 km/s.
V_SURFACE_1968 = 7.90957
EARTH_1968 = (V_SURFACE_1968**2 * 6378.165, 6378.165)


def test_table_iv4_reproduced():
    rows = [r for r in _table_iv4() if r["C"] > 0]
    for row in rows:
        for T in (5, 15, 30):
            J = orbit_transfer(EARTH_1968, 1.05, row["rho_1"], T, row["C"]).J
            assert J == pytest.approx(row[f"J_T{T}"], rel=1.2e-4), (row, T)
            # modern constants: within 0.15 %
            J_now = orbit_transfer("Earth", 1.05, row["rho_1"], T, row["C"]).J
            assert J_now == pytest.approx(row[f"J_T{T}"], rel=1.5e-3)


def test_table_iv4_average_rows():
    table = _table_iv4()
    C = np.arange(20.0, 101.0, 10.0)
    for avg in (r for r in table if r["C"] == 0):
        for T in (5, 15, 30):
            J = orbit_transfer(EARTH_1968, 1.05, avg["rho_1"], T, C).J
            column = [r[f"J_T{T}"] for r in table if r["rho_1"] == avg["rho_1"] and r["C"] > 0]
            assert J.mean() == pytest.approx(np.mean(column), rel=1e-4)
            if (avg["rho_1"], T) == (10.0, 15):
                # printed 21.031 is not the mean of its own column (21.036): a misprint
                assert abs(np.mean(column) / avg[f"J_T{T}"] - 1) > 2e-4
            else:
                assert J.mean() == pytest.approx(avg[f"J_T{T}"], rel=2e-4)
            # "the average J always occurs at C ~ 40 km/s"
            rho_1, target = avg["rho_1"], J.mean()
            c_avg = brentq(
                lambda c, T=T, rho_1=rho_1, target=target: orbit_transfer(
                    EARTH_1968, 1.05, rho_1, T, c
                ).J - target,
                20.0, 100.0,
            )
            assert 35.0 < c_avg < 45.0


def test_orbit_transfer_lowering_and_mass_flow():
    up = orbit_transfer("Earth", 1.05, 6.63, 10.0, 40.0)
    down = orbit_transfer("Earth", 6.63, 1.05, 10.0, 40.0)
    assert up.mu_1 == pytest.approx(down.mu_1, rel=1e-14) and up.J == pytest.approx(down.J)
    # J = C a_0 (1 - mu_1)/mu_1 (constant thrust)
    assert up.J == pytest.approx(40e3 * up.a_0 * (1 - up.mu_1) / up.mu_1, rel=1e-12)
    assert orbit_transfer("Earth", 2.0, 2.0, 10.0, 40.0).J == 0.0


# ----------------------------------------------------------------- zero-payload limit


def test_section_iv_zero_payload_example():
    """Section IV: alpha_w/T = 0.832; 15 kg/kW -> at least 18 days; 12 days -> at most 10 kg/kW."""
    r = zero_payload_limit(50.046, 5.0, 20.0, alpha_w=15.0, T=12.0)
    assert r.alpha_w_per_T == pytest.approx(0.832, abs=5e-4)
    assert round(r.T_min) == 18 and round(r.alpha_w_max) == 10
    # Fig. IV-8's reading: alpha_w d^2/(86.4 T) = 3.85 at 0.0864 J T/d^2 = 0.054
    assert r.alpha_w_per_T * 20.0**2 / 86.4 == pytest.approx(3.85, abs=0.01)


def test_zero_payload_limit_by_direct_maximisation():
    """Find the T where the best payload over C (rocket equation + mass flow) is zero."""
    JT, d, alpha_w = 50.046 * 5.0, 20.0, 15.0

    def best_payload(T):
        J = JT / T

        def neg(C):
            s = 0.0864 * J * T / C**2  # (1 - mu_1)^2/mu_1 = s
            mu1 = ((2 + s) - math.sqrt((2 + s) ** 2 - 4)) / 2
            mu_w = alpha_w * C**2 * (1 - mu1) / (172.8 * eta_of(C, d) * T)
            return -(mu1 - mu_w)

        return -minimize_scalar(neg, bounds=(1.0, 500.0), method="bounded",
                                options={"xatol": 1e-10}).fun

    T_min = brentq(best_payload, 5.0, 100.0, xtol=1e-12)
    assert zero_payload_limit(50.046, 5.0, d, alpha_w=alpha_w).T_min == pytest.approx(T_min,
                                                                                      rel=1e-7)
