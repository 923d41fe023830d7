"""Auelmann & Lane's coast-linked transfers between coplanar circular orbits (NAS8-20150, Sec. 2).

Two burns at constant thrust acceleration and fixed steering, linked by a Kepler coast, found
without trial and error on the energy-momentum (E-h) diagram (Sec. 2.1, Fig. 2-1):

1. the first burn is integrated forward from the inner circular orbit (point 1);
2. the second burn is found from its *image trajectory* (Sec. 2.2, Fig. 2-3): integrated forward
   from the outer circular orbit (point 2) with the image steering, it is the second burn run
   backwards and mirrored (v* = v, phi* = pi - phi, theta* = -theta, tau* = -tau,
   beta* = pi - beta; psi* = -psi), so it has the same E and h at every point;
3. where the two traces cross on the E-h diagram, a (end of burn 1) and b (start of burn 2,
   the reflection of the image point c) lie on one Kepler ellipse (E_ab, h_ab), the coast.

Equations of motion (2-5)-(2-8), in units of the inner orbit (rho = r/r_1, speed in units of
its circular speed, tau = t sqrt(mu/r_1^3), alpha = f r_1^2/mu, mu = 1):

    v'     = -cos(phi)/rho^2 + alpha cos(beta)
    phi'   = (1/rho^2 - v^2/rho) sin(phi)/v - alpha sin(beta)/v     (the scan's "/r" is /v)
    rho'   = v cos(phi)
    theta' = v sin(phi)/rho

with phi the velocity heading from the outward radial, beta the thrust angle from the velocity
and psi = phi - beta the thrust angle from the outward radial (beta = 0: tangential).
alpha tau_p (the powered time times the acceleration) is the characteristic velocity, in units
of the inner orbit's circular speed; it tends to the Hohmann value (Eq. 2-9) as alpha grows.

Table 2-1 prints "E_ab" as -2 E (= 1/a, 1 on the inner circular orbit); the result carries
both that (``E_ab``) and the energy itself (``energy_ab`` = v^2/2 - 1/rho).
"""

from __future__ import annotations

import functools
import math
import tomllib
from dataclasses import dataclass
from importlib import resources

import numpy as np

from ._common import EngineResult, history_field

__all__ = [
    "COAST_LINKED_STEERINGS",
    "CoastLinkedTransfer",
    "coast_linked_transfer",
    "TABLE_2_1_ALPHAS",
    "TABLE_2_1_RHO2",
    "TABLE_2_1_QUANTITIES",
    "Table21Cell",
    "table_2_1",
    "table_2_1_printed",
]

#: steering programs: thrust along the velocity (beta = 0), or fixed beta, or fixed psi
COAST_LINKED_STEERINGS = ("tangential", "beta", "psi")
#: Table 2-1's thrust accelerations and final radii (alpha = 0.5 and 0.05 use 1.228 for 1.2)
TABLE_2_1_ALPHAS = (0.5, 0.2, 0.1, 0.05, 0.02)
TABLE_2_1_RHO2 = (1.2, 1.5, 2.0, 5.0, 10.0)

_RTOL = 1e-11
_ATOL = 1e-12
_TWO_PI = 2.0 * math.pi


def _rhs(alpha: float, mode: str, angle: float):
    sin, cos = math.sin, math.cos

    def rhs(_t, y):
        v, phi, rho, _theta = y
        beta = angle if mode != "psi" else phi - angle
        sp = sin(phi)
        return [
            -cos(phi) / rho**2 + alpha * cos(beta),
            (1.0 / rho**2 - v * v / rho) * sp / v - alpha * sin(beta) / v,
            v * cos(phi),
            v * sp / rho,
        ]

    return rhs


def _eh(y):
    """Energy v^2/2 - 1/rho and angular momentum rho v sin(phi) along a solution."""
    v, phi, rho = y[0], y[1], y[2]
    return 0.5 * v * v - 1.0 / rho, rho * v * np.sin(phi)


