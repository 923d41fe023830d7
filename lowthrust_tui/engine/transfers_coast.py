"""Constant-thrust heliocentric transfers with optimum coast: the handbook's deck F615 problem.

Section VII (deck F615) and Section IV (how Table IV-1 was made): constant power, constant
thrust F, constant exhaust velocity C, mass decreasing, thrust on or off with up to two coast
periods of optimum occurrence and duration, fixed trip time, optimum steering; C and the
powerplant fraction μw are chosen together with the trajectory for maximum payload
(simplified definition μL = μ1 − μw, Section II Eq. 2) at the given αw and thruster efficiency
η = 1/(1 + (d/C)²). Here the orbits are coplanar circles (the handbook used elliptic orbits at
one early-1980s alignment); the free phase makes the final polar angle free.

Method: a multi-phase direct transcription (Legendre-Gauss-Lobatto pseudospectral collocation
per arc). The arcs alternate burn, coast, burn (optionally burn, coast, burn, coast, burn),
the thrust is fixed on or off on each arc and the arc durations are free, so the switch times
are exact (no smoothed throttle whose switches stick to mesh nodes). Variables: the states at
the nodes, the steering angle at the burn nodes, the arc durations, a0 = F/m0 and C. The NLP
(SLSQP with analytic Jacobians) maximises μL = 1 − (a0/C)·T_HP − αw a0 C/(2η(C)). Several
starts are tried and the best kept. The found steering is then re-integrated forward (DOP853)
with the mass as a state and the quadrature of (F/m)² alongside: the arrival miss and the
constant-thrust identity J = F C (1/m_f − 1/m0) = a0 C (1/μ1 − 1) are both checked.

The first guess is a variable-thrust (min ∫a² dt) solution: the ``vt`` solver's result when
one is passed, otherwise an own small collocation solve of the variable-thrust problem
(:func:`variable_thrust_estimate`), which also serves as an independent check.

Canonical units inside: 1 AU, μ_sun = 1, time unit = 1 yr/2π (≈ 58.13 days).
"""

from __future__ import annotations

import math

import numpy as np

from .transfers import AU_KM, MU_SUN_KM3_S2, TransferResult

__all__ = ["constant_thrust_transfer", "variable_thrust_estimate", "j_quadrature",
           "MISS_TOL_KM", "MISS_TOL_M_S"]

_DU_M = AU_KM * 1e3
_MU_M3_S2 = MU_SUN_KM3_S2 * 1e9
_TU_S = math.sqrt(_DU_M**3 / _MU_M3_S2)
_TU_DAYS = _TU_S / 86400.0
_VU_M_S = _DU_M / _TU_S
_AU_M_S2 = _VU_M_S / _TU_S
#: J [m²/s³] per canonical J unit (acceleration² x time)
_JU = _AU_M_S2**2 * _TU_S

#: A re-integrated arrival is a hit when it is within these [km], [m/s].
MISS_TOL_KM = 1000.0
MISS_TOL_M_S = 1.0


# --------------------------------------------------------------------------------------------
# Legendre-Gauss-Lobatto nodes, weights and differentiation matrix
# --------------------------------------------------------------------------------------------

_LGL_CACHE: dict[int, tuple] = {}


def _lgl(n: int):
    """LGL nodes τ ∈ [−1, 1], quadrature weights and differentiation matrix for n nodes."""
    if n in _LGL_CACHE:
        return _LGL_CACHE[n]
    from numpy.polynomial import legendre as leg

    c = np.zeros(n)
    c[-1] = 1.0  # P_{n-1}
    inner = np.sort(leg.legroots(leg.legder(c)).real)
    x = np.concatenate(([-1.0], inner, [1.0]))
    p = leg.legval(x, c)
    w = 2.0 / (n * (n - 1) * p**2)
    diff = x[:, None] - x[None, :]
    np.fill_diagonal(diff, 1.0)
    D = (p[:, None] / p[None, :]) / diff
    np.fill_diagonal(D, 0.0)
    D[0, 0] = -n * (n - 1) / 4.0
    D[-1, -1] = n * (n - 1) / 4.0
    _LGL_CACHE[n] = (x, w, D)
    return x, w, D


