"""Dated 3D minimum-J transfers between real orbits (variable thrust, the indirect method).

Between the heliocentric states of two bodies at launch and at launch + T (ecliptic J2000,
:mod:`.ephemeris`), minimise J = ∫ a²/s(r) dt (power-limited, acceleration unbounded;
s ≡ 1 unless a power weight is given, :mod:`.power`). Canonical units inside: 1 AU, μ_Sun =
1, time unit 1 yr/2π.

Pontryagin, in Cartesian coordinates, with y = (r, v, λ_r, λ_v):

    a = −s(|r|) λ_v                      (the primer vector, scaled by the power weight)
    r' = v,   v' = −r/|r|³ + a
    λ_r' = −G λ_v + ½ |λ_v|² s'(|r|) r/|r|,   G = ∂g/∂r = 3 r rᵀ/|r|⁵ − I/|r|³
    λ_v' = −λ_r

Boundary conditions: r(0) = r_A, v(0) = v_A (with a launch V∞: v(0) = v_A + √C3 û, û free:
transversality puts λ_v(0) antiparallel to û, so v(0) = v_A − √C3 λ_v(0)/|λ_v(0)|);
rendezvous r(T) = r_B, v(T) = v_B; flyby r(T) = r_B, λ_v(T) = 0 (arrival V∞ reported).

The ends are fixed, so there is no symmetry to free: the winding (the total angle swept,
the revolutions) is the global choice. The scan solves each plausible prograde winding
(θ = θ₀ + 2πk about the departure orbit's normal, k around the mean motion over the trip)
from a first path that blends the two bodies' own orbits, and keeps the cheapest that
converges and flies: every answer is re-integrated forward (DOP853) under the found control,
its arrival miss reported (``miss_km``, ``miss_m_s``), NaN with a reason otherwise. The
two-point problem is solved by collocation (scipy's solve_bvp, analytic Jacobian).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._common import EngineResult, history_field
from .budget import check_budget
from .constants import AU_KM, AU_M_S2, JU_M2_S3, MISS_KM_PER_AU, MISS_M_S, TU_DAYS, VU_KM_S
from .ephemeris import body_state, resolve_body
from .epochs import EpochError, iso_date, mjd2000
from .power import resolve_power
from .ranges import (
    EFFICIENCY_PARAMETER_KM_S,
    LAUNCH_C3_KM2_S2,
    SPECIFIC_MASS_KG_PER_KW,
    TRIP_TIME_DAYS,
)

__all__ = ["DatedTransferResult", "dated_transfer", "DATED_KINDS"]

DATED_KINDS = ("rendezvous", "flyby")
#: Initial collocation nodes per radian of the winding (solve_bvp refines where needed).
NODES_PER_RAD = 4
#: solve_bvp tolerance of the scan (J only) and of the final answer.
SCAN_TOL = 1e-4
FINAL_TOL = 1e-6


@dataclass(frozen=True)
class DatedTransferResult(EngineResult):
    """One dated heliocentric transfer.

    Attributes
    ----------
    J : float
        The objective ∫ a²/s(r) dt [m²/s³] (= ∫ a² dt without a power weight); NaN when
        not converged.
    J_unweighted : float
        ∫ a² dt [m²/s³] of the same trajectory.
    T_days, T_powered_days : float
        Trip time and powered time [days] (equal for variable thrust).
    launch_mjd2000, arrival_mjd2000 : float
        Epochs [MJD2000 days, TDB]; ``launch``/``arrival`` the ISO dates.
    c3_km2_s2 : float
        Launch energy C3 = V∞² [km²/s²] given.
    v_inf_launch_km_s : float
        Launch V∞ magnitude [km/s] (√C3).
    v_inf_km_s : float
        Arrival V∞ [km/s] (0 for a rendezvous).
    revolutions : int
        Complete revolutions about the Sun of the winning winding (floor of the swept
        angle / 360°).
    transfer_angle_deg : float
        Heliocentric angle swept [deg].
    windings_tried : tuple
        (swept angle [deg], J [m²/s³]) of each winding the scan looked at: NaN where it did
        not converge, inf where its first path needed over PRUNE_FACTOR (100) times the best
        J and it was not solved.
    miss_km, miss_m_s : float
        Arrival position and velocity miss of the forward re-integration [km], [m/s].
    converged : bool
    reason : str
    kind, thrust, origin, target : str
    C_km_s, mu_w : float
        Constant thrust only (NaN here).
    n_burns, n_coasts : int
    t_days, x_au, y_au, z_au, r_au, a_m_s2 : arrays
        Histories: time from launch [days], position [AU], distance [AU], |a| [m/s²].
    """

    J: float
    J_unweighted: float
    T_days: float
    T_powered_days: float
    launch_mjd2000: float
    arrival_mjd2000: float
    c3_km2_s2: float
    v_inf_launch_km_s: float
    v_inf_km_s: float
    revolutions: int
    transfer_angle_deg: float
    miss_km: float
    miss_m_s: float
    converged: bool
    reason: str
    kind: str
    thrust: str
    origin: str
    target: str
    windings_tried: tuple = ()
    C_km_s: float = float("nan")
    mu_w: float = float("nan")
    n_burns: int = 1
    n_coasts: int = 0
    t_days: np.ndarray = history_field()
    x_au: np.ndarray = history_field()
    y_au: np.ndarray = history_field()
    z_au: np.ndarray = history_field()
    r_au: np.ndarray = history_field()
    a_m_s2: np.ndarray = history_field()

    @property
    def launch(self) -> str:
        return iso_date(self.launch_mjd2000)

    @property
    def arrival(self) -> str:
        return iso_date(self.arrival_mjd2000)


# ----------------------------------------------------------------------------------------
# The boundary-value problem (canonical units, τ = t/T)
# ----------------------------------------------------------------------------------------

@dataclass
class _Case:
    r0: np.ndarray
    v0: np.ndarray
    r1: np.ndarray
    v1: np.ndarray
    T: float                  # [TU]
    kind: str
    v_inf: float = 0.0        # launch V∞ magnitude [VU]
    power: object = None
    meta: dict = field(default_factory=dict)

    def bc(self, ya, yb):
        start_v = ya[3:6] - self.v0
        if self.v_inf > 0.0:
            lam = ya[9:12]
            start_v = start_v + self.v_inf * lam / max(float(np.linalg.norm(lam)), 1e-300)
        end = yb[3:6] - self.v1 if self.kind == "rendezvous" else yb[9:12]
        return np.concatenate((ya[0:3] - self.r0, start_v, yb[0:3] - self.r1, end))


def _weight(power, rho):
    if power is None:
        return 1.0, 0.0
    return power.s(rho), power.ds_dr(rho)


def _rhs(case: _Case):
    T, power = case.T, case.power

    def fun(tau, y):
        check_budget()
        r, v, lr, lv = y[0:3], y[3:6], y[6:9], y[9:12]
        rho = np.sqrt(np.sum(r * r, axis=0))
        s, ds = _weight(power, rho)
        ir3 = rho**-3
        rdotl = np.sum(r * lv, axis=0)
        g_lv = 3.0 * r * rdotl * rho**-5 - lv * ir3          # G λ_v
        lv2 = np.sum(lv * lv, axis=0)
        f = np.empty_like(y)
        f[0:3] = v
        f[3:6] = -r * ir3 - s * lv
        f[6:9] = -g_lv + 0.5 * lv2 * ds * r / rho
        f[9:12] = -lr
        return T * f

    return fun


def _jacobian(case: _Case):
    T, power = case.T, case.power
    eye = np.eye(3)[:, :, None]

    def jac(tau, y):
        r, lv = y[0:3], y[9:12]
        m = y.shape[1]
        rho = np.sqrt(np.sum(r * r, axis=0))
        s, ds = _weight(power, rho)
        rr = r[:, None, :] * r[None, :, :]
        G = 3.0 * rr * rho**-5 - eye * rho**-3                 # ∂g/∂r (symmetric)
        rdotl = np.sum(r * lv, axis=0)
        # ∂(G λ_v)/∂r: 3 (r λ_vᵀ + λ_v rᵀ + (r·λ_v) I)/ρ⁵ − 15 (r·λ_v) r rᵀ/ρ⁷
        dG = (3.0 * rho**-5 * (r[:, None, :] * lv[None, :, :] + lv[:, None, :] * r[None, :, :]
                               + eye * rdotl) - 15.0 * rdotl * rr * rho**-7)
        J = np.zeros((12, 12, m))
        J[0:3, 3:6] = eye
        J[3:6, 0:3] = G
        J[3:6, 9:12] = -eye * s
        J[6:9, 0:3] = -dG
        J[6:9, 9:12] = -G
        J[9:12, 6:9] = -eye
        if power is not None:
            _power_jacobian(J, power, r, lv, rho, s, ds)
        return T * J

    return jac


def _power_jacobian(J, power, r, lv, rho, s, ds):
    """The power weight's terms of the Jacobian (s'' by a central difference of s')."""
    h = 1e-6
    dds = (power.ds_dr(rho + h) - power.ds_dr(rho - h)) / (2 * h)
    rhat = r / rho
    lv2 = np.sum(lv * lv, axis=0)
    J[3:6, 0:3] -= lv[:, None, :] * (ds * rhat)[None, :, :]          # −λ_v ∂s/∂r
    # ½|λ_v|² ∂(s' r̂)/∂r = ½|λ_v|² (s'' r̂ r̂ᵀ + s' (I − r̂ r̂ᵀ)/ρ)
    outer = rhat[:, None, :] * rhat[None, :, :]
    eye = np.eye(3)[:, :, None]
    J[6:9, 0:3] += 0.5 * lv2 * (dds * outer + ds * (eye - outer) / rho)
    J[6:9, 9:12] += lv[None, :, :] * (ds * rhat)[:, None, :]


def _bc_jacobian(case: _Case):
    eye = np.eye(3)

    def bcjac(ya, yb):
        A = np.zeros((12, 12))
        B = np.zeros((12, 12))
        A[0:3, 0:3] = eye
        A[3:6, 3:6] = eye
        if case.v_inf > 0.0:
            lam = ya[9:12]
            n = max(float(np.linalg.norm(lam)), 1e-300)
            u = lam / n
            A[3:6, 9:12] = case.v_inf * (eye - np.outer(u, u)) / n
        B[6:9, 0:3] = eye
        end = slice(3, 6) if case.kind == "rendezvous" else slice(9, 12)
        B[9:12, end] = eye
        return A, B

    return bcjac


# ----------------------------------------------------------------------------------------
# First paths: the two bodies' own orbits blended in the departure plane, one per winding
# ----------------------------------------------------------------------------------------

@dataclass
class _Geometry:
    """The departure plane (e1 toward the launch position, e3 along the departure body's
    angular momentum) and the bodies' paths over the trip in its cylindrical coordinates;
    ``paths`` keeps the Cartesian paths (canonical) to cut the trip short."""

    frame: np.ndarray          # rows e1, e2, e3
    t: np.ndarray              # [TU] from launch
    rho0: np.ndarray
    th0: np.ndarray            # departure body's unwrapped angle, from 0
    z0: np.ndarray
    rho1: np.ndarray
    th1: np.ndarray            # target's unwrapped angle, ending at its geometric angle
    z1: np.ndarray
    paths: tuple = ()          # (r0 path, r1 path, v1 path), each (3, len(t))

    @property
    def theta_geom(self) -> float:
        """Prograde angle from the launch position to the arrival position [rad], in
        [0, 2π)."""
        return float(self.th1[-1]) % (2 * math.pi)

    def target_state(self, fraction: float):
        """The target's position and velocity at launch + fraction·T (canonical)."""
        from scipy.interpolate import make_interp_spline

        t = fraction * self.t[-1]
        _, r1, v1 = self.paths
        return (make_interp_spline(self.t, r1, k=5, axis=1)(t),
                make_interp_spline(self.t, v1, k=5, axis=1)(t))

    def trimmed(self, fraction: float) -> _Geometry:
        """The geometry of the trip cut to launch + fraction·T."""
        from scipy.interpolate import make_interp_spline

        t = np.linspace(0.0, fraction * self.t[-1], len(self.t))
        r0, r1, v1 = (make_interp_spline(self.t, p, k=5, axis=1)(t) for p in self.paths)
        return _geometry_of(self.frame, t, r0, r1, v1)


