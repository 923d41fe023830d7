"""Constant-thrust heliocentric transfers with optimum coast: the handbook's deck F615 problem.

Section VII (deck F615) and Section IV (how Table IV-1 was made): constant power, constant
thrust F, constant exhaust velocity C, mass decreasing, thrust on or off with up to two coast
periods of optimum occurrence and duration, fixed trip time, optimum steering; C and the
powerplant fraction μw are chosen together with the trajectory for maximum payload
(simplified definition μL = μ1 − μw, Section II Eq. 2) at the given αw and thruster efficiency
η = 1/(1 + (d/C)²). Here the orbits are coplanar circles (the handbook used elliptic orbits at
one early-1980s alignment); the free phase makes the final polar angle free.

Method: a multi-phase direct transcription (Legendre-Gauss-Lobatto pseudospectral collocation
per arc; the NLPs are built in ``engine.transfers.nlp``). The arcs alternate burn, coast, burn
(optionally burn, coast, burn, coast, burn), the thrust is fixed on or off on each arc and the
arc durations are free, so the switch times are exact (no smoothed throttle whose switches
stick to mesh nodes). Variables: the states at the nodes, the thrust direction at the burn
nodes, the arc durations, a0 = F/m0 and C. IPOPT (through CasADi, exact derivatives)
maximises μL = 1 − (a0/C)·T_HP − αw a0 C/(2η(C)). Several starts are tried and the best
kept. The found steering is then re-integrated forward (DOP853) with the mass as a state and
the quadrature of (F/m)² alongside: the arrival miss and the constant-thrust identity
J = F C (1/m_f − 1/m0) = a0 C (1/μ1 − 1) are both checked.

The first guess is a variable-thrust (min ∫a² dt) solution: the ``guess`` passed in (the
indirect solver's answer, ``engine.transfers.variable``, as ``min_J_transfer`` does),
otherwise an own small collocation solve of the variable-thrust problem
(:func:`variable_thrust_estimate`), which also serves as an independent check.

Canonical units inside (``engine.constants``): 1 AU, μ_sun = 1, time unit = 1 yr/2π
(≈ 58.13 days).
"""

from __future__ import annotations

import math

import numpy as np

from ..budget import check_budget
from ..constants import AU_KM, AU_M_S2, JU_M2_S3, SECONDS_PER_DAY, TU_DAYS, VU_M_S
from .common import DEFAULT_BUDGET_S, TransferResult, failed_result, within_budget
from .nlp import (
    Layout,
    call,
    constant_thrust_nlp,
    lgl,
    lgl_interpolator,
    params,
    relaxed_nlp,
    variable_thrust_nlp,
)

__all__ = ["constant_thrust_transfer", "variable_thrust_estimate", "j_quadrature",
           "MISS_TOL_KM", "MISS_TOL_M_S"]

#: A re-integrated arrival is a hit when it is within these [km], [m/s].
MISS_TOL_KM = 1000.0
MISS_TOL_M_S = 1.0


# --------------------------------------------------------------------------------------------
# Problem description
# --------------------------------------------------------------------------------------------

class _Case:
    """Boundary conditions of one transfer in canonical units."""

    def __init__(self, r0, r1, T, kind, phase_rad, g=1.0, x0=None, x1=None):
        self.r0, self.r1, self.T, self.kind, self.g = r0, r1, T, kind, g
        self.x0 = np.array([r0, 0.0, 0.0, math.sqrt(g / r0)]) if x0 is None else np.asarray(x0)
        self.x1 = np.array([r1, 0.0, 0.0, math.sqrt(g / r1)]) if x1 is None else np.asarray(x1)
        self.n1 = math.sqrt(g / r1**3)
        self.phase = phase_rad  # None: free final polar angle
        self.theta_f = None  # set per start when the phase is given

    def final_rows(self):
        """State indices fixed at arrival (θ only when the phase is given)."""
        rows = [0, 2, 3] if self.kind == "rendezvous" else [0]
        if self.theta_f is not None:
            rows = rows + [1]
        return rows

    def final_values(self):
        x = self.x1.copy()
        if self.theta_f is not None:
            x[1] = self.theta_f
        return x


