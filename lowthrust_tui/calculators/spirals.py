"""Spirals: Melbourne and Breakwell-Rauch side by side, with the Table IV-3 fit.

Section IV, Eqs. 1-8 (and Eq. 9 for the fit): the planetocentric escape (or capture) spiral
from a circular parking orbit r_p in thrusting time T at exhaust velocity C.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from lowthrust_tui.calculators.base import CalcResult, Heading, Param, Quantity, planet_choices
from lowthrust_tui.engine import (
    MELBOURNE_P,
    MELBOURNE_P_MATCHED,
    STEERING_ZETA,
    spiral_breakwell_rauch,
    spiral_fits,
    spiral_melbourne,
    spiral_requirement,
)
from lowthrust_tui.engine.ranges import EFFICIENCY_PARAMETER_KM_S, PARKING_RADIUS_PLANET_RADII

__all__ = ["COLUMNS", "PARAMS", "QUANTITIES", "SOURCE", "compute"]

PARAMS = (
    Param("planet", "", "Planet", choices=planet_choices(), default="earth",
          help="Planet the spiral leaves (or is captured at); constants from the planet "
               "table."),
    Param("r_p", "r_p", "Parking radius", "radii", 1.05,
          minimum=PARKING_RADIUS_PLANET_RADII.minimum,
          maximum=PARKING_RADIUS_PLANET_RADII.maximum, help="Circular parking-orbit radius."),
    Param("T", "T", "Thrusting time", "days", 30.0, minimum=0.0, min_exclusive=True,
          maximum=20000.0, help="Powered time of the spiral phase."),
    Param("C", "C", "Exhaust velocity", "km/s", 50.0, minimum=0.0, min_exclusive=True,
          maximum=1000.0, help="Thruster exhaust velocity."),
    Param("d", "d", "Efficiency param.", "km/s", 20.0,
          minimum=EFFICIENCY_PARAMETER_KM_S.minimum, maximum=EFFICIENCY_PARAMETER_KM_S.maximum,
          help="η = 1/(1 + (d/C)²); 0 is a perfect thruster."),
    Param("steering", "ζ", "B-R steering",
          choices=tuple((k, k) for k in STEERING_ZETA), default="optimal",
          help="Breakwell-Rauch steering constant ζ of Eq. 5: "
               + ", ".join(f"{k} {v:g}" for k, v in STEERING_ZETA.items()) + "."),
    Param("direction", "", "Direction",
          choices=(("departure", "departure"), ("capture", "capture")),
          default="departure", help="Escape from the parking orbit or capture into it."),
    Param("p", "p", "Melbourne Γ", choices=((MELBOURNE_P, f"{MELBOURNE_P}"),
                                            (MELBOURNE_P_MATCHED, f"{MELBOURNE_P_MATCHED}")),
          default=MELBOURNE_P,
          help="p of Γ = 1 - p A₀^q: 0.76382 (Eq. 2) or 1.76382 (App. A asymptotic "
               "matching)."),
)


_FIT_PLANETS = set(spiral_fits())

_SPIRAL_ROWS = (
    ("mu_1", "μ₁", "Mass fraction", ""),
    ("mu_w_per_alpha_w", "μ_w/α_w", "Power/initial mass", "kW/kg"),
    ("J", "J", "Trajectory char.", "m²/s³"),
    ("delta_v", "ΔV", "C ln(1/μ₁)", "km/s"),
    ("a_0", "a₀", "Initial thrust acc.", "m/s²"),
    ("a_am", "a_AM", "AM mean acc.", "m/s²"),
    ("a_gm", "a_GM", "GM mean acc.", "m/s²"),
    ("A_parking", "A₀", "Acc./gravity at r_p", ""),
    ("Gamma", "Γ", "Melbourne factor", ""),
    ("eta", "η", "Thruster efficiency", ""),
)


SOURCE = ("Melbourne: tangential steering, Γ = 1 - p A₀^q (Eqs. 1-4). Breakwell-Rauch: "
          "switch point ΔV₁ = V_c - ζ(a₁μ)^¼ (Eqs. 5-8). Fit: J = Ĵ (T/T̂)^m, Table IV-3.")
COLUMNS = (
    ("melbourne", "Melbourne"),
    ("breakwell_rauch", "Br.-Rauch"),
    ("fit", "IV-3 fit"),
)
QUANTITIES = (
    Heading("Spiral"),
    *(Quantity(*row) for row in _SPIRAL_ROWS),
    Heading("Table IV-3 fit (B-R, optimal steering)"),
    Quantity("J_hat", "Ĵ", "Fit J at T̂", "m²/s³"),
    Quantity("m", "m", "Fit exponent", ""),
    Quantity("in_range", "", "Within fitted range", ""),
)

def compute(values: dict[str, Any]) -> CalcResult:
    args = (values["planet"], values["r_p"], values["T"], values["C"], values["d"])
    mel = spiral_melbourne(*args, p=values["p"], direction=values["direction"])
    br = spiral_breakwell_rauch(*args, steering=values["steering"],
                                direction=values["direction"])
    cells: dict[str, Any] = {}
    for key, *_ in _SPIRAL_ROWS:
        cells[f"melbourne-{key}"] = getattr(mel, key)
        cells[f"breakwell_rauch-{key}"] = getattr(br, key)
    notes = []
    for label, res in (("Melbourne", mel), ("Breakwell-Rauch", br)):
        if not res.feasible:
            notes.append(f"{label}: {res.reason}")
    if values["planet"] in _FIT_PLANETS:
        fit = spiral_requirement(values["planet"], values["r_p"], values["T"])
        cells.update({"fit-J": fit.J, "fit-J_hat": fit.J_hat, "fit-m": fit.m,
                      "fit-in_range": bool(fit.in_range)})
        if not fit.in_range:
            notes.append("Table IV-3 fit extrapolated (outside its r_p or T range).")
        if values["direction"] == "capture":
            notes.append("Table IV-3 fits departure spirals; capture J may differ.")
    else:
        notes.append("Table IV-3 has no fit for this planet.")
    return CalcResult(cells=cells, notes=notes, plot=_plot_data(values))


def _plot_data(values: dict[str, Any]) -> dict[str, Any]:
    """J against thrusting time for both methods (and the fit), current T marked."""
    T = values["T"]
    grid = np.geomspace(max(T / 10.0, 0.5), T * 10.0, 120)
    args = (values["planet"], values["r_p"], grid, values["C"], values["d"])
    series = {
        "Melbourne": spiral_melbourne(*args, p=values["p"],
                                      direction=values["direction"]).J,
        "Breakwell-Rauch": spiral_breakwell_rauch(*args, steering=values["steering"],
                                                  direction=values["direction"]).J,
    }
    if values["planet"] in _FIT_PLANETS:
        series["Table IV-3 fit"] = spiral_requirement(values["planet"], values["r_p"],
                                                      grid).J
    point = spiral_breakwell_rauch(values["planet"], values["r_p"], T, values["C"],
                                   values["d"], steering=values["steering"],
                                   direction=values["direction"]).J
    return {"x": grid, "series": series, "point": (T, point), "xlog": True, "ylog": True,
            "xlabel": "thrusting time T [days]",
            "title": "Trajectory characteristic J [m²/s³] against T"}