def _cylindrical(frame, x):
    p = frame @ x
    return np.hypot(p[0], p[1]), np.unwrap(np.arctan2(p[1], p[0])), p[2]


def _geometry(path0, path1, t) -> _Geometry:
    r0, v0 = path0[0][:, 0], path0[1][:, 0]
    e1 = r0 / np.linalg.norm(r0)
    e3 = np.cross(r0, v0)
    e3 /= np.linalg.norm(e3)
    frame = np.array([e1, np.cross(e3, e1), e3])
    return _geometry_of(frame, t, path0[0], path1[0], path1[1])


def _geometry_of(frame, t, r0, r1, v1) -> _Geometry:
    rho0, th0, z0 = _cylindrical(frame, r0)
    rho1, th1, z1 = _cylindrical(frame, r1)
    th0 = th0 - th0[0]
    th1 = th1 - th1[-1] + (th1[-1] % (2 * math.pi))
    return _Geometry(frame, t, rho0, th0, z0, rho1, th1, z1, (r0, r1, v1))


def _profile(case: _Case, geo: _Geometry, n: int):
    """τ, the blended distance ρ(τ) and height z(τ) in the departure frame, and the local
    circular angular rate along them (canonical)."""
    from scipy.interpolate import make_interp_spline

    tau = np.linspace(0.0, 1.0, max(n, 2 * len(geo.t)))
    tg = geo.t / case.T
    h = 3 * tau**2 - 2 * tau**3

    def along(a, b):
        return (1 - h) * make_interp_spline(tg, a, k=5)(tau) + h * make_interp_spline(
            tg, b, k=5)(tau)

    rho, z = along(geo.rho0, geo.rho1), along(geo.z0, geo.z1)
    return tau, rho, z, (rho * rho + z * z) ** -0.75


