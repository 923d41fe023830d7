"""Variable-thrust heliocentric transfers: the indirect (Euler-Lagrange) solver.

Power-limited, minimum J = ∫a² dt, acceleration unbounded, between coplanar circular
orbits. The public entry is the façade ``engine.transfers.min_J_transfer`` (``thrust=
"variable"``, and the seed of ``"constant"``); :func:`solve_variable` is what it calls.

Units at the interface: radii in AU, times in days, angles in degrees, J in m²/s³,
speeds in km/s, miss distances in km and m/s. Inside, canonical units (``engine.constants``:
1 AU, μ_sun = 1, time unit = 1 yr / 2π).

Method (see docs/transfers.md). State x = (r, θ, u, v) in polar coordinates (u radial, v
transverse speed), control a = (a_r, a_t); minimise ½∫|a|² dt. Pontryagin gives
a = −(λ_u, λ_v) (the primer vector) and the costate equations

    λ_r' = λ_θ v/r² + λ_u (v²/r² − 2μ/r³) − λ_v u v/r²
    λ_θ' = 0
    λ_u' = −λ_r + λ_v v/r
    λ_v' = −λ_θ/r − 2 λ_u v/r + λ_v u/r

Boundary conditions: departure on the circular orbit r0; arrival at r1 with (u, v) = (0, √(μ/r1))
(rendezvous) or λ_u = λ_v = 0 (flyby: arrival velocity free). A free phase (the optimum
alignment, as Table IV-1 assumes) makes the final polar angle free: by rotational symmetry
the transversality condition is λ_θ = 0. A given phase fixes θ(T) up to whole revolutions;
J(θ_f) has several local minima, so the angle is scanned (continuation in θ_f) and the best
stationary point is kept. The two-point boundary-value problem is solved by collocation
(scipy's solve_bvp, analytic Jacobian) on τ = t/T ∈ [0, 1], and every answer is re-integrated
forward with DOP853 under the found control to measure the arrival miss.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..budget import check_budget
from ..constants import AU_KM, AU_M_S2, JU_M2_S3, MISS_KM_PER_AU, MISS_M_S, TU_DAYS, VU_KM_S
from .common import TransferResult

__all__: list[str] = []   # the public face is the façade, engine.transfers

#: The angle scan stops in a direction once J exceeds this multiple of the best J found,
#: or once J has risen at SCAN_RISES targets in a row: the other local minima of J(θ_f)
#: (dives toward the Sun) cost 15-25 times more, and where J(θ_f) is flat (many
#: revolutions) a factor alone let the scan walk the whole window.
SCAN_STOP_FACTOR = 2.0
SCAN_RISES = 3
#: A sweep scans the final angle at its first and last point and at every this many.
SCAN_EVERY = 8
#: solve_bvp tolerances: the angle scan needs J only (J is stationary, its error is of the
#: order of the residual squared), the final answer also a small forward miss.
SCAN_TOL = 1e-4
FINAL_TOL = 1e-6


# --------------------------------------------------------------------------------------
# The Euler-Lagrange boundary-value problem (canonical units, τ = t/T)
# --------------------------------------------------------------------------------------

def _odes(T: float, mu: float, free: bool):
    """Right-hand side and Jacobian of the state-costate system, times T (dτ = dt/T).

    y = (r, θ, u, v, λ_r, λ_u, λ_v); parameter p = (λ_θ,) when the final angle is fixed.
    """

    def fun(tau, y, p=None):
        check_budget()   # solve_bvp evaluates the whole mesh per call: a cheap safe point
        r, _, u, v, lr, lu, lv = y
        lt = 0.0 if free else p[0]
        ir = 1.0 / r
        ir2 = ir * ir
        f = np.empty_like(y)
        f[0] = u
        f[1] = v * ir
        f[2] = v * v * ir - mu * ir2 - lu
        f[3] = -u * v * ir - lv
        f[4] = lt * v * ir2 + lu * (v * v * ir2 - 2.0 * mu * ir2 * ir) - lv * u * v * ir2
        f[5] = -lr + lv * v * ir
        f[6] = -lt * ir - 2.0 * lu * v * ir + lv * u * ir
        return T * f

    def jac(tau, y, p=None):
        r, _, u, v, lr, lu, lv = y
        lt = 0.0 if free else p[0]
        ir = 1.0 / r
        ir2 = ir * ir
        ir3 = ir2 * ir
        jm = np.zeros((7, 7, y.shape[1]))
        jm[0, 2] = 1.0
        jm[1, 0] = -v * ir2
        jm[1, 3] = ir
        jm[2, 0] = -v * v * ir2 + 2.0 * mu * ir3
        jm[2, 3] = 2.0 * v * ir
        jm[2, 5] = -1.0
        jm[3, 0] = u * v * ir2
        jm[3, 2] = -v * ir
        jm[3, 3] = -u * ir
        jm[3, 6] = -1.0
        jm[4, 0] = -2.0 * lt * v * ir3 + lu * (-2.0 * v * v * ir3 + 6.0 * mu * ir2 * ir2) \
            + 2.0 * lv * u * v * ir3
        jm[4, 2] = -lv * v * ir2
        jm[4, 3] = lt * ir2 + 2.0 * lu * v * ir2 - lv * u * ir2
        jm[4, 5] = v * v * ir2 - 2.0 * mu * ir3
        jm[4, 6] = -u * v * ir2
        jm[5, 0] = -lv * v * ir2
        jm[5, 3] = lv * ir
        jm[5, 4] = -1.0
        jm[5, 6] = v * ir
        jm[6, 0] = lt * ir2 + 2.0 * lu * v * ir2 - lv * u * ir2
        jm[6, 2] = lv * ir
        jm[6, 3] = -2.0 * lu * ir
        jm[6, 5] = -2.0 * v * ir
        jm[6, 6] = u * ir
        jm *= T
        if free:
            return jm
        jp = np.zeros((7, 1, y.shape[1]))
        jp[4, 0] = T * v * ir2
        jp[6, 0] = -T * ir
        return jm, jp

    return fun, jac


@dataclass
class _Case:
    """One boundary-value problem in canonical units."""

    r0: float
    r1: float
    T: float                 # trip time [TU]
    kind: str
    theta_f: float | None    # fixed final polar angle [rad] (θ0 = 0), None = free phase
    mu: float = 1.0
    u0: float = 0.0
    v0: float | None = None  # departure transverse speed (default circular)
    u1: float = 0.0
    v1: float | None = None  # arrival transverse speed (default circular)

    def __post_init__(self):
        if self.v0 is None:
            self.v0 = math.sqrt(self.mu / self.r0)
        if self.v1 is None:
            self.v1 = math.sqrt(self.mu / self.r1)

    def bc(self, ya, yb, p=None):
        res = [ya[0] - self.r0, ya[1], ya[2] - self.u0, ya[3] - self.v0, yb[0] - self.r1]
        if self.theta_f is not None:
            res.append(yb[1] - self.theta_f)
        if self.kind == "rendezvous":
            res += [yb[2] - self.u1, yb[3] - self.v1]
        else:
            res += [yb[5], yb[6]]
        return np.array(res)


def _costates_from_path(tau, y, case: _Case):
    """Fill the costates of a guessed path with the acceleration it needs (a = −λ)."""
    T, mu = case.T, case.mu
    r, u, v = y[0], y[2], y[3]
    a_r = np.gradient(u, tau) / T - v * v / r + mu / r**2
    a_t = np.gradient(v, tau) / T + u * v / r
    y[5] = -a_r
    y[6] = -a_t
    y[4] = -np.gradient(y[5], tau) / T + y[6] * v / r
    return y


def _guess(case: _Case, shape: str, n: int):
    """A first path: 'spiral' (transverse speed linear in time, the quasi-circular
    optimum) or 'cubic' (radius a cubic in time); the angle follows the local circular
    rate, scaled to θ_f when the angle is fixed."""
    from scipy.integrate import cumulative_trapezoid

    tau = np.linspace(0.0, 1.0, n)
    r0, r1, mu = case.r0, case.r1, case.mu
    if shape == "spiral" and mu > 0:
        vc = math.sqrt(mu / r0) + (math.sqrt(mu / r1) - math.sqrt(mu / r0)) * tau
        r = mu / vc**2
    else:
        r = r0 + (r1 - r0) * (3 * tau**2 - 2 * tau**3)
    rate = np.sqrt(mu / r**3) if mu > 0 else np.ones_like(r)
    th = cumulative_trapezoid(rate, tau, initial=0.0) * case.T
    if case.theta_f is not None:
        th = th * (case.theta_f / th[-1]) if th[-1] else case.theta_f * tau
    u = np.gradient(r, tau) / case.T
    v = r * np.gradient(th, tau) / case.T
    y = np.array([r, th, u, v, 0 * r, 0 * r, 0 * r])
    return tau, _costates_from_path(tau, y, case)


#: Initial mesh nodes per radian of the fastest orbit's motion: final answers, angle scans
#: (SCAN_TOL asks for J only; solve_bvp refines where the residual needs it).
NODES_PER_RAD = 10
SCAN_NODES_PER_RAD = 6
#: Largest warm-started step of the final angle in a scan: this fraction of the angle, but
#: at least SCAN_SUBSTEP_RAD [rad]. The warm start's angle history is rescaled to the new
#: final angle, so what a step asks of the solver is its relative size: a fixed 60° made a
#: 20-revolution spiral (1 AU to 0.05 AU in 300 d) take 21 solves per scan step; a step that
#: fails is halved.
SCAN_SUBSTEP_RAD = math.pi / 3
SCAN_SUBSTEP_FRACTION = 0.1
#: A failing sub-step is halved down to this [rad].
SCAN_SUBSTEP_MIN_RAD = math.pi / 12
#: The search for the fixed-angle minimum over the final angle (Brent's method) stops at
#: this bracket: 0.1°, or this fraction of the angle when larger (J is stationary there: a
#: relative error ε in the angle moves J by O(ε²)).
ANGLE_MIN_TOL_RAD = math.radians(0.1)
ANGLE_MIN_TOL_FRACTION = 1e-3


def _nodes_for(case: _Case, tol: float = FINAL_TOL) -> int:
    """Initial mesh: NODES_PER_RAD (SCAN_NODES_PER_RAD at the scan tolerance) nodes per
    radian of the fastest orbit's motion over the trip."""
    rate = math.sqrt(case.mu / min(case.r0, case.r1) ** 3) if case.mu > 0 else 1.0
    angle = case.T * rate
    if case.theta_f is not None:
        angle = max(angle, abs(case.theta_f))
    per_rad = SCAN_NODES_PER_RAD if tol >= SCAN_TOL else NODES_PER_RAD
    return int(min(2000, max(41, per_rad * angle)))


