"""Dated 3D transfers flown with real thrusters: between the bodies' states at launch and at
launch + T (ecliptic J2000, :mod:`.ephemeris`), the launch excess speed's direction free.

The same model and method as :mod:`.thruster_transfers` (the thrusters on the array's power,
throttle and direction optimised, direct multiple shooting with RK4 on CasADi/IPOPT, a
forward check on the exact piecewise model) in Cartesian coordinates: states (r, v, μ = m/m0),
controls (u, σ) with |u| ≤ σ ≤ 1; departure r(0) = r_A, v(0) = v_A + v∞ with |v∞|² = C3 (as
the ideal-engine bound has it); arrival r(T) = r_B and (rendezvous) v(T) = v_B. It starts from
engineer D's dated variable-thrust optimum on the same power (:func:`.dated.dated_transfer`),
the throttle the thrusters need for its acceleration.

Units at the interface: days, kg, kW, km, m/s; canonical inside (1 AU, μ_Sun = 1, 1 yr/2π).
"""

from __future__ import annotations

import math

import numpy as np

from .budget import check_budget
from .constants import AU_KM, TU_DAYS, VU_KM_S
from .transfers.nlp import _nlpsol, _one_blas_thread, call

__all__: list[str] = []     # reached through thruster_transfers.thruster_transfer(launch=...)

_SOLVERS: dict = {}


class DatedCase:
    """One dated flight in canonical units, with its vehicle (from thruster_transfers._Case's
    conversions: kF mN → acceleration at μ = 1, km mg/s → dμ/dt)."""

    def __init__(self, flat, r0, v0, r1, v1, v_inf, kind, t0_mjd, bodies):
        self.flat = flat                       # thruster_transfers._Case (vehicle, power, T)
        self.r0, self.v0, self.r1, self.v1 = r0, v0, r1, v1
        self.v_inf, self.kind, self.t0_mjd, self.bodies = v_inf, kind, t0_mjd, bodies

    @property
    def T(self) -> float:
        return self.flat.T

    def params(self) -> np.ndarray:
        f = self.flat
        return np.concatenate(([f.T, f.power.power_1au_kw, f.kF, f.km, f.duty,
                                self.v_inf ** 2], self.r0, self.v0, self.r1, self.v1))


def _dynamics(cs, model, count: int, power):
    """f(x, u, t, p) in Cartesian canonical units with the smoothed thrusters;
    x = (r, v, μ), u = (u, σ), p = [T, P0, kF, km, duty, C3, r0, v0, r1, v1]."""
    from .thruster_transfers import _cs_power, _cs_system

    x, u = cs.SX.sym("x", 7), cs.SX.sym("u", 4)
    t, p = cs.SX.sym("t"), cs.SX.sym("p", 18)
    r, v, mu = x[0:3], x[3:6], x[6]
    rho = cs.sqrt(cs.dot(r, r))
    F_tot, m_tot = _cs_system(cs, model, count, _cs_power(cs, power, p[1], rho, t))
    acc = p[2] * p[4] * F_tot / mu
    f = cs.vertcat(v, -r / rho**3 + acc * u[0:3], -p[3] * p[4] * m_tot * u[3])
    return cs.Function("f", [x, u, t, p], [f])


def _rk4(cs, f, substeps: int):
    x, u = cs.SX.sym("x", 7), cs.SX.sym("u", 4)
    t0, h, p = cs.SX.sym("t0"), cs.SX.sym("h"), cs.SX.sym("p", 18)
    dt, y, t = h / substeps, x, t0
    for _ in range(substeps):
        k1 = f(y, u, t, p)
        k2 = f(y + 0.5 * dt * k1, u, t + 0.5 * dt, p)
        k3 = f(y + 0.5 * dt * k2, u, t + 0.5 * dt, p)
        k4 = f(y + dt * k3, u, t + dt, p)
        y, t = y + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4), t + dt
    return cs.Function("phi", [x, u, t0, h, p], [y])


