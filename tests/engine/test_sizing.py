"""Sizing engine (handbook Sections II-III) against independent computations.

The reference here never calls the engine's solvers: the constant-thrust optimum is found by
maximising mu_L directly along the curve the handbook's assumption defines (J and a_bar do not
depend on mu_w). Parametrised by mu_1, that curve is

    C   = sqrt(mu_1 J T_c)/(1 - mu_1)              (GM, Eq. 22; J T_c in (km/s)^2)
    C   = (1 + mu_1)/(1 - mu_1) J/(2 a_bar)        (AM, Eq. 22 with the ERRATA factor 2)
    mu_w = gamma^2 mu_1/(eta(C)(1 - mu_1))          (rocket equation, Eq. 1)
    mu_L = Eq. (2) or Eq. (3)

and scipy's bounded minimize_scalar finds its maximum: no derivative of eta or alpha_F and
none of Eqs. (14)-(21) enters, so the optimality conditions the engine solves are checked too.
"""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.interpolate import PchipInterpolator
from scipy.optimize import brentq, minimize_scalar

from lowthrust_tui.engine import (
    TabulatedEfficiency,
    constant_thrust_alpha_w_max,
    constant_thrust_optimum,
    constant_thrust_optimum_iterative,
    payload_fraction,
    terminal_mass_fraction,
    variable_thrust_optimum,
)

JT = 0.0864  # J [m^2/s^3] T [days] -> (km/s)^2


def eta_hyp(C, d):
    return C * C / (C * C + d * d)


# Table III-1, electron bombardment 2, constants as printed in the handbook
def alpha_f_eb2(C):
    x = C / 20.0 - 1.0
    return 0.429867 * math.exp(-0.403804 * x) + 1.05991 * math.exp(-1.06851 * x)


# a tabulated thruster curve (a made-up but thruster-like eta(C)) and its own interpolant
TABLE_C = np.array([10.0, 20.0, 30.0, 40.0, 60.0, 80.0, 100.0, 150.0, 200.0, 300.0])
TABLE_ETA = np.array([0.30, 0.55, 0.68, 0.76, 0.84, 0.88, 0.905, 0.93, 0.94, 0.95])
_table_ref = PchipInterpolator(TABLE_C, TABLE_ETA)


def eta_table_ref(C):
    return float(_table_ref(min(max(C, TABLE_C[0]), TABLE_C[-1])))


def eta_callable(C):
    """A smooth efficiency curve unlike the hypothetical one."""
    return 0.92 * (1.0 - np.exp(-((C / 30.0) ** 1.5)))


def reference_optimum(alpha_w, J, *, eta, mean="GM", T_c=None, a_bar=None, alpha_f=None,
                      rho=1.0, sigma=0.0):
    """Direct maximisation of mu_L over mu_1 along the constant-a_bar curve (see module doc)."""
    gamma2 = alpha_w * J / 2000.0

    def state(mu_1):
        if mean == "GM":
            C = math.sqrt(mu_1 * JT * J * T_c) / (1.0 - mu_1)
        else:
            C = (1.0 + mu_1) / (1.0 - mu_1) * J / (2.0 * a_bar) / 1000.0
        e = eta(C)
        mu_w = gamma2 * mu_1 / (e * (1.0 - mu_1))
        af = 0.0 if alpha_f is None else alpha_f(C)
        mu_L = (1.0 - (1.0 + sigma) / rho * (1.0 - mu_1)
                - (1.0 + sigma) * (1.0 + af / alpha_w) * mu_w)
        return C, e, mu_w, mu_L

    grid = np.linspace(1e-3, 1.0 - 1e-4, 2000)
    values = [state(m)[3] for m in grid]
    k = int(np.argmax(values))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    res = minimize_scalar(lambda m: -state(m)[3], bounds=(lo, hi), method="bounded",
                          options={"xatol": 1e-13})
    C, e, mu_w, mu_L = state(res.x)
    return dict(mu_1=res.x, C=C, eta=e, mu_w=mu_w, mu_L=mu_L)


def assert_matches(r, ref, *, rtol_x=2e-6, atol_L=1e-11):
    # mu_L is stationary at the optimum, so the maximiser locates it to ~sqrt(eps) in mu_1;
    # C and mu_w then agree to ~1e-7 relative and mu_L to ~1e-13
    assert r.mu_L == pytest.approx(ref["mu_L"], abs=atol_L)
    assert r.C == pytest.approx(ref["C"], rel=rtol_x)
    assert r.mu_w == pytest.approx(ref["mu_w"], rel=rtol_x)
    assert r.mu_1 == pytest.approx(ref["mu_1"], rel=rtol_x)
    assert r.eta == pytest.approx(ref["eta"], rel=rtol_x)
    assert r.mu_L <= ref["mu_L"] + 1e-12  # nothing beats the true maximum
    assert r.feasible and r.reason == ""


# --------------------------------------------------------------- Section VI-A worked numbers