def _windings(case: _Case, geo: _Geometry) -> list[float]:
    """Total prograde angles θ₀ + 2πk to try first: k around the local circular motion
    along the blended path (the spiral's natural winding)."""
    tau, _, _, rate = _profile(case, geo, 101)
    natural = case.T * float(np.trapezoid(rate, tau))
    base = geo.theta_geom
    k_nat = round((natural - base) / (2 * math.pi))
    ks = sorted({max(0, k) for k in (k_nat - 1, k_nat, k_nat + 1)})
    return [base + 2 * math.pi * k for k in ks if base + 2 * math.pi * k > 0.05]


def _guess(case: _Case, geo: _Geometry, theta_total: float, n: int):
    """(τ, y): a spiral blending the two bodies' distances and heights, its angle advancing
    at the local circular rate to θ_total, and the costates its acceleration needs
    (a = −s λ_v, λ_r = −λ_v'), differentiated as quintic splines."""
    from scipy.integrate import cumulative_trapezoid
    from scipy.interpolate import make_interp_spline

    tau, rho, z, rate = _profile(case, geo, n)
    F = cumulative_trapezoid(rate, tau, initial=0.0)
    th = theta_total * F / F[-1]
    r = geo.frame.T @ np.array([rho * np.cos(th), rho * np.sin(th), z])
    t = tau * case.T
    spline = make_interp_spline(t, r, k=5, axis=1)
    v = spline(t, 1)
    acc = spline(t, 2) + r / np.sqrt(np.sum(r * r, axis=0)) ** 3
    s = 1.0 if case.power is None else case.power.s(np.sqrt(np.sum(r * r, axis=0)))
    lv = -acc / s
    lr = -make_interp_spline(t, lv, k=5, axis=1)(t, 1)
    pick = np.linspace(0, len(tau) - 1, n).round().astype(int)
    return tau[pick], np.vstack((r, v, lr, lv))[:, pick]