def _burn(alpha, mode, angle, y0, tau_max, energy_stop, sign):
    """Integrate a powered segment until its energy passes ``energy_stop`` (sign +1 rising)."""
    from scipy.integrate import solve_ivp

    def stop(_t, y):
        return sign * (0.5 * y[0] ** 2 - 1.0 / y[2] - energy_stop)

    def low(_t, y):  # fell into the Sun or stalled: stop
        return min(y[2] - 0.05, y[0] - 1e-3)

    stop.terminal = True
    low.terminal = True
    return solve_ivp(
        _rhs(alpha, mode, angle), (0.0, tau_max), y0, method="DOP853", rtol=_RTOL, atol=_ATOL,
        events=[stop, low], dense_output=True,
    )


def _crossings(s1, s2):
    """All crossings of the two E-h traces: list of (tau1, tau2), refined."""
    from scipy.optimize import fsolve

    # densify so that polyline crossings are found reliably (capped; chunked below)
    t1 = np.linspace(s1.t[0], s1.t[-1], min(max(400, 8 * len(s1.t)), 20000))
    t2 = np.linspace(s2.t[0], s2.t[-1], min(max(400, 8 * len(s2.t)), 20000))
    E1, h1 = _eh(s1.sol(t1))
    E2, h2 = _eh(s2.sol(t2))
    q = np.stack([E2[:-1], h2[:-1]], -1)[None, :, :]
    s = np.stack([np.diff(E2), np.diff(h2)], -1)[None, :, :]

    def cross(a, b):
        return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]

    found = []
    for start in range(0, len(t1) - 1, 256):  # rows of segment pairs, bounded memory
        stop = min(start + 256, len(t1) - 1)
        p = np.stack([E1[start:stop], h1[start:stop]], -1)[:, None, :]
        r = np.stack([E1[start + 1:stop + 1] - E1[start:stop],
                      h1[start + 1:stop + 1] - h1[start:stop]], -1)[:, None, :]
        rxs = cross(r, s)
        with np.errstate(divide="ignore", invalid="ignore"):
            u = cross(q - p, s) / rxs
            w = cross(q - p, r) / rxs
        for i, j in np.argwhere((u >= 0) & (u <= 1) & (w >= 0) & (w <= 1) & (rxs != 0)):
            found.append((start + i, j, u[i, j], w[i, j]))
    hits = [(i, j) for i, j, _, _ in found]
    weights = {(i, j): (uu, ww) for i, j, uu, ww in found}
    out = []
    for i, j in hits:
        uu, ww = weights[(i, j)]
        g1 = t1[i] + uu * (t1[i + 1] - t1[i])
        g2 = t2[j] + ww * (t2[j + 1] - t2[j])

        def resid(x):
            e1, k1 = _eh(s1.sol(x[0]))
            e2, k2 = _eh(s2.sol(x[1]))
            return [e1 - e2, k1 - k2]

        x, _info, _ier, _msg = fsolve(resid, [g1, g2], full_output=True, xtol=1e-13)
        good = max(abs(v) for v in resid(x)) < 1e-10
        if good and s1.t[0] <= x[0] <= s1.t[-1] and s2.t[0] <= x[1] <= s2.t[-1]:
            out.append((float(x[0]), float(x[1])))
    return out


def _true_anomaly(energy, h, rho, outbound):
    e = math.sqrt(max(0.0, 1.0 + 2.0 * energy * h * h))
    if e < 1e-12:
        return 0.0, e
    c = min(1.0, max(-1.0, (h * h / rho - 1.0) / e))
    nu = math.acos(c)
    return (nu if outbound else _TWO_PI - nu), e


def _time_since_periapsis(nu, e, a):
    E = 2.0 * math.atan2(math.sqrt(1.0 - e) * math.sin(nu / 2.0),
                         math.sqrt(1.0 + e) * math.cos(nu / 2.0))
    M = E - e * math.sin(E)
    return (M % _TWO_PI) * a**1.5