def _bvp(case: _Case, tau, y, lam_theta=0.0, tol=1e-6):
    """solve_bvp on ``case`` from the guess (tau, y); returns the scipy result or None."""
    from scipy.integrate import solve_bvp

    free = case.theta_f is None
    fun, jac = _odes(case.T, case.mu, free)
    max_nodes = int(min(20000, 300 + 3 * len(tau)))   # fail fast rather than refine for ever
    kw = dict(fun_jac=jac, tol=tol, max_nodes=max_nodes)
    with np.errstate(all="ignore"):
        try:
            if free:
                sol = solve_bvp(fun, case.bc, tau, y, **kw)
            else:
                sol = solve_bvp(fun, case.bc, tau, y, p=np.array([lam_theta]), **kw)
        except (ValueError, np.linalg.LinAlgError, FloatingPointError):
            return None
    if sol.status != 0 or not np.all(np.isfinite(sol.y)) or np.any(sol.y[0] <= 0):
        return None
    return sol


def _J_of(sol, T: float) -> float:
    """∫|a|² dt [canonical] of a collocation solution (Simpson on the cubic interpolant)."""
    from scipy.integrate import simpson

    n = max(401, 4 * len(sol.x) + 1)
    tau = np.linspace(0.0, 1.0, n)
    y = sol.sol(tau)
    return float(T * simpson(y[5] ** 2 + y[6] ** 2, x=tau))


