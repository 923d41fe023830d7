"""Orbit-transfer calculator: tangential spiral between circular orbits with the
zero-payload limit (Section IV, Eqs. 10-13)."""

from __future__ import annotations

from typing import Any

import numpy as np

from lowthrust_tui.calculators import ORBIT_TRANSFER_PARAMS, CalcResult, Heading, Quantity
from lowthrust_tui.engine import orbit_transfer, zero_payload_limit

from .base import CalculatorScreen

__all__ = ["OrbitTransferScreen"]




class OrbitTransferScreen(CalculatorScreen):
    """Orbit raising/lowering: μ₁, J, ΔV, a₀; T_min for α_w and α_w,max for T at zero payload."""

    NAME = "orbit-transfer"
    TITLE_TEXT = "Orbit transfer and the zero-payload limit (Sec. IV, Eqs. 10-13)"
    SHORT_TITLES = ("Orbit transfer (Sec. IV, Eqs. 10-13)", "Orbit transfer")
    SOURCE = ("μ₁ = exp[-(V_p/C)|ρ₀^-½ - ρ₁^-½|] (Eq. 10), J = C²(1-μ₁)²/(0.0864 T μ₁) "
              "(Eq. 11). Zero payload: J T constant (Eq. 12), α_w,max/T = 2000/(J T (1 + "
              "2d/√(0.0864 J T))) (Eq. 13), with J at this C and T as the reference.")
    PLOT = True
    LABEL_WIDTH = 26
    COLUMN_WIDTH = 12
    UNIT_WIDTH = 12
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
    PARAMS = ORBIT_TRANSFER_PARAMS

    def compute(self, values: dict[str, Any]) -> CalcResult:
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