# --------------------------------------------------------------------------------------------
# Polar equations of motion and their partial derivatives (canonical units)
# --------------------------------------------------------------------------------------------

def _rhs(X, ar, at, g):
    """ṙ, θ̇, v̇r, v̇t for states X = (r, θ, vr, vt) (4, N) and thrust acceleration (ar, at)."""
    r, _, vr, vt = X
    return np.array([vr, vt / r, vt * vt / r - g / (r * r) + ar, -vr * vt / r + at])


def _rhs_dx(X, g):
    """∂(ṙ, θ̇, v̇r, v̇t)/∂(r, θ, vr, vt): shape (4, 4, N)."""
    r, _, vr, vt = X
    J = np.zeros((4, 4, r.size))
    J[0, 2] = 1.0
    J[1, 0] = -vt / r**2
    J[1, 3] = 1.0 / r
    J[2, 0] = -vt * vt / r**2 + 2.0 * g / r**3
    J[2, 3] = 2.0 * vt / r
    J[3, 0] = vr * vt / r**2
    J[3, 2] = -vt / r
    J[3, 3] = -vr / r
    return J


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


class _Layout:
    """Index bookkeeping of the multi-phase NLP vector."""

    def __init__(self, pattern: str, nodes):
        self.pattern = pattern  # e.g. "BCB"
        self.n = list(nodes)
        self.xs, self.us = [], []
        k = 0
        for kind, n in zip(pattern, self.n, strict=True):
            self.xs.append(k)
            k += 4 * n
            if kind == "B":
                self.us.append(k)
                k += n
            else:
                self.us.append(None)
        self.t = k  # durations
        k += len(pattern)
        self.a0 = k
        self.c = k + 1
        self.size = k + 2

    def X(self, z, p):
        n = self.n[p]
        return z[self.xs[p]:self.xs[p] + 4 * n].reshape(4, n)

    def U(self, z, p):
        n = self.n[p]
        return z[self.us[p]:self.us[p] + n]

    def burn_before(self, p):
        return [q for q in range(p) if self.pattern[q] == "B"]


