"""Guided low-thrust capture into a circular orbit (Auelmann & Lane, NAS8-20150, 1966,
Sections 4.2-4.3).

Normalised on the desired final circular orbit (radius r, circular speed, time 1/n) as in
:mod:`.escape`; the equations of motion are the shared ones of :mod:`._polar`
(Eqs. 3-4 ... 3-7). From zero energy at radius rho_c with heading phi_c (Eq. 4-8) the
vehicle steers beta = pi + K(E) (pi/2 - phi) (Eqs. 4-9 ... 4-14) within the constraint
(4-10) until E = -1/2:

* :func:`capture_guidance` - the characteristic velocity, time and final orbit;
* :func:`capture_trajectory` - the capture path sampled for plots;
* :func:`capture_contours` - the cost over a grid of capture conditions (Fig. 4-8).

The integrations loop over the distinct scalar inputs and are cached (``functools.lru_cache``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ._common import EngineResult, as_arrays, describe_infeasible, finish
from ._polar import ATOL, HALF_PI, RTOL, first_event, polar_rhs, trajectory_fields

__all__ = [
    "CAPTURE_GAINS",
    "CaptureResult",
    "capture_guidance",
    "CaptureTrajectory",
    "capture_trajectory",
    "CaptureContours",
    "capture_contours",
    "guidance_steering",
]

#: capture gain laws: K constant (4-9), K_1/2 (|E|-E)^1/2 (4-11), K1 (|E|-E) (4-12, 4-14),
#: K2 (|E|-E)^2 (4-13)
CAPTURE_GAINS = ("constant", "sqrt", "linear", "quadratic")


def _check_gain(gain: str) -> str:
    if gain not in CAPTURE_GAINS:
        raise ValueError(f"unknown gain law {gain!r}; expected one of {', '.join(CAPTURE_GAINS)}")
    return gain


def guidance_steering(gain: str, K: float):
    """The steering law beta = pi + K(E) (pi/2 - phi), Eqs. (4-9)-(4-14), as a function of
    the state (v, phi, rho); beta is held in [pi/2, 3 pi/2] (4-10).

    K(E) = K (constant, 4-9), K (|E| - E)^1/2 (4-11), K (|E| - E) (4-12, 4-14) or
    K (|E| - E)^2 (4-13).

    >>> steer = guidance_steering("linear", 30.0)
    >>> round(steer(math.sqrt(2.0 / 8.78), math.radians(128.9), 8.78), 12) == round(math.pi, 12)
    True
    """
    pi = math.pi
    power = {"constant": 0.0, "sqrt": 0.5, "linear": 1.0, "quadratic": 2.0}[gain]

    def law(v, phi, rho):
        energy = 0.5 * v * v - 1.0 / rho
        s = abs(energy) - energy
        gain_now = K if power == 0.0 else K * s**power
        beta = pi + gain_now * (HALF_PI - phi)
        return min(max(beta, HALF_PI), 1.5 * pi)

    return law


def _circular_event(_t, y):
    return 0.5 * y[0] ** 2 - 1.0 / y[2] + 0.5


_circular_event.terminal = True
_circular_event.direction = -1.0


def _stall_event(_t, y):
    # the speed has (nearly) vanished: the thrust exceeds gravity and "pinwheels"
    return y[0] - 1e-3 / math.sqrt(y[2])


_stall_event.terminal = True
_stall_event.direction = -1.0


def _capture_start(rho_c: float, phi_c_deg: float):
    """Initial state at capture (E = 0, Eq. 4-8); a retrograde heading is mirrored."""
    phi = math.radians(phi_c_deg % 360.0)
    if phi > math.pi:  # retrograde: the mirror image (theta -> -theta) has the same cost
        phi = 2.0 * math.pi - phi
    return [math.sqrt(2.0 / rho_c), phi, rho_c, 0.0]


def _capture_solve(alpha, rho_c, phi_c_deg, K, gain, max_char_velocity, dense=False):
    from scipy.integrate import solve_ivp

    return solve_ivp(
        polar_rhs(alpha, guidance_steering(gain, K)),
        (0.0, max_char_velocity / alpha),
        _capture_start(rho_c, phi_c_deg),
        method="DOP853",
        rtol=RTOL,
        atol=ATOL,
        events=[_circular_event, _stall_event],
        dense_output=dense,
    )


@lru_cache(maxsize=4096)
def _capture_point(alpha, rho_c, phi_c_deg, K, gain, max_char_velocity):
    """(tau, rho, eccentricity, rho_min, code) at E = -1/2; code 0 = reached."""
    nan = math.nan
    if not (
        alpha > 0
        and math.isfinite(alpha)
        and rho_c > 0
        and math.isfinite(rho_c)
        and math.isfinite(phi_c_deg)
        and math.isfinite(K)
    ):
        return (nan, nan, nan, nan, 1)
    sol = _capture_solve(alpha, rho_c, phi_c_deg, K, gain, max_char_velocity)
    rho_min = float(np.min(sol.y[2]))
    tau, y = first_event(sol, 0)
    if tau is None:
        return (nan, nan, nan, rho_min, 2 if len(sol.t_events[1]) else 3)
    v, phi, rho, _theta = y
    k = rho * v * math.sin(phi)
    ecc = math.sqrt(max(0.0, 1.0 - k * k))  # e = sqrt(1 + 2 E k^2) at E = -1/2
    return (tau, rho, ecc, rho_min, 0)


_CAPTURE_REASONS = {
    1: "alpha and rho_c must be positive and finite",
    2: "no convergence: the speed fell to zero where the thrust exceeds gravity",
    3: "no convergence: E = -1/2 not reached within the characteristic-velocity limit",
}


@dataclass(frozen=True)
class CaptureResult(EngineResult):
    """Guided capture from (rho_c, phi_c) at zero energy to the circular orbit (E = -1/2)."""

    char_velocity: float | np.ndarray  #: alpha tau [circular speed of the final orbit]
    tau: float | np.ndarray  #: time from capture to E = -1/2 [1/n of the final orbit]
    eccentricity: float | np.ndarray  #: eccentricity of the orbit at E = -1/2 [-]
    rho_final: float | np.ndarray  #: radius at E = -1/2 [r of the final orbit]
    rho_min: float | np.ndarray  #: lowest radius on the way (at the integrator's steps) [-]
    feasible: bool | np.ndarray
    reason: str


def capture_guidance(
    alpha, rho_c, phi_c_deg, K1, gain: str = "linear", max_char_velocity: float = 3.0
):
    """Capture with the terminal guidance law (Eqs. 4-14 and 4-10), by integration.

    Starts at zero energy (4-8) at radius rho_c with heading phi_c from the outward radial
    (v_c = sqrt(2/rho_c)), steers beta = pi + K1 (|E| - E)(pi/2 - phi) held in
    [pi/2, 3 pi/2], and stops at E = -1/2, the energy of the circular orbit rho = 1.
    ``gain`` picks the law: "linear" (4-14; default), "constant" (4-9, K = K1),
    "sqrt" (4-11) or "quadratic" (4-13). K1 = 0 is pure negative-tangential thrust
    (beta = pi), the nominal capture: the time reverse of the tangential escape, which
    starts at (rho_E, 180 deg - phi_E). A heading above 180 deg (retrograde) is the mirror image
    of 360 deg - phi_c and costs the same (the symmetry of Fig. 4-8).

    alpha : thrust acceleration / gravity of the final circular orbit [-];
    rho_c : capture radius [final-orbit radii]; phi_c_deg : heading at capture [deg];
    K1 : gain coefficient [-].

    >>> r = capture_guidance(1e-3, 40.0, 147.0, 30.0)
    >>> r.eccentricity < 3e-3, round(r.char_velocity, 3)
    (True, 0.955)
    """
    _check_gain(gain)
    (alpha, rho_c, phi_c_deg, K1), scalar = as_arrays(alpha, rho_c, phi_c_deg, K1)
    names = ["tau", "rho_final", "eccentricity", "rho_min"]
    out = {name: np.full(alpha.shape, np.nan) for name in names}
    codes = np.zeros(alpha.shape, dtype=int)
    for idx in np.ndindex(alpha.shape):
        tau, rho, ecc, rho_min, code = _capture_point(
            float(alpha[idx]),
            float(rho_c[idx]),
            float(phi_c_deg[idx]),
            float(K1[idx]),
            gain,
            float(max_char_velocity),
        )
        out["tau"][idx], out["rho_final"][idx], out["eccentricity"][idx] = tau, rho, ecc
        out["rho_min"][idx] = rho_min
        codes[idx] = code
    feasible = codes == 0
    values = dict(char_velocity=alpha * out["tau"], **out, feasible=feasible)
    reason = describe_infeasible(feasible, codes, _CAPTURE_REASONS, scalar)
    return CaptureResult(**finish(scalar, values), reason=reason)


@dataclass(frozen=True)
class CaptureTrajectory(EngineResult):
    """Samples of a guided capture (the capture path and its E-h trace)."""

    tau: float | np.ndarray  #: time from capture [1/n]
    rho: float | np.ndarray  #: radius [final-orbit radii]
    theta_deg: float | np.ndarray  #: polar angle from the capture point [deg]
    v: float | np.ndarray  #: speed [-]
    phi_deg: float | np.ndarray  #: heading [deg]
    energy: float | np.ndarray  #: E [-]
    momentum: float | np.ndarray  #: k [-]
    x: float | np.ndarray  #: rho cos(theta)
    y: float | np.ndarray  #: rho sin(theta)


def capture_trajectory(
    alpha: float,
    rho_c: float,
    phi_c_deg: float,
    K1: float,
    gain: str = "linear",
    n_points: int = 2000,
    max_char_velocity: float = 3.0,
):
    """Samples of the guided capture of :func:`capture_guidance` (scalar inputs).

    Returns a :class:`CaptureTrajectory` sampled evenly in tau up to E = -1/2 (or up to
    where the run stopped).

    >>> tr = capture_trajectory(1e-2, 8.78, 128.9, 30.0, n_points=3)
    >>> round(float(tr.energy[0]), 6), round(float(tr.energy[-1]), 6)
    (0.0, -0.5)
    """
    _check_gain(gain)
    sol = _capture_solve(
        float(alpha),
        float(rho_c),
        float(phi_c_deg),
        float(K1),
        gain,
        float(max_char_velocity),
        dense=True,
    )
    return CaptureTrajectory(**trajectory_fields(sol, sol.t[-1], n_points))


@dataclass(frozen=True)
class CaptureContours(EngineResult):
    """Capture cost over a grid of capture conditions (Fig. 4-8)."""

    rho_c: float | np.ndarray  #: capture radii, 1-D [final-orbit radii]
    phi_c_deg: float | np.ndarray  #: capture headings, 1-D [deg]
    char_velocity: float | np.ndarray  #: alpha tau, shape (len(phi_c_deg), len(rho_c)) [-]
    eccentricity: float | np.ndarray  #: final eccentricity, same shape [-]
    feasible: bool | np.ndarray  #: converged, same shape


def capture_contours(alpha: float, rho_c, phi_c_deg, K1: float = 30.0, gain: str = "linear"):
    """Characteristic velocity of the guided capture over a (rho_c, phi_c) grid (Fig. 4-8).

    alpha : thrust acceleration [-]; rho_c, phi_c_deg : 1-D grids [radii], [deg];
    K1 : gain. Rows follow phi_c_deg, columns rho_c (ready for a contour plot).

    >>> c = capture_contours(1e-2, [8.0, 10.0], [120.0, 240.0])
    >>> c.char_velocity.shape, bool(abs(c.char_velocity[0, 0] - c.char_velocity[1, 0]) < 1e-9)
    ((2, 2), True)
    """
    rho_c = np.atleast_1d(np.asarray(rho_c, dtype=float))
    phi_c_deg = np.atleast_1d(np.asarray(phi_c_deg, dtype=float))
    rr, pp = np.meshgrid(rho_c, phi_c_deg)
    res = capture_guidance(alpha, rr, pp, K1, gain)
    return CaptureContours(
        rho_c=rho_c,
        phi_c_deg=phi_c_deg,
        char_velocity=np.asarray(res.char_velocity),
        eccentricity=np.asarray(res.eccentricity),
        feasible=np.asarray(res.feasible),
    )
