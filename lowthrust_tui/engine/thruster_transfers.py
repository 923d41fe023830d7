"""Transfers flown with real thrusters on solar-electric power: the mass-optimal trajectory of
``count`` thrusters of a published curve on the power an array gives.

Model (coplanar circular orbits, free phase unless given; with a launch date the dated 3D
flight of :mod:`.thruster_transfers_dated`). At distance r and time t the
thrusters get P(r, t) = (1 − margin)(P0 s(r) D(t) − P_bus(r)) (``solar_power``). As many of
them operate as keep their share above the thruster's minimum input power, each at an equal
share capped at its maximum (``electric_thrusters.thruster_system``): total thrust F(P) and
mass flow ṁ(P). The optimiser chooses the thrust direction and a throttle σ ∈ [0, 1], the
fraction of the time the thrusters are on (on/off: the thrust and the mass flow both scale with
σ, the specific impulse does not), times the duty cycle:

    r'' = ... + (σ · duty · F(P)/m) û,     m' = −σ · duty · ṁ(P).

It maximises the final mass at the fixed trip time.

Method: direct multiple shooting (CasADi/IPOPT, exact Hessians; every call through
``transfers.nlp.call``: the NLP lock and the budget's iteration callback): the states at the ends of
segments of about 20 days, the controls constant on each segment (σ then is the fraction of
the segment the thrusters fire), four RK4 steps per segment; the steps of the thruster count
smoothed over a watt or two (as EMTG smooths them with Heaviside approximations). It starts
from the solar-electric variable-thrust optimum (``solar_transfers``) and is refined (twice the
segments) while the forward check misses.
The forward check integrates the exact piecewise thruster model (the count's steps and the
caps unsmoothed) under the found controls (DOP853): the arrival miss is reported, and the final
mass and the propellant are the integrated ones.

Bounds asserted in the tests: the final mass never exceeds the ideal engine's on the same power
at the thrusters' best efficiency η*, m_f ≤ 1/(1/m0 + J_eff/(2 η* P0)) (Eq. 1 of
``solar_transfers``); the propellant equals the mass flow integrated.

Units at the interface: AU, days, kg, kW, mN, mg/s, s, km, m/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._common import EngineResult, history_field
from .budget import check_budget
from .constants import (
    AU_KM,
    AU_M_S2,
    DAYS_PER_YEAR,
    MISS_KM_PER_AU,
    MISS_M_S,
    TU_DAYS,
    TU_S,
    VU_KM_S,
)
from .transfers.nlp import _nlpsol, _one_blas_thread, call

__all__ = ["ThrusterTransferResult", "thruster_transfer"]

#: Mesh: segments of about SEGMENT_DAYS (at least MIN_SEGMENTS), doubled up to twice while
#: the forward check misses; RK4 steps per segment. Measured (load ~8): 20-day segments with
#: 2 RK4 steps missed by 46 km (Earth-Mars, 500 d) and 1300 km (Earth-Vesta, 1388 d); 12-day
#: segments by 19 and 1380 km for 2-3 times the CPU time (more IPOPT iterations); 4 RK4 steps
#: cut the integration error 16-fold for twice the time per iteration.
SEGMENT_DAYS = 20.0
MIN_SEGMENTS = 40
REFINEMENTS = 2
RK4_SUBSTEPS = 4
#: An IPOPT stop at its iteration limit counts as a flyable answer when every constraint is
#: met to this (canonical units; the result is then marked not optimal).
FEASIBLE_VIOLATION = 1e-8
#: Width of the smoothed steps of the thruster count, as a fraction of the minimum power.
SMOOTH_FRACTION = 0.002


@dataclass(frozen=True)
class ThrusterTransferResult(EngineResult):
    """A transfer flown with real thrusters.

    Attributes
    ----------
    m_final_kg, propellant_kg : float
        Final mass and propellant used [kg] (forward-integrated; NaN if not converged).
    burn_days : float
        Thrusting time ∫σ dt (throttle-weighted, before the duty cycle) [days].
    delta_v_km_s : float
        ∫F/m dt [km/s].
    converged : bool
        IPOPT converged and the forward integration hits the target.
    miss_km, miss_m_s : float
        Arrival miss of the forward integration [km], [m/s].
    reason : str
        Why not converged ('' when it is).
    optimal : bool
        IPOPT certified the optimum. False when it stopped at its iteration limit with every
        constraint met and the forward check hitting (long trips, where the placement of the
        coasts is nearly free): the trajectory flies, its final mass may lie a little below
        the optimum; ``note`` says so.
    note : str
    thruster : str
    count : int
    throughput_kg : float
        Xenon through the most-used thruster (thrusters share the work in the order they
        switch on) [kg].
    qualified_throughput_kg : float
        The thruster's published throughput [kg] (NaN where none is known).
    m_final_ideal_kg : float
        The bound: ideal engine on the same power at the thrusters' best efficiency [kg].
    best_efficiency : float
        η* [-].
    T_days, r0_au, r1_au, kind, phase_deg
    t_days, r_au, theta_rad, power_kw, n_operating, throttle, thrust_mN, isp_s, mass_kg,
    steer_rad : numpy arrays
        Histories: time [days], radius [AU], polar angle [rad], power available [kW],
        thrusters operating, throttle σ [-], thrust σ·duty·F [mN], Isp [s], mass [kg],
        thrust direction from the local horizontal [rad].
    """

    m_final_kg: float
    propellant_kg: float
    burn_days: float
    delta_v_km_s: float
    converged: bool
    miss_km: float
    miss_m_s: float
    reason: str
    thruster: str
    count: int
    throughput_kg: float
    qualified_throughput_kg: float
    m_final_ideal_kg: float
    best_efficiency: float
    T_days: float
    r0_au: float
    r1_au: float
    kind: str
    phase_deg: float
    optimal: bool = True
    note: str = ""
    t_days: np.ndarray = history_field()
    r_au: np.ndarray = history_field()
    theta_rad: np.ndarray = history_field()
    power_kw: np.ndarray = history_field()
    n_operating: np.ndarray = history_field()
    throttle: np.ndarray = history_field()
    thrust_mN: np.ndarray = history_field()
    isp_s: np.ndarray = history_field()
    mass_kg: np.ndarray = history_field()
    steer_rad: np.ndarray = history_field()


# --------------------------------------------------------------------------------------
# The thruster curve in CasADi (smooth) and numpy (exact)
# --------------------------------------------------------------------------------------

def _cs_curve(cs, model):
    """(F(p), ṁ(p)) of one thruster as CasADi functions of p [kW]: the polynomial itself, or
    a cubic B-spline through dense samples of the table's PCHIP (extended below the minimum
    by PCHIP's own end cubic, where the smoothed count switches the thruster off)."""
    if model.kind == "polynomial":
        def poly(c):
            return lambda p: sum(a * p**k for k, a in enumerate(c))
        return poly(model.thrust_coefficients), poly(model.mass_flow_coefficients)
    lo, hi = 0.8 * model.min_power_kw, model.max_power_kw * 1.02
    grid = np.linspace(lo, hi, 240)
    F = cs.interpolant("F", "bspline", [grid], model.raw_thrust_mN(grid).tolist())
    m = cs.interpolant("m", "bspline", [grid], model.raw_mdot_mg_s(grid).tolist())
    return (lambda p: F(p)), (lambda p: m(p))