def _build(model, count: int, power, n_seg: int, kind: str, has_c3: bool):
    """The dated multiple-shooting NLP (cached by structure): z = (X (7, n+1), U (4, n),
    w (3): the launch excess velocity)."""
    from .thruster_transfers import RK4_SUBSTEPS

    key = (model, count, power.kind, power.coefficients, power.bus_kw, power.margin,
           power.decay_per_year, power.decay_law, n_seg, kind, has_c3)
    if key in _SOLVERS:
        return _SOLVERS[key]
    import casadi as cs

    _one_blas_thread(cs)
    phi = _rk4(cs, _dynamics(cs, model, count, power), RK4_SUBSTEPS).map(n_seg)
    X, U, w = cs.MX.sym("X", 7, n_seg + 1), cs.MX.sym("U", 4, n_seg), cs.MX.sym("w", 3)
    p = cs.MX.sym("p", 18)
    T, c3, r0, v0, r1, v1 = p[0], p[5], p[6:9], p[9:12], p[12:15], p[15:18]
    h = T / n_seg
    t0 = cs.DM(np.arange(n_seg)).T * h
    ends = phi(X[:, :-1], U, t0, cs.repmat(h, 1, n_seg), cs.repmat(p, 1, n_seg))
    eq = [cs.vec(X[:, 1:] - ends), X[0:3, 0] - r0, X[3:6, 0] - v0 - w, X[6, 0] - 1,
          X[0:3, -1] - r1]
    if kind == "rendezvous":
        eq.append(X[3:6, -1] - v1)
    # |v∞|² = C3 as the ideal-engine bound has it (w = 0 without one: a zero-gradient
    # equality would leave IPOPT without a constraint qualification)
    eq = cs.vertcat(*eq, cs.dot(w, w) - c3 if has_c3 else w)
    ineq = cs.vec(cs.sum1(U[0:3, :] ** 2) - U[3, :] ** 2)
    z = cs.veccat(X, U, w)
    solver = _nlpsol(cs, "thruster_dated", {"x": z, "p": p, "f": -X[6, -1],
                                            "g": cs.vertcat(eq, ineq)}, _ipopt())
    n_eq, n_in = int(eq.numel()), int(ineq.numel())
    lbg = np.concatenate((np.zeros(n_eq), np.full(n_in, -np.inf)))
    ubg = np.zeros(n_eq + n_in)
    lbx = np.concatenate((np.tile([-np.inf] * 6 + [0.01], n_seg + 1),
                          np.tile([-1.0, -1.0, -1.0, 0.0], n_seg), [-np.inf] * 3))
    ubx = np.concatenate((np.tile([np.inf] * 6 + [1.0], n_seg + 1),
                          np.tile([1.0, 1.0, 1.0, 1.0], n_seg), [np.inf] * 3))
    out = (solver, lbx, ubx, lbg, ubg)
    _SOLVERS[key] = out
    return out


def _ipopt() -> dict:
    from .thruster_transfers import _IPOPT

    return dict(_IPOPT)


def _guess(case: DatedCase, ideal, n_seg: int) -> np.ndarray:
    """Start from the dated ideal-engine path: positions from its histories, velocities and
    the acceleration vector by spline differentiation (a = r'' + r/|r|³), the throttle the
    thrusters need for it (at most 1), the mass that throttle burns."""
    from scipy.interpolate import CubicSpline

    f = case.flat
    t_h = np.asarray(ideal.t_days) / TU_DAYS
    keep = np.concatenate(([True], np.diff(t_h) > 0))
    R = np.array([np.asarray(getattr(ideal, k))[keep] for k in ("x_au", "y_au", "z_au")])
    spline = CubicSpline(t_h[keep], R, axis=1)
    t = np.linspace(0.0, f.T, n_seg + 1)
    r, v, a = spline(t), spline(t, 1), spline(t, 2)
    rho = np.sqrt(np.sum(r * r, axis=0))
    a = a + r / rho**3
    sys = f.system(rho, t)
    capacity = f.kF * f.duty * np.asarray(sys.thrust_mN)
    amag = np.sqrt(np.sum(a * a, axis=0))
    mu = np.ones_like(t)
    for _ in range(3):
        with np.errstate(divide="ignore", invalid="ignore"):
            sigma = np.clip(np.where(capacity > 0, amag * mu / capacity, 0.0), 0.0, 1.0)
        rate = f.km * f.duty * np.asarray(sys.mdot_mg_s) * sigma
        mu = np.maximum(1.0 - np.concatenate(
            ([0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(t)))), 0.05)
    with np.errstate(divide="ignore", invalid="ignore"):
        direction = np.where(amag > 0, a / np.where(amag > 0, amag, 1.0), 0.0)
    U = np.vstack((direction * sigma, sigma))
    U = 0.5 * (U[:, 1:] + U[:, :-1])
    w = v[:, 0] - case.v0
    X = np.vstack((r, v, mu))
    return np.concatenate((X.T.ravel(), U.T.ravel(), w))