class _ConstantThrustNLP:
    """Objective, constraints and analytic Jacobians of the multi-phase F615 problem."""

    def __init__(self, case: _Case, layout: _Layout, kappa: float, dn: float, mu_min=0.05):
        self.case, self.L, self.kappa, self.dn, self.mu_min = case, layout, kappa, dn, mu_min
        self.burns = [p for p, k in enumerate(layout.pattern) if k == "B"]

    # objective: −μL = −1 + a0 T_HP / C + κ a0 (C² + d²)/C
    def objective(self, z):
        L = self.L
        a0, c = z[L.a0], z[L.c]
        tp = sum(z[L.t + p] for p in self.burns)
        f = -1.0 + a0 * tp / c + self.kappa * a0 * (c * c + self.dn**2) / c
        g = np.zeros_like(z)
        g[L.a0] = tp / c + self.kappa * (c * c + self.dn**2) / c
        g[L.c] = -a0 * tp / c**2 + self.kappa * a0 * (1.0 - self.dn**2 / c**2)
        for p in self.burns:
            g[L.t + p] = a0 / c
        return f, g

    def _accel(self, z, p, s):
        """Thrust acceleration a = a0/μ on burn p at normalised times s, with derivatives."""
        L = self.L
        a0, c = z[L.a0], z[L.c]
        before = L.burn_before(p)
        P = sum(z[L.t + q] for q in before)
        ell = P + z[L.t + p] * s
        mu = 1.0 - a0 / c * ell
        a = a0 / mu
        da = {
            "a0": 1.0 / mu + a0 * ell / (c * mu * mu),
            "c": -a0 * a0 * ell / (c * c * mu * mu),
            "t": a0 * a0 / (c * mu * mu),  # times ∂ℓ/∂t
        }
        return a, da, before

    def eq(self, z):
        return self._eq(z, jac=False)[0]

    def eq_jac(self, z):
        return self._eq(z, jac=True)[1]

    def _eq(self, z, jac):
        L, case = self.L, self.case
        rows, jrows = [], []
        row0 = 0
        J = np.zeros((self._n_eq(), L.size)) if jac else None
        for p, kind in enumerate(L.pattern):
            n = L.n[p]
            tau, _, D = _lgl(n)
            s = 0.5 * (tau + 1.0)
            X = L.X(z, p)
            tk = z[L.t + p]
            if kind == "B":
                psi = L.U(z, p)
                a, da, before = self._accel(z, p, s)
                sp, cp = np.sin(psi), np.cos(psi)
                F = _rhs(X, a * sp, a * cp, case.g)
            else:
                F = _rhs(X, 0.0, 0.0, case.g)
            defect = X @ D.T - 0.5 * tk * F  # (4, n)
            rows.append(defect.ravel())
            if jac:
                ridx = row0 + np.arange(4 * n).reshape(4, n)
                x0 = L.xs[p]
                cidx = x0 + np.arange(4 * n).reshape(4, n)
                for si in range(4):
                    J[np.ix_(ridx[si], cidx[si])] += D
                dF = _rhs_dx(X, case.g)
                ii = np.arange(n)
                for si in range(4):
                    for sj in range(4):
                        if np.any(dF[si, sj]):
                            J[ridx[si], cidx[sj]] -= 0.5 * tk * dF[si, sj]
                J[ridx, L.t + p] -= 0.5 * F
                if kind == "B":
                    u0 = L.us[p]
                    J[ridx[2], u0 + ii] -= 0.5 * tk * a * cp
                    J[ridx[3], u0 + ii] += 0.5 * tk * a * sp
                    dFa = np.array([sp, cp])  # ∂(v̇r, v̇t)/∂a
                    for k, si in enumerate((2, 3)):
                        J[ridx[si], L.a0] -= 0.5 * tk * dFa[k] * da["a0"]
                        J[ridx[si], L.c] -= 0.5 * tk * dFa[k] * da["c"]
                        J[ridx[si], L.t + p] -= 0.5 * tk * dFa[k] * da["t"] * s
                        for q in before:
                            J[ridx[si], L.t + q] -= 0.5 * tk * dFa[k] * da["t"]
            row0 += 4 * n
        # continuity between arcs
        for p in range(len(L.pattern) - 1):
            Xa, Xb = L.X(z, p), L.X(z, p + 1)
            rows.append(Xa[:, -1] - Xb[:, 0])
            if jac:
                na, nb = L.n[p], L.n[p + 1]
                for si in range(4):
                    J[row0 + si, L.xs[p] + si * na + na - 1] = 1.0
                    J[row0 + si, L.xs[p + 1] + si * nb] = -1.0
            row0 += 4
        # departure state
        X0 = L.X(z, 0)
        rows.append(X0[:, 0] - case.x0)
        if jac:
            for si in range(4):
                J[row0 + si, L.xs[0] + si * L.n[0]] = 1.0
        row0 += 4
        # arrival
        last = len(L.pattern) - 1
        Xf = L.X(z, last)
        fr = case.final_rows()
        rows.append(Xf[fr, -1] - case.final_values()[fr])
        if jac:
            nl = L.n[last]
            for k, si in enumerate(fr):
                J[row0 + k, L.xs[last] + si * nl + nl - 1] = 1.0
        row0 += len(fr)
        # trip time
        rows.append(np.array([sum(z[L.t + p] for p in range(len(L.pattern))) - case.T]))
        if jac:
            J[row0, L.t:L.t + len(L.pattern)] = 1.0
        del jrows
        return np.concatenate(rows), J

    def _n_eq(self):
        L = self.L
        return (4 * sum(L.n) + 4 * (len(L.pattern) - 1) + 4 + len(self.case.final_rows()) + 1)

    # inequality: final mass fraction ≥ μ_min
    def ineq(self, z):
        L = self.L
        tp = sum(z[L.t + p] for p in self.burns)
        return np.array([1.0 - z[L.a0] / z[L.c] * tp - self.mu_min])

    def ineq_jac(self, z):
        L = self.L
        a0, c = z[L.a0], z[L.c]
        tp = sum(z[L.t + p] for p in self.burns)
        J = np.zeros((1, L.size))
        J[0, L.a0] = -tp / c
        J[0, L.c] = a0 * tp / c**2
        for p in self.burns:
            J[0, L.t + p] = -a0 / c
        return J

    def bounds(self):
        L = self.L
        lo = np.full(L.size, -np.inf)
        hi = np.full(L.size, np.inf)
        for p in range(len(L.pattern)):
            X = np.arange(L.xs[p], L.xs[p] + 4 * L.n[p])
            lo[X[: L.n[p]]] = 0.05  # r > 0
            lo[L.t + p] = 0.0
        lo[L.a0] = 1e-5
        lo[L.c] = 0.05
        return list(zip(lo, hi, strict=True))