def _cs_system(cs, model, count: int, P):
    """Total thrust [mN] and mass flow [mg/s] of ``count`` thrusters on P [kW]:
    Σ_k H_k (k f(p_k) − (k−1) f(p_{k−1})), H_k a step at k·P_min smoothed over
    SMOOTH_FRACTION of P_min, p_k = min(P/k, P_max) exact (a kink, not a step: IPOPT takes
    it; smoothing it over a few watts moved a 1388-day Vesta arrival by 1300 km). With exact
    steps this is k f(P/k) on [k P_min, (k+1) P_min), as ``thruster_system``."""
    fF, fm = _cs_curve(cs, model)
    d = SMOOTH_FRACTION * model.min_power_kw
    F_tot, m_tot = 0, 0
    prev_F, prev_m = 0, 0
    for k in range(1, count + 1):
        H = 0.5 * (1 + cs.tanh((P - k * model.min_power_kw) / d))
        pk = cs.fmin(P / k, model.max_power_kw)
        Fk, mk = k * fF(pk), k * fm(pk)
        F_tot += H * (Fk - prev_F)
        m_tot += H * (mk - prev_m)
        prev_F, prev_m = Fk, mk
    return F_tot, m_tot


def _cs_power(cs, power, P0, r, t_canon):
    """P_avail(r, t) [kW] as a CasADi expression (Eq. 2 of ``solar_power``, no clamp), with
    the array's power at 1 AU ``P0`` [kW] a symbol (one built solver serves every array)."""
    g0, g1, g2, g3, g4 = power.coefficients
    b1, b2, b3 = power.bus_kw
    years = t_canon * TU_DAYS / DAYS_PER_YEAR
    decay = cs.exp(-power.decay_per_year * years) if power.decay_law == "exponential" \
        else (1.0 - power.decay_per_year) ** years
    shape = 1.0 if power.kind == "nuclear" else \
        (g0 + g1 / r + g2 / r**2) / (1 + g3 * r + g4 * r**2) / r**2
    return (1 - power.margin) * (P0 * shape * decay - (b1 + b2 / r + b3 / r**2))


