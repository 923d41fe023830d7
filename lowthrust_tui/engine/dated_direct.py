"""Dated 3D transfers by direct collocation (CasADi/IPOPT): variable thrust, and constant
thrust with coast.

A second, independent method for the dated transfers of :mod:`.dated`: the trajectory is
transcribed on Legendre-Gauss-Lobatto (LGL) segments in Cartesian coordinates (canonical
units: 1 AU, μ_Sun = 1, 1 yr/2π) and handed to IPOPT (through CasADi, exact Hessians).

- **Variable thrust** (:func:`direct_variable_transfer`): states r, v and the acceleration a
  at the nodes of K segments of equal duration; minimise ∫ a²/s(r) dt (LGL quadrature);
  the launch V∞ is a variable with |V∞|² = C3 (its direction free: the optimiser finds the
  transversality the indirect method imposes). Seeded by the indirect solution.
- **Constant thrust with coast** (:func:`direct_constant_transfer`): the handbook's F615
  problem in 3D: arcs burn-coast-burn (rendezvous) or burn-coast (flyby), the thrust on or
  off per arc, the arc durations free (exact switch times), |u| = 1 on the burns, the mass
  analytic (μ = 1 − (a0/C)·powered time so far), a0 = F/m0 and C chosen with the
  trajectory for the largest payload μL = μ1 − μw at αw and d (Section II, Eqs. 1, 2;
  η = 1/(1 + (d/C)²)). Seeded by the variable-thrust solution.

Every IPOPT call runs through :func:`.transfers.nlp.call` (inside :func:`.budget.nlp_lock`:
IPOPT/MUMPS are not thread safe; a cancel or a spent budget stops IPOPT at its next
iteration), and every solver is built under the lock with the budget's iteration callback.
"""

from __future__ import annotations

import math

import numpy as np

from .budget import check_budget, nlp_lock
from .constants import AU_M_S2, JU_M2_S3, SECONDS_PER_DAY, TU_DAYS, VU_KM_S, VU_M_S
from .transfers.nlp import IPOPT_OPTIONS, _nlpsol, _one_blas_thread, call, lgl, lgl_interpolator

__all__ = ["direct_variable_transfer", "direct_constant_transfer"]

_SOLVERS: dict = {}


def _symbolic_weight(cs, power, rho):
    """s(ρ) as a CasADi expression: 1, or the weight's ``s_symbolic`` (the built-in
    inverse-square weight has one); other weights are refused by this method."""
    if power is None:
        return 1.0
    symbolic = getattr(power, "s_symbolic", None)
    if symbolic is None:
        raise NotImplementedError("the direct method needs the power weight as a CasADi "
                                  "expression (s_symbolic); use the indirect solver")
    return symbolic(rho)


def _variable_nlp(K: int, n: int, kind: str, c3: bool, power):
    """The variable-thrust NLP (cached by structure). Parameters p = [T, r0, v0, r1, v1,
    V∞²]; variables: X (6 × N), A (3 × N) at the N = K(n − 1) + 1 nodes, V∞ (3)."""
    key = ("var", K, n, kind, c3, getattr(power, "name", type(power).__name__))
    if key not in _SOLVERS:
        with nlp_lock():
            _SOLVERS[key] = _build_variable(K, n, kind, c3, power)
    return _SOLVERS[key]


def _build_variable(K: int, n: int, kind: str, c3: bool, power):
    import casadi as cs

    _one_blas_thread(cs)
    N = K * (n - 1) + 1
    z = cs.MX.sym("z", 9 * N + (3 if c3 else 0))
    p = cs.MX.sym("p", 14)
    T, r0, v0, r1, v1, vinf2 = p[0], p[1:4], p[4:7], p[7:10], p[10:13], p[13]
    X = cs.reshape(z[:6 * N], 6, N)
    A = cs.reshape(z[6 * N:9 * N], 3, N)
    vinf = z[9 * N:] if c3 else 0
    _, w, D = lgl(n)
    h = T / K
    cons, f = [], 0
    for k in range(K):
        cols = slice(k * (n - 1), k * (n - 1) + n)
        Xk, Ak = X[:, cols], A[:, cols]
        r, v = Xk[0:3, :], Xk[3:6, :]
        rho = cs.sqrt(cs.sum1(r * r))
        g = -r / cs.repmat(rho**3, 3, 1)
        F = cs.vertcat(v, g + Ak)
        cons.append(cs.reshape(cs.mtimes(Xk, cs.DM(D.T)) - 0.5 * h * F, -1, 1))
        s = _symbolic_weight(cs, power, rho)
        f = f + 0.5 * h * cs.mtimes(cs.sum1(Ak * Ak) / s, cs.DM(w))
    cons.append(X[0:3, 0] - r0)
    cons.append(X[3:6, 0] - v0 - vinf)
    cons.append(X[0:3, -1] - r1)
    if kind == "rendezvous":
        cons.append(X[3:6, -1] - v1)
    if c3:
        cons.append(cs.sumsqr(vinf) - vinf2)
    opts = dict(IPOPT_OPTIONS, **{"ipopt.tol": 1e-10, "ipopt.max_iter": 300})
    solver = _nlpsol(cs, "dated_var", {"x": z, "p": p, "f": f, "g": cs.vertcat(*cons)}, opts)
    return solver, N