# ----------------------------------------------------------------------------------------
# Solving, checking, scanning
# ----------------------------------------------------------------------------------------

#: Tolerances of the staged solve: solve_bvp refines its mesh where the residual is large and
#: never coarsens it, so a first guess far from the solution piles up nodes (1,772 nodes
#: for a path that needs 84): each stage is solved loosely, resampled on a uniform mesh
#: and solved again tighter.
STAGES = (3e-2, 1e-3)


def _bvp(case: _Case, tau, y, tol, stages=STAGES):
    """solve_bvp in stages from the guess (τ, y) to ``tol``; the solution or None."""
    from scipy.integrate import solve_bvp

    n = len(tau)
    fun, jac, bcjac = _rhs(case), _jacobian(case), _bc_jacobian(case)
    sol = None
    for stage_tol in [t for t in stages if t > tol] + [tol]:
        with np.errstate(all="ignore"):
            try:
                sol = solve_bvp(fun, case.bc, tau, y, fun_jac=jac, bc_jac=bcjac,
                                tol=stage_tol, max_nodes=20 * n)
            except (ValueError, np.linalg.LinAlgError, FloatingPointError):
                return None
        if sol.status != 0 or not np.all(np.isfinite(sol.y)):
            return None
        if np.min(np.sum(sol.y[0:3] ** 2, axis=0)) < 0.05**2:      # through the Sun
            return None
        tau = np.linspace(0.0, 1.0, max(n, min(len(sol.x), 3 * n)))
        y = sol.sol(tau)
    return sol


def _J_of(case: _Case, sol):
    """(∫ a²/s dt, ∫ a² dt) [canonical] by Simpson on the collocation interpolant."""
    from scipy.integrate import simpson

    tau = np.linspace(0.0, 1.0, max(401, 4 * len(sol.x) + 1))
    y = sol.sol(tau)
    rho = np.sqrt(np.sum(y[0:3] ** 2, axis=0))
    s = 1.0 if case.power is None else case.power.s(rho)
    lv2 = np.sum(y[9:12] ** 2, axis=0)
    return (float(case.T * simpson(s * lv2, x=tau)),
            float(case.T * simpson(s * s * lv2, x=tau)))


def _swept_angle(sol) -> float:
    """Heliocentric angle swept by a solution [rad] (summed between the mesh nodes)."""
    tau = np.linspace(0.0, 1.0, max(201, 2 * len(sol.x)))
    r = sol.sol(tau)[0:3]
    cross = np.linalg.norm(np.cross(r[:, :-1].T, r[:, 1:].T), axis=1)
    dot = np.sum(r[:, :-1] * r[:, 1:], axis=0)
    return float(np.sum(np.arctan2(cross, dot)))


def _forward(case: _Case, sol):
    """Fly the found control forward (DOP853) from the launch state; returns (r, v, J_w,
    J) at arrival, canonical, or None."""
    from scipy.integrate import solve_ivp

    T, power = case.T, case.power
    v_start = sol.y[3:6, 0]

    def rhs(t, x):
        check_budget()
        r = x[0:3]
        rho = math.sqrt(float(r @ r))
        s = 1.0 if power is None else float(power.s(rho))
        a = -s * sol.sol(t / T)[9:12]
        a2 = float(a @ a)
        return np.concatenate((x[3:6], -r / rho**3 + a, [a2 / s, a2]))

    x0 = np.concatenate((case.r0, v_start, [0.0, 0.0]))
    with np.errstate(all="ignore"):
        out = solve_ivp(rhs, (0.0, T), x0, method="DOP853", rtol=1e-10, atol=1e-12)
    if not out.success:
        return None
    return out.y[0:3, -1], out.y[3:6, -1], float(out.y[6, -1]), float(out.y[7, -1])


@dataclass
class _Local:
    case: _Case
    sol: object
    J: float
    theta: float


