"""The CasADi/IPOPT nonlinear programs of the constant-thrust solver, built once per structure.

Three transcriptions, each built on first use and cached by its structure for the life of
the process (``_SOLVERS``):

- :func:`constant_thrust_nlp`: the multi-phase F615 problem (burn and coast arcs, LGL
  pseudospectral collocation per arc, arc durations free), maximum payload μL;
- :func:`relaxed_nlp`: one arc with a relaxed throttle (smoothed bang-bang), which gives the
  switching structure and the start of the exact solve;
- :func:`variable_thrust_nlp`: one arc of min ½∫a² dt (the direct variable-thrust estimate).

:func:`params` packs one case into the parameter vector all three read:
p = [T, x0 (4), x1 (4), κ, d, g, μ_min, w] (canonical units; κ = αw/2 in canonical units,
d the efficiency parameter, g the gravity switch, w the objective weight or ε), and
:func:`lgl` gives the Legendre-Gauss-Lobatto nodes, weights and differentiation matrix.
Everything here is package-internal (the solver is ``engine.transfers.constant``); CasADi
is imported when the first NLP is built.
"""

from __future__ import annotations

import threading

import numpy as np

from ..budget import SolveInterrupted, check_budget, nlp_lock

__all__: list[str] = []   # package-internal: the constant-thrust solver's building blocks

# --------------------------------------------------------------------------------------------
# Legendre-Gauss-Lobatto nodes, weights and differentiation matrix
# --------------------------------------------------------------------------------------------

_LGL_CACHE: dict[int, tuple] = {}


def lgl(n: int):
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


_BARY_CACHE: dict[int, np.ndarray] = {}


def lgl_interpolator(n: int, values):
    """The polynomial through ``values`` (n × m) at the n LGL nodes on τ ∈ [−1, 1], as
    scipy's barycentric interpolator with its weights w_j = 1 / Π_{k≠j} (τ_j − τ_k) given.

    Left to itself scipy computes the weights over a random permutation of the nodes: the
    last bits of the steering then differ from call to call, and IPOPT amplified them (the
    same Earth→Mercury case gave J 3.964-4.023 m²/s³ and missed by 0.003-50 km).
    """
    from scipy.interpolate import BarycentricInterpolator

    x = lgl(n)[0]
    if n not in _BARY_CACHE:
        diff = x[:, None] - x[None, :]
        np.fill_diagonal(diff, 1.0)
        w = 1.0 / np.prod(diff, axis=1)
        _BARY_CACHE[n] = w / np.abs(w).max()
    return BarycentricInterpolator(x, values, wi=_BARY_CACHE[n])


class Layout:
    """Index bookkeeping of the multi-phase NLP vector.

    The arcs of ``pattern`` ("B" burn, "C" coast) are each cut into ``segments[q]`` equal
    segments, one LGL polynomial of ``nodes[q]`` nodes each (a burn of several revolutions
    is not one polynomial: with 36 nodes for a three-revolution arc the forward check missed
    Mercury by 5000 km). The segments, in order, are the phases: per phase its states
    (4 × n, from ``xs[k]``) and, on a burn, its thrust direction (2 × n, from ``us[k]``);
    then one duration per arc (from ``t``), a0 and C.
    """

    def __init__(self, pattern: str, nodes, segments=None):
        self.pattern = pattern  # e.g. "BCB"
        self.nodes = list(nodes)
        self.segments = list(segments) if segments is not None else [1] * len(pattern)
        #: (arc, segment of the arc) of each phase
        self.phases = [(q, j) for q in range(len(pattern)) for j in range(self.segments[q])]
        self.n = [self.nodes[q] for q, _ in self.phases]
        self.kinds = [pattern[q] for q, _ in self.phases]
        self.xs, self.us = [], []
        k = 0
        for kind, n in zip(self.kinds, self.n, strict=True):
            self.xs.append(k)
            k += 4 * n
            if kind == "B":
                self.us.append(k)  # thrust direction (ur, ut), unit length, at the nodes
                k += 2 * n
            else:
                self.us.append(None)
        self.t = k  # durations
        k += len(pattern)
        self.a0 = k
        self.c = k + 1
        self.size = k + 2

    def U(self, z, k):
        """The thrust directions of phase ``k`` (2 × n)."""
        n = self.n[k]
        return z[self.us[k]:self.us[k] + 2 * n].reshape(2, n)

    def spans(self, durations):
        """(start, length) of every phase for the arc ``durations`` (canonical time)."""
        out, start = [], 0.0
        for q, _ in self.phases:
            length = durations[q] / self.segments[q]
            out.append((start, length))
            start += length
        return out