# --------------------------------------------------------------------------------------
# The NLP: trapezoidal collocation, states (r, θ, vr, vt, μ = m/m0), controls (ux, uy, σ)
# --------------------------------------------------------------------------------------

_SOLVERS: dict = {}
_IPOPT = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.tol": 1e-9,
          "ipopt.constr_viol_tol": 1e-10, "ipopt.max_iter": 400, "ipopt.mu_init": 1e-3}


def _dynamics(cs, model, count: int, power):
    """f(x, u, t, p): the equations of motion in canonical units with the smoothed thrusters,
    x = (r, θ, vr, vt, μ), u = (ux, uy, σ), p = [T, r0, r1, P0, kF, km, duty, θ_f, Δv0]."""
    x, u = cs.SX.sym("x", 5), cs.SX.sym("u", 3)
    t, p = cs.SX.sym("t"), cs.SX.sym("p", 9)
    r, vr, vt, mu = x[0], x[2], x[3], x[4]
    F_tot, m_tot = _cs_system(cs, model, count, _cs_power(cs, power, p[3], r, t))
    acc = p[4] * p[6] * F_tot / mu
    f = cs.vertcat(vr, vt / r, vt * vt / r - 1.0 / (r * r) + acc * u[0],
                   -vr * vt / r + acc * u[1], -p[5] * p[6] * m_tot * u[2])
    return cs.Function("f", [x, u, t, p], [f])


def _rk4_step(cs, f, substeps: int):
    """Φ(x, u, t0, h, p): ``substeps`` classical RK4 steps over one segment, u held."""
    x, u = cs.SX.sym("x", 5), cs.SX.sym("u", 3)
    t0, h, p = cs.SX.sym("t0"), cs.SX.sym("h"), cs.SX.sym("p", 9)
    dt = h / substeps
    y, t = x, t0
    for _ in range(substeps):
        k1 = f(y, u, t, p)
        k2 = f(y + 0.5 * dt * k1, u, t + 0.5 * dt, p)
        k3 = f(y + 0.5 * dt * k2, u, t + 0.5 * dt, p)
        k4 = f(y + dt * k3, u, t + dt, p)
        y = y + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        t = t + dt
    return cs.Function("phi", [x, u, t0, h, p], [y])


def _build(model, count: int, power, n_seg: int, final_rows: tuple):
    """The CasADi/IPOPT solver of the direct multiple-shooting NLP (cached by structure):
    states at the n_seg + 1 segment ends, controls constant on each segment (σ the fraction
    of the segment the thrusters are on), RK4_SUBSTEPS RK4 steps per segment. Parameters
    p = [T, r0, r1, P0, kF, km, duty, θ_f, Δv0]: kF converts mN to canonical acceleration at
    μ = 1, km mg/s to canonical dμ/dt, Δv0 is the departure excess speed (canonical)."""
    key = (model, count, power.kind, power.coefficients, power.bus_kw, power.margin,
           power.decay_per_year, power.decay_law, n_seg, final_rows)
    if key in _SOLVERS:
        return _SOLVERS[key]
    import casadi as cs

    _one_blas_thread(cs)
    phi = _rk4_step(cs, _dynamics(cs, model, count, power), RK4_SUBSTEPS).map(n_seg)
    X = cs.MX.sym("X", 5, n_seg + 1)
    U = cs.MX.sym("U", 3, n_seg)
    p = cs.MX.sym("p", 9)
    T, r0, r1, theta_f = p[0], p[1], p[2], p[7]
    h = T / n_seg
    t0 = cs.DM(np.arange(n_seg)).T * h
    ends = phi(X[:, :-1], U, t0, cs.repmat(h, 1, n_seg), cs.repmat(p, 1, n_seg))
    start = X[:, 0] - cs.vertcat(r0, 0, 0, 1 / cs.sqrt(r0) + p[8], 1)
    end = {0: X[0, -1] - r1, 1: X[1, -1] - theta_f, 2: X[2, -1], 3: X[3, -1] - 1 / cs.sqrt(r1)}
    eq = cs.vertcat(cs.vec(X[:, 1:] - ends), start, *[end[i] for i in final_rows])
    cone = cs.vec(U[0, :] ** 2 + U[1, :] ** 2 - U[2, :] ** 2)
    z = cs.veccat(X, U)
    g = cs.vertcat(eq, cone)
    solver = _nlpsol(cs, "thruster", {"x": z, "p": p, "f": -X[4, -1], "g": g}, _IPOPT)
    n_eq = int(eq.numel())
    lbg = np.concatenate((np.zeros(n_eq), np.full(n_seg, -np.inf)))
    ubg = np.zeros(n_eq + n_seg)
    lbx = np.tile([0.05, -np.inf, -np.inf, -np.inf, 0.01], n_seg + 1)
    ubx = np.tile([np.inf, np.inf, np.inf, np.inf, 1.0], n_seg + 1)
    lbu = np.tile([-1.0, -1.0, 0.0], n_seg)
    ubu = np.tile([1.0, 1.0, 1.0], n_seg)
    out = (solver, np.concatenate((lbx, lbu)), np.concatenate((ubx, ubu)), lbg, ubg)
    _SOLVERS[key] = out
    return out