def _node_times(K: int, n: int) -> np.ndarray:
    """The N node times on [0, 1] of K equal LGL segments."""
    x, _, _ = lgl(n)
    seg = 0.5 * (x + 1.0)
    return np.concatenate([(k + seg[: (n - 1) if k < K - 1 else n]) / K for k in range(K)])


def direct_variable_transfer(case, guess_sol, *, nodes_per_rev: int = 48,
                             n: int = 13) -> dict:
    """The variable-thrust transfer of an indirect ``case`` (:class:`.dated._Case`) by
    direct collocation, seeded by the indirect solution ``guess_sol``.

    Returns {"J": ∫ a²/s dt [m²/s³], "success": bool, "v_inf_dir": unit launch V∞ (or
    None), "nodes": N}.
    """
    swept = float(case.meta.get("swept", 2 * math.pi))
    K = max(4, math.ceil(nodes_per_rev * swept / (2 * math.pi) / (n - 1)))
    c3 = case.v_inf > 0.0
    solver, N = _variable_nlp(K, n, case.kind, c3, case.power)
    tau = _node_times(K, n)
    y = guess_sol.sol(tau)
    rho = np.sqrt(np.sum(y[0:3] ** 2, axis=0))
    s = 1.0 if case.power is None else case.power.s(rho)
    vinf0 = y[3:6, 0] - case.v0
    z0 = np.concatenate((y[0:6].ravel(order="F"), (-s * y[9:12]).ravel(order="F"),
                         vinf0 if c3 else []))
    p = np.concatenate(([case.T], case.r0, case.v0, case.r1, case.v1, [case.v_inf**2]))
    out, stats = call(solver, x0=z0, p=p, lbg=0.0, ubg=0.0)
    ok = bool(stats["success"])
    zz = np.asarray(out["x"]).ravel()
    vinf = zz[9 * N:] if c3 else None
    return {"J": float(out["f"]) * JU_M2_S3, "success": ok, "nodes": N,
            "v_inf_dir": vinf / np.linalg.norm(vinf) if c3 else None}


# ----------------------------------------------------------------------------------------
# Constant thrust with coast (deck F615 in 3D)
# ----------------------------------------------------------------------------------------

#: LGL nodes per burn and per coast arc (fixed, so the compiled solver is reused).
NODES = {"B": 36, "C": 36}


def _constant_nlp(pattern: str, kind: str, c3: bool, warm: bool = False):
    """The constant-thrust NLP: per arc X (6 × n) and, on burns, u (3 × n); the arc
    durations, a0, C and the launch V∞ (3). Parameters p = [T, r0, v0, r1, v1, κ, d,
    V∞², ρ (proximal weight), z_ref...]. Objective −μL = −1 + a0 T_HP/C + κ a0 (C² + d²)/C."""
    key = ("ct", pattern, kind, c3, warm)
    if key not in _SOLVERS:
        with nlp_lock():
            _SOLVERS[key] = _build_constant(pattern, kind, c3, warm)
    return _SOLVERS[key]


