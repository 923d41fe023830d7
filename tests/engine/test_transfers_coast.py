"""Constant-thrust transfers with optimum coast (deck F615 problem, issue 9 item 2)."""

import math

import numpy as np
import pytest
from scipy.optimize import minimize

from lowthrust_tui.engine.constants import AU_KM
from lowthrust_tui.engine.heliocentric import heliocentric_requirement
from lowthrust_tui.engine.planets import get_planet
from lowthrust_tui.engine.thrusters import thruster_efficiency
from lowthrust_tui.engine.transfers import (
    MISS_TOL_KM,
    MISS_TOL_M_S,
    TransferResult,
    constant_thrust_transfer,
    j_quadrature,
    variable_thrust_estimate,
)

R_EARTH = get_planet("earth").distance_au
R_JUPITER = get_planet("jupiter").distance_au
R_MERCURY = get_planet("mercury").distance_au
R_SATURN = get_planet("saturn").distance_au


@pytest.fixture(scope="module")
def jupiter():
    return {T: constant_thrust_transfer(R_EARTH, R_JUPITER, T) for T in (450.0, 600.0, 900.0)}


@pytest.fixture(scope="module")
def saturn_flyby():
    return constant_thrust_transfer(R_EARTH, R_SATURN, 900.0, kind="flyby")


@pytest.fixture(scope="module")
def mercury():
    return constant_thrust_transfer(R_EARTH, R_MERCURY, 120.0)


def _identity_J(r: TransferResult, alpha_w=5.0, d=20.0):
    """J = a0 C (1/μ1 − 1) from the reported C, μw and T_HP alone (Eqs. 1, 12)."""
    C = r.C_km_s * 1e3
    eta = thruster_efficiency(r.C_km_s, d)
    a0 = 2.0 * eta * r.mu_w / (alpha_w * 1e-3 * C)  # Eq. (12) at μ = 1 [m/s²]
    mu1 = 1.0 - a0 * r.T_powered_days * 86400.0 / C
    return a0 * C * (1.0 / mu1 - 1.0)


def test_result_fields(jupiter, saturn_flyby):
    r = jupiter[600.0]
    assert isinstance(r, TransferResult)
    assert r.converged and r.reason == ""
    assert r.thrust == "constant" and r.kind == "rendezvous"
    assert (r.n_burns, r.n_coasts) == (2, 1)  # burn, coast, burn
    assert 0 < r.T_powered_days < r.T_days
    assert r.v_inf_km_s == 0.0
    assert saturn_flyby.converged
    assert saturn_flyby.v_inf_km_s > 0
    assert saturn_flyby.n_coasts >= 1


def test_forward_reintegration_hits(jupiter, saturn_flyby, mercury):
    for r in (*jupiter.values(), saturn_flyby, mercury):
        assert r.converged, r.reason
        # well inside the acceptance limits: 1e-7 AU is 15 km
        assert r.miss_km < 0.01 * MISS_TOL_KM
        assert r.miss_m_s < 0.01 * MISS_TOL_M_S
        # the history ends at the target radius
        assert abs(r.r_au[-1] - r.r1_au) * AU_KM < 0.01 * MISS_TOL_KM


def test_constant_thrust_identity(jupiter, saturn_flyby, mercury):
    """J = F C (1/m_f − 1/m_0): the quadrature of (F/m)² along the re-integrated history,
    against the identity evaluated from the reported C, μw and T_HP only."""
    for r in (*jupiter.values(), saturn_flyby, mercury):
        jq = j_quadrature(r)
        assert jq == pytest.approx(r.J, rel=1e-6)
        assert _identity_J(r) == pytest.approx(jq, rel=1e-6)


def test_constant_thrust_never_cheaper_than_variable(jupiter, saturn_flyby, mercury):
    cases = [(R_JUPITER, T, "rendezvous", r) for T, r in jupiter.items()]
    cases += [(R_SATURN, 900.0, "flyby", saturn_flyby), (R_MERCURY, 120.0, "rendezvous", mercury)]
    for r1, T, kind, r in cases:
        v = variable_thrust_estimate(R_EARTH, r1, T, kind=kind)
        assert v.converged
        assert r.J > v.J
    from lowthrust_tui.engine.transfers import min_J_transfer

    v = min_J_transfer("earth", "jupiter", 600.0)
    if v.converged:
        assert jupiter[600.0].J > v.J


def test_J_falls_with_trip_time(jupiter):
    Ts = sorted(jupiter)
    J = [jupiter[T].J for T in Ts]
    assert all(a > b for a, b in zip(J, J[1:], strict=False))