def test_section_vi_a_printed_numbers():
    """1000-day Saturn flyby: J = 17.645, T_p = 568.47 d, alpha_w = 20, d = 20 (Section VI-A)."""
    r = constant_thrust_optimum(20.0, 17.645, 568.47, 20.0)
    printed = dict(mu_L=0.30279, mu_1=0.59607, eta=0.88783, mu_w=0.29328)
    for name, value in printed.items():
        assert getattr(r, name) == pytest.approx(value, abs=5e-6), name
    assert r.C == pytest.approx(56.268, abs=5e-4)
    assert r.alpha_w_max == pytest.approx(48.054, abs=5e-4)
    assert r.mean == "GM" and r.feasible
    # the same numbers from the iterative GM with the hypothetical curve
    it = constant_thrust_optimum_iterative(20.0, 17.645, T_c=568.47, d=20.0)
    for name in ("C", "mu_L", "mu_1", "eta", "mu_w"):
        assert getattr(it, name) == pytest.approx(getattr(r, name), rel=1e-10)
    assert it.alpha_w_max == pytest.approx(48.054, abs=5e-4)
    # Eq. (1) and Eq. (2) on the printed values
    assert terminal_mass_fraction(20.0, 17.645, 0.88783, 0.29328) == pytest.approx(
        0.59607, abs=1e-5)
    assert payload_fraction(0.59607, 0.29328) == pytest.approx(0.30279, abs=1e-12)


# ---------------------------------------------------------- closed form vs direct maximum

GM_CASES = [
    (20.0, 17.645, 568.47, 20.0),
    (5.0, 28.68, 154.22, 20.0),
    (5.0, 30.91, 596.36, 20.0),
    (30.0, 5.0, 300.0, 10.0),
    (2.0, 120.0, 80.0, 40.0),
    (60.0, 2.0, 900.0, 30.0),
]


@pytest.mark.parametrize("alpha_w, J, T_c, d", GM_CASES)
def test_closed_form_gm_is_the_direct_maximum(alpha_w, J, T_c, d):
    ref = reference_optimum(alpha_w, J, eta=lambda C: eta_hyp(C, d), T_c=T_c)
    assert_matches(constant_thrust_optimum(alpha_w, J, T_c, d), ref)


def test_iterative_gm_equals_closed_form_on_arrays():
    rng = np.random.default_rng(2)
    n = 400
    alpha_w = rng.uniform(1.0, 40.0, n)
    J = rng.uniform(2.0, 60.0, n)
    T_c = rng.uniform(50.0, 1200.0, n)
    d = rng.uniform(5.0, 45.0, n)
    closed = constant_thrust_optimum(alpha_w, J, T_c, d)
    it = constant_thrust_optimum_iterative(alpha_w, J, T_c=T_c, d=d)
    np.testing.assert_array_equal(closed.feasible, it.feasible)
    assert closed.feasible.sum() > n // 2
    for name in ("C", "mu_w", "mu_1", "mu_L", "eta"):
        np.testing.assert_allclose(getattr(it, name), getattr(closed, name), rtol=1e-9,
                                   atol=1e-12, equal_nan=True, err_msg=name)


AM_CASES = [
    (5.0, 28.68, 1.489e-3, 20.0),
    (20.0, 17.645, 0.70e-3, 20.0),
    (10.0, 8.0, 0.30e-3, 30.0),
    (3.0, 80.0, 3.0e-3, 15.0),
]


@pytest.mark.parametrize("alpha_w, J, a_bar, d", AM_CASES)
def test_iterative_am_is_the_direct_maximum(alpha_w, J, a_bar, d):
    ref = reference_optimum(alpha_w, J, eta=lambda C: eta_hyp(C, d), mean="AM", a_bar=a_bar)
    r = constant_thrust_optimum_iterative(alpha_w, J, a_bar=a_bar, mean="AM", d=d)
    assert_matches(r, ref)
    assert r.a_bar_m_s2 == pytest.approx(a_bar, rel=1e-14)
    # the result is a constant-thrust profile with that arithmetic-mean acceleration
    assert r.a_0_m_s2 / 2.0 * (1.0 + 1.0 / r.mu_1) == pytest.approx(a_bar, rel=1e-9)


IMPROVED = dict(alpha_f=alpha_f_eb2, rho=0.9, sigma=0.05)