def _solve_nlp(case, layout, z0, kappa, dn, mu_init=1e-4, stage1=False, rho=1e-3):
    """IPOPT solves; returns (z, objective, success, max constraint violation).

    First with a proximal term ρ |z − z0|² (the Hessian is singular in the steering at a start
    without multipliers, and the first Newton step would leave for an all-burn answer),
    then without it, warm-started with the multipliers: the exact F615 optimum.
    ``stage1``: arc durations and C held at their values in ``z0``, least a0 sought.
    """
    fr = tuple(case.final_rows())
    pattern, nodes, segments = layout.pattern, tuple(layout.nodes), tuple(layout.segments)
    solver, L, lbg, ubg, lbx, ubx = constant_thrust_nlp(pattern, nodes, fr, mu_init, tol=1e-9,
                                                        segments=segments)
    if stage1:
        lbx, ubx = lbx.copy(), ubx.copy()
        fixed = [L.c] + [L.t + q for q in range(len(pattern))]
        lbx[fixed] = ubx[fixed] = z0[fixed]
    prm = np.concatenate((params(case, kappa, dn, stage1=stage1), [rho], z0))
    sol, stats = call(solver, x0=z0, p=prm, lbg=lbg, ubg=ubg, lbx=lbx, ubx=ubx)
    if rho > 0:
        warm, *_ = constant_thrust_nlp(pattern, nodes, fr, 1e-9, warm=True, segments=segments)
        prm[14] = 0.0
        lbg = np.where(np.isneginf(lbg), 0.0, lbg)  # now |u| = 1 exactly (constant thrust)
        sol, stats = call(warm, x0=sol["x"], lam_x0=sol["lam_x"], lam_g0=sol["lam_g"], p=prm,
                          lbg=lbg, ubg=ubg, lbx=lbx, ubx=ubx)
    g = np.asarray(sol["g"]).ravel()
    viol = float(np.max(np.maximum(lbg - g, g - ubg)))
    return np.asarray(sol["x"]).ravel(), float(sol["f"]), bool(stats["success"]), viol


def _relaxed_solve(case, t_h, X_h, u_h, a0, c, kappa, dn, n_seg=60, eps_seq=(3e-2, 0.0)):
    """Smoothed bang-bang continuation (ε → 0) from a variable-thrust history.

    Returns the last converged (t, X (5, n), u (2, n), σ, a0, C) or None.
    """
    solver, lbg, ubg, lbx, ubx = relaxed_nlp(n_seg, tuple(case.final_rows()))
    n = n_seg + 1
    t = np.linspace(0.0, case.T, n)
    Xg = np.array([np.interp(t, t_h, X_h[i]) for i in range(4)])
    ur = np.interp(t, t_h, u_h[0])
    ut = np.interp(t, t_h, u_h[1])
    amag = np.hypot(ur, ut)
    amax = max(float(amag.max()), 1e-12)
    sg = amag / amax
    mu = 1.0 - a0 / c * np.concatenate(([0.0], np.cumsum(0.5 * (sg[1:] + sg[:-1]) * np.diff(t))))
    mu = np.maximum(mu, 0.2)
    z = np.concatenate((Xg.ravel(), mu, ur / amax, ut / amax, sg, [a0, c]))
    best = None
    for eps in eps_seq:
        prm = params(case, kappa, dn)
        prm[13] = eps
        sol, _ = call(solver, x0=z, p=prm, lbg=lbg, ubg=ubg, lbx=lbx, ubx=ubx)
        g = np.asarray(sol["g"]).ravel()
        viol = float(np.max(np.abs(g[: lbg.size - n - 1])))
        if viol > 1e-7:
            break
        z = np.asarray(sol["x"]).ravel()
        best = z
    if best is None:
        return None
    z = best
    X = z[:5 * n].reshape(5, n)
    return t, X, np.array([z[5 * n:6 * n], z[6 * n:7 * n]]), z[7 * n:8 * n], z[8 * n], z[8 * n + 1]


def _arcs_from_throttle(t, sg, T, min_frac=0.01):
    """Burn/coast pattern and arc durations from a relaxed throttle history (σ ≥ 0.5 = on)."""
    on = sg >= 0.5
    edges = np.flatnonzero(np.diff(on.astype(int))) if on.size > 1 else np.array([], int)
    sw = [t[i] + (0.5 - sg[i]) * (t[i + 1] - t[i]) / (sg[i + 1] - sg[i]) for i in edges]
    bounds = [0.0] + sw + [T]
    kinds = []
    state = bool(on[0])
    for _ in range(len(bounds) - 1):
        kinds.append("B" if state else "C")
        state = not state
    durs = np.diff(bounds)
    keep_k, keep_d = [], []
    for k, dd in zip(kinds, durs, strict=True):
        if dd < min_frac * T and keep_d:  # a sliver: merge into its neighbour
            keep_d[-1] += dd
            continue
        if keep_k and keep_k[-1] == k:
            keep_d[-1] += dd
        else:
            keep_k.append(k)
            keep_d.append(dd)
    return "".join(keep_k), list(keep_d)


