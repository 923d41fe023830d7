"""Approach-phase corrective impulses (Friedlander & Harry, NASA TN D-255).

The independent reference throughout is plain two-body mechanics in vectors: a velocity
at the correction point, the perigee of its orbit from the eccentricity vector, impulses as
vector differences, and (once) an ODE propagation to the perigee.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, minimize_scalar

from lowthrust_tui.engine.approach import (
    APPROACH_DIRECTIONS,
    approach_conditions,
    approach_impulse,
    approach_impulse_at_angle,
    approach_minimum_impulse,
    approach_perigee_correction,
    circular_orbit_entry,
    entry_angle,
    miss_distance_coefficients,
    perigee_correction_solution_b_limit,
)

# ---------------------------------------------------------------- independent two-body model
# Units: mu = 1, target perigee r_p2 = 1, so the escape speed there is v* = sqrt(2).
MU = 1.0
V_STAR = math.sqrt(2.0)


def apsides(r, v):
    """(periapsis, apoapsis) of the orbit through position r with velocity v (2-D vectors)."""
    r = np.asarray(r, float)
    v = np.asarray(v, float)
    h = r[0] * v[1] - r[1] * v[0]
    rn = np.hypot(*r)
    e_vec = ((v @ v - MU / rn) * r - (r @ v) * v) / MU
    e = np.hypot(*e_vec)
    periapsis = h * h / MU / (1.0 + e)
    energy = v @ v / 2.0 - MU / rn
    # apoapsis = 2a - periapsis (stable near e = 1, unlike p/(1 - e))
    return periapsis, (-MU / energy - periapsis if energy < 0 else np.inf)


def initial_state(E1, Rp1, R):
    """Position and velocity (approaching, counterclockwise) from energy and perigee alone."""
    energy = E1 * V_STAR**2 / 2.0  # E = 2 (v^2/2 - mu/r) / v*^2
    v = math.sqrt(2.0 * (energy + MU / R))
    vp = math.sqrt(2.0 * (energy + MU / Rp1))  # speed at the perigee
    h = Rp1 * vp
    v_t = h / R
    v_r = -math.sqrt(v * v - v_t * v_t)  # inbound
    return np.array([R, 0.0]), np.array([v_r, v_t])


def velocity_with_angle(alpha_2, r, target=1.0, apsis=0):
    """Speed along the direction of trajectory angle alpha_2 [rad] whose orbit has its
    periapsis (apsis=0) or apoapsis (apsis=1) at ``target``: found by a root finder."""
    d = np.array([-math.sin(alpha_2), math.cos(alpha_2)])
    top = 50.0 if apsis == 0 else math.sqrt(2.0 * MU / np.hypot(*r)) * (1.0 - 1e-12)
    s = brentq(lambda s: apsides(r, s * d)[apsis] - target, 1e-6, top, xtol=1e-15, rtol=1e-15)
    return s * d


def direct_minimum(E1, Rp1, R, lo_deg, hi_deg):
    """Minimise |v2 - v1| over alpha_2 in (lo, hi) with scipy, normalised by v*."""
    r, v1 = initial_state(E1, Rp1, R)

    def dv(a):
        return np.hypot(*(velocity_with_angle(a, r) - v1)) / V_STAR

    res = minimize_scalar(
        dv, bounds=(math.radians(lo_deg), math.radians(hi_deg)), method="bounded",
        options={"xatol": 1e-11},
    )
    return res.fun, math.degrees(res.x)


# ------------------------------------------------------------------ the report's own numbers


def test_fig_2a_minimum_and_the_rotation_reversing_optimum():
    m = approach_minimum_impulse(0.0, 5.0, 50.0)
    assert m.feasible and m.reason == ""
    assert round(m.dV, 4) == 0.0247
    assert round(m.alpha_2_deg, 2) == 81.53
    assert not m.reverses_rotation
    # the second optimum (clockwise-toward quadrant): printed 0.0648 at 98.47 deg
    assert abs(m.dV_retrograde - 0.0648) < 1.5e-4
    assert abs(m.alpha_2_retrograde_deg - 98.47) < 0.02


def test_fig_2a_nonreal_band():
    """88.85 < alpha_2 < 91.15 deg has no real corrected speed at R = 50 (Eq. 12)."""
    inside = approach_impulse_at_angle(0.0, 5.0, 50.0, [88.86, 90.0, 91.14])
    outside = approach_impulse_at_angle(0.0, 5.0, 50.0, [88.84, 91.16])
    assert not inside.feasible.any() and np.isnan(inside.dV).all()
    assert "Eq. 12" in inside.reason
    assert outside.feasible.all()


def test_fig_2b_sensitivity_near_the_minimum():
    """The report: dV + 0.01 on both sides spans 2.9 deg of alpha_2 and 86 deg of beta.

    Both are read off its Fig. 2(b); the exact values are 3.08 deg and 89.2 deg.
    """
    m = approach_minimum_impulse(0.0, 5.0, 50.0)

    def f(a):
        return approach_impulse_at_angle(0.0, 5.0, 50.0, a).dV - (m.dV + 0.01)

    lo = brentq(f, 70.0, m.alpha_2_deg)
    hi = brentq(f, m.alpha_2_deg, 88.8)
    b_lo = approach_impulse_at_angle(0.0, 5.0, 50.0, lo).beta_deg
    b_hi = approach_impulse_at_angle(0.0, 5.0, 50.0, hi).beta_deg
    assert hi - lo == pytest.approx(3.076, abs=2e-3)
    assert b_lo - b_hi == pytest.approx(89.21, abs=0.02)
    assert abs((hi - lo) - 2.9) < 0.2 and abs((b_lo - b_hi) - 86.0) < 4.0  # figure reading


def test_venus_example():
    """v_h = 1.70 mi/s, r_p1 = 4.95, r = 75, r_p2 = 1.1 Venus radii (Table I: 3750 mi,
    surface escape 6.51 mi/s) -> E1 = 0.075, Rp1 = 4.5, R = 68.2, v* = 6.2 mi/s = 32,750 ft/s.
    The report reads dV = 0.03 at R = 50 off Fig. 4 and scales it by 50/R: 0.0222, 727 ft/s."""
    mile = 1.609344
    radius = 3750.0 * mile
    mu = (6.51 * mile) ** 2 * radius / 2.0
    c = approach_conditions(mu, 1.1 * radius, 1.70 * mile, 4.95 * radius, 75.0 * radius)
    assert round(c.E1, 3) == 0.075 and round(c.Rp1, 2) == 4.5 and round(c.R, 1) == 68.2
    assert round(c.escape_speed / mile, 1) == 6.2
    exact = approach_minimum_impulse(c.E1, c.Rp1, c.R).dV
    at_50 = approach_minimum_impulse(c.E1, c.Rp1, 50.0).dV
    # Eq. 14's 1/R scaling itself is excellent here ...
    assert at_50 * 50.0 / c.R == pytest.approx(exact, rel=2e-3)
    # ... the figure reading (0.03 for 0.0283) is what makes the printed answer 6.6 % high
    assert at_50 == pytest.approx(0.0283, abs=1e-4)
    a_max = math.degrees(math.acos(1.0 / c.R))
    assert exact == pytest.approx(direct_minimum(c.E1, c.Rp1, c.R, 0.0, a_max - 1e-7)[0],
                                  rel=1e-8)
    dv_ft_s = exact * c.escape_speed / 0.0003048
    assert abs(dv_ft_s / 727.0 - 1.0) < 0.07  # 681 ft/s


def test_eq_13_table_terms():
    """The table after Eq. 18 (E1 = 0, Rp1 = 10): both terms of Eq. 13 at the optimum."""
    printed = {100.0: (0.953, 0.000301), 50.0: (0.905, 0.00115), 20.0: (0.740, 0.00595)}
    for R, (first, second) in printed.items():
        m = approach_minimum_impulse(0.0, 10.0, R)
        a1, a2 = math.radians(m.alpha_1_deg), math.radians(m.alpha_2_deg)
        t1 = math.sin(a1) / math.sin(a2) * (1.0 - 1.0 / R**2)
        t2 = math.cos(a1) / math.cos(a2) / R**2
        assert t1 == pytest.approx(first, abs=1.5e-3)
        assert t2 == pytest.approx(second, rel=6e-3)
        assert m.V2 / m.V1 == pytest.approx(t1 + t2, rel=1e-9)  # Eq. 13 holds exactly


def test_tangential_and_radial_limits_of_fig_5():
    """E1 = 0, R = 100: radial thrust cannot be applied for Rp1 < 0.99 (B9: R/(R+1))."""
    edge = 100.0 / 101.0
    ok = approach_impulse(0.0, [edge + 1e-9, 2.0], 100.0, "radial")
    bad = approach_impulse(0.0, [edge - 1e-6, 0.5], 100.0, "radial")
    assert ok.feasible.all()
    assert not bad.feasible.any() and "B9" in bad.reason
    # tangential approaches the minimum only as Rp1 -> R
    near = approach_impulse(0.0, 99.0, 100.0, "tangential")
    far = approach_impulse(0.0, 0.05, 100.0, "tangential")
    assert near.excess_fraction < 0.02
    assert far.excess_fraction > 10.0


def test_perigee_correction_appendix_a():
    """Parabolic approach corrected at its perigee: solution B exists only for
    1 < R < 1.220 (A8: 1.466, A9: 1.220); at R = 1.1 it is at alpha_2 = 14.15 deg and the
    circumferential solution A is 14.3 % above it (the report reads 13.8 deg and "about
    13.5 percent" off its Fig. 10)."""
    assert perigee_correction_solution_b_limit(0.0) == pytest.approx(1.22074, abs=1e-5)
    root_a8 = brentq(lambda x: x**3 - x**2 - 1.0, 1.0, 2.0)
    assert round(root_a8, 3) == 1.466
    p = approach_perigee_correction(0.0, np.array([0.5, 1.05, 1.1, 1.2, 1.23, 1.4]))
    assert p.b_exists.tolist() == [False, True, True, True, False, False]
    p11 = approach_perigee_correction(0.0, 1.1)
    assert p11.solution_b and p11.alpha_2_deg == pytest.approx(14.153, abs=1e-3)
    assert p11.dV_A / p11.dV_B - 1.0 == pytest.approx(0.1428, abs=5e-4)
    # the direct minimisation over alpha_2 agrees with A4 and A10
    dv, a2 = direct_minimum(0.0, 1.1, 1.1, 0.0, math.degrees(math.acos(1 / 1.1)) - 1e-7)
    assert dv == pytest.approx(p11.dV_B, rel=1e-9)
    assert a2 == pytest.approx(p11.alpha_2_B_deg, abs=1e-4)
    # and with A2 where B does not exist
    dv14, a14 = direct_minimum(0.0, 1.4, 1.4, 0.0, math.degrees(math.acos(1 / 1.4)) - 1e-7)
    p14 = approach_perigee_correction(0.0, 1.4)
    assert not p14.b_exists and dv14 == pytest.approx(p14.dV_A, rel=1e-9) and a14 < 1e-3


@pytest.mark.parametrize("E1", [0.0, 0.3, 1.0])
@pytest.mark.parametrize("R", [0.5, 1.1, 1.3, 3.0, 20.0])
def test_general_solver_at_the_perigee_is_appendix_a(E1, R):
    m = approach_minimum_impulse(E1, R, R)
    p = approach_perigee_correction(E1, R)
    assert m.dV == pytest.approx(p.dV, rel=1e-9, abs=1e-13)
    assert m.alpha_2_deg == pytest.approx(p.alpha_2_deg, abs=1e-5)


def test_circular_orbit_entry_eqs_19_20():
    # on course: 1 - 1/sqrt(2) for both
    c = circular_orbit_entry(0.0, 1.0, 10.0)
    assert c.perigee_intersection_dV == pytest.approx(1 - 1 / math.sqrt(2), abs=1e-12)
    assert c.transfer_ellipse_dV == pytest.approx(1 - 1 / math.sqrt(2), abs=1e-12)
    # E1 = 1: the transfer ellipse equals the on-course value for every Rp1 < 1 (Fig. 7(b))
    rp = np.array([0.05, 0.1, 0.5, 0.9])
    te = circular_orbit_entry(1.0, rp, 10.0).transfer_ellipse_dV
    np.testing.assert_allclose(te, math.sqrt(2.0) - 1 / math.sqrt(2.0), rtol=1e-12)
    # Fig. 7(a), E1 = 0: the transfer-ellipse curve peaks "at about Rp1 = 7" (exactly 6.46),
    # perigee intersection at R = 100 saves "about 35 percent" at most (35.2 %, at Rp1 = 5.2)
    rp = np.linspace(1.0, 20.0, 1901)
    c = circular_orbit_entry(0.0, rp, 100.0)
    assert rp[np.argmax(c.transfer_ellipse_dV)] == pytest.approx(6.46, abs=0.02)
    assert c.saving_fraction.max() == pytest.approx(0.352, abs=1e-3)
    # Fig. 7(b), Rp1 = 0.1: with the correction at R = 10 the perigee intersection is the
    # cheaper below E1 = 0.57; R -> infinity coincides with the on-course curve
    E = np.linspace(0.0, 1.5, 1501)
    d = np.diff(np.sign(circular_orbit_entry(E, 0.1, 10.0).saving_fraction))
    assert E[np.nonzero(d)[0]] == pytest.approx([0.572], abs=2e-3)
    far = circular_orbit_entry(E, 0.1, 1e6).perigee_intersection_dV
    np.testing.assert_allclose(far, np.sqrt(E + 1.0) - np.sqrt(0.5), atol=2e-6)


def test_circular_orbit_entry_against_vectors():
    """Eq. 19 from vectors: speed at the corrected perigee minus the circular speed there."""
    E1, Rp1, R = 0.2, 3.0, 8.0
    m = approach_minimum_impulse(E1, Rp1, R)
    r, v1 = initial_state(E1, Rp1, R)
    a2 = math.radians(m.alpha_2_deg)
    v2 = velocity_with_angle(a2, r)
    energy = (v2 @ v2) / 2 - MU / R
    vp = math.sqrt(2 * (energy + MU / 1.0))
    c = circular_orbit_entry(E1, Rp1, R)
    assert c.perigee_intersection_dV * V_STAR == pytest.approx(
        np.hypot(*(v2 - v1)) + vp - math.sqrt(MU), rel=1e-9
    )
    # transfer ellipse from vis-viva: at Rp1 onto the ellipse with periapsis 1, apoapsis Rp1
    a = (Rp1 + 1.0) / 2.0
    v_at_rp1 = math.sqrt(2 * (E1 * V_STAR**2 / 2 + MU / Rp1))
    te = (v_at_rp1 - math.sqrt(MU * (2 / Rp1 - 1 / a))) + (
        math.sqrt(MU * (2 / 1.0 - 1 / a)) - math.sqrt(MU)
    )
    assert c.transfer_ellipse_dV * V_STAR == pytest.approx(te, rel=1e-12)


def test_miss_distance_earth_example():
    """Earth, parabolic, target perigee 4040 mi (40 mi altitude), Rp1 = 5, R = 50: the
    report reads -11.2 mile/(ft/s) and -0.47 mile/deg off Fig. 8 (its beta is counted the
    other way), an on-course entry angle of 2.86 deg at 4050 mi, and non-entry below
    -0.88 ft/s and -21.3 deg."""
    v_star_ft_s = 6.95 * math.sqrt(3960.0 / 4040.0) * 5280.0  # Table I surface escape speed
    c = miss_distance_coefficients(0.0, 5.0, 50.0)
    per_ft_s = c.dRp_ddV * 4040.0 / v_star_ft_s
    per_deg = c.dRp_dbeta_deg * 4040.0
    assert per_ft_s == pytest.approx(-11.14, abs=0.01)
    assert abs(per_ft_s - (-11.2)) < 0.1
    assert per_deg == pytest.approx(0.4695, abs=1e-3)
    assert abs(-per_deg - (-0.47)) < 0.005
    # 10 miles of perigee rise means no entry
    assert 10.0 / per_ft_s == pytest.approx(-0.88, abs=0.02)
    assert 10.0 / -per_deg == pytest.approx(-21.3, abs=0.05)
    # entry angle, Eq. 8 for a parabola: cos alpha_i = sqrt(rp / 4050)
    assert entry_angle(0.0, 4040.0, 4050.0).alpha_deg == pytest.approx(2.848, abs=1e-3)
    assert abs(entry_angle(0.0, 4040.0, 4050.0).alpha_deg - 2.86) < 0.02
    miss = entry_angle(0.0, 4051.0, 4050.0)
    assert not miss.feasible and "no entry" in miss.reason


@pytest.mark.parametrize("case", [(0.0, 5.0, 50.0), (0.3, 0.4, 6.0), (0.05, 2.0, 3.0)])
def test_miss_distance_against_finite_differences(case):
    """Perturb the circumferential impulse's magnitude and direction, recompute the perigee
    from the vectors."""
    E1, Rp1, R = case
    c = miss_distance_coefficients(*case)
    r, v1 = initial_state(E1, Rp1, R)
    s = -1.0 if Rp1 > 1 else 1.0
    dv = c.dV * V_STAR

    def perigee(mag, beta):
        # impulse direction: horizontal (s), turned by beta in the sense alpha increases
        psi = (0.0 if s > 0 else math.pi) + beta
        d = np.array([-math.sin(psi), math.cos(psi)])
        return apsides(r, v1 + mag * d)[0]

    assert perigee(dv, 0.0) == pytest.approx(1.0, abs=1e-12)
    h = 1e-6 * V_STAR
    ddv = (perigee(dv + h, 0.0) - perigee(dv - h, 0.0)) / (2 * h / V_STAR)
    db = (perigee(dv, 1e-6) - perigee(dv, -1e-6)) / 2e-6
    assert c.dRp_ddV == pytest.approx(ddv, rel=1e-6)
    assert c.dRp_dbeta == pytest.approx(db, rel=1e-5, abs=1e-12)


def test_printed_eq_26_27_with_the_corrected_radical():
    """Eq. 26 as printed has sqrt(E1 (R^2 - Rp1^2) + (R^2 - Rp1^2)); the derivation gives
    (R^2 - Rp1). Eq. 27 as printed (its beta counted the other way) matches."""
    for E1, Rp1, R in [(0.0, 5.0, 50.0), (0.4, 0.3, 7.0), (1.0, 3.0, 4.0)]:
        s = -1.0 if Rp1 > 1 else 1.0
        den = 2 * E1 * (R**2 - Rp1**2) + (R**2 - 2 * Rp1 + 1)
        eq26 = (s * 2 * (R**2 - 1) ** 2 * math.sqrt(E1 * (R**2 - Rp1**2) + (R**2 - Rp1))
                / (R * math.sqrt(R**2 - 1) * den))
        h1 = math.sqrt(E1 * Rp1**2 + Rp1)
        h2 = math.sqrt((E1 * (R**2 - Rp1**2) + (R**2 - Rp1)) / (R**2 - 1))
        eq27 = (-2 * (R**2 - 1) * math.sqrt(E1 * (R**2 - Rp1**2) + (R - Rp1)) * (h1 - h2)
                / (R**2 * den))
        c = miss_distance_coefficients(E1, Rp1, R)
        assert c.dRp_ddV == pytest.approx(eq26, rel=1e-12)
        assert c.dRp_dbeta == pytest.approx(-eq27, rel=1e-12)


# ------------------------------------------------------- the minimum, proved by minimisation

CASES = [
    (0.0, 5.0, 50.0),
    (0.05, 0.2, 10.0),
    (0.05, 2.0, 3.0),
    (0.22, 0.1, 5.0),
    (1.0, 0.01, 100.0),
    (0.5, 30.0, 40.0),
    (0.0, 1.05, 1.1),
    (-0.05, 3.0, 6.0),
]


@pytest.mark.parametrize("case", CASES)
def test_minimum_against_direct_minimisation_both_branches(case):
    E1, Rp1, R = case
    m = approach_minimum_impulse(*case)
    a_max = math.degrees(math.acos(1.0 / R))
    dv_p, a_p = direct_minimum(E1, Rp1, R, 0.0, a_max - 1e-7)
    dv_r, a_r = direct_minimum(E1, Rp1, R, 180.0 - a_max + 1e-7, 180.0)
    assert m.dV_prograde == pytest.approx(dv_p, rel=1e-8, abs=1e-13)
    assert m.alpha_2_prograde_deg == pytest.approx(a_p, abs=1e-4)
    assert m.dV_retrograde == pytest.approx(dv_r, rel=1e-8)
    assert m.alpha_2_retrograde_deg == pytest.approx(a_r, abs=1e-4)
    assert m.dV == pytest.approx(min(dv_p, dv_r), rel=1e-8, abs=1e-13)


def test_minimum_inside_the_target_perigee_has_its_apoapsis_there():
    """R < 1 (the paper's range goes down to 0.01): the target is an ellipse through R with
    its apoapsis at 1; the minimum agrees with a direct minimisation on that family."""
    E1, Rp1, R = 0.1, 0.3, 0.6
    m = approach_minimum_impulse(E1, Rp1, R)
    r, v1 = initial_state(E1, Rp1, R)

    def dv(a):
        return np.hypot(*(velocity_with_angle(a, r, apsis=1) - v1)) / V_STAR

    res = minimize_scalar(dv, bounds=(0.0, math.pi / 2), method="bounded",
                          options={"xatol": 1e-11})
    assert m.dV_prograde == pytest.approx(res.fun, rel=1e-8)
    assert m.alpha_2_prograde_deg == pytest.approx(math.degrees(res.x), abs=1e-4)


@pytest.mark.parametrize("case", CASES[:5])
def test_corrected_orbit_reaches_the_target_perigee_propagated(case):
    """Apply the minimum impulse as a vector, then integrate the two-body equations to the
    perigee: the closest approach is 1 and the trajectory angle there 0."""
    E1, Rp1, R = case
    m = approach_minimum_impulse(*case)
    r, v1 = initial_state(E1, Rp1, R)
    a1 = math.radians(m.alpha_1_deg)
    psi = a1 + math.radians(m.beta_deg)  # impulse direction, measured like alpha
    v2 = v1 + m.dV * V_STAR * np.array([-math.sin(psi), math.cos(psi)])
    assert apsides(r, v2)[0] == pytest.approx(1.0, abs=1e-10)

    def rhs(t, y):
        rr = math.hypot(y[0], y[1])
        return [y[2], y[3], -MU * y[0] / rr**3, -MU * y[1] / rr**3]

    def radial_rate(t, y):
        return y[0] * y[2] + y[1] * y[3]

    radial_rate.terminal = True
    radial_rate.direction = 1
    sol = solve_ivp(rhs, (0.0, 1e4), [*r, *v2], events=radial_rate, rtol=1e-12, atol=1e-13)
    y = sol.y_events[0][0]
    assert math.hypot(y[0], y[1]) == pytest.approx(1.0, abs=1e-8)


def test_beta_is_the_angle_of_the_impulse_from_v1():
    m = approach_minimum_impulse(0.0, 5.0, 50.0)
    a1, a2 = math.radians(m.alpha_1_deg), math.radians(m.alpha_2_deg)
    # Eq. 10: sin beta = V2 sin(alpha_2 - alpha_1) / dV
    assert math.sin(math.radians(m.beta_deg)) == pytest.approx(
        m.V2 * math.sin(a2 - a1) / m.dV, rel=1e-9
    )
    # as Rp1 -> 1 the impulse turns along the normal of the target conic at V1, the
    # gradient of (R^2 - 1) u^2 - w^2: ((R^2 - 1) u1, -w1). That is 90 deg from V1 only as
    # R -> infinity (the report: "beta_opt approaches 90 deg as Rp approaches unity").
    for R in (20.0, 1000.0):
        near = approach_minimum_impulse(0.05, [0.99999, 1.00001], R)
        a1 = math.radians(near.alpha_1_deg[0])
        u1, w1 = math.cos(a1), math.sin(a1)
        normal = math.degrees(math.atan2(-w1, (R**2 - 1) * u1) - a1)
        assert near.beta_deg[1] == pytest.approx(normal + 180.0, abs=0.01)  # lowers H
        assert near.beta_deg[0] == pytest.approx(normal, abs=0.01)  # raises H
    assert abs(abs(near.beta_deg[0]) - 90.0) < 2.0


# ----------------------------------------------------------------- directional impulses


def printed_eq(direction, E1, Rp1, R):
    """Eqs. 15-18 exactly as printed (they survive the scan intact)."""
    if direction == "tangential":
        return abs(math.sqrt(E1 + 1 / R) - math.sqrt(
            (E1 * R + 1) * (R - 1) / (E1 * R**2 * (Rp1**2 - 1) + R * (R * Rp1 - 1))))
    if direction == "radial":
        return abs(math.sqrt(E1 * Rp1**2 * (R**2 - 1) + R**2 * (Rp1 - 1) + (R - Rp1))
                   - math.sqrt(E1 * (R**2 - Rp1**2) + (R - Rp1))) / R
    if direction == "circumferential":
        return abs(math.sqrt(E1 * Rp1**2 + Rp1) - math.sqrt(
            (E1 * (R**2 - Rp1**2) + (R**2 - Rp1)) / (R**2 - 1))) / R
    return 2 * math.sqrt(E1 + 1 / R) * math.sin(abs(
        0.5 * math.acos(math.sqrt((E1 + 1) / (R**2 * E1 + R)))
        - 0.5 * math.acos(math.sqrt((Rp1**2 * E1 + Rp1) / (R**2 * E1 + R)))))


DIRECTIONAL = ["tangential", "radial", "circumferential", "zero-energy"]


@pytest.mark.parametrize("direction", DIRECTIONAL)
@pytest.mark.parametrize("case", [(0.0, 5.0, 50.0), (0.2, 1.5, 4.0), (0.7, 2.0, 9.0)])
def test_directional_impulses_reach_the_target_perigee(direction, case):
    E1, Rp1, R = case
    imp = approach_impulse(E1, Rp1, R, direction)
    assert imp.feasible
    assert imp.dV == pytest.approx(printed_eq(direction, *case), rel=1e-10)
    r, v1 = initial_state(E1, Rp1, R)
    a2 = math.radians(imp.alpha_2_deg)
    v2 = imp.V2 * V_STAR * np.array([-math.sin(a2), math.cos(a2)])
    assert apsides(r, v2)[0] == pytest.approx(1.0, abs=1e-10)
    dv = v2 - v1
    assert np.hypot(*dv) / V_STAR == pytest.approx(imp.dV, rel=1e-10)
    unit = dv / np.hypot(*dv)
    if direction == "tangential":
        assert abs(unit @ (v1 / np.hypot(*v1))) == pytest.approx(1.0, abs=1e-12)
    elif direction == "radial":
        assert abs(unit[1]) < 1e-9
    elif direction == "circumferential":
        assert abs(unit[0]) < 1e-9
    else:
        assert np.hypot(*v2) == pytest.approx(np.hypot(*v1), rel=1e-12)
    assert imp.dV >= imp.dV_min * (1 - 1e-12)
    assert imp.excess == pytest.approx(imp.dV - imp.dV_min, abs=1e-15)


def test_where_each_direction_is_impossible():
    # B2: tangential needs R (E1 (Rp1^2 - 1) + Rp1) >= 1 for R > 1
    t = approach_impulse(0.0, [0.01, 0.05], 50.0, "tangential")  # 50*0.01 < 1 < 50*0.05
    assert t.feasible.tolist() == [False, True]
    # B12 for R < 1: R^2 (E1 + 1) <= E1 Rp1^2 + Rp1 needed
    c = approach_impulse(0.0, [0.3, 0.5], 0.6, "circumferential")  # 0.36 vs 0.3, 0.5
    assert c.feasible.tolist() == [False, True]
    assert "B12" in approach_impulse(0.0, 0.3, 0.6, "circumferential").reason
    # B14: zero-energy change only beyond the target perigee
    z = approach_impulse(0.1, 0.3, [0.8, 1.2], "zero-energy")
    assert z.feasible.tolist() == [False, True]
    # B9 at R < 1 reverses: radial works at Rp1 = 0.3, R = 0.6 only if B8 holds
    b8 = 0.1 * 0.09 * (0.36 - 1) + 0.36 * (0.3 - 1) + (0.6 - 0.3)
    assert approach_impulse(0.1, 0.3, 0.6, "radial").feasible == (b8 >= 0)
    # bad initial conditions
    assert "inside the initial perigee" in approach_minimum_impulse(0.0, 5.0, 4.0).reason
    assert "apogee" in approach_minimum_impulse(-0.2, 1.0, 10.0).reason
    with pytest.raises(ValueError, match="unknown direction"):
        approach_impulse(0.0, 5.0, 50.0, "sideways")


def test_circumferential_is_close_to_the_minimum_far_out():
    """Conclusion of the report: far from the planet the circumferential impulse is
    practically the minimum (E1 = 0, Rp1 = 10)."""
    for R, tol in [(100.0, 1e-4), (50.0, 5e-4), (20.0, 5e-3)]:
        assert approach_impulse(0.0, 10.0, R, "circumferential").excess_fraction < tol


# --------------------------------------------------------------------------- properties

finite = dict(allow_nan=False, allow_infinity=False)


@settings(max_examples=40, deadline=None)
@given(
    E1=st.floats(0.0, 1.0, **finite),
    Rp1=st.floats(0.01, 100.0, **finite),
    extra=st.floats(1.0001, 50.0, **finite),
)
def test_minimum_is_below_every_directional_impulse(E1, Rp1, extra):
    R = max(Rp1 * extra, 1.001)
    m = approach_minimum_impulse(E1, Rp1, R)
    assert m.feasible
    for d in DIRECTIONAL:
        imp = approach_impulse(E1, Rp1, R, d)
        if imp.feasible:
            assert m.dV <= imp.dV * (1 + 1e-9) + 1e-12
    # and below the impulse at any sampled angle on either branch
    a = np.linspace(0.0, 180.0, 73)
    curve = approach_impulse_at_angle(E1, Rp1, R, a)
    assert np.nanmin(curve.dV) >= m.dV * (1 - 1e-9) - 1e-12


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.floats(-0.02, 1.0, **finite), st.floats(0.01, 50.0, **finite),
                          st.floats(0.05, 100.0, **finite)), min_size=1, max_size=6))