@pytest.mark.parametrize("mean", ["GM", "AM"])
@pytest.mark.parametrize("curve", ["hypothetical", "table", "callable"])
@pytest.mark.parametrize("improved", [False, True])
def test_iterative_general_curves_are_the_direct_maximum(mean, curve, improved):
    alpha_w, J, T_c, a_bar, d = 10.0, 17.645, 568.47, 0.75e-3, 20.0
    eta_ref = {"hypothetical": lambda C: eta_hyp(C, d), "table": eta_table_ref,
               "callable": lambda C: float(eta_callable(C))}[curve]
    efficiency = {"hypothetical": None, "table": TabulatedEfficiency(TABLE_C, TABLE_ETA),
                  "callable": eta_callable}[curve]
    extra = IMPROVED if improved else {}
    trajectory = dict(T_c=T_c) if mean == "GM" else dict(a_bar=a_bar)
    ref = reference_optimum(alpha_w, J, eta=eta_ref, mean=mean, **trajectory, **extra)
    r = constant_thrust_optimum_iterative(
        alpha_w, J, mean=mean, d=d if curve == "hypothetical" else None,
        efficiency=efficiency, thruster_mass="electron-bombardment-2" if improved else None,
        rho=extra.get("rho", 1.0), sigma=extra.get("sigma", 0.0), **trajectory)
    # the callable's slope comes from central differences inside the engine (~1e-9)
    assert_matches(r, ref, rtol_x=2e-6 if curve != "callable" else 1e-5)
    # the profile is consistent: Eq. (12) a_0, mass flow T_c = C(1 - mu_1)/a_0, and the mean
    assert r.a_0_m_s2 == pytest.approx(2 * r.eta * r.mu_w / (alpha_w * r.C), rel=1e-12)
    if mean == "GM":
        assert r.T_c_days == pytest.approx(T_c, rel=1e-8)
        assert r.a_bar_m_s2 == pytest.approx(math.sqrt(J / (T_c * 86400.0)), rel=1e-8)
    else:
        assert r.a_0_m_s2 / 2 * (1 + 1 / r.mu_1) == pytest.approx(a_bar, rel=1e-8)
    # Eq. (3) evaluated on the engine's own optimum gives its mu_L
    if improved:
        assert payload_fraction(r.mu_1, r.mu_w, alpha_w=alpha_w, alpha_f=alpha_f_eb2(r.C),
                                rho=0.9, sigma=0.05) == pytest.approx(r.mu_L, abs=1e-12)


def test_improved_payload_sigma_scales_the_loss_only():
    """Eq. (3): sigma multiplies every loss, so the optimum C, mu_w do not depend on it."""
    kw = dict(T_c=568.47, d=20.0, thruster_mass="contact-1", rho=0.95)
    a = constant_thrust_optimum_iterative(10.0, 17.645, sigma=0.0, **kw)
    b = constant_thrust_optimum_iterative(10.0, 17.645, sigma=0.1, **kw)
    assert b.C == pytest.approx(a.C, rel=1e-10) and b.mu_w == pytest.approx(a.mu_w, rel=1e-10)
    assert 1.0 - b.mu_L == pytest.approx(1.1 * (1.0 - a.mu_L), rel=1e-10)


# ------------------------------------------------- vectorised solver vs scalar root finders


def brentq_nested(alpha_w, J, d, *, mean, T_c=None, a_bar=None):
    """Per point, scipy brentq on the handbook's equations: inner mu_1 from Eqs. (15) and (1)
    at fixed C, outer C from Eq. (22) (hypothetical eta, simplified payload)."""
    gamma2 = alpha_w * J / 2000.0

    def inner(C):
        e = eta_hyp(C, d)
        slope = 2.0 * (1.0 - e)  # eta' C/eta for this curve

        def f(mu_1):
            q = (1.0 + mu_1) / 2.0 if mean == "GM" else 2.0 * mu_1 / (1.0 + mu_1)
            mu_w_opt = mu_1 * (1.0 - mu_1) / (1.0 - q * slope)  # Eq. (15)
            mu_w_rocket = gamma2 * mu_1 / (e * (1.0 - mu_1))  # Eq. (1)
            return mu_w_rocket - mu_w_opt

        return brentq(f, 1e-9, 1.0 - 1e-12, xtol=1e-15, rtol=1e-14)

    def eq22(mu_1):
        if mean == "GM":
            return math.sqrt(mu_1 * JT * J * T_c) / (1.0 - mu_1)
        return (1.0 + mu_1) / (1.0 - mu_1) * J / (2.0 * a_bar) / 1000.0

    # above C = d, eta'C/eta < 1 and Eq. (15)'s denominator stays positive
    C = brentq(lambda C: C - eq22(inner(C)), 1.001 * d, 5000.0, xtol=1e-13, rtol=1e-14)
    return C, inner(C)


@pytest.mark.parametrize("mean", ["GM", "AM"])
def test_vectorised_solver_matches_brentq_per_point(mean):
    rng = np.random.default_rng(7)
    n = 40
    alpha_w = rng.uniform(2.0, 25.0, n)
    J = rng.uniform(3.0, 40.0, n)
    d = rng.uniform(10.0, 40.0, n)
    T_c = rng.uniform(150.0, 900.0, n)
    a_bar = np.sqrt(J / (T_c * 86400.0))
    kw = dict(T_c=T_c) if mean == "GM" else dict(a_bar=a_bar)
    r = constant_thrust_optimum_iterative(alpha_w, J, mean=mean, d=d, **kw)
    assert r.feasible.sum() >= n - 5  # a few points lie beyond alpha_w,max: no payload
    for i in np.flatnonzero(r.feasible):
        C, mu_1 = brentq_nested(alpha_w[i], J[i], d[i], mean=mean, T_c=T_c[i], a_bar=a_bar[i])
        assert r.C[i] == pytest.approx(C, rel=1e-10)
        assert r.mu_1[i] == pytest.approx(mu_1, rel=1e-10)