def _rocket_1d_optimum(D_m, T_s, alpha_w, d_km_s):
    """Independent field-free optimum: rest to rest over D with constant thrust, burn, coast,
    burn, from the closed-form rocket kinematics (v = C ln(μa/μ), its time integral), payload
    μL = μf − αw a0 C/(2η) maximised over (a0, C, τ1) by scipy SLSQP. Rest-to-rest needs equal
    Δv in both burns: μ at the end of the first burn is √μf."""
    kappa = alpha_w * 1e-3 / 2.0

    def parts(x):
        a0, c, tau1 = x
        b = a0 / c
        mm = 1.0 - b * tau1
        mf = mm * mm
        tau2 = (mm - mf) / b
        v1 = c * math.log(1.0 / mm)
        x1 = (c / b) * ((1.0 - mm) - mm * math.log(1.0 / mm))
        x2 = v1 * tau2 - (c / b) * ((mm - mf) - mf * math.log(mm / mf))
        coast = T_s - tau1 - tau2
        return mf, tau1 + tau2, x1 + v1 * coast + x2, coast

    def payload(x):
        a0, c, _ = x
        eta = c * c / (c * c + (d_km_s * 1e3) ** 2)
        return parts(x)[0] - kappa * a0 * c / eta

    sc = np.array([1e-3, 1e4, 1e6])
    res = minimize(lambda y: -payload(y * sc), np.array([1e-3, 6e4, 0.3 * T_s]) / sc,
                   method="SLSQP",
                   constraints=[{"type": "eq", "fun": lambda y: parts(y * sc)[2] / D_m - 1.0},
                                {"type": "ineq", "fun": lambda y: parts(y * sc)[3] / T_s}],
                   bounds=[(1e-3, 100), (0.1, 100), (1e-3, 10)],
                   options={"ftol": 1e-15, "maxiter": 500})
    assert res.success
    a0, c, _ = res.x * sc
    mf, tp, _, _ = parts(res.x * sc)
    return a0 * c * (1.0 / mf - 1.0), tp / 86400.0, c / 1e3


def test_field_free_rest_to_rest():
    """Gravity off, rest to rest over D = 0.5 AU in 200 days: the collocation reproduces the
    independent closed-form-kinematics optimum; variable thrust gives 12 D²/T³."""
    D_au, T_days = 0.5, 200.0
    r = constant_thrust_transfer(1.0, 1.0 + D_au, T_days, phase_deg=0.0, _gravity=0.0)
    assert r.converged, r.reason
    J, tp, C = _rocket_1d_optimum(D_au * AU_KM * 1e3, T_days * 86400.0, 5.0, 20.0)
    assert r.J == pytest.approx(J, rel=1e-6)
    assert r.T_powered_days == pytest.approx(tp, rel=1e-6)
    assert r.C_km_s == pytest.approx(C, rel=1e-5)
    assert (r.n_burns, r.n_coasts) == (2, 1)
    v = variable_thrust_estimate(1.0, 1.0 + D_au, T_days, phase_deg=0.0, _gravity=0.0)
    D, T = D_au * AU_KM * 1e3, T_days * 86400.0
    assert v.J == pytest.approx(12.0 * D**2 / T**3, rel=1e-9)
    # constant thrust costs more; with little mass change the bound is 13.5 D²/T³
    # (accelerate T/3, coast T/3, decelerate T/3); mass loss raises it further
    assert r.J > 13.5 * D**2 / T**3 > v.J


def _payload(r):
    """μL = μ1 − μw of a constant-thrust result, μ1 = 1 − a0 T_HP/C (a0 from its history)."""
    return 1.0 - r.a_m_s2[0] * r.T_powered_days * 86400.0 / (r.C_km_s * 1e3) - r.mu_w


#: Two solves of one case reach the same maximum payload μL (what the NLP optimises) to what
#: IPOPT's tolerances determine: the constraint tolerance 1e-10, times multipliers of order
#: one, lets μL move by ~1e-10 (seen: 4e-13 here, 4e-11 once on the CI machine). μL is
#: stationary there, so J, T_HP and C lie in a valley that μL hardly sees: solves from
#: different starts (another guess, another phase path) have ended 1e-9 … 2.6e-6 apart in J.
#: (One solve repeated is bit-identical: see test_the_solve_is_repeatable.) So the same
#: optimum is asserted through μL (1e-9), and J to 1e-5; a different local optimum (another
#: switching structure or revolution count) differs by far more in both.
SAME_OPTIMUM_MU_L = 1e-9
SAME_OPTIMUM_J = 1e-5