IPOPT_OPTIONS = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
               "ipopt.tol": 1e-9, "ipopt.constr_viol_tol": 1e-10, "ipopt.max_iter": 200}
#: Built solvers, by structure, for the life of the process. The NLPs are written in CasADi
#: MX (matrix operations kept whole): building one takes ~0.02 s, where the same NLP in SX
#: took 0.3-0.6 s (its Jacobian through the dense LGL differentiation matrices needs ~200
#: colours of symbolic sweeps); IPOPT's time per solve is the same.
_SOLVERS: dict = {}
#: Lower bound of the radius in every NLP [AU]: keeps the iterates off the Sun (r = 0), below
#: the smallest orbit a transfer may reach (0.05 AU).
RADIUS_FLOOR_AU = 0.01
#: Build the solvers with the budget's iteration callback (off only to measure its cost).
ITERATION_CALLBACK = True


def call(solver, **arguments) -> tuple[dict, dict]:
    """Run a built CasADi/IPOPT ``solver`` on ``arguments``: ``(solution, stats)``.

    The call holds the process-wide NLP lock (IPOPT/MUMPS are not safe in two threads at
    once: two constant-thrust solves in two threads crashed the process), and the stats are
    read before it is released (another thread's call would overwrite them). IPOPT stops
    at its next iteration once this thread's budget is cancelled or spent, and the
    :class:`~lowthrust_tui.engine.budget.SolveInterrupted` is raised here.
    """
    with nlp_lock():
        _INTERRUPTED.exc = None
        try:
            solution = solver(**arguments)
            stats = solver.stats()
        finally:
            interrupted, _INTERRUPTED.exc = _INTERRUPTED.exc, None
    if interrupted is not None:
        raise interrupted
    return solution, stats


def _cached(key, build):
    """The solver of ``key``, built once (under the NLP lock: CasADi's symbolic graph is
    no safer in two threads than IPOPT)."""
    with nlp_lock():
        if key not in _SOLVERS:
            _SOLVERS[key] = build()
        return _SOLVERS[key]


#: The interruption the iteration callback caught in this thread's running solve.
_INTERRUPTED = threading.local()


def _nlpsol(cs, name: str, problem: dict, options: dict):
    """``casadi.nlpsol`` with IPOPT and, unless switched off, the budget callback."""
    options = dict(options)
    if ITERATION_CALLBACK:
        sizes = {key: int(problem[key].numel()) for key in ("x", "g", "p")}
        callback = _budget_callback(cs, name, sizes)
        options["iteration_callback"] = callback
    solver = cs.nlpsol(name, "ipopt", problem, options)
    if ITERATION_CALLBACK:
        _CALLBACKS.append(callback)   # CasADi holds no Python reference: keep it alive
    return solver


_CALLBACKS: list = []


def _budget_callback(cs, name: str, sizes: dict):
    """A CasADi iteration callback that stops IPOPT (returns 1) once
    :func:`~lowthrust_tui.engine.budget.check_budget` raises, keeping the exception for
    :func:`call` to raise after the solve."""

    class BudgetCallback(cs.Callback):
        def __init__(self):
            cs.Callback.__init__(self)
            self.construct(f"{name}_budget", {})

        def get_n_in(self):
            return cs.nlpsol_n_out()

        def get_n_out(self):
            return 1

        def get_name_in(self, i):
            return cs.nlpsol_out(i)

        def get_name_out(self, i):
            return "stop"

        def get_sparsity_in(self, i):
            which = cs.nlpsol_out(i)
            if which == "f":
                return cs.Sparsity.scalar()
            size = sizes.get(which.removeprefix("lam_"))
            return cs.Sparsity.dense(size) if size is not None else cs.Sparsity(0, 0)

        def eval(self, arg):
            try:
                check_budget()
            except SolveInterrupted as exc:
                _INTERRUPTED.exc = exc
                return [1]
            return [0]

    return BudgetCallback()