def _build_constant(pattern: str, kind: str, c3: bool, warm: bool):
    import casadi as cs

    _one_blas_thread(cs)
    layout = _layout(pattern)
    size = layout["size"]
    z = cs.MX.sym("z", size)
    p = cs.MX.sym("p", 17 + size)
    T, r0, v0, r1, v1, kappa, dn, vinf2, rho_w = (p[0], p[1:4], p[4:7], p[7:10], p[10:13],
                                                   p[13], p[14], p[15], p[16])
    z_ref = p[17:]
    a0, c = z[layout["a0"]], z[layout["c"]]
    vinf = z[layout["vinf"]:layout["vinf"] + 3]
    eq, units, Xs, powered = [], [], [], 0
    for q, arc in enumerate(pattern):
        n = NODES[arc]
        tau, _, D = lgl(n)
        X = cs.reshape(z[layout["x"][q]:layout["x"][q] + 6 * n], 6, n)
        Xs.append(X)
        dur = z[layout["t"] + q]
        r, v = X[0:3, :], X[3:6, :]
        rho = cs.sqrt(cs.sum1(r * r))
        acc = -r / cs.repmat(rho**3, 3, 1)
        if arc == "B":
            U = cs.reshape(z[layout["u"][q]:layout["u"][q] + 3 * n], 3, n)
            units.append(cs.sum1(U * U).T - 1.0)
            mu = 1.0 - a0 / c * (powered + dur * cs.DM(0.5 * (tau + 1.0)).T)
            acc = acc + U * cs.repmat(a0 / mu, 3, 1)
            powered = powered + dur
        eq.append(cs.reshape(cs.mtimes(X, cs.DM(D.T)) - 0.5 * dur * cs.vertcat(v, acc), -1, 1))
    for q in range(len(pattern) - 1):
        eq.append(Xs[q][:, -1] - Xs[q + 1][:, 0])
    eq += [Xs[0][0:3, 0] - r0, Xs[0][3:6, 0] - v0 - (vinf if c3 else 0), Xs[-1][0:3, -1] - r1]
    if kind == "rendezvous":
        eq.append(Xs[-1][3:6, -1] - v1)
    eq.append(sum(z[layout["t"] + q] for q in range(len(pattern))) - T)
    if c3:
        eq.append(cs.sumsqr(vinf) - vinf2)
    n_eq = sum(int(e.numel()) for e in eq)
    n_u = sum(int(u.numel()) for u in units)
    f = -1.0 + a0 * powered / c + kappa * a0 * (c * c + dn * dn) / c
    f = f + rho_w * cs.sumsqr(z - z_ref)
    opts = dict(IPOPT_OPTIONS, **{"ipopt.tol": 1e-9, "ipopt.max_iter": 150,
                                  "ipopt.acceptable_tol": 1e-7, "ipopt.acceptable_iter": 5,
                                  "ipopt.mu_init": 1e-9 if warm else 1e-6})
    if warm:
        opts.update({"ipopt.warm_start_init_point": "yes", "ipopt.warm_start_bound_push": 1e-9,
                     "ipopt.warm_start_mult_bound_push": 1e-9})
    g = cs.vertcat(*eq, *units, 1.0 - a0 / c * powered - 0.05)
    solver = _nlpsol(cs, "dated_ct", {"x": z, "p": p, "f": f, "g": g}, opts)
    return solver, layout, _bounds(layout, pattern, n_eq, n_u, c3)


def _layout(pattern: str) -> dict:
    """Offsets of each arc's states and steering, the durations, a0, C and V∞ in z."""
    k, xs, us = 0, [], []
    for arc in pattern:
        n = NODES[arc]
        xs.append(k)
        k += 6 * n
        us.append(k if arc == "B" else None)
        k += 3 * n if arc == "B" else 0
    t = k
    k += len(pattern)
    return {"x": xs, "u": us, "t": t, "a0": k, "c": k + 1, "vinf": k + 2, "size": k + 5}


def _bounds(layout: dict, pattern: str, n_eq: int, n_u: int, c3: bool):
    lbg = np.concatenate((np.zeros(n_eq), np.full(n_u, -np.inf), [0.0]))
    ubg = np.concatenate((np.zeros(n_eq), np.zeros(n_u), [np.inf]))
    lbx = np.full(layout["size"], -np.inf)
    ubx = np.full(layout["size"], np.inf)
    for q in range(len(pattern)):
        lbx[layout["t"] + q] = 0.0
    lbx[layout["a0"]] = 1e-7
    lbx[layout["c"]] = 0.05
    if not c3:       # no launch V∞: held at zero (a |V∞|² = 0 constraint is degenerate)
        lbx[layout["vinf"]:layout["vinf"] + 3] = ubx[layout["vinf"]:layout["vinf"] + 3] = 0.0
    return lbg, ubg, lbx, ubx