def _vt_solve(case: _Case, n: int, guess_hist=None, theta_f_guess=None):
    """Collocated min ∫a² dt; returns (J_canonical, t, X, ar, at, ok)."""
    tau, _, _ = lgl(n)
    T = case.T
    t = 0.5 * (tau + 1.0) * T
    if guess_hist is None:
        X, ar, at = _shape_guess(case, t, theta_f_guess)
    else:
        X, ar, at = guess_hist
    solver, m, lbx = variable_thrust_nlp(n, tuple(case.final_rows()))
    z0 = np.concatenate((X.ravel(), ar, at))
    sol, stats = call(solver, x0=z0, p=params(case), lbg=0.0, ubg=0.0, lbx=lbx, ubx=np.inf)
    zz = np.asarray(sol["x"]).ravel()
    viol = float(np.max(np.abs(np.asarray(sol["g"]))))
    ok = bool(stats["success"]) and viol < 1e-8
    return (float(sol["f"]), t, zz[:4 * n].reshape(4, n), zz[4 * n:5 * n], zz[5 * n:], ok)


def _shape_guess(case: _Case, t, theta_f=None):
    """A smooth radius profile with circular-speed azimuthal motion, controls from the dynamics."""
    T = case.T
    s = t / T
    h = 3 * s**2 - 2 * s**3
    dh = (6 * s - 6 * s**2) / T
    r = case.x0[0] + (case.x1[0] - case.x0[0]) * h
    vr = (case.x1[0] - case.x0[0]) * dh
    vt0, vt1 = case.x0[3], case.x1[3]
    vt = vt0 + (vt1 - vt0) * h
    w = vt / r
    theta = np.concatenate(([0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(t))))
    if theta_f is not None and theta[-1] > 0:
        theta *= theta_f / theta[-1]
    X = np.array([r, theta, vr, vt])
    # accelerations that make this profile a trajectory (approximately)
    ddr = (case.x1[0] - case.x0[0]) * (6 - 12 * s) / T**2
    dvt = (vt1 - vt0) * dh
    ar = ddr - vt * vt / r + case.g / r**2
    at = dvt + vr * vt / r
    return X, ar, at


def _vt_multistart(case: _Case, n=40):
    """Variable-thrust estimate, keeping the best over a few transfer-angle guesses."""
    best = None
    if case.phase is None:
        starts = [None]
    else:
        # θ(T) = φ + n1 T + 2πk: try the revolution counts near a Hohmann-like sweep
        base = case.phase + case.n1 * case.T
        mean_rate = 0.5 * (math.sqrt(case.g / case.r0**3) + case.n1)
        k0 = round((mean_rate * case.T - base) / (2 * math.pi))
        starts = [base + 2 * math.pi * k for k in (k0 - 1, k0, k0 + 1)
                  if base + 2 * math.pi * k >= 0]
    for thf in starts:
        case.theta_f = thf
        out = _vt_solve(case, n, theta_f_guess=thf)
        if out[-1] and (best is None or out[0] < best[0][0]):
            best = (out, thf)
    case.theta_f = None
    return best


def variable_thrust_estimate(r0_au, r1_au, T_days, *, kind="rendezvous", phase_deg=None,
                             nodes=40, _gravity=1.0) -> TransferResult:
    """Own variable-thrust (power-limited, min J = ∫a² dt) estimate between circular orbits.

    A single-arc LGL collocation (CasADi/IPOPT), free final polar angle unless ``phase_deg``
    is given (then the best of three revolution counts). It is the cold-start seed of
    :func:`constant_thrust_transfer` and an independent lower bound on its J. The histories
    are the collocation nodes (no forward re-integration: miss fields are NaN); the full
    variable-thrust solver is ``transfers.min_J_transfer``.

    >>> r = variable_thrust_estimate(1.0, 1.0, 100.0, phase_deg=0.0)
    >>> abs(r.J) < 1e-9, r.converged
    (True, True)
    """
    case = _Case(float(r0_au), float(r1_au), float(T_days) / TU_DAYS, kind,
                 None if phase_deg is None else math.radians(phase_deg), g=_gravity)
    best = _vt_multistart(case, nodes)
    nan = float("nan")
    if best is None:
        return failed_result(float(r0_au), float(r1_au), float(T_days), kind, "variable",
                     "the variable-thrust estimate did not converge")
    (Jc, t, X, ar, at, _), _ = best
    v_inf = 0.0 if kind == "rendezvous" else float(
        np.hypot(X[2, -1], X[3, -1] - case.x1[3]) * VU_M_S / 1e3)
    return TransferResult(
        J=float(Jc * JU_M2_S3), T_days=float(T_days), T_powered_days=float(T_days),
        phase_deg=math.degrees(X[1, -1] - case.n1 * case.T) % 360.0,
        transfer_angle_deg=math.degrees(X[1, -1]), v_inf_km_s=v_inf, miss_km=nan, miss_m_s=nan,
        converged=True, reason="", kind=kind, thrust="variable", r0_au=float(r0_au),
        r1_au=float(r1_au), t_days=t * TU_DAYS, r_au=X[0], theta_rad=X[1],
        a_m_s2=np.hypot(ar, at) * AU_M_S2, steer_rad=np.arctan2(ar, at))


