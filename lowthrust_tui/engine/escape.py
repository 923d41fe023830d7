"""Low-thrust escape spirals (Auelmann & Lane, NAS8-20150, 1966); capture guidance is in
:mod:`.capture`, the equations of motion both integrate in :mod:`._polar`.

Normalised units throughout (Section 3.1): radius rho = r/r0 and speed v = V/sqrt(mu/r0)
on the circular orbit r0 (the initial orbit for escape, the desired final orbit for capture),
time tau = t sqrt(mu/r0^3) (radians of the circular orbit), thrust acceleration
alpha = f r0^2/mu (thrust over the gravity of the circular orbit), energy
E = v^2/2 - 1/rho (-1/2 on the circular orbit, 0 at escape/capture), angular momentum
k = rho v sin(phi). The velocity heading phi is measured from the outward radial, the thrust
direction beta from the velocity and psi = phi - beta from the outward radial
(Eqs. 3-4 ... 3-7). alpha*tau is the characteristic velocity in units of the circular speed.

What is here:

* :func:`escape_spiral` - numerical integration of Eqs. (3-4)-(3-7) from the circular orbit
  to zero energy (the reference), tangential, circumferential or fixed-angle steering; below
  alpha = 2e-4 (thousands of revolutions) the secular spiral of :func:`slow_spiral` carries
  the orbit to alpha rho^2 = 2e-3 and the integration does only the last revolutions;
* the analytic approximations beside it: :func:`series_char_velocity` (Anthony/Benney/Lawden,
  Eqs. 3-16 ... 3-18), :func:`johnson_stumpf_char_velocity` (Eq. 3-33), :func:`zee_spiral`
  (Eqs. 3-50 ... 3-54), and :func:`escape_comparison` with their errors;
* :func:`escape_sensitivities` (Eqs. 4-1 ... 4-5, measured by finite differences),
  :func:`coast_time` (Eq. 4-6) and :func:`coast_corrected_escape` (the coast simulated);
* :func:`hohmann_char_velocity` (Eq. 2-9) and :func:`linear_constant_steering`
  (Eqs. 2-23 ... 2-26, corrected; see ``docs/escape.md``).

The integrations loop over the distinct scalar inputs and are cached (``functools.lru_cache``);
the closed forms broadcast over numpy arrays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache, partial

import numpy as np

from ._common import EngineResult, as_arrays, describe_infeasible, find_root, finish
from ._polar import ATOL, HALF_PI, RTOL, first_event, polar_rhs, trajectory_fields
from ._polar import energy as _energy

__all__ = [
    "STEERINGS",
    "EscapeSpiral",
    "escape_spiral",
    "SECULAR_ALPHA",
    "SECULAR_SWITCH",
    "SlowSpiral",
    "slow_spiral",
    "EscapeTrajectory",
    "escape_trajectory",
    "series_char_velocity",
    "johnson_stumpf_char_velocity",
    "ZeeSpiral",
    "zee_spiral",
    "EscapeComparison",
    "escape_comparison",
    "EscapeSensitivity",
    "escape_sensitivities",
    "coast_time",
    "CoastCorrection",
    "coast_corrected_escape",
    "hohmann_char_velocity",
    "LinearSolution",
    "linear_constant_steering",
]

#: escape steering programs: thrust along the velocity, perpendicular to the radius, or at a
#: fixed angle psi from the outward radial
STEERINGS = ("tangential", "circumferential", "fixed-angle")


def _check_steering(steering: str) -> str:
    if steering not in STEERINGS:
        raise ValueError(f"unknown steering {steering!r}; expected one of {', '.join(STEERINGS)}")
    return steering


def _psi_of(steering: str, psi_deg: float) -> float | None:
    """Fixed thrust angle from the radial [rad], or None for tangential thrust."""
    if steering == "tangential":
        return None
    if steering == "circumferential":
        return HALF_PI
    return math.radians(psi_deg)


def _polar_rhs(alpha: float, psi: float | None):
    """Eqs. (3-4)-(3-7) with tangential thrust (psi None, beta = 0) or the thrust at the
    fixed angle psi from the outward radial (beta = phi - psi)."""
    if psi is None:
        return polar_rhs(alpha, None)
    return polar_rhs(alpha, lambda _v, phi, _rho: phi - psi)


def _escape_event(_t, y):
    return 0.5 * y[0] ** 2 - 1.0 / y[2]


_escape_event.terminal = True
_escape_event.direction = 1.0

DECAY_RADIUS = 0.5  # [r0]: a spiral that falls this low has decayed (thrust against motion)
MAX_REVOLUTIONS = 3000.0  # give up (infeasible): 7x the tangential spiral at alpha = 1e-4


def _decay_event(_t, y):
    return y[2] - DECAY_RADIUS


_decay_event.terminal = True
_decay_event.direction = -1.0


def _revolutions_event(_t, y):
    return y[3] - 2.0 * math.pi * MAX_REVOLUTIONS


_revolutions_event.terminal = True
_revolutions_event.direction = 1.0


def _asymptote_deg(v, phi, rho, theta) -> float:
    """Direction of the escape asymptote Phi [deg, 0-360) of the parabola at E = 0.

    The asymptote points away from periapsis: Phi = argument of (-e_vec), where
    e_vec = v x h - r_hat (mu = 1).
    """
    vr, vt = v * math.cos(phi), v * math.sin(phi)
    k = rho * vt
    # components in the (r_hat, theta_hat) frame: v x h = (vt k, -vr k)
    er_r, er_t = vt * k - 1.0, -vr * k
    angle = theta + math.atan2(-er_t, -er_r)
    return math.degrees(angle) % 360.0


@lru_cache(maxsize=512)
def _escape_point(alpha: float, psi: float | None, max_char_velocity: float,
                  method: str = "integration"):
    """(tau, v, phi, rho, theta, asymptote_deg, code) at zero energy; code 0 = escaped.

    ``method`` "integration" integrates from the circular orbit; "secular" starts the
    integration at alpha rho^2 = SECULAR_SWITCH on the slow spiral (:func:`_secular_point`).
    """
    nan = math.nan
    if not (alpha > 0.0 and math.isfinite(alpha)):
        return (nan,) * 6 + (1,)
    if method == "secular":
        return _secular_point(alpha, psi, max_char_velocity)
    from scipy.integrate import solve_ivp

    tau_max = max_char_velocity / alpha
    sol = solve_ivp(
        _polar_rhs(alpha, psi),
        (0.0, tau_max),
        [1.0, HALF_PI, 1.0, 0.0],
        method="DOP853",
        rtol=RTOL,
        atol=ATOL,
        events=(_escape_event, _decay_event, _revolutions_event),
    )
    tau, y = first_event(sol)
    if tau is None:
        code = (3 if first_event(sol, 1)[0] is not None
                else 4 if first_event(sol, 2)[0] is not None else 2)
        return (nan,) * 6 + (code,)
    v, phi, rho, theta = y
    return (tau, v, phi, rho, theta, _asymptote_deg(v, phi, rho, theta), 0)


_ESCAPE_REASONS = {
    1: "the thrust acceleration alpha must be positive and finite",
    2: "no escape (zero energy not reached within the characteristic-velocity limit)",
    3: f"no escape: the orbit decays (radius below {DECAY_RADIUS:g} of the initial one)",
    4: f"no escape within {MAX_REVOLUTIONS:g} revolutions",
    5: "no escape: the thrust has no prograde component (psi outside 0 ... 180 deg), so a "
       "spiral this slow never gains the angular momentum to escape",
}


# --------------------------------------------------------------------------------------------
# the secular (slow) spiral: small alpha without thousands of integrated revolutions
# --------------------------------------------------------------------------------------------

#: below this alpha, ``method="auto"`` is "secular": the integration from the start costs
#: ~0.04/alpha revolutions (4000 at 1e-5, 4-15 s); at and above it, the integration
SECULAR_ALPHA = 2e-4
#: alpha rho^2 where the secular spiral hands over to the integration (tangential thrust:
#: ~20 revolutions before escape, the same integration for every alpha)
SECULAR_SWITCH = 2e-3
#: below this sin(psi) (almost radial thrust) the secular spiral is not used
_SECULAR_SIN_MIN = 0.1
_ORDER = 10  # terms of the power series in eps = alpha rho^2 (asymptotic; 1e-12 at 2e-3)


def _trunc(p) -> np.ndarray:
    p = np.asarray(p, dtype=float)[: _ORDER + 1]
    return np.pad(p, (0, _ORDER + 1 - p.size))


def _mul(a, b) -> np.ndarray:
    return _trunc(np.convolve(a, b))


def _times_eps(a) -> np.ndarray:
    return _trunc(np.concatenate([[0.0], a]))


def _derivative(a) -> np.ndarray:
    return _trunc(a[1:] * np.arange(1, a.size))


def _sqrt_one_minus(q) -> np.ndarray:
    """Series of sqrt(1 - q) for a series q without a constant term (binomial series)."""
    out, term, coef = _trunc([1.0]), _trunc([1.0]), 1.0
    for k in range(1, _ORDER + 1):
        coef *= (1.5 - k) / k
        term = _mul(term, -q)
        out = out + coef * term
    return out


def _inverse(a) -> np.ndarray:
    """Series of 1/a (a[0] != 0) by Newton's iteration x <- 2x - a x^2."""
    out = _trunc([1.0 / a[0]])
    for _ in range(_ORDER + 1):
        out = _trunc(2.0 * out - _mul(_mul(out, out), a))
    return out