@dataclass
class _Local:
    """One converged stationary point (kept for warm starts)."""

    case: _Case
    sol: object
    J: float          # canonical

    @property
    def theta_f(self) -> float:
        return float(self.sol.y[1, -1])

    def guess(self, n: int | None = None):
        """(τ, y, λ_θ) to warm-start another solve: the solution resampled on a fresh
        uniform mesh of ``n`` nodes (so meshes refined for one case do not pile up)."""
        lt = self.sol.p[0] if self.sol.p is not None else 0.0
        n = n or _nodes_for(self.case)
        tau = np.linspace(0.0, 1.0, n)
        return tau, self.sol.sol(tau), lt


def _solve_case(case: _Case, warm: _Local | None = None, tol=1e-6,
                cold: bool = True) -> _Local | None:
    """Solve one BVP from a warm start if given, then (if ``cold``) from the built-in
    guesses."""
    tries = []
    if warm is not None:
        tau, y, lt = warm.guess(_nodes_for(case, tol))
        tries.append((tau, y, lt))
    order = ("cubic", "spiral") if case.kind == "flyby" else ("spiral", "cubic")
    for shape in (order if cold or warm is None else ()):
        tau, y = _guess(case, shape, _nodes_for(case, tol))
        tries.append((tau, y, 0.0))
    for tau, y, lt in tries:
        sol = _bvp(case, tau, y, lt, tol)
        if sol is not None:
            return _Local(case, sol, _J_of(sol, case.T))
    return None