# --------------------------------------------------------------------------------------------
# Constant-thrust solve
# --------------------------------------------------------------------------------------------

#: LGL nodes per arc of the exact solve (fixed per arc kind, so that the compiled solver is
#: reused); 24/20 left 6-11 km misses on long Uranus coasts and failed on Mercury flybys.
NODES = {"B": 36, "C": 24}
#: An arc is cut into segments of at most this polar angle [rad], each its own LGL
#: polynomial of NODES nodes (one revolution: every transfer of the Table IV-1 comparison has
#: arcs shorter than that, and one polynomial per arc; Mercury in 1000 days, 6 revolutions,
#: missed by 5000 km with one polynomial per arc).
SEGMENT_RAD = 2.0 * math.pi


def _nodes_for(pattern, durations):
    """Nodes per segment of each arc."""
    return [NODES[k] for k in pattern]


def _segments_for(durations, t_h, theta_h):
    """Segments per arc: the arc's polar angle in the history (t_h, θ_h) over SEGMENT_RAD,
    rounded up."""
    bounds = np.concatenate(([0.0], np.cumsum(durations)))
    theta = np.interp(bounds, t_h, theta_h)
    return [max(1, math.ceil(abs(b - a) / SEGMENT_RAD - 1e-9))
            for a, b in zip(theta[:-1], theta[1:], strict=True)]


def _build_guess(case, layout, hist, durations, a0, c):
    """NLP start from a time history (t, r, θ, vr, vt, ψ) and arc durations."""
    t_h, X_h, u_h = hist
    z = np.zeros(layout.size)
    for k, (start, length) in enumerate(layout.spans(durations)):
        tau, _, _ = lgl(layout.n[k])
        tt = start + 0.5 * (tau + 1.0) * length
        X = np.array([np.interp(tt, t_h, X_h[i]) for i in range(4)])
        z[layout.xs[k]:layout.xs[k] + 4 * layout.n[k]] = X.ravel()
        if layout.kinds[k] == "B":
            u = np.array([np.interp(tt, t_h, u_h[0]), np.interp(tt, t_h, u_h[1])])
            u /= np.maximum(np.hypot(u[0], u[1]), 1e-300)
            z[layout.us[k]:layout.us[k] + 2 * layout.n[k]] = u.ravel()
    z[layout.t:layout.t + len(durations)] = durations
    z[layout.a0] = a0
    z[layout.c] = c
    return z


def _hist_from_result(guess: TransferResult, T):
    """(t, X, ψ) canonical histories from a TransferResult (velocities by differentiation)."""
    from scipy.interpolate import CubicSpline

    t = np.asarray(guess.t_days, float) / TU_DAYS
    keep = np.concatenate(([True], np.diff(t) > 1e-12))
    t = t[keep]
    r = np.asarray(guess.r_au, float)[keep]
    th = np.unwrap(np.asarray(guess.theta_rad, float)[keep])
    th = th - th[0]
    sr, sth = CubicSpline(t, r), CubicSpline(t, th)
    vr = sr(t, 1)
    vt = r * sth(t, 1)
    psi = np.unwrap(np.asarray(guess.steer_rad, float)[keep])
    a = np.asarray(guess.a_m_s2, float)[keep] / AU_M_S2
    return t, np.array([r, th, vr, vt]), psi, a


def _gm_sizing(J_m2_s3, Tp_days, alpha_w, d):
    """C [km/s] and a0 [m/s²] from the closed-form GM optimum (Section II Eqs. 16-18)."""
    from ..sizing import constant_thrust_optimum

    opt = constant_thrust_optimum(alpha_w, J_m2_s3, Tp_days, d)
    return float(opt.C_km_s), float(opt.a_0_m_s2)


