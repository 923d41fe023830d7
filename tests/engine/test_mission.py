"""Mission analyses (handbook Section V) against independent computations.

References: the Section VI-A printed split; the stationarity conditions re-derived here and
solved with brentq; scipy.optimize.minimize on (T_D, T_C); for the system variations, Eq. (25)
(the average thrust acceleration held at its overall-optimum value) solved for C with brentq
and the net mass maximised with minimize_scalar; the impulsive stage from its masses.

Eq. (25), re-derived: with Eq. (12) a_0 = 2 eta mu_w/(alpha_w C) (this holds in handbook units
a [m/s^2], alpha_w [kg/kW], C [km/s]) and the rocket equation mu_1 = 1/(1 + gamma^2/(eta mu_w)),
  AM  a_bar = (a_0/2)(1 + 1/mu_1)  ->  a_bar alpha_w C = 2 eta mu_w + gamma^2,
  GM  a_bar = a_0/sqrt(mu_1)       ->  a_bar alpha_w C = 2 eta mu_w (1 + gamma^2/(eta mu_w))^(1/2),
with a_bar = sqrt(J/T_p) for GM.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq, minimize, minimize_scalar

from lowthrust_tui.engine import (
    PowerLaw,
    average_acceleration,
    fixed_power_and_gross_mass,
    fixed_power_system,
    given_powerplant_and_net_mass,
    high_thrust_stage_fraction,
    optimum_mixed_staging,
    optimum_time_split,
)

DAY = 86400.0


def eta_hyp(C, d):
    return C * C / (C * C + d * d)


def power_law(J_hat, T_hat, m):
    return lambda T: J_hat * (T / T_hat) ** m


def power_law_slope(J_hat, T_hat, m):
    return lambda T: m * J_hat * (T / T_hat) ** m / T


# ------------------------------------------------------------------ optimum time split

# Section VI-A: 1000-day Saturn flyby from 1.05 Earth radii (Tables IV-1, IV-3 constants)
HELIO = (30.230, 600.0, -2.06470)
POWERED = (321.034, 600.0, 0.887848)
EARTH_DEPARTURE = (13.588, 30.0, -0.89256)


def test_section_vi_a_time_split_printed():
    s = optimum_time_split(1000.0, PowerLaw(*HELIO), PowerLaw(*POWERED),
                           J_D=PowerLaw(*EARTH_DEPARTURE))
    assert s.T_H_days == pytest.approx(884.73, abs=0.005)
    assert s.T_HP_days == pytest.approx(453.20, abs=0.005)
    assert s.T_D_days == pytest.approx(115.27, abs=0.005)
    # printed 568.47 is the sum of the rounded 115.27 and 453.20 (each +-0.005)
    assert s.T_p_days == pytest.approx(568.47, abs=0.01)
    assert s.J_D == pytest.approx(4.0865, abs=5e-5)
    assert s.J_H == pytest.approx(13.558, abs=5e-4)
    assert s.J == pytest.approx(17.645, abs=5e-4)
    assert s.T_C_days == 0.0 and s.J_C == 0.0 and s.feasible and s.reason == ""


def eq11_heliocentric_time(T, helio, departure=None, capture=None):
    """Eq. (11) re-derived: at the optimum dJ_D/dT_D = dJ_H/dT_H = dJ_C/dT_C, so for power
    laws T_X = [(m_X J_X/(m_H J_H)) (T_H^^m_H / T_X^^m_X)]^(1/(1 - m_X)) T_H^((1-m_H)/(1-m_X))
    (^^ on the reference times); T_H solves T = T_H + T_D(T_H) + T_C(T_H) (brentq)."""
    J_H, T_Hr, m_H = helio

    def phase_time(phase, T_H):
        J_X, T_Xr, m_X = phase
        k = (m_X * J_X / (m_H * J_H)) * (T_Hr**m_H / T_Xr**m_X)
        return k ** (1.0 / (1.0 - m_X)) * T_H ** ((1.0 - m_H) / (1.0 - m_X))

    def residual(T_H):
        return T_H + sum(phase_time(p, T_H) for p in (departure, capture) if p) - T

    T_H = brentq(residual, 1e-6 * T, T, xtol=1e-12)
    T_D = phase_time(departure, T_H) if departure else 0.0
    T_C = phase_time(capture, T_H) if capture else 0.0
    return T_H, T_D, T_C


def test_section_vi_a_split_is_eq_11():
    T_H, T_D, _ = eq11_heliocentric_time(1000.0, HELIO, EARTH_DEPARTURE)
    s = optimum_time_split(1000.0, PowerLaw(*HELIO), PowerLaw(*POWERED),
                           J_D=PowerLaw(*EARTH_DEPARTURE))
    assert s.T_H_days == pytest.approx(T_H, rel=1e-7)
    assert s.T_D_days == pytest.approx(T_D, rel=1e-6)


# a Mars-like capture spiral (synthetic constants of the Table IV-3 form)
CAPTURES = [(3.2, 30.0, -0.85), (0.9, 20.0, -0.95), (8.0, 60.0, -0.7)]


@pytest.mark.parametrize("capture", CAPTURES)
@pytest.mark.parametrize("T", [400.0, 1000.0, 1800.0])
def test_three_phase_split(capture, T):
    s = optimum_time_split(T, PowerLaw(*HELIO), PowerLaw(*POWERED),
                           J_D=PowerLaw(*EARTH_DEPARTURE), J_C=PowerLaw(*capture))
    assert s.feasible
    assert s.T_D_days + s.T_H_days + s.T_C_days == pytest.approx(T, rel=1e-12)  # Eq. (1)
    # stationarity (Eqs. 8 and 11): equal marginal J in every phase
    dH = power_law_slope(*HELIO)(s.T_H_days)
    dD = power_law_slope(*EARTH_DEPARTURE)(s.T_D_days)
    dC = power_law_slope(*capture)(s.T_C_days)
    assert dD == pytest.approx(dH, rel=1e-5) and dC == pytest.approx(dH, rel=1e-5)
    # the re-derived Eq. (11) by brentq
    T_H, T_D, T_C = eq11_heliocentric_time(T, HELIO, EARTH_DEPARTURE, capture)
    assert (s.T_H_days, s.T_D_days, s.T_C_days) == pytest.approx((T_H, T_D, T_C), rel=1e-6)
    # a direct 2-D minimisation over (T_D, T_C)
    J_of = [power_law(*HELIO), power_law(*EARTH_DEPARTURE), power_law(*capture)]

    def total(x):
        t_d, t_c = np.exp(x)
        t_h = T - t_d - t_c
        return J_of[0](t_h) + J_of[1](t_d) + J_of[2](t_c) if t_h > 0 else 1e300

    res = minimize(total, np.log([0.1 * T, 0.1 * T]), method="Nelder-Mead",
                   options={"xatol": 1e-10, "fatol": 1e-14, "maxiter": 4000})
    assert s.J == pytest.approx(res.fun, rel=1e-9)
    assert s.J <= res.fun * (1 + 1e-12)
    assert (s.T_D_days, s.T_C_days) == pytest.approx(tuple(np.exp(res.x)), rel=1e-4)
    assert s.J == pytest.approx(s.J_D + s.J_H + s.J_C, rel=1e-14)
    assert s.T_p_days == pytest.approx(s.T_D_days + s.T_HP_days + s.T_C_days, rel=1e-14)


def test_capture_only_and_helio_only_split():
    cap = CAPTURES[0]
    s = optimum_time_split(800.0, PowerLaw(*HELIO), PowerLaw(*POWERED), J_C=PowerLaw(*cap))
    T_H, _, T_C = eq11_heliocentric_time(800.0, HELIO, capture=cap)
    assert (s.T_H_days, s.T_C_days, s.T_D_days) == pytest.approx((T_H, T_C, 0.0), rel=1e-6)
    h = optimum_time_split(800.0, PowerLaw(*HELIO), PowerLaw(*POWERED))
    assert h.T_H_days == 800.0 and h.J == pytest.approx(power_law(*HELIO)(800.0))
    bad = optimum_time_split(-5.0, PowerLaw(*HELIO), PowerLaw(*POWERED))
    assert bad.feasible is False and math.isnan(bad.J) and bad.reason


def test_average_acceleration():
    assert average_acceleration(28.68, 154.22) == pytest.approx(
        math.sqrt(28.68 / (154.22 * DAY)), rel=1e-14)
    a0 = math.sqrt(0.7 * 28.68 / (154.22 * DAY))  # constant thrust: a_0^2 = mu_1 J/T_p
    assert average_acceleration(28.68, 154.22, 0.7, mean="AM") == pytest.approx(
        a0 / 2 * (1 + 1 / 0.7), rel=1e-14)


# -------------------------------------------------------------- Eq. (25) reference solver


def eq25_residual(C, alpha_w, J, mu_w, d, mean, a_bar):
    gamma2 = alpha_w * J / 2000.0
    e = eta_hyp(C, d)
    if mean == "AM":
        rhs = 2.0 * e * mu_w + gamma2
    else:
        rhs = 2.0 * e * mu_w * math.sqrt(1.0 + gamma2 / (e * mu_w))
    return a_bar * alpha_w * C - rhs


def all_roots(f, lo=0.01, hi=1e5, n=4000):
    """Every sign change of f on a log grid, refined by brentq."""
    grid = np.geomspace(lo, hi, n)
    vals = np.array([f(x) for x in grid])
    out = []
    # NaN marks C where the model has no meaning (e.g. no powerplant fraction left)
    for i in np.flatnonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) < 0):
        out.append(brentq(f, grid[i], grid[i + 1], xtol=1e-14, rtol=1e-15))
    return out


def eq25_C(alpha_w, J, mu_w, d, mean, a_bar):
    roots = all_roots(lambda C: eq25_residual(C, alpha_w, J, mu_w, d, mean, a_bar))
    return max(roots) if roots else math.nan


def gm_acceleration(J, T_p):
    return math.sqrt(J / (T_p * DAY))


# --------------------------------------------------------- B. fixed power system

B_CASES = [  # alpha_w, J, m_w, d, T_p (GM) / a_bar (AM)
    (20.0, 17.645, 5750.0, 20.0, 568.47, 0.75e-3),
    (5.0, 28.68, 2000.0, 20.0, 154.22, 1.489e-3),
    (10.0, 8.0, 3000.0, 30.0, 400.0, 0.45e-3),
]


@pytest.mark.parametrize("mean", ["GM", "AM"])
@pytest.mark.parametrize("alpha_w, J, m_w, d, T_p, a_am", B_CASES)
def test_fixed_power_system_is_the_direct_maximum(mean, alpha_w, J, m_w, d, T_p, a_am):
    a_bar = gm_acceleration(J, T_p) if mean == "GM" else a_am
    gamma2 = alpha_w * J / 2000.0

    def net_mass(m_0):
        mu_w = m_w / m_0
        C = eq25_C(alpha_w, J, mu_w, d, mean, a_bar)
        mu_1 = 1.0 / (1.0 + gamma2 / (eta_hyp(C, d) * mu_w))
        return m_0 * (mu_1 - mu_w), C

    grid = np.geomspace(1.05 * m_w, 5.0 * m_w / gamma2, 60)
    values = [net_mass(m)[0] for m in grid]
    k = int(np.nanargmax(values))
    assert 0 < k < grid.size - 1  # an interior maximum
    res = minimize_scalar(lambda m: -net_mass(m)[0], bounds=(grid[k - 1], grid[k + 1]),
                          method="bounded", options={"xatol": 1e-9 * m_w})
    m_L, C = net_mass(res.x)
    kw = dict(T_p=T_p) if mean == "GM" else dict(a_bar=a_am, mean="AM")
    r = fixed_power_system(alpha_w, J, m_w, d, **kw)
    assert r.feasible and r.mean == mean
    assert r.m_L_kg == pytest.approx(m_L, rel=1e-9)
    assert r.m_0_kg == pytest.approx(res.x, rel=1e-4)  # flat maximum: located to ~sqrt(eps)
    assert r.C_km_s == pytest.approx(C, rel=1e-4)
    assert r.mu_w == pytest.approx(m_w / r.m_0_kg, rel=1e-12)
    assert r.mu_L == pytest.approx(r.m_L_kg / r.m_0_kg, rel=1e-12)
    assert r.eta == pytest.approx(eta_hyp(r.C_km_s, d), rel=1e-12)
    assert r.mu_1 == pytest.approx(1.0 / (1.0 + gamma2 / (r.eta * r.mu_w)), rel=1e-10)
    assert eq25_residual(r.C_km_s, alpha_w, J, r.mu_w, d, mean, a_bar) == pytest.approx(
        0.0, abs=1e-12)
    # GM: Eq. (22) C/d = (1 + sqrt(J T_p/d^2))^(1/2)
    if mean == "GM":
        s = 0.0864 * J * T_p / d**2
        assert r.C_km_s / d == pytest.approx(math.sqrt(1 + math.sqrt(s)), rel=1e-12)


def test_fixed_power_system_infeasible():
    r = fixed_power_system(200.0, 17.645, 5750.0, 20.0, T_p=568.47)
    assert r.feasible is False and math.isnan(r.m_L_kg) and r.reason
    arr = fixed_power_system([20.0, 200.0], 17.645, 5750.0, 20.0, T_p=568.47)
    assert arr.feasible.tolist() == [True, False] and "1 points" in arr.reason
    bad = fixed_power_system(20.0, -1.0, 5750.0, 20.0, T_p=568.47)
    assert bad.feasible is False and "invalid" in bad.reason


# --------------------------------------------------------- C. fixed power and gross mass


@pytest.mark.parametrize("mean", ["GM", "AM"])
@pytest.mark.parametrize("mu_w", [0.08, 0.15, 0.25, 0.4])
@pytest.mark.parametrize("alpha_w, J, d, T_p, a_am", [(20.0, 17.645, 20.0, 568.47, 0.75e-3),
                                                     (5.0, 28.68, 20.0, 154.22, 1.489e-3)])
def test_fixed_gross_mass_is_eq_25(mean, mu_w, alpha_w, J, d, T_p, a_am):
    a_bar = gm_acceleration(J, T_p) if mean == "GM" else a_am
    C = eq25_C(alpha_w, J, mu_w, d, mean, a_bar)
    kw = dict(T_p=T_p) if mean == "GM" else dict(a_bar=a_am, mean="AM")
    r = fixed_power_and_gross_mass(alpha_w, J, mu_w * 10000.0, 10000.0, d, **kw)
    if math.isnan(C):
        assert r.feasible is False
        return
    gamma2 = alpha_w * J / 2000.0
    mu_1 = 1.0 / (1.0 + gamma2 / (eta_hyp(C, d) * mu_w))
    if mu_1 <= mu_w:
        assert r.feasible is False and math.isnan(r.mu_L)
        return
    assert r.C_km_s == pytest.approx(C, rel=1e-10)
    assert r.mu_1 == pytest.approx(mu_1, rel=1e-12)
    assert r.mu_L == pytest.approx(mu_1 - mu_w, rel=1e-10)
    assert r.m_L_kg == pytest.approx((mu_1 - mu_w) * 10000.0, rel=1e-10)
    assert r.mu_w == mu_w


def test_eq_25_larger_root_is_the_better_one():
    """Eq. (25) AM can have three roots; at fixed mu_w, mu_L rises with eta(C), so the largest
    is the one to take."""
    alpha_w, J, d, a_bar, mu_w = 5.0, 5.0, 40.0, 1.0e-3, 0.4
    roots = all_roots(lambda C: eq25_residual(C, alpha_w, J, mu_w, d, "AM", a_bar))
    assert len(roots) == 3
    gamma2 = alpha_w * J / 2000.0
    mu_L = [1.0 / (1.0 + gamma2 / (eta_hyp(C, d) * mu_w)) - mu_w for C in roots]
    assert np.argmax(mu_L) == np.argmax(roots)
    r = fixed_power_and_gross_mass(alpha_w, J, mu_w * 1000, 1000.0, d, a_bar=a_bar, mean="AM")
    assert r.C_km_s == pytest.approx(max(roots), rel=1e-10)
    assert r.mu_L == pytest.approx(max(mu_L), rel=1e-10)


# Tables V-1/V-2 rows away from the overall optimum: variation C (Eq. 25 with the overall
# optimum's J and a_bar) predicts C and mu_L at each fixed mu_w. The handbook says this holds
# "as long as the given mu_w is reasonably close to the overall optimum"; within +-20 % of it
# we hold it to the same accuracy as the AM/GM methods at the optimum (test_sizing.py:
# 5 % in C, 0.5 % in mu_L). Measured errors over all rows are in docs/sizing.md.
V1_ROWS = [(0.40, 111.15, 0.4419), (0.38, 105.94, 0.4547), (0.36, 100.72, 0.4667),
           (0.34, 95.47, 0.4780), (0.32, 90.21, 0.4882), (0.30, 84.92, 0.4973),
           (0.28, 79.61, 0.5051), (0.26, 74.27, 0.5111), (0.24, 68.90, 0.5150),
           (0.22118, 63.80, 0.5164), (0.20, 58.00, 0.5143), (0.18, 52.48, 0.5078),
           (0.16, 46.89, 0.4953), (0.14, 41.23, 0.4740), (0.12, 35.54, 0.4399),
           (0.110455, 32.83, 0.4170), (0.097865, 29.30, 0.3779)]
V2_ROWS = [(0.40, 227.42, 0.4393), (0.38, 216.59, 0.4520), (0.36, 205.74, 0.4640),
           (0.34, 194.88, 0.4753), (0.32, 184.00, 0.4856), (0.30, 173.10, 0.4948),
           (0.28, 162.17, 0.5027), (0.26, 151.21, 0.5090), (0.24, 140.21, 0.5135),
           (0.22, 129.17, 0.5157), (0.21439, 126.07, 0.5158), (0.20, 118.07, 0.5150),
           (0.18, 106.90, 0.5106), (0.16, 95.63, 0.5013), (0.14, 84.24, 0.4856),
           (0.12, 72.66, 0.4606), (0.11, 66.79, 0.4433), (0.10, 60.84, 0.4217),
           (0.09, 54.80, 0.3946), (0.08, 48.65, 0.3601), (0.07, 42.49, 0.3171),
           (0.06, 36.14, 0.2574)]
TABLES = {  # rows, J, T_p (V-2: 596.36, ERRATA), a_bar AM (V-2: the column headed GM)
    "V-1": (V1_ROWS, 28.68, 154.22, 1.489e-3, 0.22118),
    "V-2": (V2_ROWS, 30.91, 596.36, 0.7862e-3, 0.21439),
}


@pytest.mark.parametrize("table", ["V-1", "V-2"])
@pytest.mark.parametrize("mean", ["GM", "AM"])
def test_tables_v1_v2_fixed_mu_w_rows(table, mean):
    rows, J, T_p, a_am, mu_w_opt = TABLES[table]
    mu_w = np.array([row[0] for row in rows])
    C_exact = np.array([row[1] for row in rows])
    mu_L_exact = np.array([row[2] for row in rows])
    kw = dict(T_p=T_p) if mean == "GM" else dict(a_bar=a_am, mean="AM")
    r = fixed_power_and_gross_mass(5.0, J, mu_w * 1000.0, 1000.0, 20.0, **kw)
    assert r.feasible.all()
    near = np.abs(mu_w / mu_w_opt - 1.0) <= 0.2
    assert near.sum() >= 5
    np.testing.assert_allclose(r.C_km_s[near], C_exact[near], rtol=0.05)
    np.testing.assert_allclose(r.mu_L[near], mu_L_exact[near], rtol=0.005)
    # far below the optimum mu_w the assumption fails, as the handbook warns
    far = mu_w / mu_w_opt < 0.5
    if far.any():
        assert np.max(np.abs(r.C_km_s[far] / C_exact[far] - 1)) > 0.05


# --------------------------------------------------------- D. given powerplant and net mass


def d_residual(C, alpha_w, J, m_w, m_L, d, mean, a_bar):
    """Eq. (25) with mu_w from Eq. (32): mu_w = 1/(1 + m_L/m_w) - gamma^2/eta."""
    gamma2 = alpha_w * J / 2000.0
    mu_w = 1.0 / (1.0 + m_L / m_w) - gamma2 / eta_hyp(C, d)
    if mu_w <= 0:
        return math.nan
    return eq25_residual(C, alpha_w, J, mu_w, d, mean, a_bar)


def d_roots(alpha_w, J, m_w, m_L, d, mean, a_bar):
    return all_roots(lambda C: d_residual(C, alpha_w, J, m_w, m_L, d, mean, a_bar),
                     lo=1.0, hi=2e4, n=6000)


@pytest.mark.parametrize("mean", ["GM", "AM"])
@pytest.mark.parametrize("alpha_w, J, m_w, m_L, d, T_p, a_am", [
    (20.0, 17.645, 5750.0, 5940.0, 20.0, 568.47, 0.75e-3),
    (20.0, 17.645, 5750.0, 4000.0, 20.0, 568.47, 0.75e-3),
    (5.0, 28.68, 2000.0, 4000.0, 20.0, 154.22, 1.489e-3),
])
def test_given_net_mass_higher_root(mean, alpha_w, J, m_w, m_L, d, T_p, a_am):
    a_bar = gm_acceleration(J, T_p) if mean == "GM" else a_am
    roots = d_roots(alpha_w, J, m_w, m_L, d, mean, a_bar)
    kw = dict(T_p=T_p) if mean == "GM" else dict(a_bar=a_am, mean="AM")
    r = given_powerplant_and_net_mass(alpha_w, J, m_w, m_L, d, **kw)
    assert r.feasible and len(roots) >= 1
    assert r.C_km_s == pytest.approx(max(roots), rel=1e-9)
    gamma2 = alpha_w * J / 2000.0
    R = 1.0 + m_L / m_w

    def m_0(C):
        return m_w / (1.0 / R - gamma2 / eta_hyp(C, d))

    assert r.m_0_kg == pytest.approx(m_0(max(roots)), rel=1e-9)
    if len(roots) == 2:  # the higher root is the lighter vehicle (Eq. 34)
        assert r.m_0_kg < m_0(min(roots))
    assert r.mu_1 == pytest.approx((m_L + m_w) / r.m_0_kg, rel=1e-12)
    assert r.system_characteristic == pytest.approx(gamma2 * R, rel=1e-14)
    # the rocket equation closes: m_1 = m_L + m_w
    mu_1 = 1.0 / (1.0 + gamma2 / (eta_hyp(r.C_km_s, d) * r.mu_w))
    assert mu_1 * r.m_0_kg == pytest.approx(m_L + m_w, rel=1e-9)


def test_eq_33_am_as_printed_is_off_by_a_factor_two():
    """Eq. (33) AM as machine-read: C/d = (J/(a_bar d))/h [eta - h], h = gamma^2 (1 + m_L/m_w).
    Re-derived from Eqs. (25) and (32): a_bar alpha_w C (1 + m_L/m_w) = 2 eta - h, i.e.
    C/d = (J/(a_bar d))/h [eta - h/2]. Only the latter solves the two equations."""
    alpha_w, J, m_w, m_L, d, a_bar = 20.0, 17.645, 5750.0, 5940.0, 20.0, 0.75e-3
    h = alpha_w * J / 2000.0 * (1.0 + m_L / m_w)
    M = J / (a_bar * d * 1000.0)

    def printed(u):
        return u - M / h * (eta_hyp(u, 1.0) - h)

    def derived(u):
        return u - M / h * (eta_hyp(u, 1.0) - h / 2.0)

    u_derived = max(all_roots(derived, 1.0, 100.0))
    truth = max(d_roots(alpha_w, J, m_w, m_L, d, "AM", a_bar)) / d
    assert u_derived == pytest.approx(truth, rel=1e-10)
    # as printed: here no root at all (and where it has one, it is another C)
    assert all(abs(u / truth - 1) > 0.01 for u in all_roots(printed, 1.0, 100.0))
    r = given_powerplant_and_net_mass(alpha_w, J, m_w, m_L, d, a_bar=a_bar, mean="AM")
    assert r.C_km_s / d == pytest.approx(u_derived, rel=1e-10)


def test_eq_33_gm_closed_form():
    """Eq. (33) GM re-derived: (d/C)^2 = 1/w - 1 ... with 1 - eta = w solving
    w^2 - (1 - h) w + h^2/s = 0 (s = J T_p/d^2), the smaller w (higher C). The machine-read
    square root has h where h^2 belongs (and lost the d^2 of s): with h it misses the root."""
    alpha_w, J, m_w, m_L, d, T_p = 20.0, 17.645, 5750.0, 5940.0, 20.0, 568.47
    h = alpha_w * J / 2000.0 * (1.0 + m_L / m_w)
    s = 0.0864 * J * T_p / d**2
    truth = max(d_roots(alpha_w, J, m_w, m_L, d, "GM", gm_acceleration(J, T_p))) / d

    def eq33(power):
        x = 1.0 - 4.0 / s * h**power / (1.0 - h) ** 2
        if x < 0:
            return math.nan  # no real root
        return math.sqrt(0.5 * s * (1.0 - h) / h**2 * (1.0 + math.sqrt(x)) - 1.0)

    assert eq33(2) == pytest.approx(truth, rel=1e-10)
    assert not abs(eq33(1) / truth - 1) < 0.01  # as machine-read: no root here
    r = given_powerplant_and_net_mass(alpha_w, J, m_w, m_L, d, T_p=T_p)
    assert r.C_km_s / d == pytest.approx(truth, rel=1e-10)


def test_given_net_mass_infeasible():
    r = given_powerplant_and_net_mass(20.0, 17.645, 5750.0, 50000.0, 20.0, T_p=568.47)
    assert r.feasible is False and math.isnan(r.m_0_kg) and "too large" in r.reason
    assert d_roots(20.0, 17.645, 5750.0, 50000.0, 20.0, "GM", gm_acceleration(17.645, 568.47)) \
        == []


# ------------------------------------------------------------------ mixed staging


@settings(max_examples=40, deadline=None)
@given(st.floats(0.0, 8.0), st.floats(250.0, 460.0), st.floats(0.0, 0.2),
       st.floats(6500.0, 50000.0))
def test_stage_fraction_from_masses(v_inf, isp, delta, r_park):
    mu = 398600.4418
    dv = math.sqrt(v_inf**2 + 2 * mu / r_park) - math.sqrt(mu / r_park)
    if math.exp(dv / (isp * 9.80665e-3)) * delta >= 1.0:
        return  # the step cannot even lift its own inert mass (tested below)
    _stage_fraction_from_masses(v_inf, isp, delta, r_park)


def _stage_fraction_from_masses(v_inf, isp, delta, r_park):
    """Eqs. (28)-(29) by hand: the stage burns from circular speed to the hyperbolic
    periapsis speed sqrt(V^2 + 2 mu/r) (vis-viva); with payload m, inert fraction delta of
    the step and mass ratio exp(dV/c), the payload's share of the gross mass follows."""
    mu = 398600.4418
    f = high_thrust_stage_fraction(v_inf, isp, delta, r_park, mu)
    dv = math.sqrt(v_inf**2 + 2 * mu / r_park) - math.sqrt(mu / r_park)
    ratio = math.exp(dv / (isp * 9.80665e-3))
    payload = 1000.0
    gross = payload / f
    step = gross - payload
    burnout = payload + delta * step
    assert gross / burnout == pytest.approx(ratio, rel=1e-12)
    assert 0 < f <= 1