class _Case:
    """One transfer in canonical units, with its vehicle."""

    def __init__(self, r0, r1, T_days, kind, theta_f, model, count, power, m0_kg, duty,
                 dv0=0.0):
        self.r0, self.r1, self.kind, self.theta_f, self.dv0 = r0, r1, kind, theta_f, dv0
        self.T = T_days / TU_DAYS
        self.model, self.count, self.power = model, count, power
        self.m0, self.duty = m0_kg, duty
        self.kF = 1e-3 / (m0_kg * AU_M_S2)                # mN → canonical accel at μ = 1
        self.km = 1e-6 * TU_S / m0_kg                      # mg/s → canonical dμ/dt

    @property
    def final_rows(self) -> tuple:
        rows = [0] + ([2, 3] if self.kind == "rendezvous" else [])
        return tuple(rows + ([1] if self.theta_f is not None else []))

    def params(self) -> np.ndarray:
        return np.array([self.T, self.r0, self.r1, self.power.power_1au_kw, self.kF, self.km,
                         self.duty, self.theta_f or 0.0, self.dv0])

    def system(self, r, t_canon):
        """Exact (unsmoothed) thrusters on the power at (r, t): ThrusterSet."""
        from .electric_thrusters import thruster_system

        P = self.power.available_kw(r, np.asarray(t_canon) * TU_DAYS / DAYS_PER_YEAR)
        return thruster_system(self.model, P, self.count)


def _guess(case: _Case, ideal, n_seg: int) -> np.ndarray:
    """NLP start from the ideal-engine (variable-thrust, solar-electric) path: its states,
    its steering, the throttle the thrusters need for its acceleration (at most 1), the mass
    that throttle burns."""
    from scipy.interpolate import CubicSpline

    t_h = np.asarray(ideal.t_days) / TU_DAYS
    keep = np.concatenate(([True], np.diff(t_h) > 0))
    t_h = t_h[keep]
    r_h = np.asarray(ideal.r_au)[keep]
    th_h = np.unwrap(np.asarray(ideal.theta_rad)[keep])
    sr, sth = CubicSpline(t_h, r_h), CubicSpline(t_h, th_h)
    t = np.linspace(0.0, case.T, n_seg + 1)
    r, th = sr(t), sth(t) - th_h[0]
    vr, vt = sr(t, 1), r * sth(t, 1)
    a = np.interp(t, t_h, np.asarray(ideal.a_m_s2)[keep] / AU_M_S2)
    steer = np.interp(t, t_h, np.unwrap(np.asarray(ideal.steer_rad)[keep]))
    sys = case.system(r, t)
    capacity = case.kF * case.duty * np.asarray(sys.thrust_mN)
    mu = np.ones_like(t)
    sigma = np.zeros_like(t)
    for _ in range(3):                      # throttle and mass, consistently
        with np.errstate(divide="ignore", invalid="ignore"):
            sigma = np.clip(np.where(capacity > 0, a * mu / capacity, 0.0), 0.0, 1.0)
        rate = case.km * case.duty * np.asarray(sys.mdot_mg_s) * sigma
        mu = 1.0 - np.concatenate(([0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(t))))
        mu = np.maximum(mu, 0.05)
    X = np.array([r, th, vr, vt, mu])
    U = np.array([sigma * np.sin(steer), sigma * np.cos(steer), sigma])
    U = 0.5 * (U[:, 1:] + U[:, :-1])                      # constant on each segment
    return np.concatenate((X.T.ravel(), U.T.ravel()))