def _hohmann_tu(case: _Case) -> float:
    """Half the period of the ellipse tangent to both orbits [TU]."""
    a = 0.5 * (case.r0 + case.r1)
    return math.pi * math.sqrt(a**3 / case.mu)


def _at(case: _Case, T: float, theta_f: float | None) -> _Case:
    return _Case(case.r0, case.r1, T, case.kind, theta_f, case.mu, case.u0, case.v0,
                 case.u1, case.v1)


def _time_continuation(case: _Case, start: _Local | None = None, theta_of_T=None,
                       partial: bool = False, tol=SCAN_TOL) -> _Local | None:
    """Continuation in trip time out to ``case.T`` in geometric steps (a failing step is
    halved). Without ``start`` it begins cold at a short transfer (under half a
    revolution, where the first guesses converge). ``theta_of_T(T)`` gives the final angle
    along the way (None: free). With ``partial`` the last converged point is returned
    when the goal is not reached."""
    T_goal = case.T
    loc = start
    if loc is None:
        T = min(T_goal, 0.6 * _hohmann_tu(case))
        T_floor = 0.2 * T
        while loc is None and T >= T_floor:
            th = theta_of_T(T) if theta_of_T else None
            loc = _solve_case(_at(case, T, th), None, tol)
            if loc is None:
                T *= 0.7
    if loc is None:
        return None
    ratio = 1.2
    while loc.case.T < T_goal * (1 - 1e-12):
        T = min(T_goal, loc.case.T * ratio)
        th = theta_of_T(T) if theta_of_T else None
        nxt = (_solve_case(_at(case, T, None), loc, tol, cold=False) if th is None
               else _warm_fixed(_at(case, T, th), loc, tol))
        if nxt is None:
            ratio = 1.0 + 0.5 * (ratio - 1.0)
            if ratio < 1.02:
                return loc if partial else None
            continue
        loc = nxt
        ratio = min(1.2, 1.0 + 1.5 * (ratio - 1.0))
    return loc