def solve(case: DatedCase, z0: np.ndarray, n_seg: int):
    """(z, ok, status) of one IPOPT solve (a feasible stop at the iteration limit counts,
    as in :mod:`.thruster_transfers`)."""
    from .thruster_transfers import FEASIBLE_VIOLATION

    f = case.flat
    solver, lbx, ubx, lbg, ubg = _build(f.model, f.count, f.power, n_seg, case.kind,
                                        case.v_inf > 0)
    out, stats = call(solver, x0=z0, p=case.params(), lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
    g = np.asarray(out["g"]).ravel()
    viol = float(np.max(np.maximum(lbg - g, g - ubg)))
    status = str(stats["return_status"])
    feasible_stop = status == "Maximum_Iterations_Exceeded" and viol < FEASIBLE_VIOLATION
    return np.asarray(out["x"]).ravel(), bool(stats["success"]) or feasible_stop, status


def forward(case: DatedCase, z: np.ndarray, n_seg: int):
    """The exact thruster model flown under the found controls, segment by segment (DOP853):
    (segment-end times, states (r, v, μ, ∫σ dt, Δv, throughput/m0), controls (4, n))."""
    from scipy.integrate import solve_ivp

    f = case.flat
    size = n_seg + 1
    U = z[7 * size:7 * size + 4 * n_seg].reshape(n_seg, 4).T
    w = z[7 * size + 4 * n_seg:]
    t_nodes = np.linspace(0.0, f.T, size)

    def rhs(t, y, ux, uy, uz, sg):
        r, v, mu = y[0:3], y[3:6], y[6]
        rho = math.sqrt(r @ r)
        sys = f.system(rho, t)
        F, m, n_op = float(sys.thrust_mN), float(sys.mdot_mg_s), float(sys.n_operating)
        acc = f.kF * f.duty * F / mu
        u = np.array([ux, uy, uz])
        return np.concatenate((v, -r / rho**3 + acc * u, [
            -f.km * f.duty * m * sg, sg, acc * math.sqrt(u @ u),
            f.km * f.duty * sg * (m / n_op if n_op > 0 else 0.0)]))

    Y = np.empty((10, size))
    Y[:, 0] = np.concatenate((case.r0, case.v0 + w, [1.0, 0.0, 0.0, 0.0]))
    with np.errstate(all="ignore"):
        for k in range(n_seg):
            check_budget()
            out = solve_ivp(rhs, (t_nodes[k], t_nodes[k + 1]), Y[:, k], method="DOP853",
                            rtol=1e-10, atol=1e-12, args=tuple(U[:, k]))
            if not out.success:
                return None
            Y[:, k + 1] = out.y[:, -1]
    return t_nodes, Y, U, w


def miss(case: DatedCase, y_end) -> tuple[float, float]:
    """Arrival miss [km], [m/s] (velocity only for a rendezvous)."""
    miss_km = float(np.linalg.norm(y_end[0:3] - case.r1)) * AU_KM
    if case.kind == "flyby":
        return miss_km, 0.0
    return miss_km, float(np.linalg.norm(y_end[3:6] - case.v1)) * VU_KM_S * 1e3


def fly(case: DatedCase, ideal, meshes: list[int]):
    """Solve on the meshes in turn until the forward check hits: (z, n, forward, ok, status,
    miss) of the last solve (as :func:`.thruster_transfers._fly`)."""
    from .constants import MISS_KM_PER_AU, MISS_M_S
    from .thruster_transfers import _resample_generic

    z = _guess(case, ideal, meshes[0])
    last = None
    for i, n_seg in enumerate(meshes):
        if i:
            z = _resample_generic(z, meshes[i - 1], n_seg, 7, 4, extra=3)
        check_budget()
        z_new, ok, status = solve(case, z, n_seg)
        if not ok and last is not None:
            break
        z = z_new
        fwd = forward(case, z, n_seg)
        m = miss(case, fwd[1][:, -1]) if fwd is not None else (math.nan, math.nan)
        last = (z, n_seg, fwd, ok, status, m)
        r_end = float(np.linalg.norm(case.r1))
        if ok and m[0] <= MISS_KM_PER_AU * max(1.0, r_end) and m[1] <= MISS_M_S:
            break
    return last