# --------------------------------------------------------------------------------------------
# Variable-thrust estimate (single arc, min ∫a² dt), the guess builder and an independent check
# --------------------------------------------------------------------------------------------

def _vt_solve(case: _Case, n: int, guess_hist=None, theta_f_guess=None):
    """Collocated min ∫a² dt; returns (J_canonical, t, X, ar, at, ok)."""
    from scipy.optimize import minimize

    tau, w, D = _lgl(n)
    T = case.T
    t = 0.5 * (tau + 1.0) * T
    if guess_hist is None:
        X, ar, at = _shape_guess(case, t, theta_f_guess)
    else:
        X, ar, at = guess_hist
    fr = case.final_rows()
    xf = case.final_values()
    nx = 4 * n

    def unpack(z):
        return z[:nx].reshape(4, n), z[nx:nx + n], z[nx + n:]

    def obj(z):
        _, u1, u2 = unpack(z)
        f = 0.5 * T * np.sum(w * (u1 * u1 + u2 * u2))
        g = np.zeros_like(z)
        g[nx:nx + n] = T * w * u1
        g[nx + n:] = T * w * u2
        return f, g

    def cons(z):
        Xz, u1, u2 = unpack(z)
        F = _rhs(Xz, u1, u2, case.g)
        return np.concatenate(((Xz @ D.T - 0.5 * T * F).ravel(), Xz[:, 0] - case.x0,
                               Xz[fr, -1] - xf[fr]))

    def cons_jac(z):
        Xz, _, _ = unpack(z)
        m = 4 * n + 4 + len(fr)
        J = np.zeros((m, z.size))
        dF = _rhs_dx(Xz, case.g)
        ii = np.arange(n)
        for si in range(4):
            J[si * n:(si + 1) * n, si * n:(si + 1) * n] += D
            for sj in range(4):
                J[si * n + ii, sj * n + ii] -= 0.5 * T * dF[si, sj]
        J[2 * n + ii, nx + ii] = -0.5 * T
        J[3 * n + ii, nx + n + ii] = -0.5 * T
        for si in range(4):
            J[4 * n + si, si * n] = 1.0
        for k, si in enumerate(fr):
            J[4 * n + 4 + k, si * n + n - 1] = 1.0
        return J

    z0 = np.concatenate((X.ravel(), ar, at))
    lo = np.full(z0.size, -np.inf)
    lo[:n] = 0.05
    res = minimize(obj, z0, jac=True, method="SLSQP",
                   bounds=list(zip(lo, np.full(z0.size, np.inf), strict=True)),
                   constraints=[{"type": "eq", "fun": cons, "jac": cons_jac}],
                   options={"maxiter": 400, "ftol": 1e-12})
    Xz, u1, u2 = unpack(res.x)
    ok = bool(res.success) and np.max(np.abs(cons(res.x))) < 1e-8
    return res.fun, t, Xz, u1, u2, ok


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
                  if base + 2 * math.pi * k > 0]
    for thf in starts:
        case.theta_f = thf
        out = _vt_solve(case, n, theta_f_guess=thf)
        if out[-1] and (best is None or out[0] < best[0][0]):
            best = (out, thf)
    case.theta_f = None
    return best