def _sym(cs):
    _one_blas_thread(cs)
    return cs.MX.sym


_BLAS_SET = []


def _one_blas_thread(cs) -> None:
    """Run CasADi's bundled OpenBLAS (under MUMPS) on one thread.

    The KKT systems here are small (~1000 unknowns): BLAS threads gain nothing and, on a
    loaded machine, spin against each other (IPOPT's linear solves took 0.37 s wall for
    0.03 s of work in one measured case; 0.03 s with one thread). Only CasADi's private
    copy of the library is touched, not numpy's.
    """
    if _BLAS_SET:
        return
    _BLAS_SET.append(True)
    import ctypes
    from pathlib import Path

    # the wheel ships copies (.so, .so.0, .so.0.3), not links; IPOPT loads .so.0: set all
    for lib in sorted(Path(cs.__file__).parent.glob("libcasadi-tp-openblas.so*")):
        try:
            ctypes.CDLL(str(lib)).openblas_set_num_threads(1)
        except (OSError, AttributeError):
            continue


def _cs_rhs(cs, X, ar, at, g):
    """Polar equations of motion (r, θ, vr, vt)' under gravity g and acceleration (ar, at)."""
    r, vr, vt = X[0, :], X[2, :], X[3, :]
    return cs.vertcat(vr, vt / r, vt * vt / r - g / (r * r) + ar, -vr * vt / r + at)


def constant_thrust_nlp(pattern: str, nodes: tuple, final_rows: tuple, mu_init: float, warm=False,
                        tol=1e-9, segments: tuple | None = None):
    """CasADi/IPOPT solver of the multi-phase F615 NLP (cached by structure).

    Parameters p = [T, x0 (4), x1 (4), κ, d, g, μ_min, w, ρ, z_ref]; the variables follow
    :class:`Layout`.
    Objective −μL = −1 + a0 T_HP/C + κ a0 (C² + d²)/C (μw = κ a0 C/η, η = C²/(C² + d²)).
    """
    segments = tuple(segments) if segments is not None else (1,) * len(pattern)
    key = ("ct", pattern, nodes, segments, final_rows, mu_init, warm, tol)
    return _cached(key, lambda: _build_constant_thrust(Layout(pattern, nodes, segments),
                                                       final_rows, mu_init, warm, tol))


