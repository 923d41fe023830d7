"""Thruster models (Sections II-III): efficiency curves and Tables III-1..3.

Independent references: the handbook's printed constants typed in here from the text (not read
from the engine's data file), exact rational arithmetic for the Table III-2 matrix, and finite
differences for every derivative.
"""

import math
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import PchipInterpolator

from lowthrust_tui.engine import (
    THRUSTER_MASS_MODEL_NAMES,
    CallableEfficiency,
    HypotheticalEfficiency,
    TabulatedEfficiency,
    as_efficiency,
    as_thruster_mass,
    thruster_efficiency,
    thruster_efficiency_derivative,
    thruster_mass_model,
    thruster_mass_polynomial,
    thruster_specific_mass,
)

NODES = np.array([20.0, 40.0, 60.0, 80.0, 100.0])


def central(f, C, h=1e-4):
    """Fourth-order central difference."""
    return (-f(C + 2 * h) + 8 * f(C + h) - 8 * f(C - h) + f(C - 2 * h)) / (12 * h)


# ---------------------------------------------------------------------- efficiency


@given(st.floats(0.5, 500.0), st.floats(0.5, 80.0))
def test_hypothetical_efficiency_and_slope(C, d):
    eta = thruster_efficiency(C, d)
    assert eta == pytest.approx(1.0 / (1.0 + (d / C) ** 2), rel=1e-14)
    # differentiate eta - 1 = -d^2/(C^2 + d^2): same slope, no cancellation near eta = 1
    fd = central(lambda c: -d * d / (c * c + d * d), C, h=1e-4 * C)
    assert thruster_efficiency_derivative(C, d) == pytest.approx(fd, rel=1e-7, abs=1e-13)
    curve = HypotheticalEfficiency(d)
    assert float(curve.log_slope(C)) == pytest.approx(fd * C / eta, rel=1e-7, abs=1e-12)


def test_efficiency_edge_cases():
    assert thruster_efficiency(30.0, 0.0) == 1.0
    assert thruster_efficiency_derivative(30.0, 0.0) == 0.0
    np.testing.assert_allclose(thruster_efficiency([10.0, 20.0], [10.0, 0.0]), [0.5, 1.0])
    assert thruster_efficiency(56.268, 20.0) == pytest.approx(0.88783, abs=5e-6)  # VI-A


TABLE_C = [15.0, 25.0, 40.0, 60.0, 90.0, 140.0]
TABLE_ETA = [0.40, 0.60, 0.75, 0.84, 0.90, 0.93]


def test_tabulated_efficiency_is_pchip_with_held_ends():
    curve = TabulatedEfficiency(TABLE_C, TABLE_ETA)
    ref = PchipInterpolator(TABLE_C, TABLE_ETA)
    np.testing.assert_allclose(curve.eta(np.array(TABLE_C)), TABLE_ETA, rtol=1e-14)
    C = np.linspace(16.0, 139.0, 57)
    np.testing.assert_allclose(curve.eta(C), ref(C), rtol=1e-13)
    np.testing.assert_allclose(curve.deta_dC(C), central(ref, C, 1e-3), rtol=1e-6, atol=1e-10)
    assert np.all(np.diff(curve.eta(C)) > 0)  # monotone table -> monotone curve
    # held outside the table
    np.testing.assert_allclose(curve.eta([1.0, 500.0]), [0.40, 0.93])
    np.testing.assert_allclose(curve.deta_dC([1.0, 500.0]), [0.0, 0.0])
    assert isinstance(as_efficiency((TABLE_C, TABLE_ETA)), TabulatedEfficiency)
    assert isinstance(as_efficiency({"C_km_s": TABLE_C, "eta": TABLE_ETA}), TabulatedEfficiency)


@pytest.mark.parametrize("C, eta", [([10.0], [0.5]), ([10.0, 5.0], [0.5, 0.6]),
                                    ([10.0, 20.0], [0.5, 1.2])])