def _forward(case, layout, z, n_out=40, nodes=False, rtol=1e-12):
    """Re-integrate the found steering (DOP853), mass as a state, ∫(F/m)² alongside.

    ``nodes=True``: sample at the arcs' LGL nodes and write the states into ``z`` (used to make
    a dynamically consistent first guess).
    """
    from scipy.integrate import solve_ivp

    a0, c = z[layout.a0], z[layout.c]
    g = case.g
    y = np.concatenate((case.x0, [1.0, 0.0]))  # r, θ, vr, vt, μ, ∫a²
    ts, ys, acc, steer = [], [], [], []
    durations = z[layout.t:layout.t + len(layout.pattern)]
    for p, (t0, tk) in enumerate(layout.spans(durations)):
        if tk <= 0.0:
            continue
        tau, _, _ = lgl(layout.n[p])
        kind = layout.kinds[p]
        if kind == "B":
            interp = lgl_interpolator(layout.n[p], layout.U(z, p).T)

            def f(t, yy, t0=t0, tk=tk, interp=interp):
                check_budget()
                ur, ut = interp(2.0 * (t - t0) / tk - 1.0)
                norm = math.hypot(ur, ut)
                r, _, vr, vt, mu, _ = yy
                a = a0 / mu
                return [vr, vt / r, vt * vt / r - g / (r * r) + a * ur / norm,
                        -vr * vt / r + a * ut / norm, -a0 / c, a * a]
        else:
            interp = None

            def f(t, yy):
                check_budget()
                r, _, vr, vt, _, _ = yy
                return [vr, vt / r, vt * vt / r - g / (r * r), -vr * vt / r, 0.0, 0.0]
        te = t0 + 0.5 * (tau + 1.0) * tk if nodes else np.linspace(t0, t0 + tk, n_out)
        sol = solve_ivp(f, (t0, t0 + tk), y, method="DOP853", rtol=rtol, atol=rtol * 0.1,
                        t_eval=te)
        if not sol.success or sol.y.shape[1] != te.size:
            return None
        if nodes:
            z[layout.xs[p]:layout.xs[p] + 4 * layout.n[p]] = sol.y[:4].ravel()
        y = sol.y[:, -1]
        ts.append(te)
        ys.append(sol.y)
        if kind == "B":
            acc.append(a0 / sol.y[4])
            uu = interp(2.0 * (te - t0) / tk - 1.0)
            steer.append(np.arctan2(uu[:, 0], uu[:, 1]))
        else:
            acc.append(np.zeros(te.size))
            steer.append(np.full(te.size, np.nan))
    return (np.concatenate(ts), np.concatenate(ys, axis=1), np.concatenate(acc),
            np.concatenate(steer))


def j_quadrature(result: TransferResult) -> float:
    """J [m²/s³] by Simpson quadrature of the result's a² history, arc by arc.

    Independent of the constant-thrust identity J = F C (1/m_f − 1/m0): the two agree when the
    re-integration and the reported J are consistent.
    """
    from scipy.integrate import simpson

    t = np.asarray(result.t_days) * SECONDS_PER_DAY
    a2 = np.asarray(result.a_m_s2) ** 2
    cut = np.flatnonzero(np.diff(t) <= 0.0) + 1  # arcs repeat their boundary time
    total = 0.0
    for tt, aa in zip(np.split(t, cut), np.split(a2, cut), strict=True):
        if tt.size > 2:
            total += simpson(aa, x=tt)
        elif tt.size == 2:
            total += 0.5 * (aa[0] + aa[1]) * (tt[1] - tt[0])
    return float(total)


def _structure(pattern, durations, T):
    """Merge arcs of negligible duration: (number of burns, number of coasts)."""
    kinds = [k for k, d in zip(pattern, durations, strict=True) if d > 1e-5 * T]
    merged = []
    for k in kinds:
        if not merged or merged[-1] != k:
            merged.append(k)
    return merged.count("B"), merged.count("C")


def _check_inputs(r0_au, r1_au, T_days, kind, phase_deg, alpha_w, d):
    for name, v in (("r0_au", r0_au), ("r1_au", r1_au), ("T_days", T_days), ("alpha_w", alpha_w)):
        if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be a positive finite number, not {v!r}")
    if not (isinstance(d, int | float) and math.isfinite(d) and d >= 0):
        raise ValueError(f"d must be a finite number ≥ 0 [km/s], not {d!r}")
    if kind not in ("rendezvous", "flyby"):
        raise ValueError(f"kind must be 'rendezvous' or 'flyby', not {kind!r}")
    if phase_deg is not None and not (isinstance(phase_deg, int | float)
                                      and math.isfinite(phase_deg)):
        raise ValueError(f"phase_deg must be a finite number [deg] or None, not {phase_deg!r}")


