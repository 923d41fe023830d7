"""Auelmann & Lane's coast-linked transfers (issue 9 item 6): E-h patching and Table 2-1."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from lowthrust_tui.engine import (
    coast_linked_transfer,
    hohmann_char_velocity,
    table_2_1,
    table_2_1_printed,
)


def _fly_cartesian(alpha, t_a, t_coast, t_c, psi=None):
    """Independent check: burn / coast / burn in Cartesian coordinates (mu = 1, r_1 = 1).

    psi None = thrust along the velocity, else at psi [rad] from the outward radial."""

    def rhs(acc):
        def f(_t, s):
            x, y, vx, vy = s
            r = math.hypot(x, y)
            if acc == 0:
                ax = ay = 0.0
            elif psi is None:
                v = math.hypot(vx, vy)
                ax, ay = acc * vx / v, acc * vy / v
            else:  # radial (x, y)/r and prograde (-y, x)/r components
                ax = acc * (math.cos(psi) * x - math.sin(psi) * y) / r
                ay = acc * (math.cos(psi) * y + math.sin(psi) * x) / r
            return [vx, vy, -x / r**3 + ax, -y / r**3 + ay]

        return f

    s = [1.0, 0.0, 0.0, 1.0]
    for acc, dt in ((alpha, t_a), (0.0, t_coast), (alpha, t_c)):
        s = solve_ivp(rhs(acc), (0, dt), s, method="DOP853", rtol=1e-12, atol=1e-13).y[:, -1]
    return s


@pytest.mark.parametrize("rho2,alpha", [(1.5, 0.2), (5.0, 0.05), (10.0, 0.5)])
def test_transfer_arrives_on_the_outer_circular_orbit(rho2, alpha):
    t = coast_linked_transfer(rho2, alpha)
    assert t.feasible and t.reason == ""
    assert t.miss_rho < 1e-8 and t.miss_v < 1e-8
    x, y, vx, vy = _fly_cartesian(alpha, t.tau_a, t.tau_b - t.tau_a, t.tau_2 - t.tau_b)
    r = math.hypot(x, y)
    assert r == pytest.approx(rho2, rel=1e-7)
    assert (x * vx + y * vy) / r == pytest.approx(0.0, abs=1e-7)  # no radial speed
    assert (x * vy - y * vx) / r == pytest.approx(rho2**-0.5, rel=1e-7)
    # the range angle to 2
    assert math.degrees(math.atan2(y, x)) % 360 == pytest.approx(t.theta_2_deg % 360, abs=1e-5)


def test_bookkeeping_of_times_and_angles():
    t = coast_linked_transfer(2.0, 0.1)
    assert t.tau_p == pytest.approx(t.tau_a + t.tau_2 - t.tau_b, abs=1e-12)
    assert t.char_velocity == pytest.approx(0.1 * t.tau_p)
    assert t.theta_p_deg == pytest.approx(t.theta_a_deg + t.theta_2_deg - t.theta_b_deg)
    assert t.E_ab == pytest.approx(-2.0 * t.energy_ab)
    assert 0 < t.tau_a < t.tau_b < t.tau_2 and 0 < t.theta_a_deg < t.theta_b_deg
    # the path starts on the inner orbit and ends on the outer one, segments 1, 0, 2
    assert t.rho[0] == pytest.approx(1.0) and t.rho[-1] == pytest.approx(2.0, rel=1e-8)
    assert list(dict.fromkeys(t.segment.tolist())) == [1, 0, 2]
    # the two E-h traces start at the circular orbits
    assert (t.E1[0], t.h1[0]) == pytest.approx((-0.5, 1.0))
    assert (t.E2[0], t.h2[0]) == pytest.approx((-0.25, math.sqrt(2.0)))


def test_converges_to_hohmann_as_alpha_grows():
    excess = []
    for alpha in (1.0, 10.0, 100.0):
        t = coast_linked_transfer(1.5, alpha)
        excess.append(t.char_velocity - hohmann_char_velocity(1.5))
    assert all(e > 0 for e in excess)
    # finite-burn loss falls like alpha^-2 (Eq. 2-9 is the limit)
    assert excess[0] / excess[1] == pytest.approx(100.0, rel=0.02)
    assert excess[1] / excess[2] == pytest.approx(100.0, rel=0.02)
    assert excess[2] < 2e-10


def test_never_below_hohmann_and_costlier_at_low_thrust():
    cv = [coast_linked_transfer(5.0, a).char_velocity for a in (0.5, 0.2, 0.1, 0.05, 0.02)]
    assert all(np.diff(cv) > 0)
    assert cv[0] > hohmann_char_velocity(5.0)


@pytest.mark.parametrize(
    "steering,angles",
    [("psi", (90.0, 90.0)), ("psi", (100.0, 80.0)), ("beta", (5.0, -5.0))],
)
def test_fixed_angle_steering(steering, angles):
    t = coast_linked_transfer(1.5, 0.2, steering, angles_deg=angles)
    assert t.feasible, t.reason
    assert t.miss_rho < 1e-8 and t.miss_v < 1e-8
    assert t.char_velocity > coast_linked_transfer(1.5, 0.2).char_velocity * 0.999
    if steering == "psi":  # fly the fixed psi independently (the second burn: psi2)
        a1, a2 = (math.radians(a) for a in angles)
        if a1 == a2:
            x, y, vx, vy = _fly_cartesian(0.2, t.tau_a, t.tau_b - t.tau_a, t.tau_2 - t.tau_b, a1)
            assert math.hypot(x, y) == pytest.approx(1.5, rel=1e-7)
            assert (x * vy - y * vx) / 1.5 == pytest.approx(1.5**-0.5, rel=1e-7)


def test_bad_input_is_an_answer_with_a_reason():
    t = coast_linked_transfer(1.0, 0.1)
    assert not t.feasible and "rho2" in t.reason and math.isnan(t.char_velocity)
    with pytest.raises(ValueError, match="steering"):
        coast_linked_transfer(1.5, 0.1, "radial")
    with pytest.raises(ValueError, match="angles_deg"):
        coast_linked_transfer(1.5, 0.1, "psi")


# --------------------------------------------------------------------------- Table 2-1

# tolerance per printed column (relative) and the cells the print cannot have right, each
# named in docs/transfers.md
_TOLERANCE = {"rho_a": 0.006, "rho_b": 0.006, "h_ab": 0.004, "E_ab": 0.01, "theta_p_deg": 0.015}
_E_AB_EXCEPTIONS = {(0.1, 10.0), (0.05, 10.0)}  # -2.2 %, -1.3 %


@pytest.fixture(scope="module")
def cells():
    return table_2_1()


def _by(cells, quantity):
    return {(c.alpha, c.rho2): c for c in cells if c.quantity == quantity}


@pytest.mark.parametrize("quantity", sorted(_TOLERANCE))
def test_table_2_1_orbit_columns(cells, quantity):
    out = {
        k: c.difference_pct
        for k, c in _by(cells, quantity).items()
        if abs(c.difference_pct) > 100 * _TOLERANCE[quantity]
    }
    if quantity == "E_ab":
        assert set(out) == _E_AB_EXCEPTIONS
    elif quantity == "theta_p_deg":
        # 0.1/10 (-8.8 %) goes with its theta_a (-8.9 %); 0.02 at 1.2 and 1.5 disagree
        # with the column's own times; the 1.228 cells with their char. velocity
        assert set(out) == {(0.5, 1.228), (0.05, 1.228), (0.1, 10.0), (0.02, 1.2), (0.02, 1.5)}
    else:
        assert out == {}


def test_table_2_1_characteristic_velocity(cells):
    for (alpha, rho2), c in _by(cells, "char_velocity").items():
        if c.printed < hohmann_char_velocity(rho2) or c.printed == 0.986:
            # below the impulsive minimum (six cells) or a slip for 0.486 (alpha = 0.2,
            # rho2 = 5): the print cannot be right there
            continue
        assert abs(c.difference_pct) < 2.0, (alpha, rho2, c.printed, c.computed)
    impossible = [k for k, c in _by(cells, "char_velocity").items()
                  if c.printed < hohmann_char_velocity(k[1])]
    assert sorted(impossible) == [(0.02, 1.5), (0.05, 1.228), (0.05, 1.5), (0.2, 1.2),
                                  (0.5, 1.228), (0.5, 2.0)]


def test_table_2_1_first_burn(cells):
    theta = _by(cells, "theta_a_deg")
    tau = _by(cells, "tau_a")
    for key, c in theta.items():
        if key == (0.1, 10.0):  # printed 197.6 against 180.1 (see theta_p)
            continue
        assert abs(c.computed - c.printed) < max(0.02 * c.printed, 1.05), key
    for key, c in tau.items():
        if key in ((0.05, 5.0), (0.1, 1.2)):
            # 9.210 against 8.186 (and tau_p = 10.82); 0.471 repeats the cell (0.2, 1.5)
            continue
        assert abs(c.computed - c.printed) < max(0.02 * c.printed, 0.015), key


def test_printed_table_reads_back():
    printed = table_2_1_printed()
    assert printed["rho_b"][(0.5, 1.228)] == 1.2279
    assert math.isnan(printed["tau_p"][(0.05, 10.0)])
    assert len(printed["E_ab"]) == 25


def _kepler_coast(E_table, h, rho_a, rho_b):
    """Coast time from rho_a to rho_b, both outbound, on the ellipse (E = -E_table/2, h)."""
    a = 1.0 / E_table
    e = math.sqrt(1.0 - h * h / a)

    def t_peri(r):
        nu = math.acos((h * h / r - 1.0) / e)
        ecc = 2.0 * math.atan(math.sqrt((1 - e) / (1 + e)) * math.tan(nu / 2))
        return (ecc - e * math.sin(ecc)) * a**1.5

    return t_peri(rho_b) - t_peri(rho_a)


@pytest.mark.parametrize("alpha,rho2", [(0.5, 5.0), (0.5, 10.0), (0.1, 2.0)])
def test_printed_times_follow_from_the_printed_ellipse(alpha, rho2):
    # the printed coast tau_b - tau_a is Kepler's time between the printed rho_a and rho_b
    # on the printed (E_ab, h_ab): the table is self-consistent there, and its times differ
    # from ours only because b lies close to apoapsis, where the coast time is ill-conditioned
    p = {q: table_2_1_printed()[q][(alpha, rho2)] for q in ("E_ab", "h_ab", "rho_a", "rho_b",
                                                            "tau_a", "tau_b")}
    coast = _kepler_coast(p["E_ab"], p["h_ab"], p["rho_a"], p["rho_b"])
    assert coast == pytest.approx(p["tau_b"] - p["tau_a"], rel=0.01)
    ours = coast_linked_transfer(rho2, alpha)
    assert _kepler_coast(ours.E_ab, ours.h_ab, ours.rho_a, ours.rho_b) == pytest.approx(
        ours.tau_b - ours.tau_a, rel=1e-8
    )


@pytest.mark.parametrize("rho2,alpha", [(1 / 1.5, 0.2), (0.72, 0.05)])
def test_inward_transfer_is_the_image_of_the_outward_one(rho2, alpha):
    t = coast_linked_transfer(rho2, alpha)
    assert t.feasible and t.char_velocity > t.hohmann
    # flown forward independently with thrust against the velocity (negative acceleration)
    x, y, vx, vy = _fly_cartesian(-alpha, t.tau_a, t.tau_b - t.tau_a, t.tau_2 - t.tau_b)
    r = math.hypot(x, y)
    assert r == pytest.approx(rho2, rel=1e-7)
    assert (x * vx + y * vy) / r == pytest.approx(0.0, abs=1e-7)
    assert (x * vy - y * vx) / r == pytest.approx(rho2**-0.5, rel=1e-7)
    assert math.degrees(math.atan2(y, x)) % 360 == pytest.approx(t.theta_2_deg % 360, abs=1e-5)
    assert t.rho[0] == pytest.approx(1.0) and t.rho[-1] == pytest.approx(rho2, rel=1e-8)
    assert (t.E1[0], t.h1[0]) == pytest.approx((-0.5, 1.0))
    # the coast ellipse in units of the starting orbit
    assert t.E_ab == pytest.approx(-2.0 * t.energy_ab)
    assert t.rho_b < t.rho_a < 1.0


def test_inward_converges_to_hohmann():
    t = coast_linked_transfer(1 / 1.5, 100.0)
    assert t.char_velocity - hohmann_char_velocity(1 / 1.5) == pytest.approx(0.0, abs=1e-8)
    assert t.char_velocity > hohmann_char_velocity(1 / 1.5)