def variable_thrust_estimate(r0_au, r1_au, T_days, *, kind="rendezvous", phase_deg=None,
                             nodes=40):
    """Own variable-thrust (power-limited, min J = ∫a² dt) estimate between circular orbits.

    A single-arc LGL collocation solved with SLSQP, free final polar angle unless
    ``phase_deg`` is given. Used as the cold-start guess of
    :func:`constant_thrust_transfer` and as an independent lower bound on its J.

    Returns
    -------
    (J [m²/s³], transfer angle [deg]) or (nan, nan) if it did not converge.

    >>> J, ang = variable_thrust_estimate(1.0, 1.0, 100.0, phase_deg=0.0)
    >>> abs(J) < 1e-9
    True
    """
    case = _Case(float(r0_au), float(r1_au), float(T_days) / _TU_DAYS, kind,
                 None if phase_deg is None else math.radians(phase_deg))
    best = _vt_multistart(case, nodes)
    if best is None:
        return float("nan"), float("nan")
    (Jc, _, X, *_), _ = best
    return float(Jc * _JU), float(math.degrees(X[1, -1]))


# --------------------------------------------------------------------------------------------
# Constant-thrust solve
# --------------------------------------------------------------------------------------------

def _nodes_for(pattern, durations, base=20):
    """Nodes per arc: more for long arcs (canonical time ≈ radians of a 1-AU orbit)."""
    return [int(min(48, max(base if k == "B" else 14, base * d / 2.0)))
            for k, d in zip(pattern, durations, strict=True)]


def _build_guess(case, layout, hist, durations, a0, c):
    """NLP start from a time history (t, r, θ, vr, vt, ψ) and arc durations."""
    t_h, X_h, psi_h = hist
    z = np.zeros(layout.size)
    start = 0.0
    for p, kind in enumerate(layout.pattern):
        tau, _, _ = _lgl(layout.n[p])
        tt = start + 0.5 * (tau + 1.0) * durations[p]
        X = np.array([np.interp(tt, t_h, X_h[i]) for i in range(4)])
        z[layout.xs[p]:layout.xs[p] + 4 * layout.n[p]] = X.ravel()
        if kind == "B":
            z[layout.us[p]:layout.us[p] + layout.n[p]] = np.interp(tt, t_h, psi_h)
        z[layout.t + p] = durations[p]
        start += durations[p]
    z[layout.a0] = a0
    z[layout.c] = c
    return z


def _solve_nlp(case, layout, z0, kappa, dn, maxiter=300):
    from scipy.optimize import minimize

    nlp = _ConstantThrustNLP(case, layout, kappa, dn)
    res = minimize(nlp.objective, z0, jac=True, method="SLSQP", bounds=nlp.bounds(),
                   constraints=[{"type": "eq", "fun": nlp.eq, "jac": nlp.eq_jac},
                                {"type": "ineq", "fun": nlp.ineq, "jac": nlp.ineq_jac}],
                   options={"maxiter": maxiter, "ftol": 1e-12})
    feas = float(np.max(np.abs(nlp.eq(res.x))))
    return res, feas


def _hist_from_result(guess: TransferResult, T):
    """(t, X, ψ) canonical histories from a TransferResult (velocities by differentiation)."""
    from scipy.interpolate import CubicSpline

    t = np.asarray(guess.t_days, float) / _TU_DAYS
    keep = np.concatenate(([True], np.diff(t) > 1e-12))
    t = t[keep]
    r = np.asarray(guess.r_au, float)[keep]
    th = np.unwrap(np.asarray(guess.theta_rad, float)[keep])
    th = th - th[0]
    sr, sth = CubicSpline(t, r), CubicSpline(t, th)
    vr = sr(t, 1)
    vt = r * sth(t, 1)
    psi = np.unwrap(np.asarray(guess.steer_rad, float)[keep])
    a = np.asarray(guess.a_m_s2, float)[keep] / _AU_M_S2
    return t, np.array([r, th, vr, vt]), psi, a