# ---------------------------------------------------------------------- variable thrust


def reference_variable(alpha_w, J, eta, rho=1.0, sigma=0.0, alpha_f=0.0):
    gamma2 = alpha_w * J / 2000.0

    def mu_L(mu_w):
        mu_1 = 1.0 / (1.0 + gamma2 / (eta * mu_w))
        return (1.0 - (1.0 + sigma) / rho * (1.0 - mu_1)
                - (1.0 + sigma) * (1.0 + alpha_f / alpha_w) * mu_w)

    res = minimize_scalar(lambda m: -mu_L(m), bounds=(1e-9, 1.0), method="bounded",
                          options={"xatol": 1e-13})
    mu_w = res.x
    mu_1 = 1.0 / (1.0 + gamma2 / (eta * mu_w))
    return dict(mu_w=mu_w, mu_L=mu_L(mu_w), mu_1=mu_1, mu_p=1.0 - mu_1)


@pytest.mark.parametrize("alpha_w, J, eta, rho, sigma, alpha_f", [
    (20.0, 10.0, 0.8, 1.0, 0.0, 0.0),
    (5.0, 40.0, 0.7, 1.0, 0.0, 0.0),
    (20.0, 10.0, 0.8, 0.9, 0.05, 2.0),
    (10.0, 25.0, 0.9, 0.95, 0.1, 0.5),
])
def test_variable_thrust_is_the_direct_maximum(alpha_w, J, eta, rho, sigma, alpha_f):
    r = variable_thrust_optimum(alpha_w, J, eta, rho=rho, sigma=sigma, alpha_f=alpha_f)
    ref = reference_variable(alpha_w, J, eta, rho, sigma, alpha_f)
    assert r.mu_L == pytest.approx(ref["mu_L"], abs=1e-12)
    assert r.mu_w == pytest.approx(ref["mu_w"], rel=1e-6)
    assert r.mu_p == pytest.approx(ref["mu_p"], rel=1e-6)
    assert r.mu_1 == pytest.approx(ref["mu_1"], rel=1e-7)
    assert r.beta == pytest.approx(math.sqrt(alpha_w * J / (2000.0 * eta)), rel=1e-14)
    if rho == 1.0 and sigma == 0.0 and alpha_f == 0.0:  # Eqs. (4)-(6)
        b = r.beta
        assert (r.mu_w, r.mu_L, r.mu_p) == pytest.approx((b * (1 - b), (1 - b) ** 2, b))


# --------------------------------------------------------------------- alpha_w,max


@pytest.mark.parametrize("rho, sigma, alpha_f", [(1.0, 0.0, 0.0), (0.9, 0.05, 2.0)])
def test_variable_thrust_alpha_w_max_zero_payload(rho, sigma, alpha_f):
    J, eta = 12.0, 0.85
    limit = variable_thrust_optimum(10.0, J, eta, rho=rho, sigma=sigma,
                                    alpha_f=alpha_f).alpha_w_max
    # independent: the alpha_w at which the directly maximised payload vanishes
    root = brentq(lambda a: reference_variable(a, J, eta, rho, sigma, alpha_f)["mu_L"],
                  1.0, 2000.0, xtol=1e-12)
    assert limit == pytest.approx(root, rel=1e-6)
    at = variable_thrust_optimum(limit, J, eta, rho=rho, sigma=sigma, alpha_f=alpha_f)
    assert at.mu_L == pytest.approx(0.0, abs=1e-10)
    below = variable_thrust_optimum(0.999 * limit, J, eta, rho=rho, sigma=sigma, alpha_f=alpha_f)
    assert below.feasible and below.mu_L > 0
    above = variable_thrust_optimum(1.001 * limit, J, eta, rho=rho, sigma=sigma, alpha_f=alpha_f)
    assert_infeasible(above)


def assert_infeasible(r):
    assert r.feasible is False
    assert math.isnan(r.mu_L) and math.isnan(r.mu_w)
    assert "w,max" in r.reason and ("α_w" in r.reason or "alpha_w" in r.reason)


@pytest.mark.parametrize("alpha_w, J, T_c, d", GM_CASES[:4])
def test_closed_form_alpha_w_max_is_zero_payload(alpha_w, J, T_c, d):
    limit = constant_thrust_alpha_w_max(J, T_c, d)
    root = brentq(lambda a: reference_optimum(a, J, eta=lambda C: eta_hyp(C, d),
                                              T_c=T_c)["mu_L"], 0.5, 5000.0, xtol=1e-10)
    assert limit == pytest.approx(root, rel=1e-7)
    assert constant_thrust_optimum(alpha_w, J, T_c, d).alpha_w_max == pytest.approx(limit)
    at = constant_thrust_optimum(limit * (1 - 1e-10), J, T_c, d)
    assert at.feasible and at.mu_L == pytest.approx(0.0, abs=1e-9)
    below = constant_thrust_optimum(limit * 0.999, J, T_c, d)
    assert below.feasible and below.mu_L > 0
    assert_infeasible(constant_thrust_optimum(limit * 1.001, J, T_c, d))