@lru_cache(maxsize=64)
def _slow_manifold(psi: float | None):
    """Power series in eps = alpha rho^2 of the slow spiral (the orbit-averaged spiral with
    its forced eccentricity, no free oscillation), from Eqs. (3-4)-(3-6).

    With v = rho^-1/2 U(eps) and cos(phi) = X(eps) along the spiral (d eps/d rho = 2 eps/rho),
    the equations of motion become
    U X (2 eps U' - U/2) = eps cos(beta) - X and
    2 eps U^2 X X' = -(1 - X^2)(1 - U^2) + eps sqrt(1 - X^2) sin(beta),
    solved order by order (tangential: U = 1 + 4 eps^2 + ..., X = 2 eps - 48 eps^3 + ...;
    X = 2 eps is Zee's mean spiral, Eq. 3-47). Returns the coefficient arrays
    (U, X, A, B, K): d theta/d eps = A/eps^2, d tau/d eps = alpha^-3/4 eps^-5/4 B,
    angular momentum k = (eps/alpha)^1/4 K.
    """
    c, s = (0.0, 1.0) if psi is None else (math.cos(psi), math.sin(psi))
    U, X = _trunc([1.0]), _trunc([0.0])
    for _ in range(2 * _ORDER + 2):  # each pass fixes at least one more order
        root = _sqrt_one_minus(_mul(X, X))  # sin(phi)
        if psi is None:
            cos_b, sin_b = _trunc([1.0]), _trunc([0.0])
        else:  # beta = phi - psi
            cos_b, sin_b = c * X + s * root, c * root - s * X
        bracket = _mul(U, 2.0 * _times_eps(_derivative(U)) - 0.5 * U) + _trunc([0.5])
        X_new = 2.0 * (_times_eps(cos_b) - _mul(X, bracket))
        rhs = _times_eps(_mul(root, sin_b) - 2.0 * _mul(_mul(U, U), _mul(X, _derivative(X))))
        U = _sqrt_one_minus(_mul(rhs, _inverse(_trunc([1.0]) - _mul(X, X))))
        X = X_new
    x_over_eps = _trunc(X[1:])
    root = _sqrt_one_minus(_mul(X, X))
    A = _mul(root, _inverse(2.0 * x_over_eps))
    B = _inverse(2.0 * _mul(U, x_over_eps))
    return U, X, A, B, _mul(U, root)


def _polyval(coef, x):
    return np.polynomial.polynomial.polyval(x, coef)


def _theta_antiderivative(A, eps):
    k = np.arange(2, A.size)
    powers = np.asarray(eps)[..., None] ** (k - 1.0)
    return -A[0] / eps + A[1] * np.log(eps) + (powers * (A[2:] / (k - 1.0))).sum(axis=-1)


def _tau_antiderivative(B, eps):
    k = np.arange(B.size) - 0.25
    return (np.asarray(eps)[..., None] ** k * (B / k)).sum(axis=-1)


def _slow_start(alpha: float, psi: float | None) -> float:
    """eps0 of the slow spiral with the angular momentum k = 1 of the circular start."""
    K = _slow_manifold(psi)[4]
    eps0 = alpha
    for _ in range(30):
        eps0 = alpha / _polyval(K, eps0) ** 4
    return eps0


def _slow_state(alpha: float, psi: float | None, eps):
    """(tau, v, phi, rho, theta) on the slow spiral at eps = alpha rho^2 (arrays allowed),
    timed from the circular start (matched on its angular momentum)."""
    U, X, A, B, _K = _slow_manifold(psi)
    eps0 = _slow_start(alpha, psi)
    eps = np.asarray(eps, dtype=float)
    rho = np.sqrt(eps / alpha)
    tau = alpha**-0.75 * (_tau_antiderivative(B, eps) - _tau_antiderivative(B, eps0))
    theta = _theta_antiderivative(A, eps) - _theta_antiderivative(A, eps0)
    v = _polyval(U, eps) / np.sqrt(rho)
    phi = np.arccos(np.clip(_polyval(X, eps), -1.0, 1.0))
    return tau, v, phi, rho, theta


@lru_cache(maxsize=64)
def _final_segment(psi: float | None):
    """The integration from the slow spiral at eps = SECULAR_SWITCH to zero energy, in
    units of that radius (local alpha = SECULAR_SWITCH, rho = 1, theta = 0): the same for
    every alpha. Returns (solution, tau_E, state_E) or (None, code, None)."""
    from scipy.integrate import solve_ivp

    U, X = _slow_manifold(psi)[:2]
    y0 = [_polyval(U, SECULAR_SWITCH), math.acos(_polyval(X, SECULAR_SWITCH)), 1.0, 0.0]
    sol = solve_ivp(
        _polar_rhs(SECULAR_SWITCH, psi),
        (0.0, 5.0 / SECULAR_SWITCH),
        y0,
        method="DOP853",
        rtol=RTOL,
        atol=ATOL,
        events=(_escape_event, _decay_event, _revolutions_event),
        dense_output=True,
    )
    tau, y = first_event(sol)
    if tau is None:
        return None, 3 if first_event(sol, 1)[0] is not None else 2, None
    return sol, tau, y