def _durations_from_accel(t, a, T, pattern, frac):
    """Arc durations: burn where the variable-thrust acceleration is highest (fraction frac)."""
    if pattern == "B":
        return [T]
    nb = pattern.count("B")
    tp = frac * T
    if nb == 1:  # burn, coast
        return [tp, T - tp]
    if nb == 2:
        # split the powered time between the ends by the acceleration "weight" of each half
        half = t <= 0.5 * T
        w1 = np.trapezoid(a[half] ** 2, t[half]) if half.sum() > 1 else 1.0
        w2 = np.trapezoid(a[~half] ** 2, t[~half]) if (~half).sum() > 1 else 1.0
        f1 = w1 / (w1 + w2) if w1 + w2 > 0 else 0.5
        f1 = min(max(f1, 0.2), 0.8)
        return [tp * f1, T - tp, tp * (1 - f1)]
    # three burns: B C B C B
    return [0.4 * tp, 0.5 * (T - tp), 0.2 * tp, 0.5 * (T - tp), 0.4 * tp]


def _gm_sizing(J_m2_s3, Tp_days, alpha_w, d):
    """C [km/s] and a0 [m/s²] from the closed-form GM optimum (Section II Eqs. 16-18)."""
    from .sizing import constant_thrust_optimum

    opt = constant_thrust_optimum(alpha_w, J_m2_s3, Tp_days, d)
    return float(opt.C), float(opt.a_0_m_s2)


def _forward(case, layout, z, n_out=40):
    """Re-integrate the found steering (DOP853), mass as a state, ∫(F/m)² alongside."""
    from scipy.integrate import solve_ivp
    from scipy.interpolate import BarycentricInterpolator

    a0, c = z[layout.a0], z[layout.c]
    y = np.concatenate((case.x0, [1.0, 0.0]))  # r, θ, vr, vt, μ, ∫a²
    ts, ys, acc, steer = [], [], [], []
    t0 = 0.0
    for p, kind in enumerate(layout.pattern):
        tk = z[layout.t + p]
        if tk <= 0.0:
            continue
        tau, _, _ = _lgl(layout.n[p])
        if kind == "B":
            interp = BarycentricInterpolator(tau, layout.U(z, p))

            def f(t, yy, t0=t0, tk=tk, interp=interp):
                ps = float(interp(2.0 * (t - t0) / tk - 1.0))
                a = a0 / yy[4]
                d = _rhs(yy[:4].reshape(4, 1), np.array([a * math.sin(ps)]),
                         np.array([a * math.cos(ps)]), case.g)[:, 0]
                return np.concatenate((d, [-a0 / c, a * a]))
        else:
            interp = None

            def f(t, yy):
                d = _rhs(yy[:4].reshape(4, 1), 0.0, 0.0, case.g)[:, 0]
                return np.concatenate((d, [0.0, 0.0]))
        te = np.linspace(t0, t0 + tk, n_out)
        sol = solve_ivp(f, (t0, t0 + tk), y, method="DOP853", rtol=1e-12, atol=1e-13,
                        t_eval=te)
        if not sol.success:
            return None
        y = sol.y[:, -1]
        ts.append(te)
        ys.append(sol.y)
        if kind == "B":
            acc.append(a0 / sol.y[4])
            steer.append(interp(2.0 * (te - t0) / tk - 1.0))
        else:
            acc.append(np.zeros(te.size))
            steer.append(np.full(te.size, np.nan))
        t0 += tk
    return (np.concatenate(ts), np.concatenate(ys, axis=1), np.concatenate(acc),
            np.concatenate(steer))


def j_quadrature(result: TransferResult) -> float:
    """J [m²/s³] by Simpson quadrature of the result's a² history, arc by arc.

    Independent of the constant-thrust identity J = F C (1/m_f − 1/m0): the two agree when the
    re-integration and the reported J are consistent.
    """
    from scipy.integrate import simpson

    t = np.asarray(result.t_days) * 86400.0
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