@pytest.mark.parametrize("mean", ["GM", "AM"])
def test_iterative_alpha_w_max_is_zero_payload(mean):
    J, T_c, a_bar = 17.645, 568.47, 0.75e-3
    kw = dict(mean=mean, efficiency=TabulatedEfficiency(TABLE_C, TABLE_ETA),
              thruster_mass="contact-2", rho=0.95, sigma=0.03)
    traj = dict(T_c=T_c) if mean == "GM" else dict(a_bar=a_bar)
    limit = constant_thrust_optimum_iterative(10.0, J, **traj, **kw).alpha_w_max

    def alpha_f_c2(C):  # Table III-1 contact 2, as printed
        x = C / 20.0 - 1.0
        w = math.radians(13.0 + 14.428 / 60.0)
        return math.exp(-0.600736 * x) * (0.590562 * math.cos(w * x) + 0.275432 * math.sin(w * x))

    root = brentq(lambda a: reference_optimum(
        a, J, eta=eta_table_ref, mean=mean, alpha_f=alpha_f_c2, rho=0.95, sigma=0.03,
        **traj)["mu_L"], 1.0, 500.0, xtol=1e-10)
    assert limit == pytest.approx(root, rel=1e-6)
    below = constant_thrust_optimum_iterative(limit * 0.999, J, **traj, **kw)
    assert below.feasible and below.mu_L > 0
    assert_infeasible(constant_thrust_optimum_iterative(limit * 1.001, J, **traj, **kw))


# ------------------------------------------------- Tables V-1 and V-2, overall optimum rows
#
# Table V-1 (200-day Mercury rendezvous) and V-2 (1000-day Saturn rendezvous), alpha_w = 5,
# d = 20: the trajectory program's exact optimum (variational calculus with the mass
# equations). The handbook states the accuracy of the AM/GM methods only in words (Section
# II: agreement with exact solutions "very good and ... more than sufficient for mission and
# system study purposes", AM "only slightly more accurate" than GM). Its own yardstick for
# "sufficient for mission studies" elsewhere is errors of up to 10-15 % in mass fractions
# (Section IV) and "much less than 10 %" (Breakwell-Rauch vs Melbourne). We take "very good"
# as a factor two better than the 10 % yardstick, 5 %, for the location of the optimum
# (C and mu_w, which enter to first order), and 0.5 % for the payload mu_L itself: it is
# stationary at the optimum, so a method that puts C and mu_w within a few per cent must
# give mu_L to a small fraction of that (Table V-1's own rows lose only 0.3 % of mu_L
# for a 10 % change of mu_w). Measured (docs/sizing.md): C within 2.4 %, mu_w within 2.7 %,
# mu_L within 0.03 % for both methods on both tables.

TABLE_OPTIMA = {
    # name: (J, T_p, a_bar AM [m/s^2], exact C, mu_L, mu_w)
    "V-1": (28.68, 154.22, 1.489e-3, 63.80, 0.5164, 0.22118),
    # T_p printed 536.36 (ERRATA: 596.36); a_bar AM is the column printed under "GM"
    "V-2": (30.91, 596.36, 0.7862e-3, 126.07, 0.5158, 0.21439),
}


@pytest.mark.parametrize("table", ["V-1", "V-2"])
@pytest.mark.parametrize("mean", ["GM", "AM"])
def test_tables_v1_v2_overall_optimum(table, mean):
    J, T_p, a_am, C, mu_L, mu_w = TABLE_OPTIMA[table]
    if mean == "GM":
        r = constant_thrust_optimum(5.0, J, T_p, 20.0)
    else:
        r = constant_thrust_optimum_iterative(5.0, J, a_bar=a_am, mean="AM", d=20.0)
    assert r.C == pytest.approx(C, rel=0.05)
    assert r.mu_w == pytest.approx(mu_w, rel=0.05)
    assert r.mu_L == pytest.approx(mu_L, rel=0.005)
    assert r.mu_1 == pytest.approx(mu_L + mu_w, rel=0.01)