def _build_constant_thrust(L: Layout, final_rows, mu_init, warm, tol):
    import casadi as cs

    pattern = L.pattern
    z = _sym(cs)("z", L.size)
    p = _sym(cs)("p", 15 + L.size)
    T, x0, x1, kappa, dn, g, mu_min = p[0], p[1:5], p[5:9], p[9], p[10], p[11], p[12]
    rho, z_ref = p[14], p[15:]
    a0, c = z[L.a0], z[L.c]
    t = [z[L.t + q] for q in range(len(pattern))]
    cons = []
    ell0 = 0  # powered time before the current arc
    Xs = []
    units = []
    for k, (q, j) in enumerate(L.phases):
        n, m = L.n[k], L.segments[q]
        tau, _, D = lgl(n)
        X = cs.reshape(z[L.xs[k]:L.xs[k] + 4 * n], n, 4).T
        Xs.append(X)
        if pattern[q] == "B":
            ur = z[L.us[k]:L.us[k] + n].T
            ut = z[L.us[k] + n:L.us[k] + 2 * n].T
            units.append((ur * ur + ut * ut - 1.0).T)
            s = cs.DM((j + 0.5 * (tau + 1.0)) / m).T   # position in the arc, 0 … 1
            mu = 1.0 - a0 / c * (ell0 + t[q] * s)
            a = a0 / mu
            F = _cs_rhs(cs, X, a * ur, a * ut, g)
            if j == m - 1:
                ell0 = ell0 + t[q]
        else:
            F = _cs_rhs(cs, X, 0.0, 0.0, g)
        defect = cs.mtimes(X, cs.DM(D.T)) - 0.5 * (t[q] / m) * F
        cons.append(cs.reshape(defect.T, -1, 1))
    for k in range(len(L.phases) - 1):
        cons.append(Xs[k][:, -1] - Xs[k + 1][:, 0])
    cons.append(Xs[0][:, 0] - x0)
    for i in final_rows:
        cons.append(Xs[-1][i, -1] - x1[i])
    cons.append(sum(t) - T)
    n_eq = sum(int(cc.numel()) for cc in cons)
    n_u = sum(int(cc.numel()) for cc in units)
    cons.extend(units)  # |u|² − 1 ≤ 0: convex; active at the optimum (no thrust is wasted)
    tp = ell0
    cons.append(1.0 - a0 / c * tp - mu_min)
    w = p[13]  # 0: −μL (the F615 objective); 1: a0 (least thrust for fixed arcs, first stage)
    f = (1.0 - w) * (-1.0 + a0 * tp / c + kappa * a0 * (c * c + dn * dn) / c) + w * 10.0 * a0
    f = f + rho * cs.sumsqr(z - z_ref)  # proximal term: a first solve with ρ > 0 is well posed
    opts = dict(IPOPT_OPTIONS)
    opts["ipopt.mu_init"] = mu_init
    opts["ipopt.tol"] = tol
    if warm:
        opts["ipopt.warm_start_init_point"] = "yes"
        opts["ipopt.warm_start_bound_push"] = 1e-9
        opts["ipopt.warm_start_mult_bound_push"] = 1e-9
    solver = _nlpsol(cs, "ct", {"x": z, "p": p, "f": f, "g": cs.vertcat(*cons)}, opts)
    lbg = np.concatenate((np.zeros(n_eq), np.full(n_u, -np.inf), [0.0]))
    ubg = np.concatenate((np.zeros(n_eq), np.zeros(n_u), [np.inf]))
    lbx = np.full(L.size, -np.inf)
    for k, n in enumerate(L.n):
        lbx[L.xs[k]:L.xs[k] + n] = RADIUS_FLOOR_AU  # r > 0
    lbx[L.t:L.t + len(pattern)] = 0.0
    lbx[L.a0] = 1e-6
    lbx[L.c] = 0.05
    return solver, L, lbg, ubg, lbx, np.full(L.size, np.inf)


def params(case, kappa=0.0, dn=0.0, mu_min=0.05, stage1=False):
    """The parameter vector of ``case`` (an object with T, x0, g and final_values(); see the
    module docstring): κ, d [canonical], μ_min and, for the exact solve, the first-stage
    switch ``stage1`` (least a0 with the arcs and C held)."""
    xf = case.final_values()
    return np.concatenate(([case.T], case.x0, xf, [kappa, dn, case.g, mu_min, float(stage1)]))


def relaxed_nlp(n_seg: int, final_rows: tuple):
    """Single-arc relaxed-throttle F615 NLP on a uniform trapezoidal mesh (smoothed bang-bang).

    States (r, θ, vr, vt, μ) at n_seg + 1 nodes; controls u = (ur, ut) with |u| ≤ σ ≤ 1
    (thrust a0 u/μ, mass flow −(a0/C) σ). Objective −μL + ε ∫σ² dt with ε = p[13]; ε → 0 is
    the bang-bang problem. Gives the switching structure and the start of the exact solve.
    """
    return _cached(("relaxed", n_seg, final_rows), lambda: _build_relaxed(n_seg, final_rows))