def _secular_usable(alpha: float, psi: float | None) -> bool:
    """True when the slow spiral applies: prograde enough thrust, alpha below the switch."""
    s = 1.0 if psi is None else math.sin(psi)
    return s >= _SECULAR_SIN_MIN and alpha < 0.75 * SECULAR_SWITCH


def _secular_point(alpha: float, psi: float | None, max_char_velocity: float):
    """:func:`_escape_point` by the slow spiral to eps = SECULAR_SWITCH, then integration."""
    nan = math.nan
    s = 1.0 if psi is None else math.sin(psi)
    if s <= 0.0:
        return (nan,) * 6 + (5,)
    if s < _SECULAR_SIN_MIN and 8.0 * math.pi * alpha * s * MAX_REVOLUTIONS < 0.5:
        return (nan,) * 6 + (4,)  # theta_E ~ 1/(4 alpha sin psi): twice the limit
    if not _secular_usable(alpha, psi):
        return _escape_point(alpha, psi, max_char_velocity, "integration")
    sol, t_seg, y = _final_segment(psi)
    if sol is None:
        return (nan,) * 6 + (t_seg,)
    tau_s, _v, _phi, rho_s, theta_s = (float(x) for x in _slow_state(alpha, psi, SECULAR_SWITCH))
    tau = tau_s + rho_s**1.5 * t_seg
    if alpha * tau > max_char_velocity:
        return (nan,) * 6 + (2,)
    v, phi, rho, theta = y
    asym = (_asymptote_deg(v, phi, rho, theta) + math.degrees(theta_s)) % 360.0
    return (tau, v / math.sqrt(rho_s), phi, rho * rho_s, theta_s + theta, asym, 0)


def _resolve_method(method, alpha: float, psi: float | None) -> str:
    if method == "auto":
        return "secular" if alpha < SECULAR_ALPHA else "integration"
    if method not in ("integration", "secular"):
        raise ValueError(f"unknown method {method!r}; expected auto, integration or secular")
    return method


def _method_text(method: str, alpha: float, psi: float | None) -> str:
    """What :func:`_secular_point` / the integration does for these inputs, in words."""
    if method == "secular":
        s = 1.0 if psi is None else math.sin(psi)
        if s <= 0.0:
            return "secular spiral: no prograde thrust component"
        if s < _SECULAR_SIN_MIN and 8.0 * math.pi * alpha * s * MAX_REVOLUTIONS < 0.5:
            return "secular estimate of the revolutions, 1/(8 pi alpha sin psi)"
        if _secular_usable(alpha, psi):
            return (f"secular spiral (orbit-averaged, series in alpha rho^2) to alpha rho^2 = "
                    f"{SECULAR_SWITCH:g}, then integration (DOP853)")
    return "integration (DOP853) from the circular orbit"


@dataclass(frozen=True)
class SlowSpiral(EngineResult):
    """The slow (secular) escape spiral at a radius: orbit-averaged, forced eccentricity."""

    tau: float | np.ndarray  #: time from the circular start [1/n0]
    theta_deg: float | np.ndarray  #: polar angle from the start [deg]
    v: float | np.ndarray  #: speed [circular speed of r0]
    phi_deg: float | np.ndarray  #: heading from the outward radial [deg]
    local_accel: float | np.ndarray  #: alpha rho^2 [-]


def slow_spiral(alpha, rho, steering: str = "tangential", psi_deg=90.0):
    """The slow spiral of constant-thrust escape at radius rho (series in alpha rho^2).

    The orbit-averaged motion with its forced eccentricity (no free oscillation), from
    Eqs. (3-4)-(3-6) solved as power series in eps = alpha rho^2 (the tangential
    d theta/d eps = 1/(4 eps^2) + 11/2 + ... extends Zee's 1 - 4 alpha theta = 1/rho^2,
    Eq. 3-52), started with the circular orbit's angular momentum. Valid for
    alpha rho^2 << 1 (the escape spiral hands over to the integration at 2e-3); the
    circular start's free oscillation (amplitude ~2 alpha) is left out.

    alpha : thrust acceleration [-]; rho : radius [r0]; steering as :func:`escape_spiral`.

    >>> s = slow_spiral(1e-5, 3.0)
    >>> round(s.theta_deg / 360.0, 1), round(s.local_accel, 6)   # revolutions to 3 r0
    (3536.8, 9e-05)
    """
    _check_steering(steering)
    (alpha, rho, psi_deg), scalar = as_arrays(alpha, rho, psi_deg)
    names = list(SlowSpiral.__dataclass_fields__)
    out = {name: np.full(alpha.shape, np.nan) for name in names}
    for idx in np.ndindex(alpha.shape):
        a, r = float(alpha[idx]), float(rho[idx])
        psi = _psi_of(steering, float(psi_deg[idx]))
        if not (0.0 < a < 0.5 * SECULAR_SWITCH and r >= 1.0 and a * r * r < 0.1):
            continue
        if (1.0 if psi is None else math.sin(psi)) < _SECULAR_SIN_MIN:
            continue
        tau, v, phi, _rho, theta = _slow_state(a, psi, a * r * r)
        row = dict(tau=tau, theta_deg=math.degrees(theta), v=v, phi_deg=math.degrees(phi),
                   local_accel=a * r * r)
        for name in names:
            out[name][idx] = row[name]
    return SlowSpiral(**finish(scalar, out))


def _secular_trajectory(alpha: float, psi: float | None, n_points: int):
    """Samples (as :func:`trajectory_fields`) of the slow spiral then the final segment."""
    sol, t_seg, _y = _final_segment(psi)
    if sol is None:
        return None
    eps0 = _slow_start(alpha, psi)
    eps = 1.0 / np.linspace(1.0 / eps0, 1.0 / SECULAR_SWITCH, 20000)  # ~uniform in theta
    tau1, v1, phi1, rho1, theta1 = _slow_state(alpha, psi, eps)
    rho_s = float(rho1[-1])
    t2 = np.linspace(0.0, t_seg, 4000)[1:]
    v2, phi2, rho2, theta2 = sol.sol(t2)
    tau = np.concatenate([tau1, tau1[-1] + rho_s**1.5 * t2])
    v = np.concatenate([v1, v2 / math.sqrt(rho_s)])
    phi = np.concatenate([phi1, phi2])
    rho = np.concatenate([rho1, rho2 * rho_s])
    theta = np.concatenate([theta1, theta1[-1] + theta2])
    t = np.linspace(0.0, float(tau[-1]), int(n_points))
    v, phi, rho, theta = (np.interp(t, tau, f) for f in (v, phi, rho, theta))
    return dict(
        tau=t, rho=rho, theta_deg=np.degrees(theta), v=v, phi_deg=np.degrees(phi),
        energy=0.5 * v * v - 1.0 / rho, momentum=rho * v * np.sin(phi),
        x=rho * np.cos(theta), y=rho * np.sin(theta),
    )