def _arc_durations(pattern: str, t, a, T: float, powered_fraction: float):
    """Arc durations: the powered time split between the burns by the weight of the
    variable-thrust a² in each half (burn-coast-burn), or one burn then a coast."""
    tp = powered_fraction * T
    if pattern == "BC":
        return [tp, T - tp]
    half = t <= 0.5 * T
    w1 = float(np.trapezoid(a[half] ** 2, t[half]))
    w2 = float(np.trapezoid(a[~half] ** 2, t[~half]))
    f1 = min(max(w1 / (w1 + w2), 0.2), 0.8) if w1 + w2 > 0 else 0.5
    return [tp * f1, T - tp, tp * (1 - f1)]


def _constant_start(case, sol, pattern: str, layout: dict, durations, a0, c):
    """NLP start: the variable-thrust path sampled at each arc's nodes, the steering along
    its acceleration, the durations, a0, C and its launch V∞."""
    z = np.zeros(layout["size"])
    start = 0.0
    for q, arc in enumerate(pattern):
        n = NODES[arc]
        x, _, _ = lgl(n)
        tau = (start + 0.5 * (x + 1.0) * durations[q]) / case.T
        y = sol.sol(np.clip(tau, 0.0, 1.0))
        z[layout["x"][q]:layout["x"][q] + 6 * n] = y[0:6].ravel(order="F")
        if arc == "B":
            u = -y[9:12]
            u = u / np.maximum(np.linalg.norm(u, axis=0), 1e-12)
            z[layout["u"][q]:layout["u"][q] + 3 * n] = u.ravel(order="F")
        z[layout["t"] + q] = durations[q]
        start += durations[q]
    z[layout["a0"]], z[layout["c"]] = a0, c
    z[layout["vinf"]:layout["vinf"] + 3] = sol.y[3:6, 0] - case.v0
    return z


def _solve_constant(case, pattern, z0, kappa, dn):
    """Two IPOPT solves: with a proximal term ρ|z − z0|², ρ = 1e-3, and |u| ≤ 1 (at a start
    without multipliers the Hessian is singular in the steering, and the first Newton step
    would leave for an all-burn answer); then from that answer without the term and with
    |u| = 1: the exact problem. (A warm start with the multipliers, as the circular solver
    does, crawled: 150 iterations without convergence on Earth-Mars; the cold restart
    from the proximal answer converges in ~13.) Returns (z, success, constraint
    violation)."""
    c3 = case.v_inf > 0.0
    solver, layout, (lbg, ubg, lbx, ubx) = _constant_nlp(pattern, case.kind, c3, False)
    tight = np.where(np.isneginf(lbg), 0.0, lbg)
    base = np.concatenate(([case.T], case.r0, case.v0, case.r1, case.v1,
                           [kappa, dn, case.v_inf**2]))
    out, _ = call(solver, x0=z0, p=np.concatenate((base, [1e-3], z0)), lbg=lbg, ubg=ubg,
                  lbx=lbx, ubx=ubx)
    z_a = np.asarray(out["x"]).ravel()
    out, stats = call(solver, x0=z_a, p=np.concatenate((base, [0.0], z_a)), lbg=tight,
                      ubg=ubg, lbx=lbx, ubx=ubx)
    ok = stats["return_status"] in ("Solve_Succeeded", "Solved_To_Acceptable_Level")
    g = np.asarray(out["g"]).ravel()
    viol = float(np.max(np.maximum(tight - g, g - ubg)))
    return np.asarray(out["x"]).ravel(), ok, viol


def direct_constant_transfer(case, sol, J_var_m2_s3: float, *, alpha_w: float, d: float):
    """Constant thrust with optimum coast for an indirect ``case`` (:class:`.dated._Case`),
    seeded by its variable-thrust solution ``sol`` (J_var [m²/s³]).

    Returns a dict: J [m²/s³] (= a0 C (1/μ1 − 1)), T_powered_days, C_km_s, mu_w, mu_L,
    n_burns, n_coasts, success, violation, the solution vector and its layout (for the
    forward check).
    """
    from .sizing import constant_thrust_optimum

    pattern = "BCB" if case.kind == "rendezvous" else "BC"
    T_days = case.T * TU_DAYS
    opt = constant_thrust_optimum(alpha_w, max(1.1 * J_var_m2_s3, 1e-6), 0.6 * T_days, d)
    C_km, a0_m = float(opt.C_km_s), float(opt.a_0_m_s2)
    if not (math.isfinite(C_km) and math.isfinite(a0_m)):
        C_km = max(2 * d, 30.0)
        a0_m = math.sqrt(J_var_m2_s3 / (0.6 * T_days * SECONDS_PER_DAY))
    t = np.linspace(0.0, case.T, 201)
    a = np.linalg.norm(sol.sol(t / case.T)[9:12], axis=0)
    kappa = alpha_w * 1e-3 * AU_M_S2 * VU_M_S / 2.0        # μw = κ a0 C/η, canonical
    dn = d * 1e3 / VU_M_S
    best = None
    for fraction in (0.6, 0.8, 0.45):
        layout = _layout(pattern)
        z0 = _constant_start(case, sol, pattern, layout, _arc_durations(
            pattern, t, a, case.T, fraction), a0_m / AU_M_S2, C_km / VU_KM_S)
        z, ok, viol = _solve_constant(case, pattern, z0, kappa, dn)
        mu_L = _payload(z, layout, pattern, kappa, dn)
        if viol < 1e-8 and (best is None or (ok and not best[1]) or mu_L > best[3] + 1e-10):
            best = (z, ok, viol, mu_L, layout)
        if ok and viol < 1e-8:
            break
    if best is None:
        return {"success": False, "reason": "the constant-thrust optimisation did not "
                "converge (no start satisfied the dynamics and arrival conditions)"}
    return _constant_summary(best, pattern, kappa, dn)


