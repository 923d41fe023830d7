"""Orbit transfer: tangential spiral between circular orbits with the zero-payload limit
(Section IV, Eqs. 10-13).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from lowthrust_tui.calculators.base import CalcResult, Heading, Param, Quantity, planet_choices
from lowthrust_tui.engine import orbit_transfer, zero_payload_limit
from lowthrust_tui.engine.ranges import EFFICIENCY_PARAMETER_KM_S, SPECIFIC_MASS_KG_PER_KW

__all__ = ["COLUMNS", "PARAMS", "QUANTITIES", "SOURCE", "compute"]


PARAMS = (
    Param("planet", "", "Planet", choices=planet_choices(), default="earth",
          help="Central body (μ and radius from the planet table)."),
    Param("rho_0", "ρ₀", "Initial orbit", "radii", 1.05, minimum=0.0,
          min_exclusive=True, maximum=10000.0, help="Initial circular radius."),
    Param("rho_1", "ρ₁", "Final orbit", "radii", 6.630, minimum=0.0,
          min_exclusive=True, maximum=10000.0,
          help="Final circular radius (6.630 Earth radii: synchronous)."),
    Param("T", "T", "Thrusting time", "days", 5.0, minimum=0.0, min_exclusive=True,
          maximum=20000.0, help="Powered time of the transfer."),
    Param("C", "C", "Exhaust velocity", "km/s", 40.0, minimum=0.0, min_exclusive=True,
          maximum=1000.0, help="Thruster exhaust velocity."),
    Param("d", "d", "Efficiency param.", "km/s", 20.0,
          minimum=EFFICIENCY_PARAMETER_KM_S.minimum, maximum=EFFICIENCY_PARAMETER_KM_S.maximum,
          help="η = 1/(1 + (d/C)²), enters the zero-payload limit."),
    Param("alpha_w", "α_w", "Powerplant α_w", "kg/kW", 15.0,
          minimum=SPECIFIC_MASS_KG_PER_KW.minimum, maximum=SPECIFIC_MASS_KG_PER_KW.maximum,
          optional=True,
          help="For the least thrusting time at zero payload (blank: skip)."),
)



SOURCE = ("μ₁ = exp[-(V_p/C)|ρ₀^-½ - ρ₁^-½|] (Eq. 10), J = C²(1-μ₁)²/(0.0864 T μ₁) "
          "(Eq. 11). Zero payload: J T constant (Eq. 12), α_w,max/T = 2000/(J T (1 + "
          "2d/√(0.0864 J T))) (Eq. 13), with J at this C and T as the reference.")

COLUMNS = (("value", "Value"),)
QUANTITIES = (
    Heading("Transfer (tangential steering)"),
    Quantity("mu_1", "μ₁", "Mass fraction"),
    Quantity("J", "J", "Trajectory characteristic", "m²/s³"),
    Quantity("JT", "J·T", "J T (constant, Eq. 12)", "m²/s²"),
    Quantity("delta_v", "ΔV", "Velocity increment", "km/s"),
    Quantity("a_0", "a₀", "Initial thrust acc.", "m/s²"),
    Heading("Zero-payload limit (Eq. 13)"),
    Quantity("alpha_w_per_T", "α_w/T", "Limit α_w per day", "kg/kW/day"),
    Quantity("alpha_w_max", "α_w,max", "Largest α_w at this T", "kg/kW"),
    Quantity("T_min", "T_min", "Least time for this α_w", "days"),
    Quantity("payload_possible", "", "Payload possible (α_w, T)?"),
)


def compute(values: dict[str, Any]) -> CalcResult:
    """The results for valid ``values`` (by parameter key), with the plot data."""
    tr = orbit_transfer(values["planet"], values["rho_0"], values["rho_1"], values["T"],
                        values["C"])
    cells: dict[str, Any] = {
        "mu_1": tr.mu_1, "J": tr.J, "JT": tr.J * values["T"], "delta_v": tr.delta_v,
        "a_0": tr.a_0,
    }
    notes = [] if tr.feasible else [tr.reason]
    if tr.feasible and tr.J > 0:
        zp = zero_payload_limit(tr.J, values["T"], values["d"], alpha_w=values["alpha_w"],
                                T=values["T"])
        cells.update({"alpha_w_per_T": zp.alpha_w_per_T, "alpha_w_max": zp.alpha_w_max,
                      "T_min": zp.T_min})
        if values["alpha_w"] is not None:
            cells["payload_possible"] = bool(values["alpha_w"] < zp.alpha_w_max)
            if values["alpha_w"] >= zp.alpha_w_max:
                notes.append(f"α_w = {values['alpha_w']:g} kg/kW is beyond α_w,max at "
                             f"T = {values['T']:g} d: no payload; T ≥ "
                             f"{zp.T_min:.4g} d is needed.")
        if not zp.feasible:
            notes.append(zp.reason)
    elif tr.feasible:
        notes.append("ρ₀ = ρ₁: no transfer, no limit.")
    plot = None
    if "alpha_w_per_T" in cells and np.isfinite(cells["alpha_w_per_T"]):
        t_end = 2.0 * max(values["T"], cells["T_min"] if np.isfinite(cells["T_min"]) else 0)
        grid = np.linspace(0.0, t_end, 101)
        limit = zero_payload_limit(tr.J, values["T"], values["d"], T=grid[1:]).alpha_w_max
        aw = values["alpha_w"] if values["alpha_w"] is not None else cells["alpha_w_max"]
        plot = {"x": grid[1:], "series": {"α_w,max (zero payload)": limit},
                "point": (values["T"], aw), "xlabel": "thrusting time T [days]",
                "title": "Largest powerplant specific mass α_w,max [kg/kW] against T"}
    return CalcResult(cells=cells, notes=notes, plot=plot)