def test_tabulated_efficiency_rejects_bad_tables(C, eta):
    with pytest.raises(ValueError):
        TabulatedEfficiency(C, eta)


def test_callable_efficiency_slope_by_differences_and_given():
    def f(C):
        return 0.9 * (1 - np.exp(-C / 25.0))

    def df(C):
        return 0.9 / 25.0 * np.exp(-C / 25.0)

    C = np.array([10.0, 30.0, 80.0, 200.0])
    auto = as_efficiency(f)
    assert isinstance(auto, CallableEfficiency)
    np.testing.assert_allclose(auto.deta_dC(C), df(C), rtol=1e-7)
    given_slope = CallableEfficiency(f, df)
    np.testing.assert_allclose(given_slope.deta_dC(C), df(C), rtol=1e-15)
    np.testing.assert_allclose(given_slope.log_slope(C), df(C) * C / f(C), rtol=1e-14)
    assert as_efficiency(20.0) == HypotheticalEfficiency(20.0)
    with pytest.raises(ValueError):
        as_efficiency("no such curve")


# ------------------------------------------------------------------------- Table III-1

# as printed: a1, sigma1, a2, sigma2
TABLE_III_1 = {
    "electron-bombardment-1": (1.63542, 0.406626, 2.46479, 1.92452),
    "electron-bombardment-2": (0.429867, 0.403804, 1.05991, 1.06851),
    "contact-1": (-0.0197516, -0.357073, 1.10985, 0.342079),
}


def printed_fit(name, C):
    x = np.asarray(C) / 20.0 - 1.0
    if name == "contact-2":
        w = math.radians(13.0 + 14.428 / 60.0)  # 13 deg 14.428 arc-min
        return np.exp(-0.600736 * x) * (0.590562 * np.cos(w * x) + 0.275432 * np.sin(w * x))
    a1, s1, a2, s2 = TABLE_III_1[name]
    return a1 * np.exp(-s1 * x) + a2 * np.exp(-s2 * x)


FITS = ["electron-bombardment-1", "electron-bombardment-2", "contact-1", "contact-2"]


@pytest.mark.parametrize("name", FITS)
def test_table_iii_1_fits_as_printed_with_slopes(name):
    C = np.linspace(15.0, 150.0, 28)
    printed = printed_fit(name, C)
    # the printed fit, clipped at zero mass where it is extrapolated below zero (contact-1
    # beyond ~127 km/s; tests/fuzz/test_defects.py)
    np.testing.assert_allclose(thruster_specific_mass(name, C), np.maximum(printed, 0.0),
                               rtol=1e-13)
    model = thruster_mass_model(name)
    np.testing.assert_allclose(model.dalpha_f_dC(C),
                               np.where(printed > 0, central(lambda c: printed_fit(name, c),
                                                            C, 1e-3), 0.0),
                               rtol=1e-7, atol=1e-12)
    # the thruster gets lighter per kW as C rises over the fitted range (Fig. III-10)
    assert np.all(np.diff(thruster_specific_mass(name, np.linspace(20, 100, 81))) < 0)


# ------------------------------------------------------------------------- Table III-2

D_PRINTED = [
    ["5", "-10", "10", "-5", "1"],
    ["-6.41665", "17.83331", "-19.50", "10.16667", "-2.08333"],
    ["2.95833", "-9.83333", "12.25", "-6.83333", "1.45833"],
    ["-0.58333", "2.16667", "-3.0", "1.83333", "-0.41667"],
    ["0.041667", "-0.16667", "0.25", "-0.16667", "0.041667"],
]