def _stage(v, params):
    return high_thrust_stage_fraction(v, **params)


DEPART = dict(isp_s=450.0, inert_fraction=0.12, r_parking_km=6697.0, mu_km3_s2=398600.44)
ARRIVE = dict(isp_s=320.0, inert_fraction=0.15, r_parking_km=3800.0, mu_km3_s2=42828.0)


def test_mixed_staging_flyby_synthetic_table():
    """mu_H linear in V_D (the cubic interpolation is then exact): the optimum maximises
    mu_D(V_D)(a + b V_D), found independently by minimize_scalar on the exact function."""
    grid = np.linspace(0.0, 6.0, 13)
    a, b = 0.35, 0.06
    r = optimum_mixed_staging(grid, None, a + b * grid, departure=DEPART)
    res = minimize_scalar(lambda v: -_stage(v, DEPART) * (a + b * v), bounds=(0.0, 6.0),
                          method="bounded", options={"xatol": 1e-10})
    assert 0.2 < res.x < 5.8  # an interior optimum
    # the engine's interpolant (scipy RegularGridInterpolator "cubic", whose spline is fitted
    # by an iterative solver at its default tolerance) misses even linear data by up to
    # ~1.4e-5 relative, which moves this flat optimum by ~2e-3 km/s (docs/sizing.md); both
    # far finer than the handbook's "compute and plot" reading of the optimum speeds
    assert r.V_D_km_s == pytest.approx(res.x, abs=5e-3)
    assert r.mu_L == pytest.approx(-res.fun, rel=3e-5)
    assert r.mu_L == pytest.approx(r.mu_D * r.mu_H, rel=1e-14)
    assert r.mu_C == 1.0 and r.V_C_km_s == 0.0 and r.feasible


