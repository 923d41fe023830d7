"""Engine benchmarks: throughput of the sizing solvers on this machine (figures, not tests).

Run from the repository root:  python benchmarks/bench_engine.py  [--quick]

Prints one table: closed-form GM constant-thrust optimum over 10^6 points, the iterative AM
and GM solutions over 10^5 points (warm, best of several), the per-point scipy approach a user
without the engine would take (minimize_scalar of mu_L over mu_1, one point at a time, on a
sample of 200 points, extrapolated to points/s), the speed-up ratios, and the optimum time
split per mission.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from lowthrust_tui.engine import (  # noqa: E402
    PowerLaw,
    constant_thrust_optimum,
    constant_thrust_optimum_iterative,
    optimum_time_split,
)


def best_time(func, repeats):
    """Best wall time of ``repeats`` warm calls (one untimed warm-up first)."""
    func()
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - t0)
    return best


def inputs(n, seed=1):
    """Random but realistic sizing inputs: alpha_w [kg/kW], J [m^2/s^3], T_c [days], d [km/s]."""
    rng = np.random.default_rng(seed)
    alpha_w = rng.uniform(1.0, 40.0, n)
    J = rng.uniform(2.0, 60.0, n)
    T_c = rng.uniform(50.0, 1200.0, n)
    d = rng.uniform(5.0, 45.0, n)
    return alpha_w, J, T_c, d


def per_point_scipy(alpha_w, J, T_c, d, mean):
    """What a user without the engine would write: per point, maximise mu_L over mu_1 along
    the constant-a_bar curve (Eq. 22 and the rocket equation) with scipy's minimize_scalar."""
    from scipy.optimize import minimize_scalar

    out = np.empty(alpha_w.size)
    for i in range(alpha_w.size):
        g2 = alpha_w[i] * J[i] / 2000.0
        jt = 0.0864 * J[i] * T_c[i]
        a_bar = math.sqrt(J[i] / (T_c[i] * 86400.0))
        dd = d[i] * d[i]

        def minus_payload(mu_1, g2=g2, jt=jt, a_bar=a_bar, dd=dd, Ji=J[i]):
            if mean == "GM":
                C = math.sqrt(mu_1 * jt) / (1.0 - mu_1)
            else:
                C = (1.0 + mu_1) / (1.0 - mu_1) * Ji / (2000.0 * a_bar)
            eta = C * C / (C * C + dd)
            return -(mu_1 - g2 * mu_1 / (eta * (1.0 - mu_1)))

        out[i] = -minimize_scalar(minus_payload, bounds=(1e-4, 1 - 1e-6), method="bounded").fun
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="10x fewer points, fewer repeats")
    args = parser.parse_args()
    scale = 10 if args.quick else 1
    n_closed, n_iter, n_scipy = 1_000_000 // scale, 100_000 // scale, 200

    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:
        cores = os.cpu_count()
    import scipy

    print("lowthrust-tui engine benchmarks")
    print(f"  python {platform.python_version()}, numpy {np.__version__}, "
          f"scipy {scipy.__version__}")
    print(f"  {platform.machine()} {platform.processor() or platform.system()}, "
          f"{os.cpu_count()} logical cores ({cores} usable); numpy ufuncs run on one core")
    print()

    rows = []

    a, J, T, d = inputs(n_closed)
    t = best_time(lambda: constant_thrust_optimum(a, J, T, d), 5 if scale == 1 else 3)
    closed_rate = n_closed / t
    feasible = float(np.mean(constant_thrust_optimum(a, J, T, d).feasible))
    rows.append(("closed-form GM optimum (Eqs. 16-20)", n_closed, t, closed_rate, feasible))

    a, J, T, d = inputs(n_iter, seed=2)
    a_bar = np.sqrt(J / (T * 86400.0))
    t = best_time(lambda: constant_thrust_optimum_iterative(a, J, a_bar=a_bar, mean="AM", d=d),
                  3)
    am_rate = n_iter / t
    feasible = float(np.mean(
        constant_thrust_optimum_iterative(a, J, a_bar=a_bar, mean="AM", d=d).feasible))
    rows.append(("iterative AM optimum (Eqs. 15, 21, 22)", n_iter, t, am_rate, feasible))

    t = best_time(lambda: constant_thrust_optimum_iterative(a, J, T_c=T, mean="GM", d=d), 3)
    gm_rate = n_iter / t
    feasible = float(np.mean(
        constant_thrust_optimum_iterative(a, J, T_c=T, mean="GM", d=d).feasible))
    rows.append(("iterative GM optimum (Eqs. 15, 21, 22)", n_iter, t, gm_rate, feasible))

    # the same sizes with only feasible points (alpha_w below alpha_w,max everywhere): points
    # without a root cost the bracketing its full iteration budget on the whole array
    a, J, T, d = inputs(2 * n_iter, seed=2)
    keep = constant_thrust_optimum(a, J, T, d).feasible
    a, J, T, d = (v[keep][:n_iter] for v in (a, J, T, d))
    a_bar = np.sqrt(J / (T * 86400.0))
    t = best_time(lambda: constant_thrust_optimum_iterative(a, J, a_bar=a_bar, mean="AM", d=d),
                  3)
    am_feasible_rate = a.size / t
    rows.append(("iterative AM, feasible points only", a.size, t, a.size / t, 1.0))
    t = best_time(lambda: constant_thrust_optimum_iterative(a, J, T_c=T, mean="GM", d=d), 3)
    rows.append(("iterative GM, feasible points only", a.size, t, a.size / t, 1.0))

    a, J, T, d = inputs(n_scipy, seed=3)
    scipy_rates = {}
    for mean in ("AM", "GM"):
        t = best_time(lambda mean=mean: per_point_scipy(a, J, T, d, mean), 3)
        scipy_rates[mean] = n_scipy / t
        rows.append((f"per-point scipy minimize_scalar, {mean}", n_scipy, t, n_scipy / t, math.nan))

    helio, powered = PowerLaw(30.230, 600, -2.06470), PowerLaw(321.034, 600, 0.887848)
    departure, capture = PowerLaw(13.588, 30, -0.89256), PowerLaw(3.2, 30, -0.85)
    t = best_time(lambda: optimum_time_split(1000.0, helio, powered, J_D=departure), 20)
    rows.append(("time split, flyby (2 phases; per mission)", 1, t, 1 / t, math.nan))
    t = best_time(lambda: optimum_time_split(1000.0, helio, powered, J_D=departure,
                                             J_C=capture), 5)
    rows.append(("time split, capture (3 phases; per mission)", 1, t, 1 / t, math.nan))

    print(f"{'computation':46s} {'points':>9s} {'best s':>10s} {'points/s':>12s} {'feasible':>8s}")
    for name, n, t, rate, feas in rows:
        f = "" if math.isnan(feas) else f"{feas:8.1%}"
        print(f"{name:46s} {n:9d} {t:10.4f} {rate:12.3g} {f:>8s}")
    print()
    print("speed-up over the per-point scipy approach (same mean):")
    print(f"  closed-form GM / per-point GM : {closed_rate / scipy_rates['GM']:10.0f} x")
    print(f"  iterative AM   / per-point AM : {am_rate / scipy_rates['AM']:10.0f} x")
    print(f"  iterative GM   / per-point GM : {gm_rate / scipy_rates['GM']:10.0f} x")
    print(f"  iterative AM, feasible only / per-point AM : "
          f"{am_feasible_rate / scipy_rates['AM']:6.0f} x")


if __name__ == "__main__":
    main()