def _fail(r0, r1, T_days, kind, reason, **extra):
    nan = float("nan")
    return TransferResult(J=nan, T_days=T_days, T_powered_days=nan, phase_deg=nan,
                          transfer_angle_deg=nan, v_inf_km_s=nan, miss_km=extra.get("miss_km", nan),
                          miss_m_s=extra.get("miss_m_s", nan), converged=False, reason=reason,
                          kind=kind, thrust="constant", r0_au=r0, r1_au=r1, n_burns=0, n_coasts=0)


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
                             alpha_w=5.0, d=20.0, guess=None, _gravity=1.0, _x1=None,
                             _patterns=None) -> TransferResult:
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

    Returns
    -------
    TransferResult
        thrust="constant"; J = a0 C (1/μ1 − 1) [m²/s³], T_powered_days, n_burns, n_coasts,
        C_km_s, mu_w; NaN with a ``reason`` if the solve or the re-integration fails.
    """
    _check_inputs(r0_au, r1_au, T_days, kind, phase_deg, alpha_w, d)
    r0, r1, T_days = float(r0_au), float(r1_au), float(T_days)
    T = T_days / _TU_DAYS
    case = _Case(r0, r1, T, kind, None if phase_deg is None else math.radians(phase_deg),
                 g=_gravity, x1=_x1)
    kappa = alpha_w * 1e-3 * _AU_M_S2 * _VU_M_S / 2.0  # μw = κ a0 C/η (canonical a0, C)
    dn = d * 1e3 / _VU_M_S

    # --- the variable-thrust seed ---------------------------------------------------------
    if guess is not None and getattr(guess, "converged", False) and len(guess.t_days) > 3:
        t_h, X_h, psi_h, a_h = _hist_from_result(guess, T)
        J_var = float(guess.J)
        theta_f = X_h[1, -1]
    else:
        best = _vt_multistart(case)
        if best is None:
            return _fail(r0, r1, T_days, kind,
                         "no variable-thrust first guess converged for this case")
        (Jc, t_h, X_h, u1, u2, _), theta_f = best
        psi_h = np.unwrap(np.arctan2(u1, u2))
        a_h = np.hypot(u1, u2)
        J_var = float(Jc * _JU)
        theta_f = X_h[1, -1]
    if case.phase is not None:
        base = case.phase + case.n1 * T
        case.theta_f = base + 2 * math.pi * round((theta_f - base) / (2 * math.pi))

    if J_var <= 1e-12:  # nothing to do (same orbit, matching phase)
        return TransferResult(J=0.0, T_days=T_days, T_powered_days=0.0,
                              phase_deg=float(phase_deg or 0.0) % 360.0, transfer_angle_deg=
                              math.degrees(case.x0[3] / r0 * T), v_inf_km_s=0.0, miss_km=0.0,
                              miss_m_s=0.0, converged=True, reason="", kind=kind,
                              thrust="constant", r0_au=r0, r1_au=r1, n_burns=0, n_coasts=1,
                              C_km_s=float("nan"), mu_w=0.0)

    # --- starts: burn-coast-burn (and burn-coast for a flyby) at a few powered fractions --
    if _patterns is not None:
        patterns = list(_patterns)
    else:
        patterns = ["BCB"] if kind == "rendezvous" else ["BCB", "BC"]
    best = None
    fracs = (0.6, 0.45, 0.75)
    tried = []
    for pattern in patterns:
        for frac in fracs:
            dur = _durations_from_accel(t_h, a_h, T, pattern, frac)
            C_km, a0_m = _gm_sizing(max(J_var * 1.1, 1e-6), frac * T_days, alpha_w, d)
            if not (math.isfinite(C_km) and math.isfinite(a0_m)):
                C_km, a0_m = max(2 * d, 30.0), math.sqrt(J_var / (frac * T_days * 86400.0))
            layout = _Layout(pattern, _nodes_for(pattern, dur))
            z0 = _build_guess(case, layout, (t_h, X_h, psi_h), dur, a0_m / _AU_M_S2,
                              C_km * 1e3 / _VU_M_S)
            res, feas = _solve_nlp(case, layout, z0, kappa, dn)
            tried.append((pattern, frac, res.success, feas, res.fun))
            if feas < 1e-8 and (best is None or res.fun < best[0].fun - 1e-10):
                best = (res, layout, feas)
        if best is not None and best[0].success:
            # a good answer for this structure: try the next only if it might beat it
            continue
    if best is None:
        return _fail(r0, r1, T_days, kind, "the constant-thrust optimisation did not converge "
                     "(no start satisfied the equations of motion and arrival conditions)")
    res, layout, feas = best
    z = res.x
    return _finish(case, layout, z, res, kappa, dn, r0, r1, T_days, kind, alpha_w)


def _finish(case, layout, z, res, kappa, dn, r0, r1, T_days, kind, alpha_w):
    a0, c = z[layout.a0], z[layout.c]
    durations = [z[layout.t + p] for p in range(len(layout.pattern))]
    tp = sum(dd for dd, k in zip(durations, layout.pattern, strict=True) if k == "B")
    mu1 = 1.0 - a0 / c * tp
    eta = c * c / (c * c + dn * dn) if dn > 0 else 1.0
    mu_w = kappa * a0 * c / eta
    J = a0 * c * (1.0 / mu1 - 1.0) * _JU
    fwd = _forward(case, layout, z)
    if fwd is None:
        return _fail(r0, r1, T_days, kind, "the forward re-integration failed")
    t, Y, acc, steer = fwd
    yf = Y[:, -1]
    xt = case.final_values()
    if case.theta_f is None:
        xt[1] = yf[1]
    dpos = np.hypot(yf[0] - xt[0], xt[0] * (yf[1] - xt[1]))
    miss_km = float(dpos * AU_KM)
    if kind == "rendezvous":
        miss_m_s = float(np.hypot(yf[2] - xt[2], yf[3] - xt[3]) * _VU_M_S)
        v_inf = 0.0
    else:
        miss_m_s = 0.0
        v_inf = float(np.hypot(yf[2], yf[3] - case.x1[3]) * _VU_M_S / 1e3)
    J_quad = yf[5] * _JU
    n_burns, n_coasts = _structure(layout.pattern, durations, case.T)
    reasons = []
    if not res.success:
        reasons.append(f"optimiser stopped: {res.message}")
    if miss_km > MISS_TOL_KM or miss_m_s > MISS_TOL_M_S:
        reasons.append(f"re-integration misses the target by {miss_km:.3g} km, "
                       f"{miss_m_s:.3g} m/s")
    if not (abs(J_quad - J) <= 1e-6 * max(J, 1e-12)):
        reasons.append(f"J identity fails: quadrature {J_quad:.6g} vs F C(1/m_f-1/m_0) {J:.6g}")
    if not (0.0 < mu1 < 1.0):
        reasons.append("no propellant solution (terminal mass fraction outside 0..1)")
    converged = not reasons
    theta_f = float(yf[1])
    phase = math.degrees(theta_f - case.n1 * case.T) % 360.0
    nan = float("nan")
    return TransferResult(
        J=float(J) if converged else nan, T_days=T_days,
        T_powered_days=float(tp * _TU_DAYS) if converged else nan,
        phase_deg=phase if converged else nan,
        transfer_angle_deg=math.degrees(theta_f) if converged else nan,
        v_inf_km_s=v_inf if converged else nan, miss_km=miss_km, miss_m_s=miss_m_s,
        converged=converged, reason="; ".join(reasons), kind=kind, thrust="constant",
        r0_au=r0, r1_au=r1, n_burns=n_burns, n_coasts=n_coasts,
        C_km_s=float(c * _VU_M_S / 1e3) if converged else nan,
        mu_w=float(mu_w) if converged else nan,
        t_days=t * _TU_DAYS, r_au=Y[0], theta_rad=Y[1], a_m_s2=acc * _AU_M_S2,
        steer_rad=steer)