def test_given_phase_costs_no_less_than_free(jupiter):
    free = jupiter[600.0]
    given = constant_thrust_transfer(R_EARTH, R_JUPITER, 600.0, phase_deg=free.phase_deg + 20.0)
    assert given.converged, given.reason
    assert given.phase_deg == pytest.approx((free.phase_deg + 20.0) % 360.0, abs=1e-6)
    assert given.J > free.J
    # and at the free optimum's own phase it finds the same answer
    same = constant_thrust_transfer(R_EARTH, R_JUPITER, 600.0, phase_deg=free.phase_deg)
    assert _payload(same) == pytest.approx(_payload(free), rel=SAME_OPTIMUM_MU_L)
    assert same.J == pytest.approx(free.J, rel=SAME_OPTIMUM_J)


def test_variable_thrust_guess_gives_same_answer(jupiter):
    v = variable_thrust_estimate(R_EARTH, R_JUPITER, 600.0)
    r = constant_thrust_transfer(R_EARTH, R_JUPITER, 600.0, guess=v)
    assert r.converged
    assert _payload(r) == pytest.approx(_payload(jupiter[600.0]), rel=SAME_OPTIMUM_MU_L)
    assert r.J == pytest.approx(jupiter[600.0].J, rel=SAME_OPTIMUM_J)


def test_table_iv1_agreement(jupiter, saturn_flyby, mercury):
    """Circular coplanar orbits against the handbook's elliptic-orbit fit (docs/transfers.md
    gives the per-target figures): the powered time agrees closely, J is lower by the
    amount the orbits' eccentricity and inclination explain (see the docs)."""
    cases = [("jupiter", "rendezvous", 600.0, jupiter[600.0]),
             ("saturn", "flyby", 900.0, saturn_flyby), ("mercury", "rendezvous", 120.0, mercury)]
    for name, kind, T, r in cases:
        h = heliocentric_requirement(name, kind, T)
        assert r.T_powered_days == pytest.approx(h.T_HP, rel=0.05)
        assert 0.75 < r.J / h.J_H < 1.0


def test_same_orbit_costs_nothing():
    r = constant_thrust_transfer(1.0, 1.0, 100.0, phase_deg=0.0)
    assert r.converged and r.J == 0.0 and r.T_powered_days == 0.0


def test_infeasible_is_nan_with_reason():
    # Jupiter in 40 days: the best "solution" needs a powerplant heavier than the spacecraft
    r = constant_thrust_transfer(R_EARTH, R_JUPITER, 40.0)
    assert not r.converged
    assert math.isnan(r.J) and math.isnan(r.T_powered_days) and math.isnan(r.C_km_s)
    assert "no payload" in r.reason and r.no_payload


@pytest.mark.parametrize("kwargs, word", [
    ({"r0_au": -1.0}, "r0_au"), ({"T_days": float("nan")}, "T_days"),
    ({"kind": "orbit"}, "kind"), ({"alpha_w": 0.0}, "alpha_w"), ({"d": -1.0}, "d "),
    ({"phase_deg": float("inf")}, "phase_deg"),
])
def test_bad_input_is_one_line_error(kwargs, word):
    args = {"r0_au": 1.0, "r1_au": 1.5, "T_days": 200.0}
    args.update(kwargs)
    with pytest.raises(ValueError) as e:
        constant_thrust_transfer(args.pop("r0_au"), args.pop("r1_au"), args.pop("T_days"),
                                 **args)
    assert word in str(e.value) and "\n" not in str(e.value)


#: Meshes (LGL nodes per burn and per coast segment) either side of the default (36, 24).
#: Measured at Earth→Jupiter 600 d: from (32, 24) to (52, 36) J agrees to 1e-9 and C to 1e-8;
#: (28, 20) is under-resolved (C 2.4e-5 high, T_HP 5e-5 long) and (24, 16) finds another
#: answer (J 0.2 % higher, C 1.7 % high).
MESHES = [{"B": 32, "C": 24}, {"B": 44, "C": 30}]


@pytest.mark.parametrize("nodes", MESHES, ids=lambda m: f"{m['B']}-{m['C']}")
def test_the_default_mesh_is_converged(jupiter, monkeypatch, nodes):
    """Mesh convergence of the exact solve: a coarser and a finer LGL mesh than the default
    give the same J, T_HP and C."""
    import lowthrust_tui.engine.transfers.constant as tc

    monkeypatch.setattr(tc, "NODES", nodes)
    other = constant_thrust_transfer(R_EARTH, R_JUPITER, 600.0)
    default = jupiter[600.0]
    assert other.converged
    assert other.J == pytest.approx(default.J, rel=1e-7)
    # J and the payload are stationary in the switch time and in C, so they are fixed only
    # to about the square root of what fixes J
    assert other.T_powered_days == pytest.approx(default.T_powered_days, rel=1e-5)
    assert other.C_km_s == pytest.approx(default.C_km_s, rel=1e-6)