def test_mixed_staging_capture_synthetic_table():
    """mu_H = (a + b V_D)(e + f V_C): bilinear, reproduced exactly by the tensor cubic; the
    product separates, so each speed is optimised on its own (minimize_scalar)."""
    vd = np.linspace(0.0, 6.0, 13)
    vc = np.linspace(0.0, 5.0, 11)
    a, b, e, f = 0.3, 0.05, 0.9, 0.07
    table = np.outer(a + b * vd, e + f * vc)
    r = optimum_mixed_staging(vd, vc, table, departure=DEPART, capture=ARRIVE)
    rd = minimize_scalar(lambda v: -_stage(v, DEPART) * (a + b * v), bounds=(0.0, 6.0),
                         method="bounded", options={"xatol": 1e-10})
    rc = minimize_scalar(lambda v: -_stage(v, ARRIVE) * (e + f * v), bounds=(0.0, 5.0),
                         method="bounded", options={"xatol": 1e-10})
    assert 0.2 < rd.x < 5.8 and 0.2 < rc.x < 4.8
    assert r.V_D_km_s == pytest.approx(rd.x, abs=5e-3)
    assert r.V_C_km_s == pytest.approx(rc.x, abs=5e-3)
    assert r.mu_L == pytest.approx(rd.fun * rc.fun, rel=3e-5)  # interpolant, as above
    assert r.mu_L == pytest.approx(r.mu_D * r.mu_H * r.mu_C, rel=1e-14)