def _build_relaxed(n_seg: int, final_rows: tuple):
    import casadi as cs

    n = n_seg + 1
    nz = 8 * n + 2
    z = _sym(cs)("z", nz)
    p = _sym(cs)("p", 14)
    T, x0, x1, kappa, dn, g, mu_min, eps = (p[0], p[1:5], p[5:9], p[9], p[10], p[11], p[12],
                                            p[13])
    X = cs.reshape(z[:5 * n], n, 5).T
    ur, ut, sg = z[5 * n:6 * n].T, z[6 * n:7 * n].T, z[7 * n:8 * n].T
    a0, c = z[8 * n], z[8 * n + 1]
    mu = X[4, :]
    F = cs.vertcat(_cs_rhs(cs, X[:4, :], a0 * ur / mu, a0 * ut / mu, g), -a0 / c * sg)
    h = T / n_seg
    defect = X[:, 1:] - X[:, :-1] - 0.5 * h * (F[:, 1:] + F[:, :-1])
    cons = [cs.reshape(defect.T, -1, 1), X[:4, 0] - x0, X[4, 0] - 1.0]
    for i in final_rows:
        cons.append(X[i, -1] - x1[i])
    n_eq = sum(int(cc.numel()) for cc in cons)
    cons.append((sg * sg - ur * ur - ut * ut).T)  # ≥ 0
    cons.append(X[4, -1] - mu_min)
    wq = np.ones(n)
    wq[[0, -1]] = 0.5
    f = (-X[4, -1] + kappa * a0 * (c * c + dn * dn) / c
         + eps * h * cs.mtimes(sg * sg, cs.DM(wq)))
    solver = _nlpsol(cs, "relaxed", {"x": z, "p": p, "f": f, "g": cs.vertcat(*cons)},
                     dict(IPOPT_OPTIONS, **{"ipopt.mu_init": 1e-3, "ipopt.tol": 1e-6}))
    lbg = np.zeros(n_eq + n + 1)
    ubg = np.concatenate((np.zeros(n_eq), np.full(n + 1, np.inf)))
    lbx = np.full(nz, -np.inf)
    ubx = np.full(nz, np.inf)
    lbx[:n] = RADIUS_FLOOR_AU
    lbx[4 * n:5 * n] = 0.01
    lbx[7 * n:8 * n] = 0.0
    ubx[7 * n:8 * n] = 1.0
    lbx[8 * n] = 1e-6
    lbx[8 * n + 1] = 0.05
    return solver, lbg, ubg, lbx, ubx


# --------------------------------------------------------------------------------------------
# Variable-thrust estimate (single arc, min ∫a² dt), the guess builder and an independent check
# --------------------------------------------------------------------------------------------

def variable_thrust_nlp(n: int, final_rows: tuple):
    """One-arc LGL collocation of min ½∫a² dt on ``n`` nodes, the rows of the final state in
    ``final_rows`` fixed: (solver, number of equality constraints, lower bounds of z)."""
    return _cached(("vt", n, final_rows), lambda: _build_variable_thrust(n, final_rows))


def _build_variable_thrust(n: int, final_rows: tuple):
    import casadi as cs

    tau, w, D = lgl(n)
    z = _sym(cs)("z", 6 * n)
    p = _sym(cs)("p", 14)
    T, x0, x1, g = p[0], p[1:5], p[5:9], p[11]
    X = cs.reshape(z[:4 * n], n, 4).T
    ar, at = z[4 * n:5 * n].T, z[5 * n:].T
    F = _cs_rhs(cs, X, ar, at, g)
    cons = [cs.reshape((cs.mtimes(X, cs.DM(D.T)) - 0.5 * T * F).T, -1, 1), X[:, 0] - x0]
    for i in final_rows:
        cons.append(X[i, -1] - x1[i])
    f = 0.5 * T * cs.mtimes(ar * ar + at * at, cs.DM(w))
    solver = _nlpsol(cs, "vt", {"x": z, "p": p, "f": f, "g": cs.vertcat(*cons)},
                     IPOPT_OPTIONS)
    lbx = np.full(6 * n, -np.inf)
    lbx[:n] = RADIUS_FLOOR_AU
    return solver, int(sum(int(cc.numel()) for cc in cons)), lbx
