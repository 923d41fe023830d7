"""Approach-phase corrective impulses (Friedlander & Harry, NASA TN D-255, 1960).

Two-body, planar, impulsive. Everything is in the report's normalised variables: lengths
against the target perigee ``r_p2`` and speeds against the escape speed there,
``v* = sqrt(2 mu / r_p2)``, so that (Eqs. 4-8)

    E = V^2 - 1/R,    H = V R cos(alpha),    H^2 = Rp^2 E + Rp,

with E the normalised energy (E1 = (v_inf / v*)^2 for a hyperbolic approach), R the radius of
the correction, Rp a perigee and alpha the trajectory angle, measured from the local horizontal
*towards the planet* (an approaching vehicle has alpha > 0). The corrected trajectory must have
its apsis at R = 1: H2^2 = E2 + 1, which with E2 = V2^2 - 1/R is Eq. 12.

Geometry used throughout: at the correction point write a velocity as its horizontal
component u = V cos(alpha) (positive in the initial sense of rotation, u = H/R) and its
inward radial component w = V sin(alpha). The target trajectories are the conic
``(R^2 - 1) u^2 - w^2 = (R - 1)/R`` (a hyperbola for R > 1, an ellipse for R < 1) with the
prograde branch u > 0 and the rotation-reversing branch u < 0; the minimum impulse is the
distance from (u1, w1) to the nearest point of it with w >= 0 (still approaching).

Angles beta are the signed angle from the initial velocity V1 to the impulse, positive in the
sense alpha increases (turning the velocity towards the planet), in degrees.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._common import EngineResult, as_arrays, describe_infeasible, find_root, finish, plain

__all__ = [
    "APPROACH_DIRECTIONS",
    "ApproachConditions",
    "ApproachEntry",
    "ApproachImpulse",
    "ApproachImpulseAtAngle",
    "ApproachMinimumImpulse",
    "CircularOrbitEntry",
    "EntryAngle",
    "MissDistanceCoefficients",
    "PerigeeCorrection",
    "approach_conditions",
    "approach_entry_angle",
    "approach_impulse",
    "approach_impulse_at_angle",
    "approach_minimum_impulse",
    "approach_perigee_correction",
    "circular_orbit_entry",
    "entry_angle",
    "miss_distance_coefficients",
    "perigee_correction_solution_b_limit",
]

#: the impulse directions of Eqs. 15-18 (plus the optimum)
APPROACH_DIRECTIONS = ("minimum", "tangential", "radial", "circumferential", "zero-energy")

_GRID = 241  # samples per branch for the global search before the exact refinement

_INITIAL_MESSAGES = {
    1: "R, Rp1 must be positive numbers (Rp1 may be 0 for a collision course)",
    2: "the correction range R lies inside the initial perigee Rp1 (R < Rp1)",
    3: "the initial trajectory never reaches R (R beyond its apogee)",
    4: "Rp1 is not a perigee at that energy (E1 < -1/(2 Rp1))",
}


def _deg(x):
    return np.degrees(x)


def _wrap_deg(x):
    """Angle in degrees wrapped into (-180, 180]."""
    return 180.0 - np.mod(180.0 - x, 360.0)


def _initial(E1, Rp1, R):
    """Initial state at the correction point and a validity code (0 = valid).

    Returns V1, H1, u1, w1, alpha_1, code. Eqs. 5-8: V1^2 = E1 + 1/R, H1^2 = Rp1^2 E1 + Rp1,
    w1^2 = V1^2 - (H1/R)^2 = (R - Rp1)(E1 (R + Rp1) + 1)/R^2.
    """
    with np.errstate(invalid="ignore", divide="ignore"):
        code = np.zeros(np.shape(R), dtype=int)
        bad = ~np.isfinite(E1) | ~np.isfinite(Rp1) | ~np.isfinite(R) | (R <= 0) | (Rp1 < 0)
        code = np.where(bad, 1, code)
        code = np.where((code == 0) & (R < Rp1), 2, code)
        w1sq = (R - Rp1) * (E1 * (R + Rp1) + 1.0) / R**2
        code = np.where((code == 0) & ((w1sq < 0) | (E1 * R + 1.0 <= 0)), 3, code)
        code = np.where((code == 0) & (Rp1 > 0) & (E1 < -0.5 / np.where(Rp1 > 0, Rp1, 1.0)),
                        4, code)
        ok = code == 0
        E1 = np.where(ok, E1, 0.0)
        Rp1 = np.where(ok, Rp1, 1.0)
        R = np.where(ok, R, 2.0)
        V1 = np.sqrt(E1 + 1.0 / R)
        H1 = np.sqrt(Rp1**2 * E1 + Rp1)
        u1 = H1 / R
        w1 = np.sqrt(np.maximum((R - Rp1) * (E1 * (R + Rp1) + 1.0), 0.0)) / R
        alpha_1 = np.arctan2(w1, u1)
    return E1, Rp1, R, V1, H1, u1, w1, alpha_1, code


def _target_point(R, t, sign):
    """A point (u, w) of the target conic and its derivative d(u, w)/dt.

    R > 1: u = sign p cosh t, w = q sinh t (t >= 0); R < 1: u = sign p cos t, w = q sin t
    (0 <= t <= pi/2); p = 1/sqrt(R (R + 1)) (the horizontal speed at the apsis point),
    q = sqrt(|R - 1| / R).
    """
    p = 1.0 / np.sqrt(R * (R + 1.0))
    q = np.sqrt(np.abs(R - 1.0) / R)
    hyper = R > 1.0
    ch, sh = np.cosh(np.where(hyper, t, 0.0)), np.sinh(np.where(hyper, t, 0.0))
    c, s = np.cos(t), np.sin(t)
    u = sign * p * np.where(hyper, ch, c)
    w = q * np.where(hyper, sh, s)
    du = sign * p * np.where(hyper, sh, -s)
    dw = q * np.where(hyper, ch, c)
    return u, w, du, dw


def _branch_optimum(R, u1, w1, V1, sign):
    """The nearest point of one branch of the target conic to (u1, w1): t, u, w.

    A global search on a grid of the branch parameter, then the exact stationary point of
    |V2 - V1|^2 (the root of its derivative, i.e. Eq. 13) in the grid cell around the best
    sample; a minimum on the end w = 0 of the branch stays there.
    """
    p = 1.0 / np.sqrt(R * (R + 1.0))
    q = np.sqrt(np.abs(R - 1.0) / R)
    # no optimum has |V2| above |V1| + (the impulse to the branch end point t = 0)
    v2_bound = V1 + np.hypot(sign * p - u1, w1) + p
    with np.errstate(divide="ignore", over="ignore"):
        t_max = np.where(R > 1.0, 1.02 * np.arcsinh(v2_bound / q) + 1e-3, 0.5 * np.pi)
    s = np.linspace(0.0, 1.0, _GRID)
    t_grid = t_max[..., None] * s
    ug, wg, _, _ = _target_point(R[..., None], t_grid, sign)
    f = (ug - u1[..., None]) ** 2 + (wg - w1[..., None]) ** 2
    i = np.argmin(np.where(np.isfinite(f), f, np.inf), axis=-1)
    lo = np.take_along_axis(t_grid, np.maximum(i - 1, 0)[..., None], -1)[..., 0]
    hi = np.take_along_axis(t_grid, np.minimum(i + 1, _GRID - 1)[..., None], -1)[..., 0]
    best = np.take_along_axis(t_grid, i[..., None], -1)[..., 0]

    def slope(t):
        u, w, du, dw = _target_point(R, t, sign)
        return (u - u1) * du + (w - w1) * dw

    t = find_root(slope, lo, hi)
    t = np.where(np.isfinite(t), t, best)
    u, w, _, _ = _target_point(R, t, sign)
    return t, u, w


def _impulse_angles(u1, w1, alpha_1, u2, w2):
    du, dw = u2 - u1, w2 - w1
    dV = np.hypot(du, dw)
    beta = _wrap_deg(_deg(np.arctan2(dw, du) - alpha_1))
    return dV, _deg(np.arctan2(w2, u2)), beta


@dataclass(frozen=True)
class ApproachMinimumImpulse(EngineResult):
    """Minimum corrective impulse (Eqs. 9-13) and both rotation branches.

    Attributes (normalised: speeds / v*, angles in degrees)
    ----------
    dV, alpha_2_deg, beta_deg : the minimum impulse, the corrected trajectory angle and the
        impulse angle from V1 (positive towards increasing alpha)
    V1, alpha_1_deg : the initial velocity at the correction point
    V2, E2, H2 : the corrected velocity, energy and angular momentum (H2 < 0 when the minimum
        reverses the sense of rotation)
    reverses_rotation : True when the rotation-reversing branch is the cheaper
    dV_prograde, alpha_2_prograde_deg, beta_prograde_deg : optimum keeping the rotation
    dV_retrograde, alpha_2_retrograde_deg, beta_retrograde_deg : optimum reversing it
    feasible, reason
    """

    dV: float | np.ndarray
    alpha_2_deg: float | np.ndarray
    beta_deg: float | np.ndarray
    V1: float | np.ndarray
    alpha_1_deg: float | np.ndarray
    V2: float | np.ndarray
    E2: float | np.ndarray
    H2: float | np.ndarray
    reverses_rotation: bool | np.ndarray
    dV_prograde: float | np.ndarray
    alpha_2_prograde_deg: float | np.ndarray
    beta_prograde_deg: float | np.ndarray
    dV_retrograde: float | np.ndarray
    alpha_2_retrograde_deg: float | np.ndarray
    beta_retrograde_deg: float | np.ndarray
    feasible: bool | np.ndarray
    reason: str


def approach_minimum_impulse(E1, Rp1, R):
    """Minimum impulse that moves the perigee of an approach trajectory to R_p2 = 1 (Eqs. 9-13).

    E1  : initial energy, (v_inf / v*)^2 for a hyperbola [-]
    Rp1 : initial perigee / target perigee [-]
    R   : radius of the correction / target perigee [-]

    Eq. 12 gives the corrected speed for each trajectory angle, V2^2 = (R - 1) / (R (R^2
    cos^2 alpha_2 - 1)); Eq. 13 is the stationarity condition of |V2 - V1| along it. Both are
    solved together exactly (a global search on each rotation branch, then the root of the
    derivative) instead of the report's fixed-point iteration. The correction at the perigee
    (R = Rp1, Appendix A, solutions A and B) is included; see also
    :func:`approach_perigee_correction`.

    >>> m = approach_minimum_impulse(0.0, 5.0, 50.0)   # Fig. 2(a)
    >>> round(m.dV, 4), round(m.alpha_2_deg, 2), round(m.dV_retrograde, 4)
    (0.0247, 81.53, 0.0647)
    """
    (E1, Rp1, R), scalar = as_arrays(E1, Rp1, R)
    E1, Rp1, R, V1, H1, u1, w1, alpha_1, code = _initial(E1, Rp1, R)
    at_one = R == 1.0
    Rs = np.where(at_one, 2.0, R)  # R = 1 is handled in closed form below
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        _, up, wp = _branch_optimum(Rs, u1, w1, V1, 1.0)
        _, ur, wr = _branch_optimum(Rs, u1, w1, V1, -1.0)
        # R = 1: the corrected velocity must be horizontal, any speed: cancel w1
        up = np.where(at_one, u1, up)
        wp = np.where(at_one, 0.0, wp)
        ur = np.where(at_one, np.nan, ur)
        wr = np.where(at_one, np.nan, wr)
        dVp, a2p, bp = _impulse_angles(u1, w1, alpha_1, up, wp)
        dVr, a2r, br = _impulse_angles(u1, w1, alpha_1, ur, wr)
    rev = dVr < dVp
    u2 = np.where(rev, ur, up)
    w2 = np.where(rev, wr, wp)
    V2 = np.hypot(u2, w2)
    feasible = code == 0
    nan = np.where(feasible, 1.0, np.nan)
    values = dict(
        dV=np.where(rev, dVr, dVp) * nan,
        alpha_2_deg=np.where(rev, a2r, a2p) * nan,
        beta_deg=np.where(rev, br, bp) * nan,
        V1=V1 * nan,
        alpha_1_deg=_deg(alpha_1) * nan,
        V2=V2 * nan,
        E2=(V2**2 - 1.0 / R) * nan,
        H2=R * u2 * nan,
        reverses_rotation=rev & feasible,
        dV_prograde=dVp * nan,
        alpha_2_prograde_deg=a2p * nan,
        beta_prograde_deg=bp * nan,
        dV_retrograde=dVr * nan,
        alpha_2_retrograde_deg=a2r * nan,
        beta_retrograde_deg=br * nan,
        feasible=feasible,
    )
    reason = describe_infeasible(feasible, code, _INITIAL_MESSAGES, scalar)
    return ApproachMinimumImpulse(**finish(scalar, values), reason=reason)


@dataclass(frozen=True)
class ApproachImpulseAtAngle(EngineResult):
    """The impulse that reaches R_p2 = 1 with a chosen trajectory angle (Eqs. 9, 10, 12).

    Attributes: dV, V2, E2, beta_deg (normalised, degrees), feasible, reason.
    """

    dV: float | np.ndarray
    V2: float | np.ndarray
    E2: float | np.ndarray
    beta_deg: float | np.ndarray
    feasible: bool | np.ndarray
    reason: str


def approach_impulse_at_angle(E1, Rp1, R, alpha_2_deg):
    """Impulse against the corrected trajectory angle alpha_2 (Fig. 2; Eqs. 9, 10, 12).

    alpha_2_deg : corrected trajectory angle [deg]: 0-90 keeps the sense of rotation,
        90-180 reverses it (both approaching the planet)

    Eq. 12 has no real speed where R^2 cos^2 alpha_2 < 1 (R > 1): the band around 90 deg
    (88.85 < alpha_2 < 91.15 deg for R = 50).

    >>> round(approach_impulse_at_angle(0.0, 5.0, 50.0, 81.53).dV, 4)
    0.0247
    """
    (E1, Rp1, R, a2), scalar = as_arrays(E1, Rp1, R, alpha_2_deg)
    E1, Rp1, R, V1, H1, u1, w1, alpha_1, code = _initial(E1, Rp1, R)
    a2r = np.radians(a2)
    with np.errstate(invalid="ignore", divide="ignore"):
        V2sq = (R - 1.0) / (R * (R**2 * np.cos(a2r) ** 2 - 1.0))
        code = np.where((code == 0) & ~(np.isfinite(V2sq) & (V2sq > 0)), 5, code)
        V2 = np.sqrt(np.where(code == 0, V2sq, np.nan))
        dV, _, beta = _impulse_angles(u1, w1, alpha_1, V2 * np.cos(a2r), V2 * np.sin(a2r))
    feasible = code == 0
    nan = np.where(feasible, 1.0, np.nan)
    messages = dict(_INITIAL_MESSAGES)
    messages[5] = "no real speed reaches R_p2 = 1 at this trajectory angle (Eq. 12)"
    values = dict(dV=dV * nan, V2=V2 * nan, E2=(V2**2 - 1.0 / R) * nan, beta_deg=beta * nan,
                  feasible=feasible)
    reason = describe_infeasible(feasible, code, messages, scalar)
    return ApproachImpulseAtAngle(**finish(scalar, values), reason=reason)


@dataclass(frozen=True)
class ApproachImpulse(EngineResult):
    """An impulse in a prescribed direction (Eqs. 15-18) beside the minimum.

    Attributes (normalised, degrees)
    ----------
    dV : the impulse
    alpha_2_deg, V2, E2 : the corrected trajectory at the correction point
    dV_min : the minimum impulse (Eqs. 12-13)
    excess : dV - dV_min
    excess_fraction : dV / dV_min - 1 (NaN when dV_min = 0)
    direction : the direction asked for
    feasible, reason
    """

    dV: float | np.ndarray
    alpha_2_deg: float | np.ndarray
    V2: float | np.ndarray
    E2: float | np.ndarray
    dV_min: float | np.ndarray
    excess: float | np.ndarray
    excess_fraction: float | np.ndarray
    direction: str
    feasible: bool | np.ndarray
    reason: str


_DIRECTION_MESSAGES = {
    10: "tangential thrust cannot reach R_p2 = 1 here (condition B2)",
    11: "radial thrust cannot reach R_p2 = 1 here (condition B9)",
    12: "circumferential thrust cannot reach R_p2 = 1 here (condition B12)",
    13: "a zero-energy-change impulse needs R > 1 and E1 > -1 (condition B14)",
}


def approach_impulse(E1, Rp1, R, direction):
    """Corrective impulse along a prescribed direction (Eqs. 15-18, Appendix B).

    E1, Rp1, R : as :func:`approach_minimum_impulse` [-]
    direction : "tangential" (along V1, Eq. 15), "radial" (angular momentum kept, Eq. 16),
        "circumferential" (radial velocity kept, Eq. 17), "zero-energy" (speed kept, Eq. 18),
        or "minimum"

    Where a direction cannot reach the target perigee the result is NaN with ``feasible``
    False: tangential (B2), radial (B9; for R < 1 its inequality reverses), circumferential
    (B12), zero-energy change (B14: R > 1).

    >>> round(approach_impulse(0.0, 10.0, 100.0, "circumferential").dV, 5)
    0.02163
    >>> approach_impulse(0.0, 0.5, 100.0, "radial").feasible
    False
    """
    if direction not in APPROACH_DIRECTIONS:
        raise ValueError(
            f"unknown direction {direction!r}; choose one of {', '.join(APPROACH_DIRECTIONS)}"
        )
    (E1, Rp1, R), scalar = as_arrays(E1, Rp1, R)
    minimum = approach_minimum_impulse(E1, Rp1, R)
    dV_min = np.asarray(minimum.dV, dtype=float)
    E1, Rp1, R, V1, H1, u1, w1, alpha_1, code = _initial(E1, Rp1, R)
    with np.errstate(invalid="ignore", divide="ignore"):
        if direction == "minimum":
            u2 = np.asarray(minimum.H2, dtype=float) / R
            V2 = np.asarray(minimum.V2, dtype=float)
            w2 = np.sqrt(np.maximum(V2**2 - u2**2, 0.0))
            bad = np.zeros(np.shape(R), dtype=bool)
        elif direction == "tangential":  # Eq. 15: alpha_2 = alpha_1, H2/H1 = V2/V1
            V2sq = (E1 * R + 1.0) * (R - 1.0) / (E1 * R**2 * (Rp1**2 - 1.0) + R * (R * Rp1 - 1.0))
            bad = ~(V2sq > 0) | ~np.isfinite(V2sq)
            V2 = np.sqrt(np.where(bad, np.nan, V2sq))
            u2, w2 = V2 * np.cos(alpha_1), V2 * np.sin(alpha_1)
            bad = bad | (code == 0) & ~np.isfinite(V2)
            bad_code = 10
        elif direction == "radial":  # Eq. 16: H2 = H1, E2 = Rp1^2 E1 + Rp1 - 1 (B7)
            w2sq = (E1 * Rp1**2 * (R**2 - 1.0) + R**2 * (Rp1 - 1.0) + (R - Rp1)) / R**2
            bad = ~(w2sq >= 0)
            u2, w2 = u1, np.sqrt(np.where(bad, np.nan, w2sq))
            bad_code = 11
        elif direction == "circumferential":  # Eq. 17: w2 = w1, H2 from the target conic
            H2sq = (E1 * (R**2 - Rp1**2) + (R**2 - Rp1)) / (R**2 - 1.0)
            bad = ~(H2sq >= 0) | ~np.isfinite(H2sq)
            u2, w2 = np.sqrt(np.where(bad, np.nan, H2sq)) / R, w1
            bad_code = 12
        else:  # zero-energy, Eq. 18: V2 = V1, cos alpha_2 from Eq. 8 with Rp = 1
            cos2 = (E1 + 1.0) / (R**2 * E1 + R)
            bad = ~((cos2 >= 0) & (cos2 <= 1)) | (E1 <= -1.0)
            a2 = np.arccos(np.sqrt(np.where(bad, np.nan, cos2)))
            u2, w2 = V1 * np.cos(a2), V1 * np.sin(a2)
            bad_code = 13
        if direction != "minimum":
            code = np.where((code == 0) & bad, bad_code, code)
        dV = np.hypot(u2 - u1, w2 - w1)
        V2 = np.hypot(u2, w2)
        alpha_2 = _deg(np.arctan2(w2, u2))
        feasible = code == 0
        nan = np.where(feasible, 1.0, np.nan)
        dV = dV * nan
        excess_fraction = np.where(dV_min > 0, dV / dV_min - 1.0, np.nan)
    messages = {**_INITIAL_MESSAGES, **_DIRECTION_MESSAGES}
    values = dict(
        dV=dV,
        alpha_2_deg=alpha_2 * nan,
        V2=V2 * nan,
        E2=(V2**2 - 1.0 / R) * nan,
        dV_min=dV_min,
        excess=dV - dV_min,
        excess_fraction=excess_fraction,
        feasible=feasible,
    )
    reason = describe_infeasible(feasible, code, messages, scalar)
    return ApproachImpulse(**finish(scalar, values), direction=direction, reason=reason)


@dataclass(frozen=True)
class PerigeeCorrection(EngineResult):
    """Correction applied at the initial perigee, R = Rp1 (Appendix A).

    Attributes (normalised, degrees)
    ----------
    dV, alpha_2_deg : the minimum of the two solutions
    solution_b : True when solution B (alpha_2 != 0) is the minimum
    dV_A : solution A, circumferential (alpha_2 = 0), Eq. A2
    b_exists : whether solution B is real (condition A5)
    dV_B, alpha_2_B_deg : solution B, Eqs. A4 and A10 (NaN where it does not exist)
    feasible, reason
    """

    dV: float | np.ndarray
    alpha_2_deg: float | np.ndarray
    solution_b: bool | np.ndarray
    dV_A: float | np.ndarray
    b_exists: bool | np.ndarray
    dV_B: float | np.ndarray
    alpha_2_B_deg: float | np.ndarray
    feasible: bool | np.ndarray
    reason: str


def approach_perigee_correction(E1, R):
    """Minimum impulse when the correction is made at the initial perigee (Appendix A).

    E1 : initial energy [-]
    R  : radius of the correction = initial perigee Rp1, against the target perigee [-]

    Solution A keeps the velocity horizontal, dV = |V1 - 1/sqrt(R (R + 1))| (A2). Solution B
    has V2 cos alpha_2 = V1 / R^2 (A3), cos^2 alpha_2 = (E1 R + 1)/(R^2 (-R^3 + R^2 + E1 R +
    1)) (A4), real only where 0 <= cos^2 alpha_2 <= 1 (A5; for E1 = 0: 1 < R < 1.2207), and
    then dV^2 = E1 (1 - 1/R^2) + (2 - 1/R^2)/R - 1 (A10), below solution A.

    >>> p = approach_perigee_correction(0.0, 1.1)
    >>> bool(p.solution_b), round(p.alpha_2_deg, 2), round(p.dV_A / p.dV_B - 1.0, 4)
    (True, 14.15, 0.1428)
    """
    (E1, R), scalar = as_arrays(E1, R)
    E1, _, R, V1, H1, u1, w1, alpha_1, code = _initial(E1, R, R)
    with np.errstate(invalid="ignore", divide="ignore"):
        dV_A = np.abs(V1 - 1.0 / np.sqrt(R * (R + 1.0)))
        cos2 = (E1 * R + 1.0) / (R**2 * (-(R**3) + R**2 + E1 * R + 1.0))
        b_exists = (cos2 >= 0) & (cos2 < 1) & (R != 1.0) & (code == 0)
        dVBsq = E1 * (1.0 - 1.0 / R**2) + (2.0 - 1.0 / R**2) / R - 1.0
        dV_B = np.where(b_exists, np.sqrt(np.maximum(dVBsq, 0.0)), np.nan)
        a2B = np.where(b_exists, _deg(np.arccos(np.sqrt(np.where(b_exists, cos2, 1.0)))), np.nan)
    use_b = b_exists & (dV_B < dV_A)
    feasible = code == 0
    nan = np.where(feasible, 1.0, np.nan)
    values = dict(
        dV=np.where(use_b, dV_B, dV_A) * nan,
        alpha_2_deg=np.where(use_b, a2B, 0.0) * nan,
        solution_b=use_b,
        dV_A=dV_A * nan,
        b_exists=b_exists,
        dV_B=dV_B,
        alpha_2_B_deg=a2B,
        feasible=feasible,
    )
    reason = describe_infeasible(feasible, code, _INITIAL_MESSAGES, scalar)
    return PerigeeCorrection(**finish(scalar, values), reason=reason)


def perigee_correction_solution_b_limit(E1):
    """Upper end of the range 1 < R < R_B where Appendix A's solution B exists [-].

    R_B is the smaller of the positive root of R^3 - R^2 - E1 R - 1 = 0 (A6) and the root
    above 1 of R^4 - E1 R^2 - (1 + E1) R - 1 = 0 (A7 divided by its factor R - 1).

    >>> round(perigee_correction_solution_b_limit(0.0), 4)
    1.2207
    """
    (E1,), scalar = as_arrays(E1)

    def a6(x):
        return x**3 - x**2 - E1 * x - 1.0

    def a7(x):
        return x**4 - E1 * x**2 - (1.0 + E1) * x - 1.0

    hi = 3.0 + 2.0 * np.abs(E1)
    r6 = find_root(a6, 1.0, hi)
    r7 = find_root(a7, 1.0, hi)
    return plain(np.fmin(r6, r7)) if scalar else np.fmin(r6, r7)


@dataclass(frozen=True)
class CircularOrbitEntry(EngineResult):
    """Two ways from the approach trajectory into the circular orbit at R = 1 (Eqs. 19-20).

    Attributes (normalised)
    ----------
    perigee_intersection_dV : Eq. 19, dV_min + |sqrt(E2 + 1) - 1/sqrt(2)|
    perigee_intersection_dV_I, perigee_intersection_dV_II, E2
    transfer_ellipse_dV : Eq. 20 (no correction; two impulses at Rp1 and at R = 1)
    transfer_ellipse_dV_I, transfer_ellipse_dV_II
    perigee_intersection_better : True when Eq. 19 is the smaller
    saving_fraction : 1 - perigee_intersection_dV / transfer_ellipse_dV
    feasible, reason
    """

    perigee_intersection_dV: float | np.ndarray
    perigee_intersection_dV_I: float | np.ndarray
    perigee_intersection_dV_II: float | np.ndarray
    E2: float | np.ndarray
    transfer_ellipse_dV: float | np.ndarray
    transfer_ellipse_dV_I: float | np.ndarray
    transfer_ellipse_dV_II: float | np.ndarray
    perigee_intersection_better: bool | np.ndarray
    saving_fraction: float | np.ndarray
    feasible: bool | np.ndarray
    reason: str


def circular_orbit_entry(E1, Rp1, R, surface_radius=0.0):
    """Impulses into the circular orbit of radius r_p2 (Eqs. 19-20, Appendix C).

    E1, Rp1, R : as :func:`approach_minimum_impulse` [-]
    surface_radius : planet radius / r_p2 [-]; the transfer ellipse needs Rp1 above it

    Perigee intersection: the minimum correction at R, then the circular speed 1/sqrt(2)
    at the new perigee. Transfer ellipse: at Rp1 onto the ellipse of semi-major axis
    (Rp1 + 1)/2 (energy -1/(Rp1 + 1)), then circular speed at R = 1.

    >>> c = circular_orbit_entry(0.0, 1.0, 10.0)     # on course: both 1 - 1/sqrt(2)
    >>> round(c.perigee_intersection_dV, 4), round(c.transfer_ellipse_dV, 4)
    (0.2929, 0.2929)
    """
    (E1, Rp1, R, surface), scalar = as_arrays(E1, Rp1, R, surface_radius)
    m = approach_minimum_impulse(E1, Rp1, R)
    dV_I = np.asarray(m.dV, dtype=float)
    E2 = np.asarray(m.E2, dtype=float)
    _, _, _, _, _, _, _, _, code = _initial(E1, Rp1, R)
    with np.errstate(invalid="ignore", divide="ignore"):
        dV_II = np.abs(np.sqrt(E2 + 1.0) - np.sqrt(0.5))
        te_I = np.abs(np.sqrt(E1 + 1.0 / Rp1) - 1.0 / np.sqrt(Rp1 * (Rp1 + 1.0)))
        te_II = np.abs(np.sqrt(Rp1 / (Rp1 + 1.0)) - np.sqrt(0.5))
    code = np.where((code == 0) & ~(Rp1 > surface), 5, code)
    feasible = code == 0
    nan = np.where(feasible, 1.0, np.nan)
    pi_dV = dV_I + dV_II
    te_dV = (te_I + te_II) * nan
    messages = dict(_INITIAL_MESSAGES)
    messages[5] = "the initial trajectory hits the planet (Rp1 below the surface)"
    values = dict(
        perigee_intersection_dV=pi_dV * nan,
        perigee_intersection_dV_I=dV_I * nan,
        perigee_intersection_dV_II=dV_II * nan,
        E2=E2 * nan,
        transfer_ellipse_dV=te_dV,
        transfer_ellipse_dV_I=te_I * nan,
        transfer_ellipse_dV_II=te_II * nan,
        perigee_intersection_better=feasible & (pi_dV < te_dV),
        saving_fraction=1.0 - pi_dV / te_dV,
        feasible=feasible,
    )
    reason = describe_infeasible(feasible, code, messages, scalar)
    return CircularOrbitEntry(**finish(scalar, values), reason=reason)


@dataclass(frozen=True)
class MissDistanceCoefficients(EngineResult):
    """Perigee errors of a circumferential correction (Eqs. 21-27).

    Attributes (normalised; lengths / r_p2, speeds / v*)
    ----------
    dRp_ddV : d R_p2 / d(dV), error of the impulse magnitude (Eq. 26)
    dRp_dbeta : d R_p2 / d beta per radian, alignment error (Eq. 27); beta positive turning
        the impulse in the sense alpha increases (the report counts it the other way)
    dRp_dbeta_deg : the same per degree
    dV, E2 : the circumferential impulse (Eq. 17) and the corrected energy
    feasible, reason
    """

    dRp_ddV: float | np.ndarray
    dRp_dbeta: float | np.ndarray
    dRp_dbeta_deg: float | np.ndarray
    dV: float | np.ndarray
    E2: float | np.ndarray
    feasible: bool | np.ndarray
    reason: str


def miss_distance_coefficients(E1, Rp1, R):
    """Miss-distance coefficients of a circumferential correction (Eqs. 21-27).

    E1, Rp1, R : as :func:`approach_minimum_impulse` [-]

    From H2^2 = Rp2^2 E2 + Rp2 at Rp2 = 1: dRp2 = (2 H2 dH2 - dE2)/(2 E2 + 1), with
    H2 = R u2 and E2 = u2^2 + w2^2 - 1/R. For the circumferential impulse (direction s = +-1
    along the horizontal): dRp2/d(dV) = 2 s (R^2 - 1) u2 / (2 E2 + 1) (Eq. 26, minus when
    Rp1 > 1) and dRp2/dbeta = -2 s dV w1 / (2 E2 + 1) (Eq. 27 with the opposite sign of beta).
    2 E2 + 1 = (2 E1 (R^2 - Rp1^2) + R^2 - 2 Rp1 + 1)/(R^2 - 1).

    >>> c = miss_distance_coefficients(0.0, 5.0, 50.0)
    >>> round(c.dRp_ddV, 1), round(c.dRp_dbeta_deg, 6)
    (-100.2, 0.000116)
    """
    (E1, Rp1, R), scalar = as_arrays(E1, Rp1, R)
    circ = approach_impulse(E1, Rp1, R, "circumferential")
    E1, Rp1, R, V1, H1, u1, w1, alpha_1, code = _initial(E1, Rp1, R)
    ok = np.asarray(circ.feasible)
    code = np.where((code == 0) & ~ok, 12, code)
    with np.errstate(invalid="ignore", divide="ignore"):
        H2sq = (E1 * (R**2 - Rp1**2) + (R**2 - Rp1)) / (R**2 - 1.0)
        u2 = np.sqrt(H2sq) / R
        s = np.sign(u2 - u1)
        dV = np.abs(u2 - u1)
        two_e2_plus_1 = 2.0 * H2sq - 1.0
        dRp_ddV = 2.0 * s * (R**2 - 1.0) * u2 / two_e2_plus_1
        dRp_dbeta = -2.0 * s * dV * w1 / two_e2_plus_1
    feasible = code == 0
    nan = np.where(feasible, 1.0, np.nan)
    values = dict(
        dRp_ddV=dRp_ddV * nan,
        dRp_dbeta=dRp_dbeta * nan,
        dRp_dbeta_deg=np.radians(dRp_dbeta) * nan,
        dV=dV * nan,
        E2=(H2sq - 1.0) * nan,
        feasible=feasible,
    )
    messages = {**_INITIAL_MESSAGES, **_DIRECTION_MESSAGES}
    reason = describe_infeasible(feasible, code, messages, scalar)
    return MissDistanceCoefficients(**finish(scalar, values), reason=reason)


@dataclass(frozen=True)
class EntryAngle(EngineResult):
    """Trajectory angle at the entry radius (Eq. 8). alpha_deg [deg], feasible, reason."""

    alpha_deg: float | np.ndarray
    feasible: bool | np.ndarray
    reason: str


def entry_angle(E, Rp, R_entry):
    """Entry angle: the trajectory angle where the path crosses R_entry (Eq. 8).

    E       : trajectory energy (normalised as everywhere here) [-]
    Rp      : its perigee [any length unit]
    R_entry : radius of the top of the atmosphere [same unit]

    cos alpha_i = sqrt((Rp^2 E + Rp)/(R_entry^2 E + R_entry)); for a parabola
    sqrt(Rp / R_entry). A perigee above R_entry never enters (NaN, feasible False).

    >>> round(entry_angle(0.0, 4040.0, 4050.0).alpha_deg, 2)   # the report's Earth example
    2.85
    """
    (E, Rp, Re), scalar = as_arrays(E, Rp, R_entry)
    with np.errstate(invalid="ignore", divide="ignore"):
        cos2 = (Rp**2 * E + Rp) / (Re**2 * E + Re)
        code = np.where(~(Rp > 0) | ~(Re > 0), 1, np.where(~(cos2 <= 1.0) | ~(cos2 >= 0), 2, 0))
        alpha = _deg(np.arccos(np.sqrt(np.where(code == 0, cos2, np.nan))))
    feasible = code == 0
    messages = {1: "radii must be positive", 2: "the trajectory does not reach R_entry (no entry)"}
    reason = describe_infeasible(feasible, code, messages, scalar)
    return EntryAngle(**finish(scalar, dict(alpha_deg=alpha, feasible=feasible)), reason=reason)


def _perigee(H, E):
    """Perigee from H^2 = Rp^2 E + Rp (Eq. 7), in the stable form 2 H^2/(1 + sqrt(1 + 4 E H^2))."""
    return 2.0 * H**2 / (1.0 + np.sqrt(1.0 + 4.0 * E * H**2))


@dataclass(frozen=True)
class ApproachEntry(EngineResult):
    """Atmospheric entry after an imperfect circumferential correction (Eqs. 8, 21-27, Fig. 9).

    Attributes (normalised, degrees)
    ----------
    alpha_deg : entry angle with the errors, from the exact perturbed orbit
    alpha_linear_deg : the same from the linear miss distance (Eqs. 26-27) at energy E2
    alpha_on_course_deg : entry angle of the exact correction
    Rp2, Rp2_linear : the perigee reached, exactly and to first order
    nonentry_dV_error : the magnitude error that lifts the perigee to R_entry (linear)
    nonentry_beta_error_deg : the alignment error that does (linear)
    nonentry_dV_error_exact : the magnitude error that does, exactly
    nonentry_beta_error_exact_plus_deg, nonentry_beta_error_exact_minus_deg : the alignment
        errors either side that do, exactly (NaN where none does)
    feasible, reason : feasible False when the perturbed orbit misses the atmosphere
    """

    alpha_deg: float | np.ndarray
    alpha_linear_deg: float | np.ndarray
    alpha_on_course_deg: float | np.ndarray
    Rp2: float | np.ndarray
    Rp2_linear: float | np.ndarray
    nonentry_dV_error: float | np.ndarray
    nonentry_beta_error_deg: float | np.ndarray
    nonentry_dV_error_exact: float | np.ndarray
    nonentry_beta_error_exact_plus_deg: float | np.ndarray
    nonentry_beta_error_exact_minus_deg: float | np.ndarray
    feasible: bool | np.ndarray
    reason: str


def approach_entry_angle(E1, Rp1, R, R_entry, dV_error=0.0, beta_error_deg=0.0):
    """Entry angle after a circumferential correction with cutoff errors (Fig. 9).

    E1, Rp1, R : as :func:`approach_minimum_impulse` [-]
    R_entry : radius of the top of the atmosphere / target perigee [-] (>= 1)
    dV_error : error of the impulse magnitude [-] (speed / v*)
    beta_error_deg : alignment error [deg], positive turning the impulse in the sense alpha
        increases (the opposite of the report's sign)

    The perturbed orbit is computed exactly (the impulse vector with its errors, then the
    perigee from Eq. 7) beside the report's first-order miss distance (Eqs. 26-27). The
    alignment coefficient is first order only for a fraction of a degree: the loss of the
    horizontal component, (1 - cos beta) dV, raises the perigee at second order and soon
    dominates. The report's example: Earth, parabolic, Rp1 = 5, R = 50, target perigee
    4040 mi, entry at 4050 mi: on course 2.85 deg (printed 2.86); no entry (linear) below
    -0.88 ft/s or beyond 21.3 deg of misalignment; exactly, beyond +2.41 / -2.72 deg.

    >>> e = approach_entry_angle(0.0, 5.0, 50.0, 4050.0 / 4040.0)
    >>> round(e.alpha_on_course_deg, 2), round(e.nonentry_beta_error_deg, 1)
    (2.85, 21.3)
    >>> round(e.nonentry_beta_error_exact_plus_deg, 2)
    2.41
    >>> round(e.nonentry_beta_error_exact_minus_deg, 2)
    -2.72
    """
    (E1, Rp1, R, Re, err, berr), scalar = as_arrays(E1, Rp1, R, R_entry, dV_error,
                                                     beta_error_deg)
    coeff = miss_distance_coefficients(E1, Rp1, R)
    E1, Rp1, R, V1, H1, u1, w1, alpha_1, code = _initial(E1, Rp1, R)
    code = np.where((code == 0) & ~np.asarray(coeff.feasible), 12, code)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        c_dv = np.asarray(coeff.dRp_ddV, dtype=float)
        c_b = np.asarray(coeff.dRp_dbeta, dtype=float)
        dV = np.asarray(coeff.dV, dtype=float)
        E2 = np.asarray(coeff.E2, dtype=float)
        psi0 = np.where(c_dv > 0, 0.0, np.pi)  # prograde when the perigee must rise

        def perturbed(err, beta):
            """Exact perigee and energy with the errors (beta in radians)."""
            u2 = u1 + (dV + err) * np.cos(psi0 + beta)
            w2 = w1 + (dV + err) * np.sin(psi0 + beta)
            E = u2**2 + w2**2 - 1.0 / R
            return _perigee(R * u2, E), E

        rp_exact, E = perturbed(err, np.radians(berr))
        rp_lin = 1.0 + c_dv * err + c_b * np.radians(berr)

        def angle(E, rp):
            cos2 = (rp**2 * E + rp) / (Re**2 * E + Re)
            return _deg(np.arccos(np.sqrt(np.where((cos2 >= 0) & (cos2 <= 1), cos2, np.nan))))

        def miss(err, beta):
            return perturbed(err, beta)[0] - Re

        span = 10.0 * (dV + V1)
        err_lim = np.where(c_dv < 0, find_root(lambda x: miss(x, 0.0), -dV, 0.0),
                           find_root(lambda x: miss(x, 0.0), 0.0, span))
        b_plus = find_root(lambda b: miss(0.0, b), 0.0, np.pi)
        b_minus = find_root(lambda b: miss(0.0, b), -np.pi, 0.0)
        alpha = angle(E, rp_exact)
        code = np.where((code == 0) & ~(Re >= 1.0), 20, code)
        code = np.where((code == 0) & ~np.isfinite(alpha), 21, code)
    feasible = code == 0
    ok = np.where(np.isin(code, [0, 21]), 1.0, np.nan)
    messages = {**_INITIAL_MESSAGES, **_DIRECTION_MESSAGES,
                20: "R_entry must be at least the target perigee (R_entry >= 1)",
                21: "the perturbed trajectory misses the atmosphere (perigee above R_entry)"}
    values = dict(
        alpha_deg=alpha * ok,
        alpha_linear_deg=angle(E2, rp_lin) * ok,
        alpha_on_course_deg=angle(E2, np.ones_like(E2)) * ok,
        Rp2=rp_exact * ok,
        Rp2_linear=rp_lin * ok,
        nonentry_dV_error=(Re - 1.0) / c_dv * ok,
        nonentry_beta_error_deg=(Re - 1.0) / np.radians(c_b) * ok,
        nonentry_dV_error_exact=err_lim * ok,
        nonentry_beta_error_exact_plus_deg=_deg(b_plus) * ok,
        nonentry_beta_error_exact_minus_deg=_deg(b_minus) * ok,
        feasible=feasible,
    )
    reason = describe_infeasible(feasible, code, messages, scalar)
    return ApproachEntry(**finish(scalar, values), reason=reason)


@dataclass(frozen=True)
class ApproachConditions(EngineResult):
    """Normalised approach conditions from dimensional ones (Eq. 4).

    Attributes: E1, Rp1, R [-]; escape_speed [km/s] (v* at the target perigee);
    circular_speed [km/s] there; feasible, reason.
    """

    E1: float | np.ndarray
    Rp1: float | np.ndarray
    R: float | np.ndarray
    escape_speed: float | np.ndarray
    circular_speed: float | np.ndarray
    feasible: bool | np.ndarray
    reason: str


def approach_conditions(mu, target_perigee_radius, v_inf, initial_perigee_radius, radius):
    """Normalise a dimensional approach (Eq. 4): E1 = (v_inf/v*)^2, Rp1 = rp1/rp2, R = r/rp2.

    mu : planet gravitational parameter [km^3/s^2]
    target_perigee_radius : r_p2 [km]
    v_inf : hyperbolic excess speed [km/s]
    initial_perigee_radius : r_p1 [km]
    radius : radius r of the correction [km]

    >>> c = approach_conditions(398600.4418, 7000.0, 3.0, 14000.0, 700000.0)
    >>> round(c.E1, 4), c.Rp1, c.R, round(c.escape_speed, 4)
    (0.079, 2.0, 100.0, 10.6717)
    """
    (mu, rp2, v_inf, rp1, r), scalar = as_arrays(
        mu, target_perigee_radius, v_inf, initial_perigee_radius, radius
    )
    code = np.where(~(mu > 0) | ~(rp2 > 0) | ~(rp1 >= 0) | ~(r > 0) | ~np.isfinite(v_inf), 1, 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        v_star = np.sqrt(2.0 * mu / rp2)
    feasible = code == 0
    nan = np.where(feasible, 1.0, np.nan)
    values = dict(
        E1=(v_inf / v_star) ** 2 * nan,
        Rp1=rp1 / rp2 * nan,
        R=r / rp2 * nan,
        escape_speed=v_star * nan,
        circular_speed=v_star / np.sqrt(2.0) * nan,
        feasible=feasible,
    )
    messages = {1: "mu and radii must be positive and v_inf finite"}
    reason = describe_infeasible(feasible, code, messages, scalar)
    return ApproachConditions(**finish(scalar, values), reason=reason)