def test_impossible_stages_are_not_a_payload():
    """A step whose mass ratio exp(dV/c) times its inert fraction is >= 1 cannot deliver any
    payload: Eq. (28)'s factor would be negative. Two such factors must not multiply into a
    positive 'optimum'."""
    weak = dict(isp_s=250.0, inert_fraction=0.2, r_parking_km=6697.0, mu_km3_s2=398600.44)
    assert math.isnan(high_thrust_stage_fraction(6.0, **weak))
    assert high_thrust_stage_fraction(0.0, **weak) > 0
    arr = high_thrust_stage_fraction(np.array([0.0, 6.0]), **weak)
    assert arr[0] > 0 and np.isnan(arr[1])
    grid = np.linspace(6.0, 8.0, 5)
    r = optimum_mixed_staging(grid, grid, np.full((5, 5), 0.6), departure=weak, capture=weak)
    assert r.feasible is False and math.isnan(r.mu_L) and r.reason
    # where only part of the table is reachable, the optimum lies in that part
    grid = np.linspace(0.0, 8.0, 9)
    r = optimum_mixed_staging(grid, grid, np.full((9, 9), 0.6), departure=weak, capture=weak)
    assert r.feasible and r.mu_D > 0 and r.mu_C > 0 and r.mu_L > 0


def test_an_empty_heliocentric_range_is_an_infeasible_split_not_an_error():
    from lowthrust_tui.engine import PowerLaw, optimum_time_split

    helio, powered = PowerLaw(30.230, 600, -2.06470), PowerLaw(321.034, 600, 0.887848)
    split = optimum_time_split(1000.0, helio, powered, J_D=PowerLaw(13.588, 30, -0.89256),
                               T_H_bounds=(1154.8, 1000.0))
    assert not split.feasible and math.isnan(split.J)
    assert split.reason == "no heliocentric time in 1154.8-1000.0 d"