@dataclass(frozen=True)
class EscapeSpiral(EngineResult):
    """Conditions at escape (zero energy) from a circular orbit, by integration."""

    tau: float | np.ndarray  #: escape time [circular-orbit radians, 1/n0]
    rho: float | np.ndarray  #: escape radius [r0]
    v: float | np.ndarray  #: escape speed [circular speed of r0]
    phi_deg: float | np.ndarray  #: velocity heading from the outward radial at escape [deg]
    #: flight-path angle above the local horizontal, 90 - phi [deg]
    flight_path_deg: float | np.ndarray
    revolutions: float | np.ndarray  #: polar angle travelled / 2 pi [rev]
    char_velocity: float | np.ndarray  #: alpha tau [circular speed of r0]
    local_accel: float | np.ndarray  #: alpha rho^2 at escape (thrust/local gravity) [-]
    v_scaled: float | np.ndarray  #: alpha^-1/4 v at escape [-]
    #: direction of the escape asymptote from the start radius [deg]
    asymptote_deg: float | np.ndarray
    feasible: bool | np.ndarray
    reason: str
    #: how it was computed: the integration from the circular orbit, or the secular spiral
    #: to alpha rho^2 = SECULAR_SWITCH and the integration from there
    method: str = ""


def escape_spiral(alpha, steering: str = "tangential", psi_deg=90.0, max_char_velocity=5.0,
                  method="auto"):
    """Escape from a circular orbit under constant thrust acceleration (Eqs. 3-4 ... 3-7).

    Integrates the planar equations of motion (DOP853, rtol 1e-10) from the circular orbit
    (rho = 1, v = 1, phi = 90 deg) to zero energy E = v^2/2 - 1/rho = 0. With
    ``method="secular"`` (``"auto"``: for alpha < SECULAR_ALPHA = 2e-4) the orbit is carried
    by the slow spiral (:func:`slow_spiral`) to alpha rho^2 = SECULAR_SWITCH = 2e-3 and
    integrated from there (about 20 revolutions for tangential thrust, the same integration
    for every alpha): 1e-5 in milliseconds instead of 4000 integrated revolutions. Its
    error against the full integration grows like alpha (docs/escape.md): at 1e-4 below
    2e-5 relative in tau, rho, v, 1e-3 deg in phi, 2e-4 revolutions, 0.05 deg in the
    asymptote. The 3000-revolution limit applies to the full integration only.

    Parameters
    ----------
    alpha : thrust acceleration / gravity of the circular orbit [-]
    steering : "tangential" (beta = 0), "circumferential" (psi = 90 deg) or "fixed-angle"
        (psi = psi_deg from the outward radial)
    psi_deg : thrust angle from the outward radial for "fixed-angle" [deg]
    max_char_velocity : give up (infeasible) when alpha tau exceeds this [-]
    method : "auto", "integration" or "secular" (an array of them broadcasts with alpha)

    Returns
    -------
    EscapeSpiral with tau, rho, v, phi_deg, flight_path_deg (90 - phi), revolutions,
    char_velocity (alpha tau),
    local_accel (alpha rho^2), v_scaled (alpha^-1/4 v), asymptote_deg, feasible, reason,
    method (the text of the method used).

    >>> r = escape_spiral(1e-3)
    >>> round(r.rho, 1), round(180 - r.phi_deg, 1)   # the printed nominal capture point
    (27.8, 129.2)
    >>> round(escape_spiral(1e-2, "circumferential").tau)   # "escape occurs near tau = 75"
    76
    """
    _check_steering(steering)
    (alpha, psi_deg), scalar = as_arrays(alpha, psi_deg)
    names = [f for f in EscapeSpiral.__dataclass_fields__
             if f not in ("feasible", "reason", "method")]
    out = {name: np.full(alpha.shape, np.nan) for name in names}
    codes = np.zeros(alpha.shape, dtype=int)
    methods = np.broadcast_to(np.asarray(method, dtype=object), alpha.shape)
    texts = []
    for idx in np.ndindex(alpha.shape):
        a = float(alpha[idx])
        psi = _psi_of(steering, float(psi_deg[idx]))
        how = _resolve_method(methods[idx], a, psi)
        text = _method_text(how, a, psi)
        if text not in texts:
            texts.append(text)
        tau, v, phi, rho, theta, asym, code = _escape_point(a, psi, float(max_char_velocity),
                                                            how)
        codes[idx] = code
        if code:
            continue
        row = dict(
            tau=tau,
            rho=rho,
            v=v,
            phi_deg=math.degrees(phi),
            flight_path_deg=90.0 - math.degrees(phi),
            revolutions=theta / (2.0 * math.pi),
            char_velocity=a * tau,
            local_accel=a * rho * rho,
            v_scaled=v * a**-0.25,
            asymptote_deg=asym,
        )
        for name in names:
            out[name][idx] = row[name]
    feasible = codes == 0
    reason = describe_infeasible(feasible, codes, _ESCAPE_REASONS, scalar)
    return EscapeSpiral(**finish(scalar, {**out, "feasible": feasible}), reason=reason,
                        method="; ".join(texts))


@dataclass(frozen=True)
class EscapeTrajectory(EngineResult):
    """Samples of an escape spiral (for plots: the spiral and its E-h trace)."""

    tau: float | np.ndarray  #: time [1/n0]
    rho: float | np.ndarray  #: radius [r0]
    theta_deg: float | np.ndarray  #: polar angle [deg]
    v: float | np.ndarray  #: speed [circular speed of r0]
    phi_deg: float | np.ndarray  #: heading from the outward radial [deg]
    energy: float | np.ndarray  #: E = v^2/2 - 1/rho [-]
    momentum: float | np.ndarray  #: k = rho v sin(phi) [-]
    x: float | np.ndarray  #: rho cos(theta) [r0]
    y: float | np.ndarray  #: rho sin(theta) [r0]


def escape_trajectory(
    alpha: float,
    steering: str = "tangential",
    psi_deg: float = 90.0,
    n_points: int = 2000,
    max_char_velocity: float = 5.0,
    method: str = "auto",
):
    """Samples of the escape spiral of :func:`escape_spiral` (scalar alpha), to zero energy.

    ``method`` as :func:`escape_spiral`; "secular" samples the slow spiral, then the
    integration of the last revolutions.

    alpha : thrust acceleration / circular-orbit gravity [-]; returns ``n_points`` samples
    equally spaced in tau (arrays of an :class:`EscapeTrajectory`), or None when the
    spiral does not escape.

    >>> tr = escape_trajectory(0.1, n_points=5)
    >>> round(float(tr.energy[0]), 3), abs(float(tr.energy[-1])) < 1e-9
    (-0.5, True)
    """
    from scipy.integrate import solve_ivp

    _check_steering(steering)
    alpha = float(alpha)
    psi = _psi_of(steering, float(psi_deg))
    if not (alpha > 0 and math.isfinite(alpha)):
        return None
    how = _resolve_method(method, alpha, psi)
    if how == "secular" and _secular_usable(alpha, psi):
        if _escape_point(alpha, psi, float(max_char_velocity), how)[-1]:
            return None
        fields = _secular_trajectory(alpha, psi, n_points)
        return None if fields is None else EscapeTrajectory(**fields)
    sol = solve_ivp(
        _polar_rhs(alpha, psi),
        (0.0, max_char_velocity / alpha),
        [1.0, HALF_PI, 1.0, 0.0],
        method="DOP853",
        rtol=RTOL,
        atol=ATOL,
        events=_escape_event,
        dense_output=True,
    )
    tau, _ = first_event(sol)
    if tau is None:
        return None
    return EscapeTrajectory(**trajectory_fields(sol, tau, n_points))