def _fixed_seed(case: _Case, warm: _Local | None) -> _Local | None:
    """A fixed-angle solution at ``case.T`` when the free problem will not converge (J(θ_f)
    very flat: long trips to far targets): a free solution at a shorter trip time, then
    continuation in trip time with its final angle held proportional to the trip time."""
    anchor = warm if warm is not None and warm.case.T < case.T else None
    if anchor is None:
        anchor = _time_continuation(case, partial=True)
    if anchor is None:
        return None
    th0, T0 = anchor.theta_f, anchor.case.T
    fixed = _warm_fixed(_at(case, T0, th0), anchor, SCAN_TOL)
    if fixed is None:
        return None
    return _time_continuation(_at(case, case.T, th0 * case.T / T0), fixed,
                              theta_of_T=lambda T: th0 * T / T0)


def _minimise_over_angle(case: _Case, samples: list, i: int) -> _Local | None:
    """Minimise the fixed-angle J over θ_f in the bracket of samples i−1, i+1 (warm starts
    from the nearest solution) by Brent's method (golden section with parabolic steps:
    J(θ_f) is smooth there), to ANGLE_MIN_TOL_RAD or ANGLE_MIN_TOL_FRACTION of the angle."""
    from scipy.optimize import minimize_scalar

    if i == 0 or i == len(samples) - 1:
        return samples[i][1]
    a, b = samples[i - 1][0], samples[i + 1][0]
    known = {samples[k][0]: samples[k][1] for k in (i - 1, i, i + 1)}

    def J(theta):
        theta = float(theta)
        near = min(known, key=lambda t: abs(t - theta))
        loc = _warm_fixed(_fixed(case, theta), known[near], SCAN_TOL)
        if loc is None:
            return math.inf
        known[theta] = loc
        return loc.J

    tol = max(ANGLE_MIN_TOL_RAD, ANGLE_MIN_TOL_FRACTION * abs(samples[i][0]))
    minimize_scalar(J, bounds=(a, b), method="bounded", options={"xatol": tol})
    return min(known.values(), key=lambda loc: loc.J)


def _fixed(case: _Case, theta_f: float) -> _Case:
    return _Case(case.r0, case.r1, case.T, case.kind, theta_f, case.mu, case.u0, case.v0,
                 case.u1, case.v1)


def _freed(case: _Case) -> _Case:
    return _fixed(case, None)


def _warm_fixed(case: _Case, prev: _Local, tol=1e-6) -> _Local | None:
    """Fixed-angle solve warm-started from ``prev`` with its angle history rescaled."""
    tau, y, lt = prev.guess(_nodes_for(case, tol))
    if prev.theta_f:
        y[1] *= case.theta_f / prev.theta_f
    sol = _bvp(case, tau, y, lt, tol)
    return None if sol is None else _Local(case, sol, _J_of(sol, case.T))


def _continue_angle(case: _Case, start: _Local, targets, step: float,
                    best_J: float | None = None, tol: float = 1e-6) -> list:
    """Continuation in the final angle from ``start`` through the sorted ``targets`` [rad]
    (all on one side of it), by :func:`_reach` in sub-steps of at most ``step``. Where it
    fails, a cold fixed-angle solve at the target restarts it; it stops after two targets
    missed in a row and, given ``best_J`` (the lowest J known [canonical]; None: never), once
    J exceeds SCAN_STOP_FACTOR times the lowest found or has risen at SCAN_RISES targets
    in a row. Returns [(theta_f, _Local)] reached."""
    out = []
    rises, last_J = 0, start.J
    prev = start
    missed = 0
    for target in targets:
        reached = _reach(case, prev, target, step, tol)
        if reached is None:
            reached = _solve_case(_fixed(case, target), None, tol)
        if reached is None:
            missed += 1
            if missed >= 2:
                break
            continue
        missed = 0
        prev = reached
        out.append((target, prev))
        if best_J is None:
            continue
        rises = rises + 1 if prev.J > last_J else 0
        best_J, last_J = min(best_J, prev.J), prev.J
        if prev.J > SCAN_STOP_FACTOR * best_J or rises >= SCAN_RISES:
            break
    return out