def _payload(z, layout, pattern, kappa, dn) -> float:
    a0, c = z[layout["a0"]], z[layout["c"]]
    tp = sum(z[layout["t"] + q] for q, arc in enumerate(pattern) if arc == "B")
    return 1.0 - a0 / c * tp - kappa * a0 * (c * c + dn * dn) / c


def _constant_summary(best, pattern, kappa, dn) -> dict:
    z, ok, viol, mu_L, layout = best
    a0, c = z[layout["a0"]], z[layout["c"]]
    durations = [z[layout["t"] + q] for q in range(len(pattern))]
    tp = sum(dur for dur, arc in zip(durations, pattern, strict=True) if arc == "B")
    mu1 = 1.0 - a0 / c * tp
    eta = c * c / (c * c + dn * dn) if dn > 0 else 1.0
    arcs = [arc for arc, dur in zip(pattern, durations, strict=True) if dur > 1e-5 * sum(
        durations)]
    merged = [arc for i, arc in enumerate(arcs) if i == 0 or arcs[i - 1] != arc]
    return {"success": ok, "violation": viol, "z": z, "layout": layout, "pattern": pattern,
            "J": a0 * c * (1.0 / mu1 - 1.0) * JU_M2_S3, "mu_1": mu1,
            "T_powered_days": tp * TU_DAYS, "C_km_s": c * VU_KM_S,
            "mu_w": kappa * a0 * c / eta, "mu_L": mu_L, "a0": a0, "c": c,
            "durations": durations, "n_burns": merged.count("B"),
            "n_coasts": merged.count("C")}


def fly_constant(case, summary: dict, rtol: float = 1e-11):
    """Re-integrate a constant-thrust solution (DOP853), the mass as a state and
    ∫ (F/m)² dt alongside. Returns (r, v, J canonical, t, x) or None."""
    from scipy.integrate import solve_ivp

    z, layout, pattern = summary["z"], summary["layout"], summary["pattern"]
    a0, c = summary["a0"], summary["c"]
    y = np.concatenate((case.r0, z[layout["x"][0] + 3:layout["x"][0] + 6], [1.0, 0.0]))
    t0, ts, xs = 0.0, [], []
    for q, arc in enumerate(pattern):
        dur = summary["durations"][q]
        if dur <= 0.0:
            continue
        steer = (lgl_interpolator(NODES[arc], z[layout["u"][q]:layout["u"][q] + 3 * NODES[
            arc]].reshape(NODES[arc], 3)) if arc == "B" else None)

        def rhs(t, s, t0=t0, dur=dur, steer=steer):
            check_budget()
            r = s[0:3]
            g = -r / float(r @ r) ** 1.5
            if steer is None:
                return np.concatenate((s[3:6], g, [0.0, 0.0]))
            u = steer(2.0 * (t - t0) / dur - 1.0)
            acc = a0 / s[6] * u / np.linalg.norm(u)
            return np.concatenate((s[3:6], g + acc, [-a0 / c, float(acc @ acc)]))

        out = solve_ivp(rhs, (t0, t0 + dur), y, method="DOP853", rtol=rtol, atol=rtol * 0.1,
                        dense_output=False, t_eval=np.linspace(t0, t0 + dur, 40))
        if not out.success:
            return None
        y = out.y[:, -1]
        ts.append(out.t)
        xs.append(out.y)
        t0 += dur
    return y[0:3], y[3:6], float(y[7]), np.concatenate(ts), np.concatenate(xs, axis=1)