def _resample(z: np.ndarray, n_old: int, n_new: int) -> np.ndarray:
    """A solution on n_old segments onto n_new segments (states linear between the ends,
    controls held: a segment takes the control of the old segment its middle lies in)."""
    return _resample_generic(z, n_old, n_new, 5, 3)


def _resample_generic(z: np.ndarray, n_old: int, n_new: int, nx: int, nu: int,
                      extra: int = 0) -> np.ndarray:
    """:func:`_resample` for ``nx`` states, ``nu`` controls and ``extra`` trailing
    variables (kept as they are)."""
    size = n_old + 1
    X = z[:nx * size].reshape(size, nx).T
    U = z[nx * size:nx * size + nu * n_old].reshape(n_old, nu).T
    s_old, s_new = np.linspace(0, 1, size), np.linspace(0, 1, n_new + 1)
    X2 = np.array([np.interp(s_new, s_old, x) for x in X])
    mid = 0.5 * (s_new[1:] + s_new[:-1])
    U2 = U[:, np.minimum((mid * n_old).astype(int), n_old - 1)]
    tail = z[nx * size + nu * n_old:] if extra else np.empty(0)
    return np.concatenate((X2.T.ravel(), U2.T.ravel(), tail))


def _solve_nlp(case: _Case, z0: np.ndarray, n_seg: int):
    """(z, success, status) of one IPOPT solve; a budget stop is re-raised."""
    solver, lbx, ubx, lbg, ubg = _build(case.model, case.count, case.power, n_seg,
                                        case.final_rows)
    out, stats = call(solver, x0=z0, p=case.params(), lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
    g = np.asarray(out["g"]).ravel()
    viol = float(np.max(np.maximum(lbg - g, g - ubg)))
    status = str(stats["return_status"])
    feasible_stop = status == "Maximum_Iterations_Exceeded" and viol < FEASIBLE_VIOLATION
    return (np.asarray(out["x"]).ravel(), bool(stats["success"]) or feasible_stop, status)


def _forward(case: _Case, z: np.ndarray, n_seg: int):
    """Integrate the exact thruster model under the found controls (constant on each
    segment, as the NLP has them), segment by segment (DOP853): (segment-end times, states
    there (r, θ, vr, vt, μ, ∫σ dt, Δv, throughput/m0), controls (3, n_seg))."""
    from scipy.integrate import solve_ivp

    size = n_seg + 1
    U = z[5 * size:].reshape(n_seg, 3).T
    t_nodes = np.linspace(0.0, case.T, size)

    def rhs(t, y, ux, uy, sg):
        r, _, vr, vt, mu = y[:5]
        sys = case.system(r, t)
        F, m, n_op = float(sys.thrust_mN), float(sys.mdot_mg_s), float(sys.n_operating)
        acc = case.kF * case.duty * F / mu
        return [vr, vt / r, vt * vt / r - 1.0 / (r * r) + acc * ux, -vr * vt / r + acc * uy,
                -case.km * case.duty * m * sg, sg, acc * math.hypot(ux, uy),
                case.km * case.duty * sg * (m / n_op if n_op > 0 else 0.0)]

    Y = np.empty((8, size))
    Y[:, 0] = [case.r0, 0.0, 0.0, 1.0 / math.sqrt(case.r0) + case.dv0, 1.0, 0.0, 0.0, 0.0]
    with np.errstate(all="ignore"):
        for k in range(n_seg):
            out = solve_ivp(rhs, (t_nodes[k], t_nodes[k + 1]), Y[:, k], method="DOP853",
                            rtol=1e-10, atol=1e-12, args=tuple(U[:, k]))
            if not out.success:
                return None
            Y[:, k + 1] = out.y[:, -1]
    return t_nodes, Y, U


def _miss(case: _Case, y_end) -> tuple[float, float]:
    r, th, vr, vt = y_end[:4]
    if case.theta_f is not None:
        pos = math.hypot(r * math.cos(th) - case.r1 * math.cos(case.theta_f),
                         r * math.sin(th) - case.r1 * math.sin(case.theta_f))
    else:
        pos = abs(r - case.r1)
    miss_km = pos * AU_KM
    if case.kind == "flyby":
        return miss_km, 0.0
    return miss_km, math.hypot(vr, vt - 1.0 / math.sqrt(case.r1)) * VU_KM_S * 1e3


def _meshes(T_days: float) -> list[int]:
    first = max(MIN_SEGMENTS, int(math.ceil(T_days / SEGMENT_DAYS / 10.0)) * 10)
    first = min(first, 200)
    return [first * 2**k for k in range(REFINEMENTS + 1)]


def _fly(case: _Case, ideal):
    """Solve on the meshes in turn until the forward check hits: (z, n_seg, forward, ok,
    status, miss) of the last solve."""
    meshes = _meshes(case.T * TU_DAYS)
    z = _guess(case, ideal, meshes[0])
    last = None
    for i, n_seg in enumerate(meshes):
        if i:
            z = _resample(z, meshes[i - 1], n_seg)
        check_budget()
        z_new, ok, status = _solve_nlp(case, z, n_seg)
        if not ok and last is not None:
            break
        z = z_new
        fwd = _forward(case, z, n_seg)
        miss = _miss(case, fwd[1][:, -1]) if fwd is not None else (math.nan, math.nan)
        last = (z, n_seg, fwd, ok, status, miss)
        if ok and miss[0] <= MISS_KM_PER_AU * max(1.0, case.r1) and miss[1] <= MISS_M_S:
            break
    return last


# --------------------------------------------------------------------------------------
# Public
# --------------------------------------------------------------------------------------

def _check(T_days, count, power_1au_kw, m0_kg, duty_cycle) -> None:
    for name, value in (("T_days", T_days), ("power_1au_kw", power_1au_kw),
                        ("m0_kg", m0_kg)):
        if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be a positive finite number, not {value!r}")
    if not (isinstance(count, int) and count >= 1):
        raise ValueError(f"count must be a whole number of thrusters ≥ 1, not {count!r}")
    if not (isinstance(duty_cycle, int | float) and 0 < duty_cycle <= 1):
        raise ValueError(f"duty_cycle must be a fraction in (0, 1], not {duty_cycle!r}")


def thruster_transfer(origin, target, T_days, *, launch=None, thruster, count, power_1au_kw,
                      m0_kg, bus_kw=0.0, margin=0.0, duty_cycle=1.0, kind="rendezvous",
                      phase_deg=None, v_inf_km_s=0.0, decay_per_year=0.0,
                      decay_law="exponential", solar_coefficients=None,
                      power_kind="solar") -> ThrusterTransferResult:
    """The mass-optimal transfer flown with ``count`` real thrusters on a solar array.

    Parameters
    ----------
    origin, target : str or float
        Planet names (mean distance) or circular-orbit radii [AU].
    T_days : float
        Trip time [days].
    launch : None, float or str
        None: circular coplanar orbits. A date (MJD2000 days or ISO): the dated 3D flight
        between the bodies' states at launch and launch + T (:mod:`.thruster_transfers_dated`;
        ``v_inf_km_s`` is then the launch excess speed, its direction optimised).
    thruster : str or ThrusterModel
        A library name (``nstar``, ``next-c``, ``bpt-4000-hisp`` ...) or an own model.
    count : int
        Thrusters on board (as many operate as the power allows).
    power_1au_kw : float
        The array's power at 1 AU at launch, P0 [kW] (``power_kind="nuclear"``: constant).
    m0_kg : float
        Initial mass [kg].
    bus_kw : float or (B1, B2, B3)
        Bus power B1 + B2/r + B3/r² [kW] (never available to the thrusters).
    margin : float
        Power margin held back [-].
    duty_cycle : float
        Fraction of the time the thrusters may fire [-] (e.g. 0.9 for navigation passes).
    kind : {"rendezvous", "flyby"}
    phase_deg : float or None
        Departure phase [deg]; None = optimum.
    v_inf_km_s : float
        Departure hyperbolic excess speed along the departure orbit's velocity [km/s].
    decay_per_year, decay_law, solar_coefficients, power_kind
        The rest of the power model (``solar_power.PowerSystem``).

    Returns
    -------
    ThrusterTransferResult
        ``.m_final_kg .propellant_kg .burn_days .converged .miss_km .reason`` and the
        histories (power, thrusters operating, throttle, thrust, Isp, mass).
    """
    from .electric_thrusters import electric_thruster
    from .solar_power import PowerSystem
    from .transfers import resolve_radius_au

    _check(T_days, count, power_1au_kw, m0_kg, duty_cycle)
    model = electric_thruster(thruster)
    power = PowerSystem(power_kind, float(power_1au_kw), bus_kw=bus_kw, margin=margin,
                        decay_per_year=decay_per_year, decay_law=decay_law,
                        coefficients=solar_coefficients)
    if launch is not None:       # bodies by name, through the ephemeris: no circular radii
        r0 = r1 = math.nan
    else:
        r0, r1 = resolve_radius_au(origin), resolve_radius_au(target)
    header = dict(thruster=model.name, count=count, qualified_throughput_kg=model.throughput_kg,
                  best_efficiency=model.best_efficiency, T_days=float(T_days), r0_au=r0,
                  r1_au=r1, kind=kind)
    if launch is not None:
        return _dated(origin, target, float(T_days), launch, kind, model, count, power,
                      float(m0_kg), float(duty_cycle), float(v_inf_km_s), header)
    return _circular(r0, r1, float(T_days), kind, phase_deg, model, count, power,
                     float(m0_kg), float(duty_cycle), float(v_inf_km_s), header)


def _circular(r0, r1, T_days, kind, phase_deg, model, count, power, m0, duty, v_inf,
              header) -> ThrusterTransferResult:
    """A flight between circular orbits, from the ideal-engine optimum on the same power."""
    ideal = _ideal(r0, r1, T_days, kind, phase_deg, power, v_inf)
    if not ideal.converged:
        return _failed(header, f"no ideal-engine transfer to start from: {ideal.reason}")
    header["m_final_ideal_kg"] = 1.0 / (1.0 / m0 + ideal.J / (
        2.0 * model.best_efficiency * power.power_1au_kw * 1e3))
    theta_f = None if phase_deg is None else math.radians(ideal.transfer_angle_deg)
    case = _Case(r0, r1, T_days, kind, theta_f, model, count, power, m0, duty,
                 v_inf / VU_KM_S)
    return _result(case, _fly(case, ideal), header)


def _dated(origin, target, T_days, launch, kind, model, count, power, m0, duty, v_inf,
           header) -> ThrusterTransferResult:
    """A dated 3D flight (:mod:`.thruster_transfers_dated`), from D's ideal-engine optimum."""
    from . import thruster_transfers_dated as dated_flight
    from .dated import dated_transfer
    from .ephemeris import body_state
    from .epochs import mjd2000

    ideal = dated_transfer(origin, target, launch, T_days, c3=v_inf**2, kind=kind,
                           power=power)
    if not ideal.converged:
        return _failed(header, f"no dated ideal-engine transfer to start from: {ideal.reason}")
    header["m_final_ideal_kg"] = 1.0 / (1.0 / m0 + ideal.J / (
        2.0 * model.best_efficiency * power.power_1au_kw * 1e3))
    t0 = mjd2000(launch)
    (rA, vA), (rB, vB) = body_state(origin, t0), body_state(target, t0 + T_days)
    flat = _Case(1.0, 1.0, T_days, kind, None, model, count, power, m0, duty)
    case = dated_flight.DatedCase(flat, rA / AU_KM, vA / VU_KM_S, rB / AU_KM, vB / VU_KM_S,
                                  v_inf / VU_KM_S, kind, t0, (origin, target))
    header["r0_au"] = float(np.linalg.norm(case.r0))
    header["r1_au"] = float(np.linalg.norm(case.r1))
    flown = dated_flight.fly(case, ideal, _meshes(T_days))
    return _dated_result(case, flown, header)


def _dated_result(case, flown, header: dict) -> ThrusterTransferResult:
    """The public result of a dated flight (histories in the ecliptic: r = |r|, θ its
    longitude)."""
    z, n_seg, fwd, ok, status, (miss_km, miss_m_s) = flown
    if fwd is None:
        return _failed(header, f"the forward integration of the found controls failed "
                               f"(IPOPT: {status})")
    t, Y, U, _w = fwd
    problems = [] if ok else [_ipopt_reason(status)]
    if not (miss_km <= MISS_KM_PER_AU * max(1.0, header["r1_au"]) and miss_m_s <= MISS_M_S):
        problems.append(f"the forward integration misses the target by {miss_km:.3g} km, "
                        f"{miss_m_s:.3g} m/s")
    rho = np.sqrt(np.sum(Y[0:3] ** 2, axis=0))
    U = np.concatenate((U, U[:, -1:]), axis=1)
    flat = case.flat
    sys = flat.system(rho, t)
    horizontal = np.cross(np.array([0.0, 0.0, 1.0]), Y[0:3].T).T / rho
    steer = np.arctan2(np.sum(U[0:3] * Y[0:3], axis=0) / rho, np.sum(U[0:3] * horizontal,
                                                                       axis=0))
    return _assemble(flat, Y[6], Y[7, -1], Y[8, -1], Y[9, -1], t, rho,
                     np.unwrap(np.arctan2(Y[1], Y[0])), U[3], steer, sys, problems, status,
                     miss_km, miss_m_s, math.nan, header)


def _ideal(r0, r1, T_days, kind, phase_deg, power, v_inf_km_s):
    from .solar_transfers import solar_J_transfer

    return solar_J_transfer(r0, r1, T_days, kind=kind, phase_deg=phase_deg, power_system=power,
                            v_inf_km_s=v_inf_km_s)


def _failed(header: dict, reason: str) -> ThrusterTransferResult:
    nan = math.nan
    fields = dict(m_final_kg=nan, propellant_kg=nan, burn_days=nan, delta_v_km_s=nan,
                  converged=False, miss_km=nan, miss_m_s=nan, reason=reason,
                  throughput_kg=nan, m_final_ideal_kg=nan, phase_deg=nan)
    return ThrusterTransferResult(**(fields | header))


def _result(case: _Case, flown, header: dict) -> ThrusterTransferResult:
    z, n_seg, fwd, ok, status, (miss_km, miss_m_s) = flown
    if fwd is None:
        return _failed(header, f"the forward integration of the found controls failed "
                               f"(IPOPT: {status})")
    t, Y, U = fwd
    problems = [] if ok else [_ipopt_reason(status)]
    if not (miss_km <= MISS_KM_PER_AU * max(1.0, case.r1) and miss_m_s <= MISS_M_S):
        problems.append(f"the forward integration misses the target by {miss_km:.3g} km, "
                        f"{miss_m_s:.3g} m/s")
    sys = case.system(Y[0], t)
    U = np.concatenate((U, U[:, -1:]), axis=1)      # a node shows the segment it starts
    phase = math.degrees(Y[1, -1] - case.r1 ** -1.5 * case.T) % 360.0
    return _assemble(case, Y[4], Y[5, -1], Y[6, -1], Y[7, -1], t, Y[0], Y[1], U[2],
                     np.arctan2(U[0], U[1]), sys, problems, status, miss_km, miss_m_s, phase,
                     header)


def _assemble(case: _Case, mu, sigma_t, dv, through, t, r, theta, sigma, steer, sys,
              problems, status, miss_km, miss_m_s, phase, header) -> ThrusterTransferResult:
    """The result from the forward-integrated histories (canonical units): mass fraction μ,
    ∫σ dt, Δv and throughput/m0 at the end, r [AU], θ [rad], throttle, steering, the
    thrusters on the power along the path."""
    converged = not problems
    optimal = status == "Solve_Succeeded" or status.startswith("Solved_To_Acceptable")
    note = "" if optimal else (f"IPOPT stopped at its iteration limit ({status}) with every "
                               "constraint met: the trajectory flies, its final mass may lie "
                               "a little below the optimum")
    m0 = case.m0
    keep = (lambda v: v) if converged else (lambda v: math.nan)
    return ThrusterTransferResult(
        m_final_kg=keep(mu[-1] * m0), propellant_kg=keep((1.0 - mu[-1]) * m0),
        burn_days=keep(case.duty * sigma_t * TU_DAYS), delta_v_km_s=keep(dv * VU_KM_S),
        converged=converged, miss_km=miss_km, miss_m_s=miss_m_s,
        reason="; ".join(problems), throughput_kg=keep(through * m0), phase_deg=phase,
        t_days=t * TU_DAYS, r_au=r, theta_rad=theta,
        power_kw=np.asarray(sys.available_kw), n_operating=np.asarray(sys.n_operating),
        throttle=sigma, thrust_mN=case.duty * sigma * np.asarray(sys.thrust_mN),
        isp_s=np.where(sigma > 1e-6, np.asarray(sys.isp_s), np.nan), mass_kg=mu * m0,
        steer_rad=steer, optimal=optimal, note=note if converged else "", **header)


def _ipopt_reason(status: str) -> str:
    if "Infeasible" in status or "Restoration" in status:
        return ("no trajectory the thrusters can fly was found (IPOPT: " + status + "): too "
                "little thrust for this trip time; more thrusters, more power or a longer trip")
    return f"the optimiser did not converge (IPOPT: {status})"
