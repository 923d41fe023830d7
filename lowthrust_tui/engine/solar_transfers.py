"""Solar-electric trajectory characteristic: minimum J_eff = ∫ a²/s(r) dt between coplanar
circular orbits.

With an ideal engine (efficiency η, any exhaust velocity) on the power P0 s(r) an array gives
at r (P0 its power at 1 AU), the jet power is η P0 s(r) = F²/(2 ṁ), so

    d(1/m)/dt = ṁ/m² = a² / (2 η P0 s(r)),   1/m_f − 1/m_0 = J_eff / (2 η P0),          (1)
    J_eff = ∫ a²/s(r) dt                                                                 (2)

and the handbook's sizing (Sec. II, with P0 the power at 1 AU) carries over unchanged with J_eff
in J's place. For s ≡ 1 (constant power) J_eff is the handbook's J.

Minimising ½∫|a|²/s(r) dt (derived here): with the Hamiltonian

    H = ½|a|²/s(r) + λ_r u + λ_θ v/r + λ_u (v²/r − μ/r² + a_r) + λ_v (−u v/r + a_t),

∂H/∂a = 0 gives a = −s(r) (λ_u, λ_v): the primer vector scaled by the power the array gives.
The state equations take that control; the costates are those of constant power except

    λ_r' = −∂H/∂r = [λ_θ v/r² + λ_u (v²/r² − 2μ/r³) − λ_v u v/r²] + ½ s'(r) (λ_u² + λ_v²),   (3)

the last term from ∂(½|a|²/s)/∂r = −½|a|² s'/s² = −½ s' |λ|² at the optimum. s depends on r
alone, so rotational symmetry still holds: a free phase is λ_θ = 0 (free final angle). The
boundary-value problem is solved by collocation (scipy's solve_bvp, analytic Jacobian), started
from the constant-power optimum of the same case (``transfers.min_J_transfer``) and continued
in ε (s_ε = 1 − ε + ε s) where the step to the full s does not converge at once. Each answer is
re-integrated forward (DOP853) under the found control a(t) to measure the arrival miss, and
∫a²/s dt along the re-integration must equal the collocation's J_eff.

A direct method checks the equations (:func:`solar_J_direct`): a CasADi/IPOPT LGL collocation
of the same objective that knows nothing of Eq. (3).

Units at the interface: radii in AU, days, degrees, J_eff in m²/s³, km and m/s for misses;
canonical units inside (1 AU, μ_sun = 1, 1 yr/2π).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .budget import check_budget
from .constants import AU_KM, AU_M_S2, JU_M2_S3, MISS_KM_PER_AU, MISS_M_S, TU_DAYS, VU_KM_S
from .ranges import LAUNCH_V_INF_KM_S
from .transfers import TransferResult

__all__ = ["SolarTransferResult", "solar_J_transfer", "solar_J_direct", "POWER_MODES"]

POWER_MODES = ("constant", "solar")


@dataclass(frozen=True)
class SolarTransferResult(TransferResult):
    """A minimum-J_eff transfer on solar-electric power (``J`` is J_eff = ∫a²/s dt).

    Attributes (beyond :class:`~lowthrust_tui.engine.transfers.TransferResult`)
    ----------
    power : str
        "solar" (the array's power falls with distance) or "constant".
    J_constant : float
        The constant-power minimum J of the same case [m²/s³] (the start of the solve).
    s_hist : numpy array
        The power weight s(r) along the path [-], beside ``t_days``.
    """

    power: str = "solar"
    J_constant: float = float("nan")
    s_hist: np.ndarray = None


# --------------------------------------------------------------------------------------
# The boundary-value problem with the power weight
# --------------------------------------------------------------------------------------

class _Weight:
    """s_ε(r) = 1 − ε + ε s(r) with its first two derivatives, from a power-weight object
    (``s(r_au)``, ``ds_dr(r_au)``; s'' by central differences of ds_dr)."""

    def __init__(self, power, eps: float = 1.0):
        self.power, self.eps = power, float(eps)

    def values(self, r):
        e = self.eps
        s = 1.0 - e + e * np.asarray(self.power.s(r), dtype=float)
        d1 = e * np.asarray(self.power.ds_dr(r), dtype=float)
        h = 1e-6
        d2 = e * (np.asarray(self.power.ds_dr(r + h))
                  - np.asarray(self.power.ds_dr(r - h))) / (2 * h)
        return s, d1, d2


def _rhs(T: float, weight: _Weight, fixed: bool):
    """f(τ, y, p) and its Jacobians (times T, τ = t/T); y = (r, θ, u, v, λ_r, λ_u, λ_v),
    p = (λ_θ,) when the final angle is fixed (μ = 1)."""

    def fun(tau, y, p=None):
        check_budget()
        r, _, u, v, lr, lu, lv = y
        lt = p[0] if fixed else 0.0
        s, ds, _ = weight.values(r)
        ir = 1.0 / r
        ir2 = ir * ir
        f = np.empty_like(y)
        f[0] = u
        f[1] = v * ir
        f[2] = v * v * ir - ir2 - s * lu
        f[3] = -u * v * ir - s * lv
        f[4] = (lt * v * ir2 + lu * (v * v * ir2 - 2.0 * ir2 * ir) - lv * u * v * ir2
                + 0.5 * ds * (lu * lu + lv * lv))
        f[5] = -lr + lv * v * ir
        f[6] = -lt * ir - 2.0 * lu * v * ir + lv * u * ir
        return T * f

    def jac(tau, y, p=None):
        r, _, u, v, lr, lu, lv = y
        lt = p[0] if fixed else 0.0
        s, ds, d2s = weight.values(r)
        ir = 1.0 / r
        ir2, ir3 = ir * ir, ir * ir * ir
        J = np.zeros((7, 7, y.shape[1]))
        J[0, 2] = 1.0
        J[1, 0], J[1, 3] = -v * ir2, ir
        J[2, 0] = -v * v * ir2 + 2.0 * ir3 - ds * lu
        J[2, 3], J[2, 5] = 2.0 * v * ir, -s
        J[3, 0] = u * v * ir2 - ds * lv
        J[3, 2], J[3, 3], J[3, 6] = -v * ir, -u * ir, -s
        J[4, 0] = (-2.0 * lt * v * ir3 + lu * (-2.0 * v * v * ir3 + 6.0 * ir2 * ir2)
                   + 2.0 * lv * u * v * ir3 + 0.5 * d2s * (lu * lu + lv * lv))
        J[4, 2] = -lv * v * ir2
        J[4, 3] = lt * ir2 + 2.0 * lu * v * ir2 - lv * u * ir2
        J[4, 5] = v * v * ir2 - 2.0 * ir3 + ds * lu
        J[4, 6] = -u * v * ir2 + ds * lv
        J[5, 0], J[5, 3], J[5, 4], J[5, 6] = -lv * v * ir2, lv * ir, -1.0, v * ir
        J[6, 0] = lt * ir2 + 2.0 * lu * v * ir2 - lv * u * ir2
        J[6, 2], J[6, 3], J[6, 5], J[6, 6] = lv * ir, -2.0 * lu * ir, -2.0 * v * ir, u * ir
        J *= T
        if not fixed:
            return J
        Jp = np.zeros((7, 1, y.shape[1]))
        Jp[4, 0] = T * v * ir2
        Jp[6, 0] = -T * ir
        return J, Jp

    return fun, jac


def _boundary(r0: float, r1: float, kind: str, theta_f: float | None, dv0: float = 0.0):
    """Departure on the circular orbit r0 with ``dv0`` [canonical] added along its velocity
    (a launch's hyperbolic excess), arrival on r1 (matched velocity for a rendezvous)."""
    v0, v1 = 1.0 / math.sqrt(r0) + dv0, 1.0 / math.sqrt(r1)

    def bc(ya, yb, p=None):
        res = [ya[0] - r0, ya[1], ya[2], ya[3] - v0, yb[0] - r1]
        if theta_f is not None:
            res.append(yb[1] - theta_f)
        res += [yb[2], yb[3] - v1] if kind == "rendezvous" else [yb[5], yb[6]]
        return np.array(res)

    return bc


def _guess_from(base: TransferResult):
    """(τ, y) in canonical units from a constant-power result's histories: velocities by
    spline differentiation, λ_(u,v) = −a (s ≡ 1), λ_r from λ_u' = −λ_r + λ_v v/r."""
    from scipy.interpolate import CubicSpline

    t = np.asarray(base.t_days, dtype=float) / TU_DAYS
    keep = np.concatenate(([True], np.diff(t) > 0))
    t, r = t[keep], np.asarray(base.r_au, dtype=float)[keep]
    th = np.unwrap(np.asarray(base.theta_rad, dtype=float)[keep])
    a = np.asarray(base.a_m_s2, dtype=float)[keep] / AU_M_S2
    steer = np.asarray(base.steer_rad, dtype=float)[keep]
    sr, sth = CubicSpline(t, r), CubicSpline(t, th)
    u, v = sr(t, 1), r * sth(t, 1)
    lu, lv = -a * np.sin(steer), -a * np.cos(steer)
    lr = -CubicSpline(t, lu)(t, 1) + lv * v / r
    T = t[-1]
    return t / T, np.array([r, th - th[0], u, v, lr, lu, lv]), T


def _solve(y_guess, tau, T, r0, r1, kind, weight, theta_f, lam_theta, tol=1e-6, dv0=0.0):
    from scipy.integrate import solve_bvp

    fixed = theta_f is not None
    fun, jac = _rhs(T, weight, fixed)
    kw = dict(fun_jac=jac, tol=tol, max_nodes=int(min(20000, 300 + 3 * len(tau))))
    bc = _boundary(r0, r1, kind, theta_f, dv0)
    with np.errstate(all="ignore"):
        try:
            if fixed:
                sol = solve_bvp(fun, bc, tau, y_guess, p=np.array([lam_theta]), **kw)
            else:
                sol = solve_bvp(fun, bc, tau, y_guess, **kw)
        except (ValueError, np.linalg.LinAlgError, FloatingPointError):
            return None
    if sol.status != 0 or not np.all(np.isfinite(sol.y)) or np.any(sol.y[0] <= 0):
        return None
    return sol


def _continue(tau, y, T, r0, r1, kind, power, theta_f, lam_theta, dv0=0.0):
    """Solve at ε = 1 by continuation from the constant-power solution (τ, y): the weight's
    departure from 1 and the departure excess speed ``dv0`` together, and where that fails
    one after the other (measured: Earth to 2.92 AU in 1800 d with V∞ = 3 km/s)."""
    sol = _steps(tau, y, T, r0, r1, kind, power, theta_f, lam_theta, 0.0, dv0, 1.0)
    if sol is not None or not dv0:
        return sol
    first = _steps(tau, y, T, r0, r1, kind, power, theta_f, lam_theta, 0.0, 0.0, 1.0)
    if first is None:
        return None
    n = max(len(first.x), 41)
    tau = np.linspace(0.0, 1.0, n)
    lam = first.p[0] if first.p is not None else 0.0
    return _steps(tau, first.sol(tau), T, r0, r1, kind, power, theta_f, lam, dv0, dv0, 0.0)


def _steps(tau, y, T, r0, r1, kind, power, theta_f, lam_theta, dv_from, dv_to, s_from):
    """Continuation in ε ∈ [0, 1]: the weight's ε from ``s_from`` to 1 and the excess speed
    from ``dv_from`` to ``dv_to`` (halving a failing step, down to 1/256)."""
    eps, step, sol = 0.0, 1.0, None
    while eps < 1.0:
        trial = min(1.0, eps + step)
        weight = _Weight(power, s_from + (1.0 - s_from) * trial)
        out = _solve(y, tau, T, r0, r1, kind, weight, theta_f, lam_theta,
                     dv0=dv_from + (dv_to - dv_from) * trial)
        if out is None:
            step *= 0.5
            if step < 1.0 / 256:
                return None
            continue
        eps, sol = trial, out
        n = max(len(out.x), 41)
        tau = np.linspace(0.0, 1.0, n)
        y = out.sol(tau)
        lam_theta = out.p[0] if out.p is not None else 0.0
        step = min(1.0, 2.0 * step)
    return sol


def _J_eff(sol, T, weight) -> float:
    from scipy.integrate import simpson

    tau = np.linspace(0.0, 1.0, max(801, 4 * len(sol.x) + 1))
    y = sol.sol(tau)
    s, _, _ = weight.values(y[0])
    return float(T * simpson(s * (y[5] ** 2 + y[6] ** 2), x=tau))


def _forward(sol, T, r0, weight, dv0=0.0):
    """Re-integrate under a(t) = −s(r*(t)) λ(t) (DOP853), with ∫a²/s(r) dt alongside."""
    from scipy.integrate import solve_ivp

    def rhs(t, x):
        r, _, u, v, _ = x
        y = sol.sol(t / T)
        s_star = weight.values(y[0])[0]
        ar, at = -s_star * y[5], -s_star * y[6]
        s_here = weight.values(r)[0]
        return [u, v / r, v * v / r - 1.0 / r**2 + ar, -u * v / r + at,
                (ar * ar + at * at) / s_here]

    x0 = [r0, 0.0, 0.0, 1.0 / math.sqrt(r0) + dv0, 0.0]
    with np.errstate(all="ignore"):
        out = solve_ivp(rhs, (0.0, T), x0, method="DOP853", rtol=1e-10, atol=1e-12)
    return (out.y[:, -1] if out.success else None)


# --------------------------------------------------------------------------------------
# Public: the indirect solve and its result
# --------------------------------------------------------------------------------------

def _as_power(power_system):
    """The power-weight object: a :class:`~.solar_power.PowerSystem`, anything with
    ``s(r_au)`` and ``ds_dr(r_au)``, or None (a 1-kW array of GMAT's and EMTG's curve: s(r)
    does not depend on the array's size)."""
    if power_system is None:
        from .solar_power import PowerSystem

        return PowerSystem("solar", 1.0)
    if not (callable(getattr(power_system, "s", None))
            and callable(getattr(power_system, "ds_dr", None))):
        raise ValueError("power_system must have s(r_au) and ds_dr(r_au) "
                         "(e.g. engine.PowerSystem)")
    return power_system


def solar_J_transfer(origin, target, T_days, *, kind="rendezvous", phase_deg=None,
                     power_system=None, base: TransferResult | None = None,
                     v_inf_km_s: float = 0.0) -> SolarTransferResult:
    """Minimum J_eff = ∫a²/s(r) dt between coplanar circular orbits (Eqs. 1-3).

    Parameters
    ----------
    origin, target : str or float
        Planet names (mean distance) or circular-orbit radii [AU].
    T_days : float
        Trip time [days].
    kind : {"rendezvous", "flyby"}
    phase_deg : float or None
        Departure phase [deg]; None = optimum (free final angle).
    power_system : PowerSystem or object with s(r_au), ds_dr(r_au), optional
        The power weight s(r) = P_avail(r)/P0 (default: GMAT's and EMTG's array curve, no bus
        power or margin).
    base : TransferResult, optional
        The constant-power optimum of the same case, if already solved (else solved here).
    v_inf_km_s : float
        Departure hyperbolic excess speed along the departure orbit's velocity [km/s] (the
        launch vehicle's; 0: from the circular orbit itself).

    Returns
    -------
    SolarTransferResult
        ``J`` = J_eff [m²/s³] (NaN with a ``reason`` when the solve or its forward check
        fails), ``J_constant``, the histories and ``s_hist``. With 1/m_f − 1/m_0 =
        J_eff/(2 η P0) the handbook's sizing takes J_eff with P0 the power at 1 AU.
    """
    from .transfers import min_J_transfer, resolve_radius_au

    power = _as_power(power_system)
    r0, r1 = resolve_radius_au(origin), resolve_radius_au(target)
    if base is None:
        base = min_J_transfer(r0, r1, T_days, kind=kind, phase_deg=phase_deg)
    common = dict(T_days=float(T_days), T_powered_days=float(T_days), kind=base.kind,
                  thrust="variable", r0_au=r0, r1_au=r1, power="solar", J_constant=base.J)
    if not base.converged:
        return _failed(common, "the constant-power transfer it starts from did not "
                               f"converge: {base.reason}")
    if base.J == 0.0:
        return _stayed(base, common, power)
    dv0 = _check_v_inf(v_inf_km_s) / VU_KM_S
    tau, y, T = _guess_from(base)
    theta_f = None if phase_deg is None else float(y[1, -1])
    sol = _continue(tau, y, T, r0, r1, base.kind, power, theta_f, 0.0, dv0)
    if sol is None:
        return _failed(common, "the solar-electric boundary-value problem did not converge "
                               "from the constant-power optimum")
    if dv0:
        from .solar_power import PowerSystem

        flat = _continue(tau, y, T, r0, r1, base.kind, PowerSystem("nuclear", 1.0), theta_f,
                         0.0, dv0)
        common["J_constant"] = _J_eff(flat, T, _Weight(PowerSystem("nuclear", 1.0))) * JU_M2_S3 \
            if flat is not None else math.nan
    return _result(sol, T, r0, r1, base.kind, power, common, dv0)


def _check_v_inf(v_inf_km_s) -> float:
    try:
        v = float(v_inf_km_s)
    except (TypeError, ValueError):
        raise ValueError(f"v_inf_km_s must be a number of km/s, got {v_inf_km_s!r}") from None
    return LAUNCH_V_INF_KM_S.check(v, "v_inf_km_s")


def _failed(common: dict, reason: str) -> SolarTransferResult:
    nan = math.nan
    return SolarTransferResult(J=nan, phase_deg=nan, transfer_angle_deg=nan, v_inf_km_s=nan,
                               miss_km=nan, miss_m_s=nan, converged=False, reason=reason,
                               **common)


def _stayed(base: TransferResult, common: dict, power) -> SolarTransferResult:
    fields = {k: getattr(base, k) for k in ("phase_deg", "transfer_angle_deg", "v_inf_km_s",
                                            "miss_km", "miss_m_s", "converged", "reason",
                                            "n_burns", "n_coasts", "t_days", "r_au",
                                            "theta_rad", "a_m_s2", "steer_rad")}
    return SolarTransferResult(J=0.0, s_hist=np.asarray(power.s(base.r_au)), **fields,
                               **common)


def _result(sol, T, r0, r1, kind, power, common, dv0=0.0) -> SolarTransferResult:
    weight = _Weight(power)
    J = _J_eff(sol, T, weight)
    end = sol.y[:, -1]
    theta_f = float(end[1])
    n1 = r1 ** -1.5
    xf = _forward(sol, T, r0, weight, dv0)
    v1 = 1.0 / math.sqrt(r1)
    if xf is None:
        miss_km = miss_m_s = J_fwd = math.nan
    else:
        dx = xf[0] * math.cos(xf[1]) - r1 * math.cos(theta_f)
        dy = xf[0] * math.sin(xf[1]) - r1 * math.sin(theta_f)
        miss_km = math.hypot(dx, dy) * AU_KM
        miss_m_s = 0.0 if kind == "flyby" else math.hypot(xf[2], xf[3] - v1) * VU_KM_S * 1e3
        J_fwd = float(xf[4])
    problems = []
    if not miss_km <= MISS_KM_PER_AU * max(1.0, r1):
        problems.append(f"forward re-integration misses the target by {miss_km:.3g} km")
    if not miss_m_s <= MISS_M_S:
        problems.append(f"forward re-integration misses the arrival velocity by "
                        f"{miss_m_s:.3g} m/s")
    if not abs(J_fwd - J) <= 1e-3 * J + 1e-12:
        problems.append(f"∫a²/s dt along the re-integration ({J_fwd * JU_M2_S3:.6g} m²/s³) "
                        f"disagrees with the collocation ({J * JU_M2_S3:.6g})")
    ok = not problems
    tau = np.linspace(0.0, 1.0, 401)
    y = sol.sol(tau)
    s = weight.values(y[0])[0]
    ar, at = -s * y[5], -s * y[6]
    v_inf = 0.0 if kind == "rendezvous" else math.hypot(end[2], end[3] - v1) * VU_KM_S
    return SolarTransferResult(
        J=J * JU_M2_S3 if ok else math.nan, phase_deg=math.degrees(theta_f - n1 * T) % 360.0,
        transfer_angle_deg=math.degrees(theta_f), v_inf_km_s=v_inf if ok else math.nan,
        miss_km=miss_km, miss_m_s=miss_m_s, converged=ok, reason="; ".join(problems),
        t_days=tau * T * TU_DAYS, r_au=y[0], theta_rad=y[1],
        a_m_s2=np.hypot(ar, at) * AU_M_S2, steer_rad=np.arctan2(ar, at), s_hist=s, **common)


# --------------------------------------------------------------------------------------
# The direct check: the same objective by LGL collocation (CasADi/IPOPT)
# --------------------------------------------------------------------------------------

def solar_J_direct(origin, target, T_days, *, kind="rendezvous", power_system=None,
                   nodes=80, guess: TransferResult | None = None,
                   v_inf_km_s: float = 0.0) -> float:
    """J_eff [m²/s³] minimised directly: LGL collocation of min ∫a²/s(r) dt with free
    final angle (CasADi/IPOPT), started from ``guess`` (default: the constant-power optimum).
    Independent of the costate equations; NaN when IPOPT does not converge."""
    import casadi as cs

    from .transfers import min_J_transfer, resolve_radius_au
    from .transfers.nlp import _nlpsol, call
    from .transfers.nlp import lgl as _lgl

    power = _as_power(power_system)
    r0, r1 = resolve_radius_au(origin), resolve_radius_au(target)
    guess = guess or min_J_transfer(r0, r1, T_days, kind=kind)
    if not guess.converged:
        return math.nan
    T = float(T_days) / TU_DAYS
    tau, w, D = _lgl(nodes)
    X = cs.MX.sym("X", 4, nodes)
    A = cs.MX.sym("A", 2, nodes)
    r, vr, vt = X[0, :], X[2, :], X[3, :]
    F = cs.vertcat(vr, vt / r, vt * vt / r - 1.0 / (r * r) + A[0, :], -vr * vt / r + A[1, :])
    cons = [cs.vec((cs.mtimes(X, cs.DM(D.T)) - 0.5 * T * F).T),
            X[:, 0] - cs.DM([r0, 0.0, 0.0, 1.0 / math.sqrt(r0) + v_inf_km_s / VU_KM_S]),
            X[0, -1] - r1]
    if kind == "rendezvous":
        cons += [X[2, -1], X[3, -1] - 1.0 / math.sqrt(r1)]
    s = power.s_symbolic(r)
    f = 0.5 * T * cs.mtimes((A[0, :] ** 2 + A[1, :] ** 2) / s, cs.DM(w))
    z = cs.veccat(X, A)
    solver = _nlpsol(cs, "solar_direct", {"x": z, "p": cs.MX.sym("p", 0), "f": f,
                                          "g": cs.vertcat(*cons)},
                     {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                      "ipopt.tol": 1e-10, "ipopt.max_iter": 500})
    t = 0.5 * (tau + 1.0) * T
    tg, yg, Tg = _guess_from(guess)
    X0 = np.array([np.interp(t / T, tg, yg[i]) for i in range(4)])
    A0 = -np.array([np.interp(t / T, tg, yg[5]), np.interp(t / T, tg, yg[6])])
    lbx = np.full(6 * nodes, -np.inf)
    lbx[0:4 * nodes:4] = 0.05                     # r > 0 (X is stored column by column)
    out, stats = call(solver, x0=np.concatenate([X0.T.ravel(), A0.T.ravel()]), lbg=0.0,
                      ubg=0.0, lbx=lbx)
    return float(out["f"]) * JU_M2_S3 if stats["success"] else math.nan