@dataclass(frozen=True)
class CoastLinkedTransfer(EngineResult):
    """A coast-linked transfer 1 -> a (burn) -> b (coast) -> 2 (burn) (Table 2-1's columns).

    Units of the inner orbit: radii in r_1, times in 1/n_1 (radians of the inner orbit),
    speeds in its circular speed, energies in mu/r_1, angles from point 1 in degrees.

    char_velocity : alpha tau_p [-]; hohmann : Eq. (2-9) [-]
    tau_a, tau_b, tau_2 : times at a, b and 2 from 1 [-]; tau_p = tau_a + (tau_2 - tau_b)
    theta_a_deg, theta_b_deg, theta_2_deg : range angles at a, b, 2 [deg]
    theta_p_deg : powered range angle theta_a + (theta_2 - theta_b) [deg]
    E_ab : Table 2-1's "E_ab" = -2 x energy of the coast ellipse = 1/a [-]
    energy_ab : the coast ellipse's energy v^2/2 - 1/rho [-]; h_ab : its angular momentum [-]
    rho_a, rho_b : radii at a and b [-]; n_crossings : E-h crossings found (the one with the
    least tau_p is taken)
    miss_rho, miss_v : forward re-integration 1 -> 2 with the found times: radius and
    velocity error at 2 against the circular orbit rho2 [-]
    tau, rho, theta_rad, segment : the path (segment 1 = first burn, 0 = coast, 2 = second)
    E1, h1, E2, h2 : the two E-h traces (burn 1 forward, the image of burn 2) [-]
    """

    rho2: float
    alpha: float
    steering: str
    angles_deg: tuple
    char_velocity: float
    hohmann: float
    tau_a: float
    tau_b: float
    tau_2: float
    tau_p: float
    theta_a_deg: float
    theta_b_deg: float
    theta_2_deg: float
    theta_p_deg: float
    E_ab: float
    energy_ab: float
    h_ab: float
    rho_a: float
    rho_b: float
    n_crossings: int
    miss_rho: float
    miss_v: float
    feasible: bool
    reason: str
    tau: np.ndarray = history_field()
    rho: np.ndarray = history_field()
    theta_rad: np.ndarray = history_field()
    segment: np.ndarray = history_field()
    E1: np.ndarray = history_field()
    h1: np.ndarray = history_field()
    E2: np.ndarray = history_field()
    h2: np.ndarray = history_field()


def _steering(steering, angles_deg):
    key = str(steering).strip().casefold()
    if key not in COAST_LINKED_STEERINGS:
        raise ValueError(
            f"unknown steering {steering!r}; choose one of {', '.join(COAST_LINKED_STEERINGS)}"
        )
    if key == "tangential":
        return "beta", (0.0, 0.0)
    if angles_deg is None:
        raise ValueError(f"steering {key!r} needs angles_deg=(first burn, second burn) in degrees")
    a1, a2 = (math.radians(float(a)) for a in angles_deg)
    return key, (a1, a2)


def _infeasible(rho2, alpha, steering, angles, hoh, reason):
    nan = math.nan
    return CoastLinkedTransfer(
        rho2=rho2, alpha=alpha, steering=steering, angles_deg=angles, char_velocity=nan,
        hohmann=hoh, tau_a=nan, tau_b=nan, tau_2=nan, tau_p=nan, theta_a_deg=nan,
        theta_b_deg=nan, theta_2_deg=nan, theta_p_deg=nan, E_ab=nan, energy_ab=nan,
        h_ab=nan, rho_a=nan, rho_b=nan, n_crossings=0, miss_rho=nan, miss_v=nan,
        feasible=False, reason=reason,
    )


