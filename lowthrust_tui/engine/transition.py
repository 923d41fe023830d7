"""The Sun-planet transition region on arrival (Auelmann & Lane, NAS8-20150, Section 5).

An arrival at a planet is integrated in the rotating (Hill) frame of Sec. 2.5 with the
planet's attraction added (Eq. 5-1), through the region where solar and planetary forces are
of the same order, and handed to the capture guidance law of Sec. 4.3
(:func:`lowthrust_tui.engine.capture_trajectory`) once the vehicle is captured (zero energy
relative to the planet, "condition B"). The Jacobi energy (Eq. 5-2) is reported along the whole
path (Fig. 5-1).

Units (Sec. 2.5): xi = x/r_i, eta = y/r_i with the origin at the planet, x outward from the
Sun and y along the planet's motion; tau = n t (n the planet's mean motion); the thrust
acceleration alpha = f/(n^2 r_i) (f over the Sun's gravity at the planet; the scan's
"alpha = f r_i^2" drops the k m); m = mu_p/mu_sun. Equations of motion, derived again:

    xi''  - 2 eta' - 3 xi + m xi / rho^3 = alpha cos psi*             (5-1)
    eta'' + 2 xi'         + m eta / rho^3 = alpha sin psi*
    H = (xi'^2 + eta'^2)/2 - (3/2) xi^2 - m/rho                       (5-2, corrected)

The scan prints + k m_i/rho in H; with the attraction of Eq. (5-1) the integral has -m/rho
(dH/dtau = alpha (xi' cos psi* + eta' sin psi*), zero without thrust; a test checks it).

The run, as in the report's Fig. 5-1:

1. approach: psi* = pi/2 (thrust along the planet's motion) from initial conditions that would
   bring the vehicle to rest at a *massless* planet (condition A), found by integrating the
   planet-free Eq. (5-1) backwards from rest at the origin for ``tau_approach``;
2. terminal guidance from eta = ``eta_guidance``: beta = pi + K(E)(pi/2 - phi) with
   K(E) = K1 (|E| - E) (4-14); before capture E > 0 and this is pure thrust against the
   velocity (beta = pi), integrated in Eq. (5-1);
3. from capture (planetocentric two-body energy zero) the capture guidance law of Sec. 4.3
   (:func:`capture_steering`: beta from the planetocentric (v, phi, rho) normalised on the
   final orbit) steers, still in Eq. (5-1) with the solar tide and the frame rotation, down
   to the energy of the circular orbit whose thrust/gravity ratio is ``alpha_final``. The
   two-body :func:`capture_guidance` from the same capture state is reported beside it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._common import EngineResult, history_field
from .constants import AU_KM
from .planets import get_planet
from .ranges import CAPTURE_GAIN_K1

__all__ = ["TransitionArrival", "transition_arrival", "jacobi_energy", "capture_steering"]

_RTOL = 1e-11
_ATOL = 1e-14


def jacobi_energy(xi, eta, dxi, deta, m):
    """Jacobi energy H of Eq. (5-2) (corrected sign of the planet term) [-].

    xi, eta : position from the planet [r_i]; dxi, deta : velocity in the rotating frame
    [n r_i]; m : planet/Sun mass ratio [-].

    >>> round(float(jacobi_energy(0.0, 0.01, 0.0, 0.0, 1e-6)), 6)
    -0.0001
    """
    xi, eta, dxi, deta = (np.asarray(v, dtype=float) for v in (xi, eta, dxi, deta))
    rho = np.hypot(xi, eta)
    with np.errstate(divide="ignore"):
        return 0.5 * (dxi**2 + deta**2) - 1.5 * xi**2 - m / rho


def _hill_rhs(alpha, m, steer):
    """Eq. (5-1); ``steer(state)`` gives the thrust angle psi* from the x axis [rad]."""

    def rhs(_t, s):
        xi, eta, dxi, deta = s
        g = m / (xi * xi + eta * eta) ** 1.5 if m else 0.0  # planet attraction / rho
        psi = steer(s)
        return [
            dxi,
            deta,
            2.0 * deta + 3.0 * xi - g * xi + alpha * math.cos(psi),
            -2.0 * dxi - g * eta + alpha * math.sin(psi),
        ]

    return rhs


def capture_steering(m, r0, K1, gain="linear"):
    """The capture guidance law (Eqs. 4-9 ... 4-14) as a thrust angle psi* in Eq. (5-1).

    beta (from the velocity) comes from :func:`capture.guidance_steering` applied to the
    planetocentric inertial state (v, phi, rho) in units of the final orbit r0 [r_i] and its
    circular speed sqrt(m/r0); for prograde motion beta turns the thrust clockwise from the
    velocity (the sign of Eq. 3-5's -alpha sin(beta)/v), mirrored for retrograde motion.
    Returns ``steer(state) -> psi*`` [rad] for :func:`_hill_rhs`.
    """
    from .capture import guidance_steering

    law = guidance_steering(gain, float(K1))
    v_unit = math.sqrt(m / r0)

    def steer(s):
        xi, eta, dxi, deta = s
        vx, vy = dxi - eta, deta + xi  # inertial velocity in the (instantaneous) axes
        rho = math.hypot(xi, eta)
        h = xi * vy - eta * vx
        phi = math.atan2(abs(h), xi * vx + eta * vy)
        beta = law(math.hypot(vx, vy) / v_unit, phi, rho / r0)
        return math.atan2(vy, vx) - (beta if h >= 0 else -beta)

    return steer


def _along_track(_s):
    return 0.5 * math.pi


def _retrograde(s):  # beta = pi: against the velocity in the rotating frame
    return math.atan2(-s[3], -s[2])


def _two_body_energy(s, m):
    """Energy relative to the planet with its inertial (non-rotating) velocity [-]."""
    xi, eta, dxi, deta = s
    vx, vy = dxi - eta, deta + xi
    return 0.5 * (vx * vx + vy * vy) - m / math.hypot(xi, eta)


@dataclass(frozen=True)
class TransitionArrival(EngineResult):
    """An arrival through the Sun-planet transition region into the capture guidance.

    Normalised as in the module docstring (r_i, 1/n). ``phase`` labels the samples:
    0 approach (psi* = pi/2), 1 guidance before capture, 2 the capture guidance law (all
    three in Eq. 5-1).

    tau, xi, eta, H, phase : the path and its Jacobi energy (Fig. 5-1) [-]
    xi_massless, eta_massless : the same approach with a massless planet (condition A) [-]
    locus_xi, locus_eta : where the solar force 3 n^2 x equals the planet's m/rho^2 [-]
    state_capture : (xi, eta, xi', eta') handed to the capture guidance [r_i, n r_i]
    tau_guidance, tau_capture, tau_end : when guidance starts, capture happens, the run ends
    tau_massless_arrival : when the massless planet is reached (= tau_approach) [-]
    rho_capture : capture distance from the planet [r_i]; rho_capture_km [km]
    rho_equal_accel : where thrust equals the planet's gravity, sqrt(m/alpha) [r_i]
    phi_capture_deg : heading at capture from the outward radial (inertial frame) [deg]
    tide_ratio_at_capture : solar tidal force over planet gravity at capture [-]
    H_guidance, H_capture : Jacobi energy at guidance start and at capture [-]
    capture_char_velocity : alpha tau of the capture phase (in Eq. 5-1, solar tide included)
        in units of the final orbit's circular speed; final_eccentricity, rho_final_km :
        the capture's end (two-body elements about the planet)
    capture_char_velocity_two_body : the same capture by :func:`capture_guidance` about the
        planet alone (no tide, no frame rotation), for comparison
    converged : reached the final circular orbit; reason : why not, in words
    """

    planet: str
    alpha: float
    mass_ratio: float
    K1: float
    alpha_final: float
    r_i_km: float
    tau_guidance: float
    tau_capture: float
    tau_end: float
    tau_massless_arrival: float
    rho_capture: float
    rho_capture_km: float
    rho_equal_accel: float
    phi_capture_deg: float
    tide_ratio_at_capture: float
    H_guidance: float
    H_capture: float
    capture_char_velocity: float
    final_eccentricity: float
    rho_final_km: float
    capture_char_velocity_two_body: float
    converged: bool
    reason: str
    tau: np.ndarray = history_field()
    xi: np.ndarray = history_field()
    eta: np.ndarray = history_field()
    H: np.ndarray = history_field()
    phase: np.ndarray = history_field()
    xi_massless: np.ndarray = history_field()
    eta_massless: np.ndarray = history_field()
    locus_xi: np.ndarray = history_field()
    locus_eta: np.ndarray = history_field()
    state_capture: np.ndarray = history_field()


def _approach_start(alpha, tau_approach):
    """State that reaches the massless planet at rest at tau = tau_approach (psi* = pi/2)."""
    from scipy.integrate import solve_ivp

    back = solve_ivp(
        _hill_rhs(alpha, 0.0, _along_track), (0.0, -tau_approach), [0.0, 0.0, 0.0, 0.0],
        method="DOP853", rtol=_RTOL, atol=_ATOL,
    )
    return back.y[:, -1]


def transition_arrival(
    planet="mars",
    alpha=0.225,
    *,
    K1=30.0,
    gain="linear",
    eta_guidance=0.012,
    tau_approach=0.6,
    alpha_final=1e-2,
    n_points=800,
) -> TransitionArrival:
    """Arrival through the Sun-planet transition region into capture guidance (Sec. 5, Fig. 5-1).

    Parameters
    ----------
    planet : str
        Target planet (its mass ratio and distance from the planet table).
    alpha : float
        Thrust acceleration over the Sun's gravity at the planet, f/(n^2 r_i) [-]
        (the report's case: 0.225).
    K1, gain : capture guidance gain (0-1000, ``ranges.CAPTURE_GAIN_K1``) and law (Eqs. 4-9
        ... 4-14; the report: K1 = 30, linear).
    eta_guidance : float
        Along-track distance at which the terminal guidance starts [r_i] (the report: 0.012).
    tau_approach : float
        Time from the start to the massless planet on the nominal approach [1/n].
    alpha_final : float
        Thrust over the planet's gravity at the final circular orbit [-] (fixes its radius,
        r_i sqrt(m alpha_final/alpha)).
    n_points : int
        Samples of the approach and of the capture phase.

    Returns
    -------
    TransitionArrival
        ``converged`` False with a ``reason`` when capture or the final orbit is not reached.

    >>> r = transition_arrival()
    >>> r.converged, r.rho_capture < r.rho_equal_accel, r.tau_capture < r.tau_massless_arrival
    (True, True, True)
    """
    body = get_planet(planet)
    m = float(body.mass_ratio)
    alpha, K1, alpha_final = float(alpha), float(K1), float(alpha_final)
    if not (alpha > 0 and math.isfinite(alpha) and 0 < alpha_final < 1 and tau_approach > 0
            and eta_guidance > 0):
        raise ValueError("alpha, tau_approach and eta_guidance must be positive and "
                         "0 < alpha_final < 1")
    CAPTURE_GAIN_K1.check(K1, "K1")
    run = _Run(body=body, m=m, alpha=alpha, K1=K1, gain=gain, alpha_final=alpha_final,
               tau_approach=float(tau_approach), n_points=int(n_points),
               r_i_km=body.distance_au * AU_KM)
    s0 = _approach_start(alpha, run.tau_approach)
    if s0[1] <= eta_guidance:
        raise ValueError(f"the approach starts at eta = {s0[1]:.4g}, inside eta_guidance; "
                         "lengthen tau_approach or lower eta_guidance")
    try:
        run.ref_xy = _massless_reference(run, s0)
        y_g = _approach(run, s0, float(eta_guidance))
        y_c = _guided_to_capture(run, y_g)
        return _captured(run, y_g, y_c)
    except _Stopped as stop:
        return _stopped(run, str(stop))


class _Stopped(Exception):
    """A phase of the arrival did not reach its end (the reason in words)."""


@dataclass
class _Run:
    """One arrival being computed: its inputs, the phases flown so far (``pieces``: label,
    solve_ivp solution, start, end) and the values known so far."""

    body: object
    m: float
    alpha: float
    K1: float
    gain: str
    alpha_final: float
    tau_approach: float
    n_points: int
    r_i_km: float
    ref_xy: np.ndarray = None
    pieces: list = field(default_factory=list)
    t_g: float = math.nan
    t_c: float = math.nan
    rho_c: float = math.nan
    phi_c: float = math.nan
    y_c: tuple = ()


def _solve(rhs, span, s, **kwargs):
    from scipy.integrate import solve_ivp

    return solve_ivp(rhs, span, s, method="DOP853", rtol=_RTOL, atol=_ATOL, dense_output=True,
                     **kwargs)


def _massless_reference(run: _Run, s0):
    """The massless planet's approach path (condition A), sampled [r_i]."""
    ref = _solve(_hill_rhs(run.alpha, 0.0, _along_track), (0.0, run.tau_approach), s0)
    return ref.sol(np.linspace(0.0, run.tau_approach, run.n_points))[:2]


def _approach(run: _Run, s0, eta_guidance: float):
    """Phase 0: the approach with the planet, ψ* = π/2, until η = eta_guidance: its state."""
    def at_guidance(_t, s):
        return s[1] - eta_guidance

    at_guidance.terminal = True
    at_guidance.direction = -1.0
    s_app = _solve(_hill_rhs(run.alpha, run.m, _along_track), (0.0, 3.0 * run.tau_approach),
                   s0, events=at_guidance)
    run.pieces.append((0, s_app, 0.0, s_app.t[-1]))
    if len(s_app.t_events[0]) == 0:
        raise _Stopped("the approach never came within eta_guidance of the planet")
    run.t_g = float(s_app.t_events[0][0])
    return s_app.y_events[0][0]


def _guided_to_capture(run: _Run, y_g):
    """Phase 1: the guidance before capture, β = π in Eq. (5-1), until the two-body energy
    is zero: the state at capture."""
    m = run.m

    def captured(_t, s):
        return _two_body_energy(s, m)

    def stall(_t, s):
        return math.hypot(s[2], s[3]) - 1e-9

    captured.terminal = True
    captured.direction = -1.0
    stall.terminal = True
    if _two_body_energy(y_g, m) <= 0.0:  # already captured when the guidance starts
        raise _Stopped("captured before the guidance started: start it farther out (a "
                       "larger eta_guidance)")
    s_g = _solve(_hill_rhs(run.alpha, m, _retrograde), (run.t_g, run.t_g + 3.0 * run.tau_approach),
                 y_g, events=[captured, stall])
    run.pieces.append((1, s_g, run.t_g, s_g.t[-1]))
    if len(s_g.t_events[0]) == 0:
        raise _Stopped("not captured: zero energy relative to the planet never reached "
                       "under the guidance law")
    run.t_c = float(s_g.t_events[0][0])
    y_c = s_g.y_events[0][0]
    run.y_c = y_c
    xi_c, eta_c, dxi_c, deta_c = (float(v) for v in y_c)
    run.rho_c = math.hypot(xi_c, eta_c)
    vx, vy = dxi_c - eta_c, deta_c + xi_c  # inertial velocity relative to the planet
    run.phi_c = math.atan2(abs(xi_c * vy - eta_c * vx), xi_c * vx + eta_c * vy)
    return y_c


def _final_orbit_events(run: _Run, r0: float):
    """Events of phase 2: the final circular orbit's energy reached, a stall (speed below
    1e-3 of the local circular speed, as capture.py's), the planet's surface."""
    m = run.m

    def circular(_t, s):
        return _two_body_energy(s, m) + 0.5 * m / r0

    def stalled(_t, s):
        vx, vy = s[2] - s[1], s[3] + s[0]
        return math.hypot(vx, vy) - 1e-3 * math.sqrt(m / math.hypot(s[0], s[1]))

    def surface(_t, s):  # [r_i]
        return math.hypot(s[0], s[1]) - run.body.radius / run.r_i_km

    circular.terminal = stalled.terminal = surface.terminal = True
    circular.direction = stalled.direction = surface.direction = -1.0
    return [circular, stalled, surface]


def _captured(run: _Run, y_g, y_c) -> TransitionArrival:
    """Phase 2: the capture guidance law (Sec. 4.3) steering in the full Eq. (5-1) (solar
    tide and frame rotation kept; β from the planetocentric two-body state normalised on the
    final orbit r0), down to its energy (E = −1/2 there), and the result."""
    from . import capture_guidance  # public name (Sec. 4.3): the two-body comparison

    m, alpha, t_c = run.m, run.alpha, run.t_c
    r0 = math.sqrt(m * run.alpha_final / alpha)  # [r_i]
    cap = capture_guidance(run.alpha_final, run.rho_c / r0, math.degrees(run.phi_c), run.K1,
                           run.gain)
    v_unit = math.sqrt(m / r0)  # circular speed of the final orbit [n r_i]
    s_cap = _solve(_hill_rhs(alpha, m, capture_steering(m, r0, run.K1, run.gain)),
                   (t_c, t_c + 3.0 * v_unit / alpha), y_c, events=_final_orbit_events(run, r0))
    run.pieces.append((2, s_cap, t_c, s_cap.t[-1]))
    if len(s_cap.t_events[0]) == 0:
        why = ("the speed fell to zero where the thrust exceeds gravity"
               if len(s_cap.t_events[1]) else "the path hit the planet"
               if len(s_cap.t_events[2]) else "the final orbit's energy was not reached "
               "within a characteristic velocity of 3")
        raise _Stopped(f"capture guidance in Eq. (5-1) did not converge: {why}")
    t_end, y_end = float(s_cap.t_events[0][0]), s_cap.y_events[0][0]
    h_end = y_end[0] * (y_end[3] + y_end[0]) - y_end[1] * (y_end[2] - y_end[1])
    e_end = math.sqrt(max(0.0, 1.0 - h_end * h_end / (m * r0)))  # e² = 1 + 2Eh²/m², E=-m/2r0
    path = _path(run, s_cap, t_end)
    lx, ly = _equal_force_locus(m)
    return TransitionArrival(
        planet=run.body.name, alpha=alpha, mass_ratio=m, K1=run.K1,
        alpha_final=run.alpha_final, r_i_km=run.r_i_km, tau_guidance=run.t_g, tau_capture=t_c,
        tau_end=float(path["tau"][-1]), tau_massless_arrival=run.tau_approach,
        rho_capture=run.rho_c, rho_capture_km=run.rho_c * run.r_i_km,
        rho_equal_accel=math.sqrt(m / alpha), phi_capture_deg=math.degrees(run.phi_c),
        tide_ratio_at_capture=3.0 * abs(float(y_c[0])) * run.rho_c**2 / m,
        H_guidance=float(jacobi_energy(*y_g, m)), H_capture=float(jacobi_energy(*y_c, m)),
        capture_char_velocity=alpha * (t_end - t_c) / v_unit, final_eccentricity=e_end,
        rho_final_km=float(math.hypot(y_end[0], y_end[1])) * run.r_i_km,
        capture_char_velocity_two_body=float(cap.char_velocity), converged=True, reason="",
        xi_massless=run.ref_xy[0], eta_massless=run.ref_xy[1], locus_xi=lx, locus_eta=ly,
        state_capture=np.asarray(y_c, dtype=float), **path)


def _path(run: _Run, s_cap, t_end) -> dict:
    """The three phases sampled: τ, ξ, η, the Jacobi energy H and the phase label."""
    n, m = run.n_points, run.m
    s_app, s_g = run.pieces[0][1], run.pieces[1][1]
    t01 = np.concatenate([np.linspace(0.0, run.t_g, n), np.linspace(run.t_g, run.t_c, n)])
    ph01 = np.repeat([0, 1], n)
    y01 = np.where(ph01 == 0, s_app.sol(np.minimum(t01, run.t_g)),
                   s_g.sol(np.maximum(t01, run.t_g)))
    tau_cap = np.linspace(run.t_c, t_end, n)
    xi3, eta3, dxi3, deta3 = s_cap.sol(tau_cap)
    return {"tau": np.concatenate([t01, tau_cap]), "xi": np.concatenate([y01[0], xi3]),
            "eta": np.concatenate([y01[1], eta3]),
            "H": np.concatenate([jacobi_energy(*y01, m),
                                 jacobi_energy(xi3, eta3, dxi3, deta3, m)]),
            "phase": np.concatenate([ph01, np.full(len(tau_cap), 2)])}


def _equal_force_locus(m, n=181):
    """Points where 3 |xi| = m/rho^2 (the report's dashed lines): rho = (m/(3|cos t|))^1/3."""
    t = np.linspace(-0.45 * math.pi, 0.45 * math.pi, n)
    rho = (m / (3.0 * np.abs(np.cos(t)))) ** (1.0 / 3.0)
    xs, ys = rho * np.cos(t), rho * np.sin(t)
    return np.concatenate([xs, [np.nan], -xs]), np.concatenate([ys, [np.nan], ys])


def _stopped(run: _Run, reason: str) -> TransitionArrival:
    """A run that stopped before capture: the path so far, NaN for what was not reached."""
    m, alpha = run.m, run.alpha
    taus, ys, phases = [], [], []
    for label, sol, a, b in run.pieces:
        t = np.linspace(a, b, run.n_points)
        taus.append(t)
        ys.append(sol.sol(t))
        phases.append(np.full(len(t), label))
    y = np.concatenate(ys, axis=1)
    nan = math.nan
    lx, ly = _equal_force_locus(m)
    return TransitionArrival(
        planet=run.body.name, alpha=alpha, mass_ratio=m, K1=run.K1,
        alpha_final=run.alpha_final, r_i_km=run.r_i_km, tau_guidance=run.t_g,
        tau_capture=run.t_c, tau_end=float(taus[-1][-1]),
        tau_massless_arrival=run.tau_approach, rho_capture=run.rho_c,
        rho_capture_km=run.rho_c * run.r_i_km, rho_equal_accel=math.sqrt(m / alpha),
        phi_capture_deg=math.degrees(run.phi_c), tide_ratio_at_capture=nan,
        H_guidance=nan, H_capture=nan, capture_char_velocity=nan, final_eccentricity=nan,
        rho_final_km=nan, capture_char_velocity_two_body=nan, converged=False, reason=reason,
        tau=np.concatenate(taus), xi=y[0], eta=y[1], H=jacobi_energy(*y, m),
        phase=np.concatenate(phases), xi_massless=run.ref_xy[0],
        eta_massless=run.ref_xy[1], locus_xi=lx, locus_eta=ly,
        state_capture=np.asarray(run.y_c, dtype=float),
    )