# the a_bar columns, as printed: (J, T_p, "AM" column, "GM" column) per row
TABLE_V1_ABAR = [
    (29.11, 146.64, 1.525, 1.516), (29.08, 147.08, 1.523, 1.513), (29.04, 147.59, 1.520, 1.509),
    (29.00, 148.15, 1.516, 1.505), (28.96, 148.80, 1.512, 1.501), (28.91, 149.55, 1.510, 1.496),
    (28.86, 150.43, 1.505, 1.490), (28.80, 151.48, 1.500, 1.476), (28.74, 152.75, 1.495, 1.476),
    (28.68, 154.22, 1.489, 1.467), (28.61, 156.34, 1.481, 1.455), (28.55, 159.01, 1.470, 1.442),
    (28.51, 162.72, 1.460, 1.424), (28.52, 168.25, 1.446, 1.401), (28.70, 177.21, 1.432, 1.369),
    (28.91, 183.62, 1.425, 1.350), (29.47, 195.76, 1.417, 1.320),
]
TABLE_V2_ABAR = [
    (30.41, 609.29, 0.76008, 0.7650), (30.44, 608.47, 0.76089, 0.7661),
    (30.46, 607.56, 0.76182, 0.7674), (30.50, 606.56, 0.76285, 0.7688),
    (30.54, 605.44, 0.76403, 0.7706), (30.58, 604.17, 0.76540, 0.7725),
    (30.63, 602.74, 0.76698, 0.7749), (30.70, 601.11, 0.76882, 0.7775),
    (30.78, 599.23, 0.77102, 0.7807), (30.88, 597.04, 0.77369, 0.7849),
    (30.91, 536.36, 0.77454, 0.7862), (31.01, 594.45, 0.77698, 0.7901),
    (31.18, 591.37, 0.78112, 0.7966), (31.41, 587.62, 0.78651, 0.8056),
    (31.74, 583.03, 0.79378, 0.8178), (32.25, 577.31, 0.80407, 0.8363),
    (32.62, 573.96, 0.81101, 0.8490), (33.11, 570.31, 0.81975, 0.8657),
    (33.81, 566.48, 0.83111, 0.8884), (34.84, 562.86, 0.84650, 0.9214),
    (36.32, 561.11, 0.86555, 0.9674), (39.56, 563.79, 0.90119, 1.0563),
]


def gm_acceleration_1e3(J, T_p):
    return 1e3 * math.sqrt(J / (T_p * 86400.0))


def test_table_v1_gm_column_is_sqrt_j_over_tp():
    """Table V-1: the GM column is sqrt(J/T_p) (Eq. 13) and AM >= GM as it must be."""
    misses = 0
    for J, T_p, am, gm in TABLE_V1_ABAR:
        # half a unit of the printed 1e-3 digit plus the rounding of J (4 figures)
        misses += abs(gm_acceleration_1e3(J, T_p) - gm) > 0.0006
        assert am >= gm
    # one printed row (mu_w = 0.26: 1.476, a repeat of the next row) is off; 1.483 expected
    assert misses == 1
    assert gm_acceleration_1e3(28.80, 151.48) == pytest.approx(1.4834, abs=1e-4)


def test_table_v2_abar_columns_are_swapped_and_tp_misprint():
    """Table V-2: the column headed AM is sqrt(J/T_p), i.e. GM, and lies below the other one
    (the arithmetic mean of a_0 and a_1 can never be below their geometric mean); the optimum
    row's T_p = 536.36 fits only as 596.36."""
    for J, T_p, headed_am, headed_gm in TABLE_V2_ABAR:
        if T_p == 536.36:
            assert gm_acceleration_1e3(J, T_p) == pytest.approx(0.8167, abs=1e-4)  # no match
            T_p = 596.36
        # J is printed to 4 figures (up to 0.9e-4 relative in sqrt(J/T_p)); 2e-4 allows
        # twice that, while the column headed GM is 0.6-17 % away
        assert gm_acceleration_1e3(J, T_p) == pytest.approx(headed_am, rel=2e-4)
        assert headed_gm > headed_am * 1.006
    # the ratio AM/GM = (1 + mu_1)/(2 sqrt(mu_1)) at the optimum (mu_1 = mu_L + mu_w)
    for mu_1, am, gm in [(0.5164 + 0.22118, 1.489, 1.467), (0.5158 + 0.21439, 0.7862, 0.77454)]:
        assert am / gm == pytest.approx((1 + mu_1) / (2 * math.sqrt(mu_1)), abs=0.004)


# ------------------------------------------------------------------ infeasible inputs

BAD_INPUTS = [
    (-1.0, 17.645, 568.47, 20.0), (20.0, 0.0, 568.47, 20.0), (20.0, 17.645, -5.0, 20.0),
    (20.0, 17.645, 568.47, -1.0), (float("nan"), 17.645, 568.47, 20.0),
    (20.0, float("nan"), 568.47, 20.0), (500.0, 17.645, 568.47, 20.0),
    (float("inf"), 17.645, 568.47, 20.0),
]
GOOD = (20.0, 17.645, 568.47, 20.0)


def _constant_thrust_variants(alpha_w, J, T_c, d):
    yield constant_thrust_optimum(alpha_w, J, T_c, d)
    yield constant_thrust_optimum_iterative(alpha_w, J, T_c=T_c, d=d)
    yield constant_thrust_optimum_iterative(alpha_w, J, T_c=T_c, d=d, mean="AM")


@pytest.mark.parametrize("point", BAD_INPUTS)
def test_infeasible_inputs_are_answers(point):
    alpha_w, J, T_c, d = point
    for r in _constant_thrust_variants(*point):
        assert r.feasible is False, r
        assert math.isnan(r.mu_L) and math.isnan(r.mu_w) and math.isnan(r.mu_1) and \
            math.isnan(r.C)
        assert isinstance(r.reason, str) and r.reason
        if alpha_w == 500.0:
            assert "w,max" in r.reason
    # arrays: the bad point is masked, the good one answered
    both = [np.array([a, b]) for a, b in zip(point, GOOD)]
    for r in _constant_thrust_variants(*both):
        assert r.feasible.tolist() == [False, True], r
        assert np.isnan(r.mu_L[0]) and r.mu_L[1] > 0 and "1 of 2" in r.reason