def constant_thrust_transfer(r0_au, r1_au, T_days, *, kind="rendezvous", phase_deg=None,
                             alpha_w=5.0, d=20.0, guess=None, budget_s=DEFAULT_BUDGET_S,
                             _gravity=1.0) -> TransferResult:
    """Constant-thrust transfer with optimum coast between coplanar circular orbits (deck F615).

    Thrust on or off, C constant, mass decreasing; C and μw chosen with the trajectory for
    maximum payload μL = μ1 − μw (Section II Eq. 2, rocket equation Eq. 1,
    η = 1/(1 + (d/C)²)) at the given αw, as Table IV-1 was made.

    Parameters
    ----------
    r0_au, r1_au : float
        Radii of the departure and target circular orbits [AU].
    T_days : float
        Trip time T_H [days].
    kind : str
        "rendezvous" (match position and velocity) or "flyby" (position only; V∞ reported).
    phase_deg : float or None
        Departure phase, target's polar angle minus the spacecraft's [deg]; None = optimum
        (free final polar angle).
    alpha_w : float
        Powerplant specific mass [kg/kW] (Table IV-1: 5).
    d : float
        Thruster efficiency parameter [km/s] (Table IV-1: 20).
    guess : TransferResult, optional
        A variable-thrust solution of the same case (its histories seed the solve).
    budget_s : float or None
        Wall-time budget of the solve [s] (None: the caller's budget only); when it runs out
        the answer is NaN with the reason "stopped at its time budget of N s".

    Returns
    -------
    TransferResult
        thrust="constant"; J = a0 C (1/μ1 − 1) [m²/s³], T_powered_days, n_burns, n_coasts,
        C_km_s, mu_w; NaN with a ``reason`` if the solve or the re-integration fails.
    """
    _check_inputs(r0_au, r1_au, T_days, kind, phase_deg, alpha_w, d)
    r0, r1, T_days = float(r0_au), float(r1_au), float(T_days)
    return within_budget(
        budget_s, lambda: _solve(r0, r1, T_days, kind, phase_deg, alpha_w, d, guess, _gravity),
        lambda reason: failed_result(r0, r1, T_days, kind, "constant", reason))


def _solve(r0, r1, T_days, kind, phase_deg, alpha_w, d, guess, gravity) -> TransferResult:
    """The constant-thrust solve of checked inputs (see :func:`constant_thrust_transfer`):
    from the variable-thrust ``guess`` (its winding), and if that fails to converge from
    the own estimate's (the best of three windings when the phase is given); the first
    converged answer, else the first failure."""
    case = _Case(r0, r1, T_days / TU_DAYS, kind,
                 None if phase_deg is None else math.radians(phase_deg), g=gravity)
    seeds = (lambda: _seed_from_guess(case, guess) if _usable(guess) else None,
             lambda: _vt_multistart(case))
    first = None
    for make_seed in seeds:
        case.theta_f = None
        seed = make_seed()
        if seed is None:
            continue
        result, final = _from_seed(case, seed, T_days, phase_deg, alpha_w, d)
        if result.converged or final:
            return result
        first = first or result
    return first or failed_result(r0, r1, T_days, kind, "constant",
                                  "no variable-thrust first guess converged for this case")


def _from_seed(case, seed, T_days, phase_deg, alpha_w, d) -> tuple[TransferResult, bool]:
    """The solve from one variable-thrust seed: (result, final), ``final`` when another
    seed cannot change the answer (no transfer needed, or no payload even for ideal
    variable thrust)."""
    r0, r1, kind = case.r0, case.r1, case.kind
    (Jc, t_h, X_h, u1, u2, _), _ = seed
    J_var = float(Jc * JU_M2_S3)
    if case.phase is not None:
        base = case.phase + case.n1 * case.T
        case.theta_f = base + 2 * math.pi * round((X_h[1, -1] - base) / (2 * math.pi))
    if J_var <= 1e-12:  # nothing to do (same orbit, matching phase)
        return _no_transfer(case, T_days, phase_deg), True
    # ideal variable thrust (η = 1, Eq. 10) bounds the constant-thrust payload from above:
    # beyond its αw,max there is none, and no constant-thrust solve is needed to say so
    from ..sizing import variable_thrust_optimum

    vt_bound = variable_thrust_optimum(alpha_w, J_var, 1.0)
    if not vt_bound.feasible:
        return failed_result(r0, r1, T_days, kind, "constant",
                             f"no payload at this trip time: even ideal variable thrust (J = "
                             f"{J_var:.4g} m²/s³) has α_w,max = {vt_bound.alpha_w_max:.3g} "
                             f"kg/kW, below α_w = {alpha_w:g} kg/kW", no_payload=True), True
    sizing = _Sizing(alpha_w, d)
    relaxed = _relaxed_from_seed(case, (t_h, X_h, u1, u2), J_var, T_days, sizing)
    if relaxed is None:
        return failed_result(r0, r1, T_days, kind, "constant", "the smoothed bang-bang "
                             "continuation did not converge for this case"), False
    best = _exact_solve(case, relaxed, sizing)
    if best is None:
        return failed_result(r0, r1, T_days, kind, "constant",
                             "the constant-thrust optimisation did not converge (no start "
                             "satisfied the equations of motion and arrival conditions)"), False
    z, ok, layout = best
    return _finish(case, layout, z, ok, sizing.kappa, sizing.dn, r0, r1, T_days, kind), False