def coast_linked_transfer(
    rho2, alpha, steering="tangential", *, angles_deg=None, n_points=600
) -> CoastLinkedTransfer:
    """Two fixed-steering burns linked by a coast, from the E-h diagram (Sec. 2, Table 2-1).

    Parameters
    ----------
    rho2 : float
        Final orbit radius over the initial one, r_2/r_1 [-]; below 1 an inward transfer,
        solved as the image of the outward one (all results in units of the initial orbit).
    alpha : float
        Constant thrust acceleration over the initial orbit's gravity, f r_1^2/mu [-].
    steering : str
        "tangential" (beta = 0, Table 2-1; for rho2 < 1 against the velocity, beta = pi),
        "beta" (fixed angle from the velocity) or "psi" (fixed angle from the outward radial,
        Sec. 2.5).
    angles_deg : (float, float)
        The two burns' fixed angles [deg] for "beta" or "psi" (for the second burn: its
        angle on the real trajectory; the image uses pi - beta or -psi).
    n_points : int
        Samples of the returned path.

    Returns
    -------
    CoastLinkedTransfer
        Infeasible (``feasible=False`` and a ``reason``) when the traces do not cross.

    >>> t = coast_linked_transfer(1.5, 0.1)
    >>> round(t.char_velocity, 3), round(t.hohmann, 4), t.miss_rho < 1e-6
    (0.182, 0.1816, True)
    """
    from . import hohmann_char_velocity  # Eq. (2-9), through the public names

    rho2, alpha = float(rho2), float(alpha)
    mode, (ang1, ang2) = _steering(steering, angles_deg)
    shown = tuple(math.degrees(a) for a in (ang1, ang2)) if angles_deg is not None else (0.0, 0.0)
    key = str(steering).strip().casefold()
    if not (math.isfinite(rho2) and rho2 > 0.0 and rho2 != 1.0 and math.isfinite(alpha)
            and alpha > 0.0):
        return _infeasible(rho2, alpha, key, shown, math.nan,
                           "rho2 must be positive and not 1, and alpha must be positive")
    if rho2 < 1.0:
        return _inward(rho2, alpha, key, mode, ang1, ang2, shown, n_points)
    hoh = float(hohmann_char_velocity(rho2))
    E_lo, E_hi = -0.5, -0.5 / rho2
    # generous time limits: the characteristic velocity of a slow spiral ~ 1 - rho2^-1/2
    tau_max = 6.0 * (1.0 + 2.0 * hoh) / alpha + 20.0
    # burn 1 forward from the inner circular orbit
    s1 = _burn(alpha, mode, ang1, [1.0, math.pi / 2, 1.0, 0.0], tau_max, E_hi, +1.0)
    # image of burn 2 forward from the outer circular orbit: beta* = pi - beta, psi* = -psi
    img_angle = (math.pi - ang2) if mode == "beta" else -ang2
    v2 = rho2**-0.5
    s2 = _burn(alpha, mode, img_angle, [v2, math.pi / 2, rho2, 0.0], tau_max, E_lo, -1.0)
    hits = _crossings(s1, s2)
    if not hits:
        return _infeasible(rho2, alpha, key, shown, hoh,
                           "the two burns' E-h traces do not cross: no single-coast transfer")
    t_a, t_c = min(hits, key=lambda x: x[0] + x[1])
    ya, yc = s1.sol(t_a), s2.sol(t_c)
    energy, h = (float(v) for v in _eh(ya))
    if energy >= 0.0:
        return _infeasible(rho2, alpha, key, shown, hoh,
                           "the coast would be hyperbolic (traces cross at E >= 0)")
    sma = -0.5 / energy
    # point b is the reflection of c: same rho and v, phi_b = pi - phi_c
    rho_a, rho_b = float(ya[2]), float(yc[2])
    phi_b = math.pi - float(yc[1])
    nu_a, ecc = _true_anomaly(energy, h, rho_a, math.cos(ya[1]) >= 0.0)
    nu_b, _ = _true_anomaly(energy, h, rho_b, math.cos(phi_b) >= 0.0)
    d_nu = (nu_b - nu_a) % _TWO_PI
    d_tau = (_time_since_periapsis(nu_b, ecc, sma) - _time_since_periapsis(nu_a, ecc, sma)) % (
        _TWO_PI * sma**1.5
    )
    theta_a = float(ya[3])
    theta_b = theta_a + d_nu
    theta_2 = theta_b + float(yc[3])  # theta* = -theta measured back from 2
    tau_b = t_a + d_tau
    tau_2 = tau_b + t_c
    tau_p = t_a + t_c
    path, miss_rho, miss_v = _forward(alpha, mode, ang1, ang2, t_a, d_tau, t_c, rho2, n_points)
    reason = ""
    ok = miss_rho < 1e-6 and miss_v < 1e-6
    if not ok:
        reason = f"re-integration misses the orbit rho2 by {miss_rho:.2g} (radius)"
    return CoastLinkedTransfer(
        rho2=rho2, alpha=alpha, steering=key, angles_deg=shown,
        char_velocity=alpha * tau_p, hohmann=hoh,
        tau_a=t_a, tau_b=tau_b, tau_2=tau_2, tau_p=tau_p,
        theta_a_deg=math.degrees(theta_a), theta_b_deg=math.degrees(theta_b),
        theta_2_deg=math.degrees(theta_2),
        theta_p_deg=math.degrees(theta_a + float(yc[3])),
        E_ab=-2.0 * energy, energy_ab=energy, h_ab=h, rho_a=rho_a, rho_b=rho_b,
        n_crossings=len(hits), miss_rho=miss_rho, miss_v=miss_v, feasible=ok, reason=reason,
        E1=_eh(s1.y)[0], h1=_eh(s1.y)[1], E2=_eh(s2.y)[0], h2=_eh(s2.y)[1], **path,
    )