def _reach(case: _Case, prev: _Local, target: float, step: float, tol: float) -> _Local | None:
    """Warm-started fixed-angle solves from ``prev`` to the final angle ``target`` [rad] in
    sub-steps of at most ``step`` and of the larger of SCAN_SUBSTEP_RAD and
    SCAN_SUBSTEP_FRACTION of the angle; a failing sub-step is halved (down to
    SCAN_SUBSTEP_MIN_RAD). None if the target is not reached."""
    theta = prev.theta_f
    while abs(target - theta) > 1e-12:
        sub = min(step, max(SCAN_SUBSTEP_RAD, SCAN_SUBSTEP_FRACTION * abs(theta)))
        n = max(1, math.ceil(abs(target - theta) / sub))
        th = theta + (target - theta) / n
        nxt = _warm_fixed(_fixed(case, th), prev, tol)
        while nxt is None and abs(th - theta) > SCAN_SUBSTEP_MIN_RAD:
            th = 0.5 * (theta + th)
            nxt = _warm_fixed(_fixed(case, th), prev, tol)
        if nxt is None:
            return None
        prev, theta = nxt, th
    return prev


def _angle_window(case: _Case) -> tuple[float, float]:
    """Final angles [rad] a spiral between the two circular orbits can plausibly reach:
    between the slower and the faster orbit's motion over the trip, with a margin."""
    n0 = math.sqrt(case.mu / case.r0**3)
    n1 = math.sqrt(case.mu / case.r1**3)
    lo, hi = sorted((n0 * case.T, n1 * case.T))
    margin = max(math.pi / 2, 0.15 * (hi - lo))
    return max(0.05, lo - margin), hi + margin


def _global_free(case: _Case, warm: _Local | None, scan: bool = True) -> tuple[_Local | None, list]:
    """Free-phase minimum: a free solve (λ_θ = 0; from the warm start, the first guesses,
    or by continuation in trip time), then a scan of the final angle by continuation both
    ways; a local minimum of J(θ_f) lower than the first is freed (or, if the free solve
    will not converge there, minimised over θ_f by Brent's method), and the lowest kept,
    polished at the final tolerance. Returns (best, scan samples [(θ_f, J canonical)])."""
    if warm is not None and not scan:
        # a sweep's neighbour: straight to the final tolerance
        direct = _solve_case(case, warm, FINAL_TOL, cold=False)
        if direct is not None:
            return direct, [(direct.theta_f, direct.J)]
    best = _solve_case(case, warm, SCAN_TOL)
    if best is None and warm is not None and warm.case.T < case.T:
        best = _time_continuation(case, start=warm)
    if best is None:
        best = _time_continuation(case)
    seed = best if best is not None else _fixed_seed(case, warm)
    if seed is None:
        return None, []
    samples = [(seed.theta_f, seed)]
    if scan or best is None:
        lo, hi = _angle_window(case)
        step = max(math.pi / 3, (hi - lo) / 24)
        theta0 = seed.theta_f
        ups = list(np.arange(theta0 + step, max(hi, theta0 + 8 * step) + 1e-9, step))
        downs = list(np.arange(theta0 - step, lo - 1e-9, -step))
        samples += _continue_angle(case, seed, ups, step, seed.J, SCAN_TOL)
        best_J = min(sample[1].J for sample in samples)
        samples += _continue_angle(case, seed, downs, step, best_J, SCAN_TOL)
        samples.sort(key=lambda sample: sample[0])
        Js = [sample[1].J for sample in samples]
        for i in range(len(samples)):
            interior = 0 < i < len(samples) - 1
            is_min = interior and Js[i] <= Js[i - 1] and Js[i] <= Js[i + 1]
            if not is_min or (best is not None and (Js[i] >= best.J
                                                   or abs(samples[i][0] - theta0) <= step)):
                continue
            other = _solve_case(case, samples[i][1], SCAN_TOL, cold=False)
            if other is None:
                other = _minimise_over_angle(case, samples, i)
            if other is not None and (best is None or other.J < best.J):
                best = other
    if best is None:
        return None, [(sample[0], sample[1].J) for sample in samples]
    final = _solve_case(best.case, best, FINAL_TOL, cold=False)
    return final or best, [(sample[0], sample[1].J) for sample in samples]