def exact_d_matrix():
    """Inverse of the Vandermonde matrix V[i][k] = u_i^k, u = 1..5, in exact fractions."""
    n = 5
    aug = [[Fraction(i + 1) ** k for k in range(n)] + [Fraction(int(i == j)) for j in range(n)]
           for i in range(n)]
    for col in range(n):
        piv = next(r for r in range(col, n) if aug[r][col] != 0)
        aug[col], aug[piv] = aug[piv], aug[col]
        p = aug[col][col]
        aug[col] = [v / p for v in aug[col]]
        for r in range(n):
            if r != col and aug[r][col] != 0:
                f = aug[r][col]
                aug[r] = [a - f * b for a, b in zip(aug[r], aug[col])]
    return [row[n:] for row in aug]


def test_table_iii_2_d_matrix():
    exact = exact_d_matrix()
    assert exact[1][0] == Fraction(-77, 12) and exact[1][1] == Fraction(107, 6)
    engine = np.array([thruster_mass_polynomial(np.eye(5)[k]) for k in range(5)]).T
    np.testing.assert_allclose(engine, np.array(exact, dtype=float), rtol=1e-12, atol=1e-12)
    off = []
    for i in range(5):
        for k in range(5):
            printed = Decimal(D_PRINTED[i][k])
            half_unit = float(Decimal(1).scaleb(printed.as_tuple().exponent)) / 2
            err = abs(float(printed) - engine[i, k])
            if err > half_unit * (1 + 1e-9):
                off.append((i, k, D_PRINTED[i][k], round(float(exact[i][k]), 7)))
            assert err < 3e-5  # every printed entry is right to ~5 decimals
    # only two printed entries are not the exact value rounded: row a1, -77/12 and 107/6
    assert off == [(1, 0, "-6.41665", -6.4166667), (1, 1, "17.83331", 17.8333333)]


# ------------------------------------------------------------------------- Table III-3

TABLE_III_3_PRINTED = {
    "electron-bombardment-1": ["11.73", "-11.467", "4.6271", "-0.84750", "0.057916"],
    "electron-bombardment-2": ["3.44", "-2.68666", "0.88670", "-0.13833", "0.008333"],
    "contact-1": ["1.55", "-0.54083", "0.089583", "-0.091662", "0.0004167"],
    "contact-2": ["1.00", "-0.53167", "0.14333", "-0.023333", "0.0016667"],
}
CORRECTED_CONTACT_1_A3 = "-0.0091662"


MISPRINTED_LAST_DIGITS = {("electron-bombardment-2", 2), ("contact-1", 3)}


def printed_coefficients(name, corrected=True):
    values = list(TABLE_III_3_PRINTED[name])
    if name == "contact-1" and corrected:
        values[3] = CORRECTED_CONTACT_1_A3
    return values


def test_table_iii_3_contact_1_a3_misprint():
    """As printed, contact-1 gives a negative thruster mass from C = 60 km/s on; with a3 =
    -0.0091662 its node values are the round 1.09, 0.76, 0.52, 0.34, 0.20 kg/kW and lie on the
    independent Table III-1 exponential fit."""
    u = NODES / 20.0
    as_printed = np.polynomial.polynomial.polyval(u, [float(v) for v in
                                                       printed_coefficients("contact-1", False)])
    assert as_printed[2:].max() < 0
    fixed = np.polynomial.polynomial.polyval(u, [float(v) for v in
                                                  printed_coefficients("contact-1")])
    np.testing.assert_allclose(fixed, [1.09, 0.76, 0.52, 0.34, 0.20], atol=1e-4)
    np.testing.assert_allclose(fixed, printed_fit("contact-1", NODES), atol=5e-4)