def _solve_winding(case: _Case, geo: _Geometry, theta_total: float, tol: float,
                   warm: _Local | None = None):
    """The winding θ_total from the neighbouring grid cell's solution of it (``warm``, one
    stage) or, failing that, from a first path."""
    n = int(min(1500, max(31, NODES_PER_RAD * theta_total)))
    if warm is not None:
        tau = np.linspace(0.0, 1.0, n)
        sol = _bvp(case, tau, warm.sol.sol(tau), tol, stages=())
        if sol is not None:
            return _Local(case, sol, _J_of(case, sol)[0], _swept_angle(sol))
    tau, y = _guess(case, geo, theta_total, n)
    sol = _bvp(case, tau, y, tol)
    if sol is None:
        return None
    return _Local(case, sol, _J_of(case, sol)[0], _swept_angle(sol))


def _bin(theta: float) -> int:
    return int(round(theta / (math.pi / 2)))


#: A winding whose first path needs more than this many times the J of the best solution
#: found is not solved (measured over Earth-Mars 150-700 d: a converged optimum's first path
#: needs up to 32 times its J; the windings pruned needed 100-3000 times more and failed
#: or converged back onto a cheaper winding).
PRUNE_FACTOR = 100.0


def _guess_J(case: _Case, geo: _Geometry, theta_total: float) -> float:
    """∫ a²/s dt [canonical] of the first path of a winding (an estimate from above)."""
    from scipy.integrate import simpson

    tau, y = _guess(case, geo, theta_total, 121)
    rho = np.sqrt(np.sum(y[0:3] ** 2, axis=0))
    s = 1.0 if case.power is None else case.power.s(rho)
    return float(case.T * simpson(s * np.sum(y[9:12] ** 2, axis=0), x=tau))


def _revs(loc: _Local) -> int:
    """The winding of a solution in quarter-turn bins (two solutions in one bin are one)."""
    return int(round(loc.theta / (math.pi / 2)))


def _keep(found: dict, tried: list, loc: _Local | None, theta: float) -> None:
    tried.append((math.degrees(loc.theta if loc else theta),
                  loc.J * JU_M2_S3 if loc else math.nan))
    if loc is not None and (_revs(loc) not in found or loc.J < found[_revs(loc)].J):
        found[_revs(loc)] = loc


def _extend(case: _Case, geo: _Geometry, found: dict, tried: list, attempted: set) -> None:
    """While the cheapest winding found is the highest (lowest) one found, try one
    revolution more (less) from a first path (a winding already tried, or one whose first
    path needs PRUNE_FACTOR times the best J, is not tried)."""
    for direction in (+1, -1):
        for _ in range(4):
            best = min(found.values(), key=lambda loc: loc.J)
            edge = max(found) if direction > 0 else min(found)
            theta = best.theta + direction * 2 * math.pi
            if _revs(best) != edge or theta <= 0.05 or _bin(theta) in attempted:
                break
            attempted.add(_bin(theta))
            if _guess_J(case, geo, theta) > PRUNE_FACTOR * best.J:
                tried.append((math.degrees(theta), math.inf))
                break
            before = len(found)
            _keep(found, tried, _solve_winding(case, geo, theta, SCAN_TOL), theta)
            if len(found) == before:
                break


#: Most steps of the trip-time continuation (Earth-Mercury rendezvous 200 → 400 d: ~70).
MAX_CONTINUATION_STEPS = 150


def _by_time_continuation(case: _Case, geo: _Geometry) -> _Local | None:
    """Where no winding converges from a first path (long trips to inner or eccentric
    targets): a shorter trip from the same launch that does, then continuation in the trip
    time (the arrival sliding along the target's orbit) out to the real one."""
    T_goal, loc = case.T, None
    for fraction in (0.7, 0.5, 0.35, 0.25):
        short = _shortened(case, geo, fraction)
        for theta in _windings(short, geo.trimmed(fraction)):
            trial = _solve_winding(short, geo.trimmed(fraction), theta, SCAN_TOL)
            if trial is not None and (loc is None or trial.J < loc.J):
                loc = trial
        if loc is not None:
            break
    # steps in which the arrival point moves at most ~20° along the target's orbit
    rate = float(np.max(np.abs(np.gradient(geo.th1, geo.t))))
    max_step = min(0.15 * T_goal, 0.35 / max(rate, 1e-9))
    step, steps = max_step, 0
    while loc is not None and loc.case.T < T_goal * (1 - 1e-12):
        steps += 1
        if steps > MAX_CONTINUATION_STEPS:
            return None
        T = min(T_goal, loc.case.T + step)
        nxt_case = _shortened(case, geo, T / T_goal)
        tau = np.linspace(0.0, 1.0, int(min(400, max(31, 2 * NODES_PER_RAD * loc.theta))))
        sol = _bvp(nxt_case, tau, loc.sol.sol(tau), SCAN_TOL, stages=())
        if sol is None:
            step /= 2
            if step < 0.02 * max_step:
                return None
            continue
        loc = _Local(nxt_case, sol, _J_of(nxt_case, sol)[0], _swept_angle(sol))
        step = min(max_step, 1.5 * step)
    return loc


