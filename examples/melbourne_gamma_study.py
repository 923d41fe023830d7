"""Which definition of Melbourne's Gamma (Fig. IV-4) could give the printed p, q of Eq. (IV-2)?

Reproduces the tables of docs/trajectories.md ("Why the printed p and q are not regenerated").
Integrates tangential-thrust escape spirals with mass flow (Eqs. A-9, A-10; mu = 1, R_c = 1,
so A_0 is the thrust acceleration over the gravity at the circular orbit) and refits
Gamma = 1 - p A_0^q under each choice the text leaves open:

* V_c/C (not stated): 0 ... 0.5;
* the fit range (Fig. IV-4's is not in the text): sub-ranges of 1e-6 ... 1e-1;
* the residual: log(1 - Gamma) ("straight line on log paper") or Gamma itself;
* Gamma on time (Eq. 1, the text's) or on the characteristic velocity;
* the start: the circular orbit (r' = 0), the exact spiral passing r = 1 (Edelbaum's "any
  spiral passes through the initial conditions of other low-thrust trajectories"), or the
  first-order quasi-circular state r = 1, v = 1, r' = 2 A_0 (not a point of any spiral).

Run: ``.venv/bin/python examples/melbourne_gamma_study.py`` (a minute or two).
"""

import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, least_squares

from lowthrust_tui.engine.spiral_constants import _gamma_point

P, Q = 0.76382, 0.24323
A_START = 8.0**-4  # thrust/gravity where the engine's runs start on the circular branch


def _rhs(f0, k):
    def rhs(t, s):
        r, rd, v = s
        f = f0 / (1.0 - k * t)
        return [rd, v * v / r - rd * rd / r - 1.0 / (r * r) + f * rd / v, f - rd / (r * r * v)]

    return rhs


def _escape(_t, s):
    return 0.5 * s[2] ** 2 - 1.0 / s[0]


_escape.terminal, _escape.direction = True, 1.0


def _t_melbourne(A0, x):
    return 1.0 / A0 if x == 0 else -math.expm1(-x) / (x * A0)


def gamma_start(A0, x, start):
    """Gamma for start = "circular" (r' = 0) or "crude" (r' = 2 A0), both at r = 1, v = 1."""
    rd0 = 0.0 if start == "circular" else 2.0 * A0
    t_max = 2.0 / A0 + 20 if x == 0 else min(2.0 / A0 + 20, 0.999 / (x * A0))
    sol = solve_ivp(_rhs(A0, x * A0), (0, t_max), [1.0, rd0, 1.0], method="DOP853",
                    rtol=1e-11, atol=1e-13, events=_escape)
    return sol.t_events[0][0] / _t_melbourne(A0, x)


def gamma_on_spiral(A0, x):
    """Gamma with the start on the exact spiral: begun deep on the circular branch (thrust/
    gravity 8^-4, where the spiral is quasi-circular), timed from where it passes r = 1.
    Returns (A_0 at r = 1, Gamma); C is fixed by V_c/C = x at r = 1."""
    if A0 <= A_START:
        return A0, _gamma_point(A0, x)
    v_s = brentq(lambda v: A0 * math.exp(-x * (v - 1)) / v**4 - A_START, 1.0, 1e3, xtol=1e-15)
    f_s, r_s = A0 * math.exp(-x * (v_s - 1)), v_s**-2
    k = x * f_s

    def cross(_t, s):
        return s[0] - 1.0

    cross.direction = 1.0
    t_max = 1e7 if x == 0 else 0.999 / k
    sol = solve_ivp(_rhs(f_s, k), (0, t_max), [r_s, 2 * r_s**1.5 * f_s, v_s], method="DOP853",
                    rtol=1e-11, atol=1e-13, events=[cross, _escape])
    t_c, t_e = sol.t_events[0][0], sol.t_events[1][0]
    A0c = f_s / (1 - k * t_c)
    return A0c, (t_e - t_c) / _t_melbourne(A0c, x)


def fit(a, g, residual):
    q, lp = np.polyfit(np.log(a), np.log(1 - g), 1)
    p = math.exp(lp)
    if residual == "Gamma":
        p, q = least_squares(lambda c: 1 - c[0] * a ** c[1] - g, [p, q], xtol=1e-14,
                             ftol=1e-14).x
    return p, q


def pct(v, ref):
    return f"{v:.5f} ({100 * (v / ref - 1):+.1f} %)"


def main():
    A = np.logspace(-6, -1, 21)
    ranges = [(1e-5, 1e-3), (1e-5, 1e-2), (1e-4, 1e-2), (1e-5, 1e-1), (1e-3, 1e-1)]
    print("Gamma on time (circular start, the engine); fits of p, q")
    for x in (0.0, 0.1, 0.2, 0.3, 0.5):
        G = np.array([_gamma_point(float(a), x) for a in A])
        G_dv = G if x == 0 else -np.log1p(math.expm1(-x) * G) / x
        for lo, hi in ranges:
            m = (A > 0.99 * lo) & (A < 1.01 * hi)
            for name, g in (("time", G), ("dV", G_dv)):
                for res in ("log", "Gamma"):
                    p, q = fit(A[m], g[m], res)
                    print(f"  x={x:.1f} {lo:.0e}..{hi:.0e} {name:4s} {res:5s} "
                          f"p={pct(p, P)} q={pct(q, Q)}")
    print("\nthe start (x = V_c/C); Gamma at A_0, printed Eq. (2) beside")
    B = np.logspace(-4, -1, 7)
    for x in (0.0, 0.1):
        circ = np.array([gamma_start(a, x, "circular") for a in B])
        crude = np.array([gamma_start(a, x, "crude") for a in B])
        a_sp, spiral = np.array([gamma_on_spiral(float(a), x) for a in B]).T
        for i, a in enumerate(B):
            print(f"  x={x:.1f} A0={a:.2e} printed={1 - P * a**Q:.5f} circular={circ[i]:.5f} "
                  f"on-spiral={spiral[i]:.5f} (A0 {a_sp[i]:.3e}) crude={crude[i]:.5f}")
        for lo, hi in ((1e-4, 1e-2), (1e-4, 1e-1)):
            m = (B > 0.99 * lo) & (B < 1.01 * hi)
            for name, a_, g in (("circular", B, circ), ("on-spiral", a_sp, spiral),
                                ("crude", B, crude)):
                p, q = fit(a_[m], g[m], "log")
                print(f"  x={x:.1f} {lo:.0e}..{hi:.0e} {name:9s} p={pct(p, P)} q={pct(q, Q)}")
    print("\nthe crude start (r' = 2 A_0) over ranges reaching A_0 = 0.1 and beyond")
    C = np.logspace(-5, -0.5, 19)
    for x in (0.0, 0.1, 0.2):
        G = np.array([_gamma_point(float(a), x) if a < 1e-4 else gamma_start(float(a), x, "crude")
                      for a in C])
        for lo, hi in ((1e-5, 1e-1), (1e-4, 1e-1), (1e-3, 1e-1), (1e-5, 10**-0.5)):
            m = (C > 0.99 * lo) & (C < 1.01 * hi)
            for res in ("log", "Gamma"):
                p, q = fit(C[m], G[m], res)
                print(f"  x={x:.1f} {lo:.0e}..{hi:.2g} {res:5s} p={pct(p, P)} q={pct(q, Q)}")


if __name__ == "__main__":
    main()