# --------------------------------------------------------------------------------------------
# analytic approximations
# --------------------------------------------------------------------------------------------

#: (a0, a2, a4) of alpha tau_E = a0 + a2/alpha^2 + a4/alpha^4 (Eqs. 3-16, 3-17, 3-18)
_SERIES = {
    "circumferential": (0.414214, 0.002349, -0.000014),  # Anthony, Eq. (3-16)
    # Benney/Anthony, Eq. (3-17); printed a4 = -0.000064 does not reproduce the integration,
    # whose expansion gives a4 = -0.0000151 (a2 = 0.001615 confirmed): see docs/escape.md
    "tangential": (0.414214, 0.001615, -0.0000151),
    "optimum": (0.414214, 0.001481, 0.0),  # Lawden, optimum steering, Eq. (3-18)
}


def series_char_velocity(alpha, steering: str = "tangential"):
    """Characteristic velocity to escape from the series in powers of 1/alpha (Eqs. 3-16 ... 3-18).

    alpha tau_E = sqrt(2) - 1 + a2/alpha^2 + a4/alpha^4 with (a2, a4) = (0.002349, -0.000014)
    for circumferential thrust (Anthony, 3-16), (0.001615, -0.0000151) for tangential thrust
    (Benney, 3-17) and (0.001481, 0) for Lawden's optimum steering (3-18). The leading term is
    the impulsive escape speed increment sqrt(2) - 1. Valid for alpha > 0.2 only.
    The tangential a4 is printed as -0.000064; the expansion of the integrated escape gives
    -0.0000151 (it reproduces both printed digits of 3-16 and a2 of 3-17), used here.

    alpha : thrust acceleration / circular-orbit gravity [-]; steering : "tangential",
    "circumferential" or "optimum"; returns alpha tau_E [circular speed].

    >>> round(series_char_velocity(1.0, "circumferential"), 6)
    0.416549
    """
    if steering not in _SERIES:
        raise ValueError(f"unknown steering {steering!r}; expected one of {', '.join(_SERIES)}")
    (alpha,), scalar = as_arrays(alpha)
    a0, a2, a4 = _SERIES[steering]
    with np.errstate(divide="ignore", invalid="ignore"):
        inv2 = np.where(alpha > 0, 1.0 / alpha**2, np.nan)
    value = a0 + a2 * inv2 + a4 * inv2**2
    return finish(scalar, {"v": value})["v"]


def johnson_stumpf_char_velocity(alpha):
    """Characteristic velocity to escape from Johnson & Stumpf's second-order solution (Eq. 3-33).

    Circumferential thrust. Zero energy of the second-order series (3-32),
    alpha^2 [2(1 - cos tau) - tau^2/2] + alpha tau - 1/2 = 0, has the root
    alpha = (tau - 2 sqrt(1 - cos tau)) / (tau^2 - 4(1 - cos tau)) = 1/(tau + 2 sqrt(1 - cos tau)),
    which is solved here for the first (smallest) tau_E; returns alpha tau_E [circular speed].
    As alpha -> infinity it tends to sqrt(2) - 1; it is accurate only for alpha > 0.2.

    >>> round(johnson_stumpf_char_velocity(1.0), 4)
    0.416
    """
    (alpha,), scalar = as_arrays(alpha)
    good = np.isfinite(alpha) & (alpha > 0)
    target = np.where(good, 1.0 / np.where(good, alpha, 1.0), 1.0)

    def g(tau):
        return tau + 2.0 * np.sqrt(np.maximum(1.0 - np.cos(tau), 0.0)) - target

    # g + target rises on [2 pi m, 2 pi m + 3 pi/2] (to 2 pi m + 3 pi/2 + 2) and falls after:
    # the first crossing lies in the first rising segment whose top reaches the target.
    m = np.maximum(np.ceil((target - 1.5 * math.pi - 2.0) / (2.0 * math.pi)), 0.0)
    lo = 2.0 * math.pi * m
    hi = lo + 1.5 * math.pi
    tau = find_root(g, lo, hi)
    value = np.where(good, alpha * tau, np.nan)
    return finish(scalar, {"v": value})["v"]


@dataclass(frozen=True)
class ZeeSpiral(EngineResult):
    """Zee's asymptotic tangential-thrust spiral at a polar angle (Eqs. 3-50 ... 3-54)."""

    #: radius with the oscillation, 1/rho = sqrt(1-4 alpha theta)(1 + e sin theta)
    rho: float | np.ndarray
    #: mean radius 1/sqrt(1 - 4 alpha theta) (3-52) = 1/(1 - alpha tau)^2 (3-54)
    rho_mean: float | np.ndarray
    tau: float | np.ndarray  #: time (3-53) [1/n0]
    eccentricity: float | np.ndarray  #: amplitude e = 2 alpha (1 - 4 alpha theta)^1/4 (3-51) [-]
    local_accel: float | np.ndarray  #: alpha rho_mean^2 [-]
    feasible: bool | np.ndarray
    reason: str


def zee_spiral(alpha, theta):
    """Zee's asymptotic solution for constant tangential thrust (Eqs. 3-50 ... 3-54).

    From the averaged equations <dw/dtheta> = 2 alpha w^3 (3-47) and
    <dA/dtheta> = -3 alpha A w^2 (3-48, printed A^2; w = k^2, e = A w), with a circular start:
    1/rho = sqrt(1 - 4 alpha theta)(1 + e sin theta), e = 2 alpha (1 - 4 alpha theta)^1/4,
    tau = [1 - (1 - 4 alpha theta)^1/4]/alpha, rho_mean = 1/(1 - alpha tau)^2.
    Defined for 4 alpha theta < 1 (it reaches infinite radius at alpha tau = 1, never zero
    energy: it does not describe escape).

    alpha : thrust acceleration [-]; theta : polar angle from the start [rad].

    >>> z = zee_spiral(1e-3, 100.0)
    >>> round(z.rho_mean, 4), round(z.tau, 3)
    (1.291, 119.888)
    """
    (alpha, theta), scalar = as_arrays(alpha, theta)
    s = 1.0 - 4.0 * alpha * theta
    good = (alpha > 0) & (theta >= 0) & (s > 0)
    s = np.where(good, s, np.nan)
    e = 2.0 * alpha * s**0.25
    rho = 1.0 / (np.sqrt(s) * (1.0 + e * np.sin(theta)))
    rho_mean = 1.0 / np.sqrt(s)
    with np.errstate(divide="ignore", invalid="ignore"):
        tau = (1.0 - s**0.25) / alpha
    codes = np.where(good, 0, 1)
    reason = describe_infeasible(
        good, codes, {1: "outside Zee's solution (needs alpha > 0, 0 <= 4 alpha theta < 1)"}, scalar
    )
    values = dict(
        rho=rho,
        rho_mean=rho_mean,
        tau=tau,
        eccentricity=e,
        local_accel=alpha * rho_mean**2,
        feasible=good,
    )
    return ZeeSpiral(**finish(scalar, values), reason=reason)