@pytest.mark.parametrize("alpha_w, J, eta", [(-1.0, 10.0, 0.8), (20.0, 0.0, 0.8),
                                             (20.0, 10.0, 1.5), (20.0, 10.0, 0.0),
                                             (float("nan"), 10.0, 0.8), (300.0, 10.0, 0.8)])
def test_variable_thrust_infeasible_inputs_are_answers(alpha_w, J, eta):
    r = variable_thrust_optimum(alpha_w, J, eta)
    assert r.feasible is False and math.isnan(r.mu_L) and math.isnan(r.mu_w) and r.reason
    if alpha_w == 300.0:
        assert "w,max" in r.reason and r.alpha_w_max == pytest.approx(160.0)
    arr = variable_thrust_optimum([alpha_w, 20.0], [J, 10.0], [eta, 0.8])
    assert arr.feasible.tolist() == [False, True] and np.isnan(arr.mu_L[0])


# ------------------------------------------------------------------ hypothesis properties

alpha_ws = st.floats(0.5, 80.0)
Js = st.floats(0.5, 150.0)
Ts = st.floats(20.0, 2000.0)
ds = st.floats(1.0, 60.0)
SLOW = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _on_gm_curve(alpha_w, J, T_c, d, mu_1):
    """(C, mu_w, mu_L) on the constant-a_bar (GM) curve at mu_1."""
    C = math.sqrt(mu_1 * JT * J * T_c) / (1 - mu_1)
    mu_w = alpha_w * J / 2000.0 * mu_1 / (eta_hyp(C, d) * (1 - mu_1))
    return C, mu_w, mu_1 - mu_w


@SLOW
@given(alpha_ws, Js, Ts, ds, st.floats(-0.05, 0.05).filter(lambda e: abs(e) > 1e-4))
def test_optimum_is_a_maximum(alpha_w, J, T_c, d, eps):
    r = constant_thrust_optimum(alpha_w, J, T_c, d)
    if not r.feasible:
        assert r.alpha_w_max <= alpha_w * (1 + 1e-9)
        return
    # moving along the constant-a_bar curve (C and mu_w tied by Eq. 22) lowers mu_L; at fixed
    # C alone the payload is not stationary (the constraint is what makes this an optimum)
    C0, mu_w0, base = _on_gm_curve(alpha_w, J, T_c, d, r.mu_1)
    assert (C0, mu_w0, base) == pytest.approx((r.C, r.mu_w, r.mu_L), rel=1e-9, abs=1e-12)
    _, _, along = _on_gm_curve(alpha_w, J, T_c, d, min(r.mu_1 * (1 + eps), 1 - 1e-9))
    assert along < base + 1e-13
    # the AM optimum with the same mean acceleration: a maximum along the AM curve
    a_bar = r.a_0_m_s2 / 2.0 * (1.0 + 1.0 / r.mu_1)
    am = constant_thrust_optimum_iterative(alpha_w, J, a_bar=a_bar, mean="AM", d=d)
    if am.feasible:
        m = min(am.mu_1 * (1 + eps), 1 - 1e-9)
        C = (1 + m) / (1 - m) * J / (2 * a_bar) / 1000.0
        mu_w = alpha_w * J / 2000.0 * m / (eta_hyp(C, d) * (1 - m))
        assert m - mu_w < am.mu_L + 1e-13
    # variable thrust at the same eta: perturbing mu_w lowers mu_L, and it never does worse
    v = variable_thrust_optimum(alpha_w, J, r.eta)
    if v.feasible:
        g = alpha_w * J / (2000.0 * r.eta)
        perturbed = 1.0 / (1.0 + g / (v.mu_w * (1 + eps))) - v.mu_w * (1 + eps)
        assert perturbed < v.mu_L + 1e-15
        assert v.mu_L >= r.mu_L - 1e-12


@SLOW
@given(alpha_ws, Js, Ts, ds)
def test_fractions_in_unit_interval_and_consistent(alpha_w, J, T_c, d):
    for r in (constant_thrust_optimum(alpha_w, J, T_c, d),
              variable_thrust_optimum(alpha_w, J, eta_hyp(40.0, d))):
        if not r.feasible:
            assert math.isnan(r.mu_L) and r.reason
            continue
        for name in ("mu_w", "mu_L", "mu_1", "mu_p"):
            assert 0.0 <= getattr(r, name) <= 1.0, name
        assert r.mu_L == pytest.approx(r.mu_1 - r.mu_w, abs=1e-12)
        assert r.mu_p == pytest.approx(1.0 - r.mu_1, abs=1e-15)


