"""Transition region (Auelmann & Lane, Section 5): an arrival at a planet integrated through
the Sun-planet transition region in the rotating frame (Eqs. 5-1, 5-2).

Thrust along the planet's motion, then against the velocity from η_g, then the capture
guidance law (K₁) down to the circular orbit where thrust/gravity = α_f. α is the thrust over
the Sun's gravity at the planet, τ_a the approach time to a massless planet [1/n]. The
results: the capture state and characteristic velocity beside the two-body capture's; the
plots: the path about the planet [r_i] or the Jacobi energy H along it (Fig. 5-1). Up to
two seconds: the app runs it as a job.

Units: τ = n t (n the planet's mean motion), lengths in r_i (its distance from the Sun) or
km, H in n² r_i².
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lowthrust_tui.calculators.base import CalcResult, Heading, Param, Quantity, planet_choices
from lowthrust_tui.engine.ranges import CAPTURE_GAIN_K1

__all__ = ["COLUMNS", "PARAMS", "PLOTS", "QUANTITIES", "SOURCE", "compute"]

#: what the plot shows: key -> its label
PLOTS = {"path": "path, rotating frame", "energy": "Jacobi energy (Eq. 5-2)"}

PARAMS = (  # defaults: the engine's, the report's case
    Param("planet", "", "Planet", choices=planet_choices(), default="mars",
          help="Planet arrived at (its mass ratio and distance from the Sun)."),
    Param("alpha", "α", "Thrust/Sun gravity", "f/g☉", 0.225, 0.0, 10.0,
          min_exclusive=True, help="Thrust acceleration over the Sun's gravity at the "
                                   "planet's distance."),
    Param("K1", "K₁", "Guidance gain", "", 30.0, CAPTURE_GAIN_K1.minimum,
          CAPTURE_GAIN_K1.maximum, help="Gain of the capture guidance law (4-14)."),
    Param("eta_guidance", "η_g", "Guidance start", "r_i", 0.012, 0.0, 1.0,
          min_exclusive=True, help="Distance from the planet where thrust turns against "
                                   "the velocity."),
    Param("tau_approach", "τ_a", "Approach time", "1/n", 0.6, 0.0, 10.0,
          min_exclusive=True, help="Approach time to a massless planet."),
    Param("alpha_final", "α_f", "Final thrust/grav.", "f/g", 0.01, 0.0, 1.0,
          min_exclusive=True, max_exclusive=True,
          help="Thrust over the planet's gravity on the final circular orbit."),
    Param("plot_y", "", "Plot", choices=(("path", "path"), ("energy", "energy H")),
          default="path",
          help="The path about the planet, or the Jacobi energy along it."),
)

SOURCE = ("Auelmann & Lane, Sec. 5: rotating Sun-planet frame (Eqs. 5-1, 5-2), thrust along "
          "the planet's motion, against the velocity from η_g, then the capture law (K₁) to "
          "the circular orbit where f/g = α_f. τ = n t; r_i the planet's distance.")

COLUMNS = (("value", "Value"),)

QUANTITIES = (
    Heading("Capture"),
    Quantity("tau_guidance", "τ_g", "Guidance starts", "1/n"),
    Quantity("tau_capture", "τ_c", "Capture (zero energy)", "1/n"),
    Quantity("tau_massless_arrival", "τ_m", "Massless-planet arrival", "1/n"),
    Quantity("rho_capture_km", "ρ_c", "Capture distance", "km"),
    Quantity("rho_capture", "ρ_c/r_i", "Capture distance / r_i", ""),
    Quantity("rho_equal_accel", "ρ_=", "Thrust = gravity at", "r_i"),
    Quantity("phi_capture_deg", "φ_c", "Heading at capture", "deg"),
    Quantity("tide_ratio_at_capture", "", "Tide / gravity at capture", ""),
    Quantity("H_guidance", "H_g", "Jacobi energy, guidance", "n²r_i²"),
    Quantity("H_capture", "H_c", "Jacobi energy, capture", "n²r_i²"),
    Heading("Into the circular orbit"),
    Quantity("capture_char_velocity", "ατ", "Capture char. velocity", "V_f"),
    Quantity("capture_char_velocity_two_body", "ατ₂", "Two-body capture", "V_f"),
    Quantity("rho_final_km", "ρ_f", "Final orbit radius", "km"),
    Quantity("final_eccentricity", "e", "Final eccentricity", ""),
    Quantity("tau_end", "τ_end", "End", "1/n"),
    Heading("The planet"),
    Quantity("mass_ratio", "m", "Mass ratio to the Sun", ""),
    Quantity("r_i_km", "r_i", "Distance from the Sun", "km"),
)

_INPUTS = ("alpha", "K1", "eta_guidance", "tau_approach", "alpha_final")


def compute(values: dict[str, Any]) -> CalcResult:
    """The transition arrival for valid ``values`` (0.5-2 s), with its path or energy."""
    from lowthrust_tui.engine.transition import transition_arrival

    try:
        res = transition_arrival(values["planet"], **{k: values[k] for k in _INPUTS})
    except (ValueError, ArithmeticError) as exc:  # an answer, not a traceback
        return CalcResult(cells={}, notes=[f"Refused: {exc}"])
    cells = {q.key: getattr(res, q.key) for q in QUANTITIES if isinstance(q, Quantity)}
    notes = [] if res.converged else [f"Stopped: {res.reason}"]
    if not math.isfinite(res.tau_capture):
        notes.append("No capture: the arrival never reached zero energy.")
    plot = _path(res) if values["plot_y"] == "path" else _energy(res)
    return CalcResult(cells=cells, notes=notes, plot=plot)


_PHASES = ("approach ψ*=90°", "guidance β=180°", "capture law")


def _path(res) -> dict[str, Any]:
    """The path about the planet in the rotating frame [r_i], its phases apart."""
    phase = np.asarray(res.phase)
    xs, series = {}, {}
    for code, label in enumerate(_PHASES):
        part = phase == code
        if part.any():
            xs[label], series[label] = res.xi[part], res.eta[part]
    xs["massless planet"], series["massless planet"] = res.xi_massless, res.eta_massless
    xs["3n²x = μ/ρ²"], series["3n²x = μ/ρ²"] = res.locus_xi, res.locus_eta
    marks = [(0.0, 0.0, res.planet, "◉")]
    if np.size(res.state_capture):
        marks.append((float(res.state_capture[0]), float(res.state_capture[1]), "capture",
                      "×"))
    return {"x": None, "xs": xs, "series": series, "marks": marks, "equal": True,
            "xlabel": "ξ = x/r_i (from the Sun →)", "ylabel": "η [r_i]",
            "title": PLOTS["path"]}


def _energy(res) -> dict[str, Any]:
    """The Jacobi energy H along the arrival [n² r_i²], its phases apart."""
    phase = np.asarray(res.phase)
    xs, series = {}, {}
    for code, label in enumerate(_PHASES):
        part = phase == code
        if part.any():
            xs[label], series[label] = res.tau[part], res.H[part]
    marks = [(res.tau_guidance, res.H_guidance, "guidance", "○"),
             (res.tau_capture, res.H_capture, "capture", "×")]
    return {"x": None, "xs": xs, "series": series, "marks": marks, "xlabel": "τ = n t",
            "ylabel": "H [n² r_i²]", "title": PLOTS["energy"]}