@dataclass(frozen=True)
class EscapeComparison(EngineResult):
    """Integrated escape characteristic velocity beside the analytic approximations."""

    char_velocity: float | np.ndarray  #: alpha tau_E by integration [circular speed]
    #: Anthony/Benney series (3-16)/(3-17) for this steering [circular speed]
    series: float | np.ndarray
    series_error: float | np.ndarray  #: series - integration [circular speed]
    lawden_optimum: float | np.ndarray  #: Lawden's optimum-steering series (3-18) [circular speed]
    johnson_stumpf: float | np.ndarray  #: Johnson-Stumpf (3-33), circumferential only, else NaN
    johnson_stumpf_error: float | np.ndarray  #: Johnson-Stumpf - integration [circular speed]
    zee_rho_at_escape: float | np.ndarray  #: Zee's mean radius (3-54) at the integrated tau_E [r0]
    zee_rho_error: float | np.ndarray  #: relative error of that radius [-]
    #: alpha tau where Zee's spiral has zero energy, 1 - (2 alpha)^1/4
    zee_zero_energy: float | np.ndarray
    zee_zero_energy_error: float | np.ndarray  #: that minus integration [circular speed]


def escape_comparison(alpha, steering: str = "tangential"):
    """The integration (reference) beside the analytic escape approximations, with errors.

    alpha : thrust acceleration [-]; steering : "tangential" or "circumferential".
    Zee's spiral is for tangential thrust (for circumferential thrust the same mean spiral
    follows at e = 0, dw/dtheta = 2 alpha/u^3 = 2 alpha w^3); ``zee_zero_energy`` evaluates
    the energy of Zee's mean spiral with its own radial speed
    (E = 2 alpha^2 rho^3 - 1/(2 rho), zero at alpha rho^2 = 1/2; NaN for alpha >= 1/2):
    this escape estimate is ours, not the report's.

    >>> c = escape_comparison(0.5, "circumferential")
    >>> abs(c.series_error) < 2e-3, abs(c.johnson_stumpf_error) < 2e-2
    (True, True)
    """
    if steering not in ("tangential", "circumferential"):
        raise ValueError("escape_comparison: steering must be 'tangential' or 'circumferential'")
    (alpha,), scalar = as_arrays(alpha)
    exact = np.asarray(escape_spiral(alpha, steering).char_velocity, dtype=float)
    tau = exact / alpha
    series = np.asarray(series_char_velocity(alpha, steering), dtype=float)
    lawden = np.asarray(series_char_velocity(alpha, "optimum"), dtype=float)
    if steering == "circumferential":
        js = np.asarray(johnson_stumpf_char_velocity(alpha), dtype=float)
    else:
        js = np.full(alpha.shape, np.nan)
    rho_exact = np.asarray(escape_spiral(alpha, steering).rho, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        zee_rho = np.where(alpha * tau < 1.0, 1.0 / (1.0 - alpha * tau) ** 2, np.nan)
        # meaningful only while (2 alpha)^1/4 < 1
        zee_e0 = np.where((alpha > 0) & (alpha < 0.5), 1.0 - (2.0 * alpha) ** 0.25, np.nan)
    values = dict(
        char_velocity=exact,
        series=series,
        series_error=series - exact,
        lawden_optimum=lawden,
        johnson_stumpf=js,
        johnson_stumpf_error=js - exact,
        zee_rho_at_escape=zee_rho,
        zee_rho_error=zee_rho / rho_exact - 1.0,
        zee_zero_energy=zee_e0,
        zee_zero_energy_error=zee_e0 - exact,
    )
    return EscapeComparison(**finish(scalar, values))


# --------------------------------------------------------------------------------------------
# escape errors and the coast correction (Section 4.1)
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class EscapeSensitivity(EngineResult):
    """Logarithmic sensitivities d ln X / d ln alpha of the escape conditions (Eqs. 4-1 ... 4-5)."""

    d_tau: float | np.ndarray  #: d ln tau_E / d ln alpha (printed 4-1 reads -4/3) [-]
    #: d ln rho_E / d ln alpha (similarity: -1/2; printed 4-2 reads -2) [-]
    d_rho: float | np.ndarray
    d_v: float | np.ndarray  #: d ln v_E / d ln alpha (similarity: +1/4; printed 4-3 reads 4) [-]
    d_phi: float | np.ndarray  #: d ln phi_E / d ln alpha (4-4: 0) [-]
    #: d ln theta_E / d ln alpha (from 3-53: -1; printed 4-5 reads -4) [-]
    d_theta: float | np.ndarray
    revolutions_per_percent: float | np.ndarray  #: change of the revolutions for +1 % alpha [rev]
    #: asymptote rotation for +1 % alpha, (-180, 180]
    asymptote_shift_deg_per_percent: float | np.ndarray


def escape_sensitivities(alpha, steering: str = "tangential", n_samples: int = 9,
                         method="auto"):
    """Escape-condition sensitivities to a thrust-acceleration error (Eqs. 4-1 ... 4-5).

    The escape point moves round the last revolution as alpha changes, so rho_E, v_E, phi_E
    carry a small ripple of period d ln alpha ~ 1/N (N = revolutions to escape). The
    sensitivities here are the trend: least-squares slopes of ln X against ln alpha over
    ``n_samples`` integrations spanning one ripple period either side (+-1 % when N < 1).
    Perkins' similarity (alpha rho_E^2, alpha^-1/4 v_E and phi_E nearly independent of alpha
    for alpha < 1e-2) gives d ln rho = -1/2, d ln v = 1/4, d ln phi = 0, and Eq. (3-53)
    gives d ln theta ~ -1. The printed coefficients read -4/3, -2, 4, 0, -4 (fraction bars
    lost in the scan; see docs/escape.md). The asymptote shift for a +1 % alpha error is
    integrated directly. Every sample uses the method of the nominal alpha (``method`` as
    :func:`escape_spiral`; "auto" is the secular spiral below SECULAR_ALPHA, where the
    ripple vanishes: d ln rho = -1/2, d ln v = 1/4, d ln phi = 0 exactly).

    alpha : thrust acceleration [-].

    >>> s = escape_sensitivities(1e-3)
    >>> round(s.d_rho, 1), round(s.d_v, 2), round(s.d_theta, 2)
    (-0.5, 0.25, -1.0)
    """
    _check_steering(steering)
    (alpha,), scalar = as_arrays(alpha)
    psi = _psi_of(steering, 90.0)
    nominal = np.broadcast_to(np.asarray(method, dtype=object), alpha.shape)
    how = np.empty(alpha.shape, dtype=object)
    for idx in np.ndindex(alpha.shape):
        how[idx] = _resolve_method(nominal[idx], float(alpha[idx]), psi)
    run = partial(escape_spiral, steering=steering, method=how)
    mid = run(alpha)
    one = run(alpha * 1.01)
    revolutions = np.asarray(mid.revolutions, dtype=float)
    half_width = np.where(
        revolutions > 1.0, 1.0 / np.where(revolutions > 1.0, revolutions, 1.0), 0.01
    )
    offsets = np.linspace(-1.0, 1.0, int(n_samples))
    samples = [run(alpha * np.exp(o * half_width)) for o in offsets]
    x = offsets[:, None] * np.ravel(half_width)[None, :]

    def slope(name):
        y = np.log(np.array([np.ravel(getattr(s, name)) for s in samples], dtype=float))
        xm, ym = x - x.mean(axis=0), y - y.mean(axis=0)
        return ((xm * ym).sum(axis=0) / (xm * xm).sum(axis=0)).reshape(alpha.shape)

    shift = (
        np.asarray(one.asymptote_deg, dtype=float)
        - np.asarray(mid.asymptote_deg, dtype=float)
        + 180.0
    ) % 360.0 - 180.0
    values = dict(
        d_tau=slope("tau"),
        d_rho=slope("rho"),
        d_v=slope("v"),
        d_phi=slope("phi_deg"),
        d_theta=slope("revolutions"),
        revolutions_per_percent=np.asarray(one.revolutions, dtype=float) - revolutions,
        asymptote_shift_deg_per_percent=np.where(shift == -180.0, 180.0, shift),
    )
    return EscapeSensitivity(**finish(scalar, values))


def coast_time(delta_theta_deg, rho):
    """Coast duration that turns the escape asymptote by delta_theta (Eq. 4-6).

    Delta tau = rho^3/2 Delta theta: a coast on a near-circular orbit of mean radius rho
    (mean motion rho^-3/2) delays the rest of the spiral, rotated by Delta theta.

    delta_theta_deg : wanted rotation [deg]; rho : mean radius of the coast orbit [r0];
    returns Delta tau [1/n0].

    >>> round(coast_time(216.0, 5.58), 1)   # printed: "Delta tau would be 41.5" (see docs)
    49.7
    """
    (delta_theta_deg, rho), scalar = as_arrays(delta_theta_deg, rho)
    value = np.where(rho > 0, np.abs(rho) ** 1.5 * np.radians(delta_theta_deg), np.nan)
    return finish(scalar, {"v": value})["v"]


@dataclass(frozen=True)
class CoastCorrection(EngineResult):
    """A coast inserted into the escape spiral, simulated (Eq. 4-6 checked)."""

    rho_at_coast: float | np.ndarray  #: radius where the coast starts [r0]
    #: semi-major axis of the coast orbit (its mean radius) [r0]
    semi_major_axis: float | np.ndarray
    eccentricity: float | np.ndarray  #: eccentricity of the coast orbit [-]
    coast_tau: float | np.ndarray  #: coast duration from Eq. (4-6) with the semi-major axis [1/n0]
    rotation_deg: float | np.ndarray  #: asymptote rotation achieved, (0, 360) [deg]
    rotation_error_deg: float | np.ndarray  #: achieved - wanted, (-180, 180] [deg]
    escape_delay: float | np.ndarray  #: escape time with coast - nominal escape time [1/n0]
    delay_fraction: float | np.ndarray  #: escape_delay / nominal escape time [-]


def _secular_state_at_angle(alpha, psi, theta):
    """(tau, state) at the polar angle theta [rad] of the secular escape (slow spiral, then
    the final segment), or None past escape."""
    from scipy.optimize import brentq

    sol, t_seg, _y = _final_segment(psi)
    tau_s, v_s, phi_s, rho_s, theta_s = (float(x) for x in
                                         _slow_state(alpha, psi, SECULAR_SWITCH))
    if theta < theta_s:
        eps0 = _slow_start(alpha, psi)
        eps = brentq(lambda e: float(_slow_state(alpha, psi, e)[4]) - theta, eps0,
                     SECULAR_SWITCH, xtol=1e-16, rtol=1e-14)
        tau, v, phi, rho, _th = (float(x) for x in _slow_state(alpha, psi, eps))
        return tau, np.array([v, phi, rho, theta])
    t = brentq(lambda x: float(sol.sol(x)[3]) + theta_s - theta, 0.0, t_seg) \
        if theta < theta_s + float(sol.sol(t_seg)[3]) else None
    if t is None:
        return None
    v, phi, rho, th = sol.sol(t)
    return tau_s + rho_s**1.5 * t, np.array([v / math.sqrt(rho_s), phi, rho * rho_s,
                                             theta_s + th])


@lru_cache(maxsize=64)
def _coast_point(alpha, psi, coast_at_rev, delta_theta_deg, method="integration"):
    from scipy.integrate import solve_ivp

    if not all(math.isfinite(x) for x in (alpha, coast_at_rev, delta_theta_deg)):
        return (math.nan,) * 8  # a NaN coast length would never end the integration
    if method == "secular" and not _secular_usable(alpha, psi):
        method = "integration"
    nominal = _escape_point(alpha, psi, 5.0, method)
    if nominal[-1]:
        return (math.nan,) * 8
    target = 2.0 * math.pi * coast_at_rev
    opts = dict(method="DOP853", rtol=RTOL, atol=ATOL)
    if method == "secular":
        # the slow spiral to the coast point; the nominal continues from there too, so the
        # rotation compares two integrations from the same state
        start = _secular_state_at_angle(alpha, psi, target)
        if start is None:
            return (math.nan,) * 8
        t1, y1 = start
        rest = solve_ivp(_polar_rhs(alpha, psi), (t1, t1 + 5.0 / alpha), y1,
                         events=_escape_event, **opts)
        t_nom, y_nom = first_event(rest)
        if t_nom is None:
            return (math.nan,) * 8
        nominal = (t_nom, *y_nom, _asymptote_deg(*y_nom), 0)
        return _coast_from(alpha, psi, t1, y1, nominal, delta_theta_deg)

    def at_angle(_t, y):
        return y[3] - target

    at_angle.terminal = True
    at_angle.direction = 1.0
    opts = dict(method="DOP853", rtol=RTOL, atol=ATOL)
    first = solve_ivp(
        _polar_rhs(alpha, psi),
        (0.0, nominal[0]),
        [1.0, HALF_PI, 1.0, 0.0],
        events=[_escape_event, at_angle],
        **opts,
    )
    t1, y1 = first_event(first, 1)
    if t1 is None:
        return (math.nan,) * 8
    return _coast_from(alpha, psi, t1, y1, nominal, delta_theta_deg)


def _coast_from(alpha, psi, t1, y1, nominal, delta_theta_deg):
    """Coast from the state y1 at t1 by Eq. (4-6), thrust to escape, compare with nominal."""
    from scipy.integrate import solve_ivp

    opts = dict(method="DOP853", rtol=RTOL, atol=ATOL)
    energy = _energy(y1)
    a = -0.5 / energy
    k = y1[2] * y1[0] * math.sin(y1[1])
    ecc = math.sqrt(max(0.0, 1.0 + 2.0 * energy * k * k))
    dtau = a**1.5 * math.radians(delta_theta_deg)
    coast = solve_ivp(polar_rhs(0.0, None), (t1, t1 + dtau), y1, **opts)
    y2 = coast.y[:, -1]
    last = solve_ivp(
        _polar_rhs(alpha, psi),
        (t1 + dtau, t1 + dtau + 5.0 / alpha),
        y2,
        events=_escape_event,
        **opts,
    )
    t3, y3 = first_event(last)
    if t3 is None:
        return (math.nan,) * 8
    rotation = (_asymptote_deg(*y3) - nominal[5]) % 360.0
    error = (rotation - delta_theta_deg + 180.0) % 360.0 - 180.0
    return (
        float(y1[2]),
        a,
        ecc,
        dtau,
        rotation,
        error,
        t3 - nominal[0],
        (t3 - nominal[0]) / nominal[0],
    )


def coast_corrected_escape(alpha, delta_theta_deg, coast_at_rev, steering: str = "tangential",
                           method="auto"):
    """Simulate the asymptote correction by a coast (Section 4.1, Eq. 4-6).

    Thrust to the polar angle coast_at_rev x 360 deg, coast for Delta tau = a^3/2 Delta theta
    (a = semi-major axis of the osculating orbit there, its mean radius), thrust again to
    zero energy; compare the asymptote with the uncorrected escape.

    alpha : thrust acceleration [-]; delta_theta_deg : wanted rotation [deg];
    coast_at_rev : where the coast starts [revolutions from the start]; method as
    :func:`escape_spiral` ("secular": the slow spiral to the coast point, the integration
    from there, for the nominal escape as well; its cost grows with the revolutions left).

    >>> c = coast_corrected_escape(1e-3, 216.0, 30)
    >>> abs(c.rotation_error_deg) < 2.0
    True
    """
    _check_steering(steering)
    (alpha, delta_theta_deg, coast_at_rev), scalar = as_arrays(alpha, delta_theta_deg, coast_at_rev)
    psi = _psi_of(steering, 90.0)
    names = list(CoastCorrection.__dataclass_fields__)
    out = {name: np.full(alpha.shape, np.nan) for name in names}
    for idx in np.ndindex(alpha.shape):
        a = float(alpha[idx])
        row = _coast_point(
            a, psi, float(coast_at_rev[idx]), float(delta_theta_deg[idx]),
            _resolve_method(method, a, psi),
        )
        for name, value in zip(names, row):
            out[name][idx] = value
    return CoastCorrection(**finish(scalar, out))


# --------------------------------------------------------------------------------------------
# Section 2: Hohmann transfer and the linearised constant-steering solutions
# --------------------------------------------------------------------------------------------


def hohmann_char_velocity(rho2):
    """Characteristic velocity of the Hohmann transfer between circular orbits (Eq. 2-9).

    alpha tau_p = [sqrt(2 rho2/(1 + rho2)) - 1] + rho2^-1/2 [1 - sqrt(2/(1 + rho2))], the two
    tangential impulses in units of the inner orbit's circular speed. For rho2 < 1 (inward
    transfer) the magnitudes of the two impulses are added, in units of the starting orbit.

    rho2 : final/initial orbit radius [-].

    >>> round(hohmann_char_velocity(1.5), 4)
    0.1816
    """
    (rho2,), scalar = as_arrays(rho2)
    good = rho2 > 0
    r = np.where(good, rho2, 1.0)
    dv1 = np.abs(np.sqrt(2.0 * r / (1.0 + r)) - 1.0)
    dv2 = np.abs(1.0 - np.sqrt(2.0 / (1.0 + r))) / np.sqrt(r)
    return finish(scalar, {"v": np.where(good, dv1 + dv2, np.nan)})["v"]


@dataclass(frozen=True)
class LinearSolution(EngineResult):
    """Linearised (Hill) motion near a circular orbit under constant thrust (Eqs. 2-23 ... 2-26)."""

    xi: float | np.ndarray  #: radial offset x / r_i [-]
    eta: float | np.ndarray  #: along-track offset y / r_i [-]
    dxi: float | np.ndarray  #: d xi / d tau [-]
    deta: float | np.ndarray  #: d eta / d tau [-]
    energy: float | np.ndarray  #: E / (n r_i)^2 (2-21), -1/2 on the circular orbit [-]
    momentum: float | np.ndarray  #: h / (n r_i^2) (2-22) [-]


def linear_constant_steering(tau, alpha, psi_deg, xi0=0.0, eta0=0.0, dxi0=0.0, deta0=0.0):
    """Linearised solution for thrust at a constant angle in the rotating frame (2-23 ... 2-26).

    Solves xi'' - 2 eta' - 3 xi = alpha cos psi*, eta'' + 2 xi' = alpha sin psi* (2-20):

    xi  = xi0 + 3 xi0 (1 - cos t) + xi0' sin t + 2 eta0' (1 - cos t)
          + alpha [cos psi* (1 - cos t) + 2 sin psi* (t - sin t)]
    eta = eta0 - 6 xi0 (t - sin t) - 2 xi0' (1 - cos t) - 3 eta0' t + 4 eta0' sin t
          + alpha [4 sin psi* (1 - cos t) - 3/2 sin psi* t^2 - 2 cos psi* (t - sin t)]

    and their derivatives. The cos psi* terms and the 2 eta0' sin t of xi' are corrected from
    the scan (see docs/escape.md); checked against integration of (2-20) and of the full
    equations for small alpha.

    tau : time [1/n]; alpha : f/(n^2 r_i) [-]; psi_deg : thrust angle from the rotating x
    (radial) axis [deg]; xi0, eta0, dxi0, deta0 : initial offsets and rates [-].

    >>> s = linear_constant_steering(1.0, 0.01, 90.0)
    >>> round(s.xi, 6), round(s.momentum - 1.0, 6)   # h grows at alpha sin psi*
    (0.003171, 0.01)
    """
    (tau, alpha, psi_deg, xi0, eta0, dxi0, deta0), scalar = as_arrays(
        tau, alpha, psi_deg, xi0, eta0, dxi0, deta0
    )
    psi = np.radians(psi_deg)
    c, s = alpha * np.cos(psi), alpha * np.sin(psi)
    ct, st = np.cos(tau), np.sin(tau)
    xi = (
        xi0
        + 3 * xi0 * (1 - ct)
        + dxi0 * st
        + 2 * deta0 * (1 - ct)
        + c * (1 - ct)
        + 2 * s * (tau - st)
    )
    eta = (
        eta0
        - 6 * xi0 * (tau - st)
        - 2 * dxi0 * (1 - ct)
        - 3 * deta0 * tau
        + 4 * deta0 * st
        + 4 * s * (1 - ct)
        - 1.5 * s * tau**2
        - 2 * c * (tau - st)
    )
    dxi = 3 * xi0 * st + dxi0 * ct + 2 * deta0 * st + c * st + 2 * s * (1 - ct)
    deta = (
        -6 * xi0 * (1 - ct)
        - 2 * dxi0 * st
        - 3 * deta0
        + 4 * deta0 * ct
        + 4 * s * st
        - 3 * s * tau
        - 2 * c * (1 - ct)
    )
    energy = 0.5 * (
        dxi**2 + deta**2 + 2 * (xi * deta - eta * dxi) + 2 * eta**2 - xi**2 + 2 * deta + 4 * xi - 1
    )
    momentum = deta + 1 + 2 * xi
    values = dict(xi=xi, eta=eta, dxi=dxi, deta=deta, energy=energy, momentum=momentum)
    return LinearSolution(**finish(scalar, values))