def test_scalar_and_array_agree(points):
    E1, Rp1, R = (np.array(v) for v in zip(*points))
    arr = approach_minimum_impulse(E1, Rp1, R)
    for i, (e, rp, r) in enumerate(points):
        one = approach_minimum_impulse(e, rp, r)
        assert isinstance(one.dV, float)
        assert one.feasible == bool(arr.feasible[i])
        if one.feasible:
            assert one.dV == pytest.approx(arr.dV[i], rel=1e-12, abs=1e-15)
            assert one.alpha_2_deg == pytest.approx(arr.alpha_2_deg[i], abs=1e-9)
        else:
            assert math.isnan(one.dV) and math.isnan(arr.dV[i])
    for d in APPROACH_DIRECTIONS:
        arr_d = approach_impulse(E1, Rp1, R, d)
        assert np.shape(arr_d.dV) == E1.shape


def test_broadcasting_and_as_dict():
    m = approach_minimum_impulse(0.05, np.array([0.5, 2.0, 5.0])[:, None], np.array([10.0, 50.0]))
    assert m.dV.shape == (3, 2)
    assert np.all(np.diff(m.dV, axis=1) < 0)  # further out is cheaper (Fig. 3(a))
    d = approach_minimum_impulse(0.0, 5.0, 50.0).as_dict()
    assert set(d) >= {"dV", "alpha_2_deg", "beta_deg", "feasible", "reason"}
    assert isinstance(d["dV"], float)