def _usable(guess) -> bool:
    """A guess with a converged history to seed from."""
    return guess is not None and getattr(guess, "converged", False) and len(guess.t_days) > 3


class _Sizing:
    """αw [kg/kW] and d [km/s] with their canonical forms: κ (μw = κ a0 C/η with a0 and C
    canonical) and d."""

    def __init__(self, alpha_w: float, d: float):
        self.alpha_w, self.d = float(alpha_w), float(d)
        self.kappa = alpha_w * 1e-3 * AU_M_S2 * VU_M_S / 2.0
        self.dn = d * 1e3 / VU_M_S


def _seed_from_guess(case, guess: TransferResult):
    """The guess re-solved on the own 40-node mesh (a few iterations: exact velocities and
    controls), as ``_vt_multistart`` returns it, or None if that fails."""
    T = case.T
    t_g, X_g, psi_g, a_g = _hist_from_result(guess, T)
    if case.phase is not None:
        base = case.phase + case.n1 * T
        case.theta_f = base + 2 * math.pi * round((X_g[1, -1] - base) / (2 * math.pi))
    tau, _, _ = lgl(40)
    tn = 0.5 * (tau + 1.0) * T
    Xn = np.array([np.interp(tn, t_g, X_g[i]) for i in range(4)])
    out = _vt_solve(case, 40, guess_hist=(Xn, np.interp(tn, t_g, a_g * np.sin(psi_g)),
                                          np.interp(tn, t_g, a_g * np.cos(psi_g))))
    theta_f, case.theta_f = case.theta_f, None
    return (out, theta_f) if out[-1] else None


def _no_transfer(case, T_days: float, phase_deg) -> TransferResult:
    """The same orbit at a matching phase: J = 0, no thrust."""
    return TransferResult(J=0.0, T_days=T_days, T_powered_days=0.0,
                          phase_deg=float(phase_deg or 0.0) % 360.0,
                          transfer_angle_deg=math.degrees(case.x0[3] / case.r0 * case.T),
                          v_inf_km_s=0.0, miss_km=0.0, miss_m_s=0.0, converged=True, reason="",
                          kind=case.kind, thrust="constant", r0_au=case.r0, r1_au=case.r1,
                          n_burns=0, n_coasts=1, C_km_s=float("nan"), mu_w=0.0)


def _relaxed_from_seed(case, seed_hist, J_var: float, T_days: float, sizing: _Sizing):
    """The smoothed bang-bang continuation from a variable-thrust history (t, X, a_r, a_t):
    the switching structure, switch times, a0 and C (None if it fails). a0 and C start from
    the closed-form GM optimum at 60 % powered time (Section II Eqs. 16-18)."""
    t_h, X_h, u1, u2 = seed_hist
    psi_h = np.unwrap(np.arctan2(u1, u2))
    a_h = np.hypot(u1, u2)
    C_km, a0_m = _gm_sizing(max(J_var * 1.1, 1e-6), 0.6 * T_days, sizing.alpha_w, sizing.d)
    if not (math.isfinite(C_km) and math.isfinite(a0_m)):
        C_km = max(2 * sizing.d, 30.0)
        a0_m = math.sqrt(J_var / (0.6 * T_days * SECONDS_PER_DAY))
    u_h = np.array([a_h * np.sin(psi_h), a_h * np.cos(psi_h)])
    return _relaxed_solve(case, t_h, X_h[:4], u_h, a0_m / AU_M_S2, C_km * 1e3 / VU_M_S,
                          sizing.kappa, sizing.dn)