@SLOW
@given(Js, Ts, ds, st.lists(alpha_ws, min_size=2, max_size=12))
def test_payload_falls_as_alpha_w_rises(J, T_c, d, alpha_w):
    a = np.sort(np.asarray(alpha_w))
    for mu_L in (constant_thrust_optimum(a, J, T_c, d).mu_L,
                 constant_thrust_optimum_iterative(a, J, a_bar=math.sqrt(J / (T_c * 86400.0)),
                                                   mean="AM", d=d).mu_L,
                 variable_thrust_optimum(a, J, 0.8).mu_L):
        ok = ~np.isnan(mu_L)
        assert np.all(np.diff(mu_L[ok]) <= 1e-12)
        # NaN (no payload) only above the feasible ones
        if ok.any() and not ok.all():
            assert np.flatnonzero(~ok).min() > np.flatnonzero(ok).max()


@settings(max_examples=12, deadline=None)
@given(st.lists(st.tuples(alpha_ws, Js, Ts, ds), min_size=1, max_size=8),
       st.sampled_from(["GM", "AM"]))
def test_arrays_and_scalars_agree(points, mean):
    alpha_w, J, T_c, d = (np.array(v) for v in zip(*points))
    arr = constant_thrust_optimum_iterative(alpha_w, J, T_c=T_c, mean=mean, d=d)
    closed = constant_thrust_optimum(alpha_w, J, T_c, d)
    for i in range(len(points)):
        one = constant_thrust_optimum_iterative(float(alpha_w[i]), float(J[i]),
                                                T_c=float(T_c[i]), mean=mean, d=float(d[i]))
        assert isinstance(one.mu_L, float) and isinstance(one.feasible, bool)
        assert bool(arr.feasible[i]) == one.feasible
        for name in ("C", "mu_w", "mu_L", "mu_1"):
            x, y = getattr(arr, name)[i], getattr(one, name)
            assert (math.isnan(x) and math.isnan(y)) or x == pytest.approx(y, rel=1e-9)
        c1 = constant_thrust_optimum(float(alpha_w[i]), float(J[i]), float(T_c[i]), float(d[i]))
        assert bool(closed.feasible[i]) == c1.feasible
        assert (math.isnan(c1.mu_L) and np.isnan(closed.mu_L[i])) or \
            closed.mu_L[i] == pytest.approx(c1.mu_L, rel=1e-12)


@pytest.mark.parametrize("alpha_w", [19.0, 20.0])
def test_no_false_root_at_the_edge_of_the_inner_solution(alpha_w):
    """Found by test_payload_falls_as_alpha_w_rises: beyond alpha_w,max (13.8 kg/kW here) the
    AM outer residual jumps where the inner problem loses its root (rho gamma^2/eta -> 1,
    mu_1 -> 0); the bracketing solver converged onto that jump and reported mu_1 = mu_w ~ 1e-14,
    mu_L = 0 as a feasible optimum. The residual there is ~0.8, not 0: no optimum."""
    J, T_c, d = 79.0, 20.0, 6.0
    r = constant_thrust_optimum_iterative(alpha_w, J, a_bar=math.sqrt(J / (T_c * 86400.0)),
                                          mean="AM", d=d)
    assert_infeasible(r)
    assert r.alpha_w_max == pytest.approx(13.8, abs=0.05)


def test_fig_iii_9_nomograph_example():
    """Fig. III-9 example: d = 25 km/s, J_c T_c = 1.8e3 -> Gamma^2 = 15.7, alpha_w,max =
    3.95e2/J_c. Eq. (20) gives Gamma^2 = 4 d^2/(0.0864 J_c T_c) = 16.08 and 399.3/J_c: the
    printed figures are graphical readings, within 2.5 % and 1.1 %."""
    for J in (5.0, 30.0):
        exact = J * constant_thrust_alpha_w_max(J, 1.8e3 / J, 25.0)
        assert exact == pytest.approx(2000.0 / (1.0 + math.sqrt(4 * 625 / (0.0864 * 1800))))
        assert exact == pytest.approx(395.0, rel=0.011)
    assert 4 * 625 / (0.0864 * 1800) == pytest.approx(15.7, rel=0.025)


def test_eq_22_am_needs_the_factor_two():
    """ERRATA, Section II Eq. (22) AM: with C = (1 + mu_1)/(1 - mu_1) J/a_bar as machine-read
    (no factor 2) the Table V-1 optimum C would be ~126 km/s against the exact 63.80; with the
    factor it is 64.8 (AM method's own error, 1.6 %)."""
    J, a_bar = 28.68, 1.489e-3
    with_two = constant_thrust_optimum_iterative(5.0, J, a_bar=a_bar, mean="AM", d=20.0)
    # J/a_bar = J/(2 (a_bar/2)): the printed form is the corrected one at half the a_bar
    as_printed = constant_thrust_optimum_iterative(5.0, J, a_bar=a_bar / 2, mean="AM", d=20.0)
    assert with_two.C == pytest.approx(63.80, rel=0.02)
    assert as_printed.C == pytest.approx(2 * 63.80, rel=0.02)