@pytest.mark.parametrize("name", FITS)
def test_table_iii_3_from_node_values(name):
    """The printed polynomials pass (to 2 decimals) through round node values; the Table
    III-2 procedure on those values returns the printed coefficients to their printed digits,
    and the engine's '-polynomial' models are that polynomial."""
    printed = printed_coefficients(name)
    coeffs = np.array([float(v) for v in printed])
    nodes = np.round(np.polynomial.polynomial.polyval(NODES / 20.0, coeffs), 2)
    recovered = thruster_mass_polynomial(nodes)
    for k, (value, text) in enumerate(zip(recovered, printed)):
        unit = float(Decimal(1).scaleb(Decimal(text).as_tuple().exponent))
        # most are the exact value rounded or truncated (within one unit of the last digit);
        # two are a few units off (a slip in the last digit): EB-2 a2 printed 0.88670 for
        # 0.886667 and contact-1 a3 (corrected) -0.0091662 for -0.0091667
        units = abs(value - float(text)) / unit
        allowed = 5.0 if (name, k) in MISPRINTED_LAST_DIGITS else 1.0
        assert units <= allowed, (name, k, value, text)
    model = thruster_mass_model(name + "-polynomial")
    np.testing.assert_allclose(model.alpha_f(NODES), nodes, atol=1e-12)
    C = np.linspace(20.0, 100.0, 17)
    np.testing.assert_allclose(model.alpha_f(C),
                               np.polynomial.polynomial.polyval(C / 20.0, recovered), rtol=1e-12)
    np.testing.assert_allclose(model.dalpha_f_dC(C), central(model.alpha_f, C, 1e-3),
                               rtol=1e-8, atol=1e-12)


# The two fits agree closely at the nodes (they fit the same Fig. III-10 curves); between and
# beyond them the polynomial is "wavy" as Section III says. Measured (docs/sizing.md):
NODE_AGREEMENT_KG_KW = {  # largest |exponential - polynomial| at the five nodes, kg/kW
    "electron-bombardment-1": 0.011, "electron-bombardment-2": 0.021,
    "contact-1": 0.0005, "contact-2": 0.0042,
}


@pytest.mark.parametrize("name", FITS)
def test_exponential_and_polynomial_agree_at_nodes(name):
    exp_fit = thruster_specific_mass(name, NODES)
    poly = thruster_specific_mass(name + "-polynomial", NODES)
    # both read the same smoothed curve: within a few hundredths of a kg/kW (the figure's
    # reading precision), i.e. small beside the 0.05-4 kg/kW the curves span
    assert np.max(np.abs(exp_fit - poly)) <= NODE_AGREEMENT_KG_KW[name]
    assert np.max(np.abs(exp_fit - poly)) <= 0.025


def test_thruster_mass_polynomial_broadcasts_and_checks_length():
    rows = np.array([[4.10, 1.45, 0.78, 0.48, 0.33], [0.59, 0.35, 0.20, 0.10, 0.05]])
    out = thruster_mass_polynomial(rows)
    assert out.shape == (2, 5)
    np.testing.assert_allclose(out[1], thruster_mass_polynomial(rows[1]))
    with pytest.raises(ValueError):
        thruster_mass_polynomial([1.0, 2.0, 3.0])


def test_named_models_and_errors():
    assert set(FITS) <= set(THRUSTER_MASS_MODEL_NAMES)
    for name in THRUSTER_MASS_MODEL_NAMES:
        assert np.all(np.isfinite(thruster_specific_mass(name, NODES)))
    np.testing.assert_array_equal(thruster_specific_mass("none", NODES), 0.0)
    assert as_thruster_mass(None).alpha_f(40.0) == 0.0
    assert thruster_specific_mass(" Contact-2 ", 20.0) == pytest.approx(0.590562, rel=1e-12)
    with pytest.raises(ValueError, match="did you mean"):
        thruster_mass_model("contact-3")
    cm = as_thruster_mass(lambda C: 2.0 / C)
    assert float(cm.dalpha_f_dC(40.0)) == pytest.approx(-2.0 / 1600.0, rel=1e-7)


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(list(THRUSTER_MASS_MODEL_NAMES)), st.floats(15.0, 150.0))
def test_slopes_match_differences(name, C):
    m = thruster_mass_model(name)
    fd = float(central(lambda c: m.alpha_f(c), C, 1e-3))
    assert float(m.dalpha_f_dC(C)) == pytest.approx(fd, rel=1e-6, abs=1e-10)