def test_the_solve_is_repeatable():
    """The same case twice in one process gives the same numbers to the last bit (scipy's
    barycentric weights, computed over a random permutation of the nodes, once made the
    Earth→Mercury 1000 d solve land anywhere between J 3.964 and 4.023 m²/s³)."""
    first, second = (constant_thrust_transfer(R_EARTH, R_JUPITER, 450.0) for _ in range(2))
    assert first.converged
    assert (first.J, first.C_km_s, first.T_powered_days, first.miss_km) == (
        second.J, second.C_km_s, second.T_powered_days, second.miss_km)
    assert np.array_equal(first.r_au, second.r_au)


@pytest.mark.parametrize("target, kind, T", [
    ("mars", "rendezvous", 250.0), ("jupiter", "rendezvous", 600.0), ("saturn", "flyby", 900.0),
    ("venus", "flyby", 300.0), ("mercury", "rendezvous", 140.0)])
def test_direct_and_indirect_variable_thrust_agree(target, kind, T):
    # issue 9 item 12: the direct transcription (LGL collocation, IPOPT) against the indirect
    # one (Euler-Lagrange BVP, solve_bvp, forward-checked): asked for 0.1 %, they agree to 1e-6
    from lowthrust_tui.engine.transfers import min_J_transfer

    indirect = min_J_transfer("earth", target, T, kind=kind)
    direct = variable_thrust_estimate(R_EARTH, get_planet(target).distance_au, T, kind=kind)
    assert indirect.converged and direct.converged
    assert direct.J == pytest.approx(indirect.J, rel=1e-6)
    assert direct.transfer_angle_deg == pytest.approx(indirect.transfer_angle_deg, abs=1e-4)
    if kind == "flyby":
        assert direct.v_inf_km_s == pytest.approx(indirect.v_inf_km_s, rel=1e-5)


#: Multi-revolution inner transfers (BepiColombo-class trip times): the forward check missed
#: Mercury in 1000 d by 5000 km (70 000 km as the issue measured it) and Venus in 1200 d by
#: 3400 km while IPOPT reported convergence: one 36-node polynomial per arc cannot follow a
#: burn of several revolutions. Arcs are now cut into segments of at most one revolution.
MULTI_REV = [("mercury", 1000.0, 5.0, 20.0), ("venus", 1200.0, 5.0, 20.0),
             ("mercury", 1000.0, 60.0, 30.0), ("mercury", 800.0, 60.0, 30.0)]


@pytest.fixture(scope="module")
def multi_rev():
    from lowthrust_tui.engine.transfers import min_J_transfer

    out = {}
    for target, T, alpha_w, d in MULTI_REV:
        # no time budget: the answers, not the speed of a loaded test machine, are checked
        var = min_J_transfer("earth", target, T, budget_s=None)
        con = min_J_transfer("earth", target, T, thrust="constant", alpha_w=alpha_w, d=d,
                             budget_s=None)
        out[(target, T, alpha_w, d)] = (var, con)
    return out


@pytest.mark.parametrize("case", MULTI_REV)
def test_multi_revolution_inner_transfers_hit_and_stay_below_the_ideal_bound(multi_rev, case):
    from lowthrust_tui.engine.sizing import variable_thrust_optimum

    target, T, alpha_w, d = case
    var, con = multi_rev[case]
    assert var.converged and var.transfer_angle_deg > 1.5 * 360.0    # several revolutions
    assert con.converged, con.reason
    assert con.miss_km < 0.01 * MISS_TOL_KM and con.miss_m_s < 0.01 * MISS_TOL_M_S
    assert j_quadrature(con) == pytest.approx(con.J, rel=1e-6)
    assert _identity_J(con, alpha_w, d) == pytest.approx(con.J, rel=1e-6)
    # the variable-thrust J bounds constant thrust from below, and ideal variable thrust
    # (η = 1, Eq. 10) its payload from above
    assert con.J > var.J
    ideal = variable_thrust_optimum(alpha_w, var.J, 1.0)
    assert 0.0 < _payload(con) < float(ideal.mu_L)


def test_multi_revolution_segments_are_mesh_converged(multi_rev, monkeypatch):
    """Half-revolution segments (twice as many polynomials) give the same optimum: μL to
    what the optimiser determines, J to the square root of that (docs/transfers.md)."""
    import lowthrust_tui.engine.transfers.constant as tc
    from lowthrust_tui.engine.transfers import min_J_transfer

    var, con = multi_rev[("venus", 1200.0, 5.0, 20.0)]
    monkeypatch.setattr(tc, "SEGMENT_RAD", math.pi)
    fine = min_J_transfer("earth", "venus", 1200.0, thrust="constant", budget_s=None)
    assert fine.converged, fine.reason
    assert _payload(fine) == pytest.approx(_payload(con), rel=SAME_OPTIMUM_MU_L)
    assert fine.J == pytest.approx(con.J, rel=SAME_OPTIMUM_J)