def _given_phase(case: _Case, phase_rad: float, free_best: _Local) -> _Local | None:
    """Minimum over whole revolutions k of the fixed-angle transfer θ_f = phase + n1 T + 2πk
    (continuation in θ_f from the free optimum to each candidate, nearest first)."""
    n1 = math.sqrt(case.mu / case.r1**3)
    base = (phase_rad + n1 * case.T) % (2 * math.pi)
    lo, hi = _angle_window(case)
    cands = [base + 2 * math.pi * k for k in range(-2, int(hi / (2 * math.pi)) + 3)]
    cands = [c for c in cands if lo - math.pi <= c <= hi + math.pi and c > 0.02]
    th0 = free_best.theta_f
    ups = sorted(c for c in cands if c >= th0)
    downs = sorted((c for c in cands if c < th0), reverse=True)
    step = math.pi / 4
    reached = []
    for side in (ups, downs):
        prev_J = math.inf
        for _th, loc in _continue_angle(case, free_best, side, step, tol=SCAN_TOL):
            reached.append(loc)
            if loc.J > prev_J:     # J over k rises away from the free optimum: stop
                break
            prev_J = loc.J
    if not reached:
        # continuation failed: try a cold solve at the candidates nearest the optimum
        for c in sorted(cands, key=lambda c: abs(c - th0))[:2]:
            loc = _solve_case(_fixed(case, c), None, SCAN_TOL)
            if loc is not None:
                reached.append(loc)
    if not reached:
        return None
    best = min(reached, key=lambda loc: loc.J)
    return _solve_case(best.case, best, FINAL_TOL, cold=False) or best


def _forward(loc: _Local):
    """Re-integrate the state (and ∫|a|² dt) forward with DOP853 under the found control
    a(t) = −(λ_u, λ_v)(t) of the collocation solution. Returns (x_f, J) canonical."""
    from scipy.integrate import solve_ivp

    case, sol = loc.case, loc.sol
    T, mu = case.T, case.mu

    def rhs(t, x):
        check_budget()
        r, _, u, v, _ = x
        lam = sol.sol(t / T)
        a_r, a_t = -lam[5], -lam[6]
        return [u, v / r, v * v / r - mu / r**2 + a_r, -u * v / r + a_t, a_r * a_r + a_t * a_t]

    x0 = [case.r0, 0.0, case.u0, case.v0, 0.0]
    with np.errstate(all="ignore"):
        out = solve_ivp(rhs, (0.0, T), x0, method="DOP853", rtol=1e-10, atol=1e-12)
    if not out.success:
        return None, math.nan
    return out.y[:4, -1], float(out.y[4, -1])