def test_entry_angle_with_cutoff_errors_fig_9():
    """Fig. 9's example (Earth, parabolic, Rp1 = 5, R = 50, target perigee 4040 mi, entry
    at 4050 mi). The magnitude limit agrees with the report (-0.88 ft/s); its alignment
    limit (-21.3 deg, from the linear coefficient) does not survive the exact orbit: the
    perigee rises at second order, (1 - cos beta) dV of horizontal braking lost, and the
    atmosphere is missed beyond about +2.4 / -2.7 deg."""
    from lowthrust_tui.engine.approach import approach_entry_angle

    v_star_ft_s = 6.95 * math.sqrt(3960.0 / 4040.0) * 5280.0
    Re = 4050.0 / 4040.0
    e = approach_entry_angle(0.0, 5.0, 50.0, Re)
    # at the corrected energy E2 = -0.0016 (the report takes the parabola: 2.848, printed 2.86)
    assert e.feasible and e.alpha_on_course_deg == pytest.approx(2.846, abs=1e-3)
    assert e.nonentry_dV_error * v_star_ft_s == pytest.approx(-0.88, abs=0.02)
    assert e.nonentry_dV_error_exact * v_star_ft_s == pytest.approx(-0.897, abs=2e-3)
    assert abs(e.nonentry_beta_error_deg) == pytest.approx(21.3, abs=0.05)

    # independent: the impulse vector rotated by beta, perigee from the vectors
    E1, Rp1, R = 0.0, 5.0, 50.0
    r, v1 = initial_state(E1, Rp1, R)
    dv = approach_impulse(E1, Rp1, R, "circumferential").dV * V_STAR

    def rise(beta_deg):
        psi = math.pi + math.radians(beta_deg)  # retrograde horizontal, turned like alpha
        return apsides(r, v1 + dv * np.array([-math.sin(psi), math.cos(psi)]))[0] - Re

    plus = brentq(rise, 0.0, 90.0, xtol=1e-12)
    minus = brentq(rise, -90.0, 0.0, xtol=1e-12)
    assert e.nonentry_beta_error_exact_plus_deg == pytest.approx(plus, abs=1e-7)
    assert e.nonentry_beta_error_exact_minus_deg == pytest.approx(minus, abs=1e-7)
    assert 2.0 < plus < 3.0 and -3.0 < minus < -2.0
    # inside the limits the exact and the linear entry angles agree for small errors only
    small = approach_entry_angle(0.0, 5.0, 50.0, Re, -0.2 / v_star_ft_s, 0.0)
    assert small.alpha_deg == pytest.approx(small.alpha_linear_deg, abs=0.01)
    big = approach_entry_angle(0.0, 5.0, 50.0, Re, 0.0, 5.0)
    assert not big.feasible and "misses the atmosphere" in big.reason
    assert np.isfinite(big.alpha_linear_deg)  # the linear model still claims an entry