def _shortened(case: _Case, geo: _Geometry, fraction: float) -> _Case:
    """The case with the arrival at launch + fraction·T (the target where it is then)."""
    from dataclasses import replace

    if fraction >= 1.0:
        return case
    r1, v1 = geo.target_state(fraction)
    return replace(case, T=case.T * fraction, r1=r1, v1=v1)


def _scan(case: _Case, geo: _Geometry, warm: dict | None = None):
    """The windings around the natural one solved from first paths, the cheapest first path
    first, one whose first path needs PRUNE_FACTOR times the best J found not solved
    (listed with J = inf), and one more or less while the cheapest is at the edge; the
    cheapest polished; where none converges,
    continuation in the trip time. ``warm`` (a porkchop's neighbouring cell): its solution
    of each winding, by winding, seeds the same winding here, and is replaced by this
    cell's. Returns (best _Local or None, [(swept angle [deg], J [m²/s³] or NaN)])."""
    found, tried = {}, []
    seeds = {} if warm is None else warm
    windings = sorted((_guess_J(case, geo, theta), theta) for theta in _windings(case, geo))
    attempted = {_bin(theta) for _, theta in windings}
    for guess_J, theta in windings:
        if found and guess_J > PRUNE_FACTOR * min(loc.J for loc in found.values()):
            tried.append((math.degrees(theta), math.inf))
            continue
        loc = _solve_winding(case, geo, theta, SCAN_TOL, seeds.get(_bin(theta)))
        _keep(found, tried, loc, theta)
        if loc is not None:
            seeds[_bin(theta)] = loc
        else:
            seeds.pop(_bin(theta), None)
    if found:
        _extend(case, geo, found, tried, attempted)
    else:
        loc = _by_time_continuation(case, geo)
        _keep(found, tried, loc, math.nan)
    if not found:
        return None, tried
    for loc in sorted(found.values(), key=lambda loc: loc.J):
        final = _bvp(case, loc.sol.x, loc.sol.y, FINAL_TOL, stages=())
        if final is not None:
            return _Local(case, final, _J_of(case, final)[0], _swept_angle(final)), tried
    return min(found.values(), key=lambda loc: loc.J), tried


# ----------------------------------------------------------------------------------------
# Public API
# ----------------------------------------------------------------------------------------

def _inputs(origin, target, launch, T_days, c3, kind):
    """Checked inputs: (body A, body B, launch [MJD2000], T [days], C3, kind)."""
    body_a, body_b = resolve_body(origin), resolve_body(target)
    if body_a.key == body_b.key and body_a.elements == body_b.elements:
        raise EpochError("the target is the departure body", "target")
    t0 = mjd2000(launch, path="launch")
    try:
        T = float(T_days)
    except (TypeError, ValueError):
        raise EpochError(f"trip time must be a number of days, got {T_days!r}",
                         "T_days") from None
    if not TRIP_TIME_DAYS.contains(T):
        raise EpochError(f"trip time must be {TRIP_TIME_DAYS.text()}, got {T_days!r}",
                         "T_days")
    try:
        c3 = float(c3)
    except (TypeError, ValueError):
        raise EpochError(f"C3 must be a number of km²/s², got {c3!r}", "c3") from None
    if not LAUNCH_C3_KM2_S2.contains(c3):
        raise EpochError(f"C3 must be {LAUNCH_C3_KM2_S2.text()}, got {c3!r}", "c3")
    k = str(kind).strip().casefold()
    if k not in DATED_KINDS:
        raise EpochError(f"kind must be 'rendezvous' or 'flyby', got {kind!r}", "kind")
    return body_a, body_b, t0, T, c3, k


def _case(body_a, body_b, t0, T_days, c3, kind, power, ephemeris):
    """The canonical problem and the bodies' paths over the trip (for first guesses)."""
    t = t0 + np.linspace(0.0, T_days, int(min(2001, max(97, T_days / 4))))
    path0 = body_state(body_a, t, ephemeris=ephemeris)
    path1 = body_state(body_b, t, ephemeris=ephemeris)
    to_du = 1.0 / AU_KM
    to_vu = 1.0 / VU_KM_S
    case = _Case(path0[0][:, 0] * to_du, path0[1][:, 0] * to_vu, path1[0][:, -1] * to_du,
                 path1[1][:, -1] * to_vu, T_days / TU_DAYS, kind,
                 math.sqrt(c3) * to_vu, power)
    geo = _geometry((path0[0] * to_du, path0[1] * to_vu), (path1[0] * to_du,
                                                            path1[1] * to_vu), (t - t0) / TU_DAYS)
    return case, geo