def _inward(rho2, alpha, key, mode, ang1, ang2, shown, n_points):
    """An inward transfer 1 -> rho2 < 1 as the image of the outward one rho2 -> 1.

    By the image theorem the inward path, run backwards and mirrored, is an outward transfer
    from the orbit rho2 to the orbit 1 with beta' = pi - beta (psi' = -psi) and the burns in the
    opposite order. In units of the orbit rho2: radii / rho2, alpha' = alpha rho2^2, times
    / rho2^3/2, speeds x rho2^1/2, energies x rho2, momenta / rho2^1/2.
    """
    from . import hohmann_char_velocity

    if key == "tangential":
        out = coast_linked_transfer(1.0 / rho2, alpha * rho2**2, n_points=n_points)
    elif mode == "beta":
        angles = (math.degrees(math.pi - ang2), math.degrees(math.pi - ang1))
        out = coast_linked_transfer(1.0 / rho2, alpha * rho2**2, "beta", angles_deg=angles,
                                    n_points=n_points)
    else:
        angles = (-math.degrees(ang2), -math.degrees(ang1))
        out = coast_linked_transfer(1.0 / rho2, alpha * rho2**2, "psi", angles_deg=angles,
                                    n_points=n_points)
    hoh = float(hohmann_char_velocity(rho2))
    if not out.feasible:
        return _infeasible(rho2, alpha, key, shown, hoh, out.reason)
    ts, ls = rho2**1.5, rho2  # time and length scales of the orbit rho2 in units of orbit 1
    burn1, coast = out.tau_2 - out.tau_b, out.tau_b - out.tau_a
    total = out.tau_2
    tau = (total - out.tau[::-1]) * ts
    seg = out.segment[::-1]
    return CoastLinkedTransfer(
        rho2=rho2, alpha=alpha, steering=key, angles_deg=shown,
        char_velocity=out.char_velocity * rho2**-0.5, hohmann=hoh,
        tau_a=burn1 * ts, tau_b=(burn1 + coast) * ts, tau_2=total * ts, tau_p=out.tau_p * ts,
        theta_a_deg=out.theta_2_deg - out.theta_b_deg,
        theta_b_deg=out.theta_2_deg - out.theta_a_deg,
        theta_2_deg=out.theta_2_deg, theta_p_deg=out.theta_p_deg,
        E_ab=out.E_ab / ls, energy_ab=out.energy_ab / ls, h_ab=out.h_ab * math.sqrt(ls),
        rho_a=out.rho_b * ls, rho_b=out.rho_a * ls, n_crossings=out.n_crossings,
        miss_rho=out.miss_rho, miss_v=out.miss_v, feasible=True, reason="",
        tau=tau, rho=out.rho[::-1] * ls, theta_rad=math.radians(out.theta_2_deg)
        - out.theta_rad[::-1], segment=np.where(seg == 0, 0, 3 - seg),
        E1=out.E2 / ls, h1=out.h2 * math.sqrt(ls), E2=out.E1 / ls, h2=out.h1 * math.sqrt(ls),
    )


