"""Melbourne's Gamma (Fig. IV-4) if his points mixed exhaust velocities: V_c/C = k A_0.

A vehicle family of one specific power P/m_0 (and one eta) has a_0 C fixed, so on one parking
orbit V_c/C grows in proportion to A_0. This refits Gamma = 1 - p A_0^q (log residual, 13
log-spaced points) to integrated escapes (``melbourne_gamma``) with V_c/C = k A_0, for a few
k and ranges, beside the fixed-V_c/C fits. The numbers are quoted in docs/trajectories.md.

Run: ``.venv/bin/python examples/melbourne_gamma_mixed.py`` (about a minute).
"""

import numpy as np
from scipy.interpolate import RectBivariateSpline

from lowthrust_tui.engine.spiral_constants import melbourne_gamma

P, Q = 0.76382, 0.24323


def main() -> None:
    A = np.logspace(-6, -1, 21)
    X = np.array([0.0, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0])
    G = np.array([melbourne_gamma(A, x) for x in X])
    spline = RectBivariateSpline(X, np.log(A), np.log(1.0 - G))

    def fit(a, x):
        q, lp = np.polyfit(np.log(a), spline.ev(x, np.log(a)), 1)
        return float(np.exp(lp)), float(q)

    print("| V_c/C | A_0 range | p | q | p vs printed | q vs printed |")
    print("|---|---|---|---|---|---|")
    rows = [(f"{x:g}", (-5, -2), lambda a, x=x: np.full(a.shape, x)) for x in (0.0, 0.1, 0.2)]
    rows += [(f"{k:g} A_0", rng, lambda a, k=k: k * a)
             for k, rng in ((22.4, (-5, -2)), (6.3, (-5, -1)), (100, (-5, -3)),
                            (1000, (-6, -4)), (1000, (-6, -3)))]
    for label, (lo, hi), xs in rows:
        a = np.logspace(lo, hi, 13)
        p, q = fit(a, xs(a))
        print(f"| {label} | 1e{lo} ... 1e{hi} | {p:.4f} | {q:.4f} | {100 * (p / P - 1):+.1f} % "
              f"| {100 * (q / Q - 1):+.1f} % |")


if __name__ == "__main__":
    main()