def _result(loc: _Local | None, case: _Case, T_days: float, reason: str = "") -> TransferResult:
    """The public result of a solve: verified forward, NaN with a reason when it fails."""
    nan = math.nan
    common = dict(T_days=T_days, T_powered_days=T_days, kind=case.kind, thrust="variable",
                  r0_au=case.r0, r1_au=case.r1)
    if loc is None:
        return TransferResult(J=nan, phase_deg=nan, transfer_angle_deg=nan, v_inf_km_s=nan,
                              miss_km=nan, miss_m_s=nan, converged=False,
                              reason=reason or "the boundary-value solver did not converge",
                              **common)
    sol, T = loc.sol, case.T
    end = sol.y[:, -1]
    theta_f = float(end[1])
    n1 = math.sqrt(case.mu / case.r1**3)
    phase = math.degrees(theta_f - n1 * T) % 360.0
    v1 = case.v1
    v_inf = 0.0 if case.kind == "rendezvous" else math.hypot(end[2], end[3] - v1) * VU_KM_S
    xf, J_fwd = _forward(loc)
    if xf is None:
        miss_km = miss_m_s = nan
    else:
        dx = xf[0] * math.cos(xf[1]) - case.r1 * math.cos(theta_f)
        dy = xf[0] * math.sin(xf[1]) - case.r1 * math.sin(theta_f)
        miss_km = math.hypot(dx, dy) * AU_KM
        miss_m_s = 0.0 if case.kind == "flyby" else \
            math.hypot(xf[2] - case.u1, xf[3] - v1) * VU_KM_S * 1e3
    problems = []
    if not (miss_km <= MISS_KM_PER_AU * max(1.0, case.r1)):
        problems.append(f"forward re-integration misses the target by {miss_km:.3g} km")
    if not (miss_m_s <= MISS_M_S):
        problems.append(f"forward re-integration misses the arrival velocity by {miss_m_s:.3g} m/s")
    if not (abs(J_fwd - loc.J) <= 1e-3 * loc.J + 1e-12):
        problems.append("the quadrature of the control disagrees with the collocation J "
                        f"({J_fwd * JU_M2_S3:.6g} vs {loc.J * JU_M2_S3:.6g} m²/s³)")
    converged = not problems
    tau = np.linspace(0.0, 1.0, 401)
    y = sol.sol(tau)
    a_r, a_t = -y[5], -y[6]
    return TransferResult(
        J=J_fwd * JU_M2_S3 if converged else nan,
        phase_deg=phase,
        transfer_angle_deg=math.degrees(theta_f),
        v_inf_km_s=v_inf if converged else nan,
        miss_km=miss_km, miss_m_s=miss_m_s, converged=converged,
        reason="; ".join(problems), n_burns=1, n_coasts=0,
        t_days=tau * T * TU_DAYS, r_au=y[0], theta_rad=y[1],
        a_m_s2=np.hypot(a_r, a_t) * AU_M_S2, steer_rad=np.arctan2(a_r, a_t),
        **common)


# --------------------------------------------------------------------------------------
# The solve the façade calls
# --------------------------------------------------------------------------------------

def solve_variable(r0, r1, T_days, kind, phase_deg=None, warm=None, scan=True):
    """One variable-thrust solve between circular orbits of radii r0, r1 [AU] in T_days
    [days]: ``(TransferResult, warm start)``. ``warm`` is the warm start of a neighbouring
    trip time (a sweep's continuation) and ``scan=False`` skips the final-angle scan when
    the warm start is trusted; the second item warm-starts the next solve (None if none)."""
    case = _Case(r0, r1, T_days / TU_DAYS, kind, None)
    if phase_deg is not None and r0 == r1 and phase_deg % 360.0 == 0.0 or (
            phase_deg is None and r0 == r1):
        # same orbit, zero (or free) phase: stay on the orbit, J = 0 exactly
        return _stay(case, T_days), None
    best, _ = _global_free(case, warm, scan=scan)
    if best is None:
        return _result(None, case, T_days), None
    if phase_deg is None:
        return _result(best, case, T_days), best
    loc = _given_phase(case, math.radians(float(phase_deg)), best)
    if loc is None:
        return _result(None, case, T_days,
                       "no transfer converged at the given phase"), best
    return _result(loc, case, T_days), best


def _stay(case: _Case, T_days: float) -> TransferResult:
    """Coasting on the circular orbit: the zero-cost 'transfer' to the same orbit."""
    n = math.sqrt(case.mu / case.r0**3)
    tau = np.linspace(0.0, 1.0, 401)
    return TransferResult(
        J=0.0, T_days=T_days, T_powered_days=T_days, phase_deg=0.0,
        transfer_angle_deg=math.degrees(n * case.T), v_inf_km_s=0.0, miss_km=0.0,
        miss_m_s=0.0, converged=True, reason="", kind=case.kind, thrust="variable",
        r0_au=case.r0, r1_au=case.r1, n_burns=0, n_coasts=1,
        t_days=tau * T_days, r_au=np.full_like(tau, case.r0), theta_rad=n * case.T * tau,
        a_m_s2=np.zeros_like(tau), steer_rad=np.zeros_like(tau))