def _forward(alpha, mode, ang1, ang2, t_a, d_tau, t_c, rho2, n_points):
    """Fly the transfer forward (burn, coast, burn) and measure the arrival miss."""
    from scipy.integrate import solve_ivp

    y = [1.0, math.pi / 2, 1.0, 0.0]
    t0 = 0.0
    parts = []
    for seg, (acc, ang, dt) in enumerate(((alpha, ang1, t_a), (0.0, 0.0, d_tau),
                                          (alpha, ang2, t_c))):
        sol = solve_ivp(_rhs(acc, mode, ang), (t0, t0 + dt), y, method="DOP853",
                        rtol=_RTOL, atol=_ATOL, dense_output=True)
        parts.append((seg, t0, t0 + dt, sol))
        y, t0 = sol.y[:, -1], t0 + dt
    v, phi, rho = y[0], y[1], y[2]
    vc = rho2**-0.5
    miss_rho = float(abs(rho - rho2) / rho2)
    miss_v = float(math.hypot(v * math.cos(phi), v * math.sin(phi) - vc) / vc)
    total = parts[-1][2]
    tau = np.linspace(0.0, total, int(n_points))
    rho_s, th_s, seg_s = np.empty_like(tau), np.empty_like(tau), np.empty(tau.shape, dtype=int)
    labels = (1, 0, 2)
    for seg, a, b, sol in parts:
        k = (tau >= a) & (tau <= b)
        if k.any():
            ys = sol.sol(tau[k])
            rho_s[k], th_s[k], seg_s[k] = ys[2], ys[3], labels[seg]
    return {"tau": tau, "rho": rho_s, "theta_rad": th_s, "segment": seg_s}, miss_rho, miss_v


#: Table 2-1's quantities in the order of the data file
TABLE_2_1_QUANTITIES = (
    "char_velocity", "tau_p", "tau_a", "tau_b", "tau_2", "theta_a_deg", "theta_p_deg",
    "theta_2_deg", "rho_a", "rho_b", "h_ab", "E_ab",
)


@functools.cache
def table_2_1_printed() -> dict:
    """Table 2-1 as printed (``data/table_2_1.toml``): {quantity: {(alpha, rho2): value}}.

    NaN marks a value the scan lost. ``theta_p_deg`` is the column the scan labels theta_b
    (it is the powered range angle theta_a + theta_2 - theta_b).

    >>> table_2_1_printed()["rho_a"][(0.02, 10.0)]
    4.1916
    """
    path = resources.files("lowthrust_tui.engine").joinpath("data/table_2_1.toml")
    data = tomllib.loads(path.read_text("utf-8"))
    out: dict = {}
    for quantity in TABLE_2_1_QUANTITIES:
        cells = {}
        for alpha in data["alphas"]:
            key = f"{alpha:g}"
            for rho2, value in zip(data["rho2"][key], data[quantity][key], strict=True):
                cells[(float(alpha), float(rho2))] = float(value)
        out[quantity] = cells
    return out


@dataclass(frozen=True)
class Table21Cell(EngineResult):
    """One cell of Table 2-1: printed beside regenerated."""

    quantity: str
    alpha: float
    rho2: float
    printed: float
    computed: float
    difference_pct: float  #: 100 (computed/printed - 1) [%] (NaN where nothing is printed)


def table_2_1() -> tuple[Table21Cell, ...]:
    """Table 2-1 regenerated by :func:`coast_linked_transfer`, cell by cell beside the print.

    Each (alpha, rho2) of the printed table (rho2 = 1.228 where it prints 1.228) is solved
    once (cached) with tangential steering.
    """
    printed = table_2_1_printed()
    cells = []
    for (alpha, rho2) in printed["rho_a"]:
        t = _table_transfer(alpha, rho2)
        for quantity in TABLE_2_1_QUANTITIES:
            pv = printed[quantity][(alpha, rho2)]
            cv = float(getattr(t, quantity))
            diff = 100.0 * (cv / pv - 1.0) if math.isfinite(pv) else math.nan
            cells.append(Table21Cell(quantity, alpha, rho2, pv, cv, diff))
    return tuple(cells)


@functools.lru_cache(maxsize=64)
def _table_transfer(alpha: float, rho2: float) -> CoastLinkedTransfer:
    return coast_linked_transfer(rho2, alpha, n_points=50)