def dated_transfer(origin, target, launch, T_days, *, c3=0.0, kind="rendezvous",
                   thrust="variable", power=None, ephemeris=None, alpha_w=5.0,
                   d=20.0) -> DatedTransferResult:
    """The 3D variable-thrust minimum-J transfer between two bodies at dates.

    Parameters
    ----------
    origin, target : str or Elements
        Planets (``"earth"`` is the Earth-Moon barycentre), built-in small bodies
        (``"vesta"``, ``"67P"``) or :class:`~.kepler.Elements`.
    launch : float or str
        Launch epoch: MJD2000 days (TDB) or an ISO date ``"2028-10-01"``.
    T_days : float
        Trip time [days] (5-40000); arrival = launch + T.
    c3 : float
        Launch energy C3 = V∞² [km²/s²] (0-225, ``ranges.LAUNCH_C3_KM2_S2``); its direction
        is optimised.
    kind : {"rendezvous", "flyby"}
        Match the target's position and velocity, or its position (arrival V∞ reported).
    thrust : {"variable", "constant"}
        "variable": power-limited, acceleration unbounded (this module's indirect solver).
        "constant": constant thrust with optimum coast, C and μw for the largest payload at
        ``alpha_w`` [kg/kW] and ``d`` [km/s] (:mod:`.dated_direct`), seeded by the
        variable-thrust answer.
    power : None, str or PowerWeight
        Weight s(r) of the objective ∫ a²/s(r) dt (:mod:`.power`); None: s ≡ 1 (variable
        thrust only).
    ephemeris : None, "de421" or DEKernel
        Planet ephemeris (:func:`~.ephemeris.body_state`).
    alpha_w, d : float
        Constant thrust only: powerplant specific mass [kg/kW], efficiency parameter [km/s].

    Returns
    -------
    DatedTransferResult
        J [m²/s³], the winning winding (``revolutions``), the forward-integration miss; NaN
        with a ``reason`` when no winding converges or the check fails.
    """
    body_a, body_b, t0, T, c3, kind = _inputs(origin, target, launch, T_days, c3, kind)
    thrust = _check_thrust(thrust, power, alpha_w, d)
    return solve_checked(body_a, body_b, t0, T, c3, kind, thrust, resolve_power(power),
                         ephemeris, float(alpha_w), float(d))


def solve_checked(body_a, body_b, t0, T, c3, kind, thrust, power, ephemeris, alpha_w, d,
                  warm: dict | None = None) -> DatedTransferResult:
    """:func:`dated_transfer` on checked inputs (resolved bodies, MJD2000 launch, power
    weight object); ``warm`` carries a porkchop's neighbouring cell's solutions."""
    case, geo = _case(body_a, body_b, t0, T, c3, kind, power, ephemeris)
    case.meta = {"origin": body_a.label, "target": body_b.label, "launch": t0, "T": T,
                 "c3": c3}
    best, tried = _scan(case, geo, warm)
    variable = _result(case, best, tried)
    if thrust == "variable":
        return variable
    return _constant_result(case, best, variable, alpha_w, d)


def _check_thrust(thrust, power, alpha_w, d) -> str:
    t = str(thrust).strip().casefold()
    if t not in ("variable", "constant"):
        raise EpochError(f"thrust must be 'variable' or 'constant', got {thrust!r}", "thrust")
    if t == "constant":
        if resolve_power(power) is not None:
            raise EpochError("a power weight is for variable thrust; constant thrust is "
                             "sized at constant power", "power")
        for name, value, rng in (("alpha_w", alpha_w, SPECIFIC_MASS_KG_PER_KW),
                                 ("d", d, EFFICIENCY_PARAMETER_KM_S)):
            try:
                number = float(value)
            except (TypeError, ValueError):
                raise EpochError(f"must be a number, got {value!r}", name) from None
            if not rng.contains(number):
                raise EpochError(f"must be {rng.text()}, got {value!r}", name)
    return t


