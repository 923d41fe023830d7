"""Capture-guidance calculator (Auelmann & Lane, Section 4.2-4.3): the terminal steering law
(4-14) with its constraint (4-10) flown from the capture conditions (ρc, φc) to the circular
orbit, beside pure negative-tangential thrust from the same point; the capture path plotted.

The integrations run in a worker thread.
"""

from __future__ import annotations

from typing import Any

from lowthrust_tui.engine import CAPTURE_GAINS, capture_guidance, capture_trajectory

from .calculators import CalcResult, CalculatorScreen, Heading, Param, Quantity

__all__ = ["SCREEN_INFO", "CaptureScreen", "PLOT_CHOICES"]

SCREEN_INFO = {
    "name": "capture",
    "title": "Capture guidance",
    "key": "shift+f12",
    "help": "Guided low-thrust capture from zero energy at (ρc, φc) into the circular orbit "
            "with the steering law 4-14 (gain K1, constraint 4-10), beside pure "
            "negative-tangential thrust; ατ, time, final eccentricity; the path plotted.",
}

PLOT_CHOICES = {
    "path": ("path x–y", "x", "y", "x [r]", "y [r]"),
    "rho": ("radius ρ(τ)", "tau", "rho", "τ [1/n]", "ρ [r]"),
    "eh": ("E–h trace", "momentum", "energy", "h = ρ v sin φ", "E"),
}

_COLUMNS = (("guided", "Guided"), ("tangential", "Tangential"))


class CaptureScreen(CalculatorScreen):
    """Capture with the guidance law beside negative-tangential thrust."""

    NAME = "capture"
    TITLE_TEXT = "Capture guidance (Auelmann & Lane, Eqs. 4-9 ... 4-14)"
    SOURCE = ("Normalised on the final circular orbit r: ρ = r_c/r, speeds in its circular "
              "speed, τ = t n. Steering β = π + K(E)(π/2 - φ), β held in [π/2, 3π/2] (4-10); "
              "'Tangential' is K1 = 0 (β = π) from the same point.")
    SLOW = True
    PLOT = True
    COLUMNS = _COLUMNS
    COLUMN_WIDTH = 11
    LABEL_WIDTH = 24
    UNIT_WIDTH = 6
    QUANTITIES = (
        Heading("From capture (E = 0) to the circular orbit (E = -1/2)"),
        Quantity("char_velocity", "ατ", "Characteristic velocity", "V_c"),
        Quantity("tau", "τ", "Time", "1/n"),
        Quantity("eccentricity", "e", "Final eccentricity"),
        Quantity("rho_final", "ρ_f", "Final radius", "r"),
        Quantity("rho_min", "ρ_min", "Lowest radius on the way", "r"),
        Quantity("feasible", "", "Converged"),
    )
    PARAMS = (
        Param("alpha", "α", "Thrust acceleration", "", 0.01, minimum=1e-4, maximum=10.0,
              help="Thrust acceleration over the gravity of the final circular orbit."),
        Param("rho_c", "ρc", "Capture radius", "r", 8.78, minimum=0.0, min_exclusive=True,
              maximum=1e4, help="Radius where the vehicle is captured (zero energy)."),
        Param("phi_c_deg", "φc", "Capture heading", "deg", 128.9, minimum=0.0, maximum=360.0,
              help="Velocity heading from the outward radial at capture (above 180: "
                   "retrograde, the mirror image)."),
        Param("K1", "K1", "Gain", "", 30.0, minimum=0.0, maximum=1e4,
              help="Gain coefficient of the steering law; 0 is negative-tangential thrust."),
        Param("gain", "", "Gain law", choices=tuple((g, g) for g in CAPTURE_GAINS),
              default="linear", help="K(E): constant (4-9), sqrt (4-11), linear (4-12, "
                                     "4-14) or quadratic (4-13)."),
        Param("plot_y", "", "Plot", choices=tuple((k, v[0]) for k, v in PLOT_CHOICES.items()),
              default="path", help="The capture path, radius against time or the E–h trace."),
    )

    def compute(self, values: dict[str, Any]) -> CalcResult:
        point = (values["alpha"], values["rho_c"], values["phi_c_deg"])
        guided = capture_guidance(*point, values["K1"], values["gain"])
        tangential = capture_guidance(*point, 0.0, "linear")
        cells: dict[str, Any] = {}
        notes = []
        for column, res in (("guided", guided), ("tangential", tangential)):
            for key in ("char_velocity", "tau", "eccentricity", "rho_final", "rho_min",
                        "feasible"):
                cells[f"{column}-{key}"] = getattr(res, key)
            if not res.feasible:
                notes.append(f"{column.capitalize()}: {res.reason}")
        label, xf, yf, xl, yl = PLOT_CHOICES[values["plot_y"]]
        series, xs = {}, {}
        for name, K1, gain in (("guided", values["K1"], values["gain"]),
                               ("tangential", 0.0, "linear")):
            trace = capture_trajectory(*point, K1, gain, n_points=1500)
            series[name] = getattr(trace, yf)
            xs[name] = getattr(trace, xf)
        plot = {"x": None, "xs": xs, "series": series, "xlabel": xl, "ylabel": yl,
                "title": f"Capture: {label}"}
        return CalcResult(cells=cells, notes=notes, plot=plot)