def _exact_solve(case, relaxed, sizing: _Sizing):
    """The multi-phase exact solve on the relaxed solution's structure: (z, IPOPT converged,
    layout) of the best start that satisfies the constraints, or None."""
    t_r, X_r, u_r, sg_r, a0_r, c_r = relaxed
    pattern, dur = _arcs_from_throttle(t_r, sg_r, case.T)
    layout = Layout(pattern, _nodes_for(pattern, dur), _segments_for(dur, t_r, X_r[1]))
    z_raw = _build_guess(case, layout, (t_r, X_r[:4], u_r), dur, a0_r, c_r)
    z_fwd = z_raw.copy()
    if _forward(case, layout, z_fwd, nodes=True, rtol=1e-10) is None:
        z_fwd = z_raw
    best = None
    # starts: the dynamically consistent one (only the arrival is off), then the relaxed
    # solution's own states, with a stronger proximal term; keep the best that converged
    for z0, rho in ((z_fwd, 1e-3), (z_raw, 1e-2), (z_fwd, 1e-1)):
        z, f, ok, viol = _solve_nlp(case, layout, z0, sizing.kappa, sizing.dn, 1e-6, rho=rho)
        if viol < 1e-8 and (best is None or (ok and not best[2]) or f < best[1] - 1e-10):
            best = (z, f, ok)
        if ok and viol < 1e-8:
            break
    return None if best is None else (best[0], best[2], layout)


def _finish(case, layout, z, ok, kappa, dn, r0, r1, T_days, kind):
    a0, c = z[layout.a0], z[layout.c]
    durations = [z[layout.t + p] for p in range(len(layout.pattern))]
    tp = sum(dd for dd, k in zip(durations, layout.pattern, strict=True) if k == "B")
    mu1 = 1.0 - a0 / c * tp
    eta = c * c / (c * c + dn * dn) if dn > 0 else 1.0
    mu_w = kappa * a0 * c / eta
    J = a0 * c * (1.0 / mu1 - 1.0) * JU_M2_S3
    fwd = _forward(case, layout, z)
    if fwd is None:
        return failed_result(r0, r1, T_days, kind, "constant", "the forward re-integration failed")
    t, Y, acc, steer = fwd
    yf = Y[:, -1]
    xt = case.final_values()
    if case.theta_f is None:
        xt[1] = yf[1]
    dpos = np.hypot(yf[0] - xt[0], xt[0] * (yf[1] - xt[1]))
    miss_km = float(dpos * AU_KM)
    if kind == "rendezvous":
        miss_m_s = float(np.hypot(yf[2] - xt[2], yf[3] - xt[3]) * VU_M_S)
        v_inf = 0.0
    else:
        miss_m_s = 0.0
        v_inf = float(np.hypot(yf[2], yf[3] - case.x1[3]) * VU_M_S / 1e3)
    J_quad = yf[5] * JU_M2_S3
    n_burns, n_coasts = _structure(layout.pattern, durations, case.T)
    reasons = []
    if not ok:
        reasons.append("the optimiser (IPOPT) did not report convergence")
    if miss_km > MISS_TOL_KM or miss_m_s > MISS_TOL_M_S:
        reasons.append(f"re-integration misses the target by {miss_km:.3g} km, "
                       f"{miss_m_s:.3g} m/s")
    if not (abs(J_quad - J) <= 1e-6 * max(J, 1e-12)):
        reasons.append(f"J identity fails: quadrature {J_quad:.6g} vs F C(1/m_f-1/m_0) {J:.6g}")
    if not (0.0 < mu1 < 1.0):
        reasons.append("no propellant solution (terminal mass fraction outside 0..1)")
    elif mu1 - mu_w <= 0.0:
        reasons.append(f"no payload at this trip time (best μ_L = {mu1 - mu_w:.3g}: the "
                       "powerplant outweighs what is left; α_w too large for this trip)")
    converged = not reasons
    # failed for want of payload and for nothing else
    no_payload = len(reasons) == 1 and 0.0 < mu1 < 1.0 and mu1 - mu_w <= 0.0
    theta_f = float(yf[1])
    phase = math.degrees(theta_f - case.n1 * case.T) % 360.0
    nan = float("nan")
    return TransferResult(
        J=float(J) if converged else nan, T_days=T_days,
        T_powered_days=float(tp * TU_DAYS) if converged else nan,
        phase_deg=phase if converged else nan,
        transfer_angle_deg=math.degrees(theta_f) if converged else nan,
        v_inf_km_s=v_inf if converged else nan, miss_km=miss_km, miss_m_s=miss_m_s,
        converged=converged, reason="; ".join(reasons), kind=kind, thrust="constant",
        r0_au=r0, r1_au=r1, n_burns=n_burns, n_coasts=n_coasts,
        C_km_s=float(c * VU_M_S / 1e3) if converged else nan,
        mu_w=float(mu_w) if converged else nan, no_payload=no_payload,
        t_days=t * TU_DAYS, r_au=Y[0], theta_rad=Y[1], a_m_s2=acc * AU_M_S2,
        steer_rad=steer)