def _result(case: _Case, loc: _Local | None, tried) -> DatedTransferResult:
    meta = case.meta
    common = dict(T_days=meta["T"], T_powered_days=meta["T"], launch_mjd2000=meta["launch"],
                  arrival_mjd2000=meta["launch"] + meta["T"], c3_km2_s2=meta["c3"],
                  v_inf_launch_km_s=math.sqrt(meta["c3"]), kind=case.kind, thrust="variable",
                  origin=meta["origin"], target=meta["target"], windings_tried=tuple(tried))
    nan = math.nan
    if loc is None:
        return DatedTransferResult(J=nan, J_unweighted=nan, v_inf_km_s=nan, revolutions=-1,
                                   transfer_angle_deg=nan, miss_km=nan, miss_m_s=nan,
                                   converged=False, reason="no winding of the transfer "
                                   "converged (boundary-value solver)", **common)
    fwd = _forward(case, loc.sol)
    J_w, J_plain = _J_of(case, loc.sol)
    problems, miss_km, miss_m_s, v_inf = _check(case, loc, fwd, J_w)
    converged = not problems
    tau = np.linspace(0.0, 1.0, 401)
    y = loc.sol.sol(tau)
    rho = np.sqrt(np.sum(y[0:3] ** 2, axis=0))
    s = 1.0 if case.power is None else case.power.s(rho)
    return DatedTransferResult(
        J=J_w * JU_M2_S3 if converged else nan,
        J_unweighted=J_plain * JU_M2_S3 if converged else nan,
        v_inf_km_s=v_inf if converged else nan,
        revolutions=int(loc.theta // (2 * math.pi)),
        transfer_angle_deg=math.degrees(loc.theta), miss_km=miss_km, miss_m_s=miss_m_s,
        converged=converged, reason="; ".join(problems),
        t_days=tau * case.T * TU_DAYS, x_au=y[0], y_au=y[1], z_au=y[2], r_au=rho,
        a_m_s2=s * np.sqrt(np.sum(y[9:12] ** 2, axis=0)) * AU_M_S2, **common)


def _check(case: _Case, loc: _Local, fwd, J_w):
    """Problems found by the forward flight, the misses [km], [m/s] and the arrival V∞."""
    nan = math.nan
    if fwd is None:
        return ["the forward re-integration failed"], nan, nan, nan
    r_end, v_end, J_fwd, _ = fwd
    miss_km = float(np.linalg.norm(r_end - case.r1)) * AU_KM
    dv = float(np.linalg.norm(v_end - case.v1)) * VU_KM_S
    miss_m_s = 0.0 if case.kind == "flyby" else dv * 1e3
    v_inf = dv if case.kind == "flyby" else 0.0
    problems = []
    if not miss_km <= MISS_KM_PER_AU * max(1.0, float(np.linalg.norm(case.r1))):
        problems.append(f"forward re-integration misses the target by {miss_km:.3g} km")
    if not miss_m_s <= MISS_M_S:
        problems.append(f"forward re-integration misses the arrival velocity by "
                        f"{miss_m_s:.3g} m/s")
    if not abs(J_fwd - J_w) <= 1e-3 * J_w + 1e-12:
        problems.append(f"the quadrature of the control disagrees with the collocation J "
                        f"({J_fwd * JU_M2_S3:.6g} vs {J_w * JU_M2_S3:.6g} m²/s³)")
    return problems, miss_km, miss_m_s, v_inf


def _constant_result(case: _Case, loc: _Local | None, variable: DatedTransferResult,
                     alpha_w: float, d: float) -> DatedTransferResult:
    """Constant thrust with coast (:func:`.dated_direct.direct_constant_transfer`) seeded
    by the variable-thrust solution, flown forward and checked like it."""
    from dataclasses import replace

    from .dated_direct import direct_constant_transfer, fly_constant

    nan = math.nan
    failed = replace(variable, J=nan, J_unweighted=nan, T_powered_days=nan, thrust="constant",
                     converged=False, v_inf_km_s=nan, n_burns=0, n_coasts=0)
    if loc is None or not variable.converged:
        return replace(failed, reason="no variable-thrust solution to start the "
                       "constant-thrust solve from: " + (variable.reason or "not converged"))
    summary = direct_constant_transfer(case, loc.sol, variable.J, alpha_w=alpha_w, d=d)
    if "J" not in summary:
        return replace(failed, reason=summary["reason"])
    flown = fly_constant(case, summary)
    problems = [] if summary["success"] else ["the optimiser (IPOPT) did not report "
                                              "convergence"]
    if flown is None:
        return replace(failed, reason="the forward re-integration failed")
    r_end, v_end, J_fwd, t, x = flown
    miss_km = float(np.linalg.norm(r_end - case.r1)) * AU_KM
    dv = float(np.linalg.norm(v_end - case.v1)) * VU_KM_S
    miss_m_s = 0.0 if case.kind == "flyby" else dv * 1e3
    J = summary["J"]
    if not miss_km <= MISS_KM_PER_AU * max(1.0, float(np.linalg.norm(case.r1))) or \
            not miss_m_s <= MISS_M_S:
        problems.append(f"re-integration misses the target by {miss_km:.3g} km, "
                        f"{miss_m_s:.3g} m/s")
    if not abs(J_fwd * JU_M2_S3 - J) <= 1e-6 * max(J, 1e-12):
        problems.append(f"J identity fails: quadrature {J_fwd * JU_M2_S3:.6g} vs "
                        f"F C (1/m_f − 1/m_0) {J:.6g}")
    if summary["mu_L"] <= 0.0:
        problems.append(f"no payload at this trip time (best μ_L = {summary['mu_L']:.3g}: "
                        "α_w too large for this trip)")
    ok = not problems
    rho = np.sqrt(np.sum(x[0:3] ** 2, axis=0))
    return replace(
        failed, J=J if ok else nan, J_unweighted=J if ok else nan,
        T_powered_days=summary["T_powered_days"] if ok else nan,
        C_km_s=summary["C_km_s"] if ok else nan, mu_w=summary["mu_w"] if ok else nan,
        v_inf_km_s=(dv if case.kind == "flyby" else 0.0) if ok else nan,
        n_burns=summary["n_burns"], n_coasts=summary["n_coasts"], miss_km=miss_km,
        miss_m_s=miss_m_s, converged=ok, reason="; ".join(problems),
        t_days=t * TU_DAYS, x_au=x[0], y_au=x[1], z_au=x[2], r_au=rho,
        a_m_s2=np.where(np.gradient(x[6]) < 0, summary["a0"] / x[6], 0.0) * AU_M_S2)
