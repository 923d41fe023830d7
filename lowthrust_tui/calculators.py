"""The calculators' inputs and result rows, Textual-free.

Each calculator (spirals, orbit transfer, offsets, approach, escape, capture) declares its
inputs as a tuple of :class:`Param` here: key, symbol, label, unit, default, allowed range or
choices, help. The app's calculator forms
(:mod:`lowthrust_tui.app.screens.calculators`) and the CLI's calculator commands
(:mod:`lowthrust_tui.commands`) both read these tables, so a range or a help line is written
once. :class:`Quantity` and :class:`Heading` describe result rows, :class:`CalcResult` what a
calculator's ``compute`` returns. No physics and no Textual here.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from lowthrust_tui.engine import (
    MELBOURNE_P,
    MELBOURNE_P_MATCHED,
    PLANETS,
    STEERING_ZETA,
)
from lowthrust_tui.schema import FIELDS_BY_PATH, NumberRange

__all__ = [
    "APPROACH_DIMENSIONAL_PARAMS",
    "APPROACH_PARAMS",
    "CAPTURE_PARAMS",
    "CAPTURE_PLOTS",
    "CalcResult",
    "ESCAPE_PARAMS",
    "ESCAPE_PLOTS",
    "Heading",
    "OFFSETS_PARAMS",
    "ORBIT_TRANSFER_PARAMS",
    "Param",
    "Quantity",
    "SPIRAL_PARAMS",
    "params_by_key",
]


@dataclass(frozen=True)
class Param:
    """One input of a calculator.

    ``choices`` (value, label) pairs make a choice; otherwise a number in the inclusive (or
    exclusive) range ``minimum``..``maximum``; ``optional`` allows a blank (the value is
    then None).
    """

    key: str
    symbol: str
    label: str
    unit: str = ""
    default: Any = None
    minimum: float | None = None
    maximum: float | None = None
    min_exclusive: bool = False
    max_exclusive: bool = False
    choices: tuple[tuple[str, Any], ...] = ()
    optional: bool = False
    help: str = ""

    @property
    def is_choice(self) -> bool:
        return bool(self.choices)

    @property
    def number_range(self) -> NumberRange:
        """The allowed numbers: the schema's rule, shared with the mission form."""
        return NumberRange(self.minimum, self.maximum, self.min_exclusive, self.max_exclusive)

    def range_text(self) -> str:
        """The allowed values in words, e.g. ``0 < value <= 500``."""
        text = self.number_range.text()
        text = "any number" if text == "a number" else text
        return text + (" (or blank)" if self.optional else "")

    def parse(self, text: str) -> float | None:
        """The number typed (None for an allowed blank); ValueError if it is refused."""
        if not text.strip():
            if self.optional:
                return None
            raise ValueError("a value is needed")
        try:
            return self.number_range.parse(text)
        except ValueError as exc:
            if str(exc).startswith("out of range"):
                raise ValueError(f"out of range: allowed {self.range_text()}") from None
            raise

    def default_text(self) -> str:
        return "" if self.default is None else f"{self.default:g}"

    @classmethod
    def from_field(cls, path: str, labels: dict[str, str] | None = None) -> Param:
        """The input for a mission-file field (``schema.CALCULATOR_FIELDS``): the schema
        stays the one source of its range, default and help; ``labels`` name choices."""
        f = FIELDS_BY_PATH[path]
        labels = labels or {}
        return cls(f.key, f.symbol, f.label, f.unit, f.default, f.minimum, f.maximum,
                   f.min_exclusive, f.max_exclusive,
                   tuple((c, labels.get(c, c)) for c in f.choices),
                   optional=not f.required and f.default is None, help=f.help)


@dataclass(frozen=True)
class Quantity:
    """One result row: ``key`` (part of the cell id), symbol, name, unit."""

    key: str
    symbol: str
    label: str
    unit: str = ""
    digits: int = 5


@dataclass(frozen=True)
class Heading:
    """A heading row in the results table."""

    text: str


@dataclass
class CalcResult:
    """What a calculator's ``compute`` returns: cell values keyed ``quantity`` or
    ``column-quantity``, notes (infeasibility reasons, warnings) and the plot data."""

    cells: dict[str, Any]
    notes: list[str] = field(default_factory=list)
    plot: dict[str, Any] | None = None


def params_by_key(params: tuple[Param, ...]) -> dict[str, Param]:
    """A parameter table keyed by ``Param.key``."""
    return {p.key: p for p in params}


_PLANET_CHOICES = tuple((key.casefold(), key) for key in PLANETS if key != "Sun")

# ---------------------------------------------------------------------------- spirals
SPIRAL_PARAMS = (
    Param("planet", "", "Planet", choices=_PLANET_CHOICES, default="earth",
          help="Planet the spiral leaves (or is captured at); constants from the planet "
               "table."),
    Param("r_p", "r_p", "Parking radius", "radii", 1.05, minimum=1.0, maximum=1000.0,
          help="Circular parking-orbit radius."),
    Param("T", "T", "Thrusting time", "days", 30.0, minimum=0.0, min_exclusive=True,
          maximum=20000.0, help="Powered time of the spiral phase."),
    Param("C", "C", "Exhaust velocity", "km/s", 50.0, minimum=0.0, min_exclusive=True,
          maximum=1000.0, help="Thruster exhaust velocity."),
    Param("d", "d", "Efficiency param.", "km/s", 20.0, minimum=0.0, maximum=500.0,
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

# ---------------------------------------------------------------------------- orbit transfer
ORBIT_TRANSFER_PARAMS = (
    Param("planet", "", "Planet", choices=_PLANET_CHOICES, default="earth",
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
    Param("d", "d", "Efficiency param.", "km/s", 20.0, minimum=0.0, maximum=500.0,
          help="η = 1/(1 + (d/C)²), enters the zero-payload limit."),
    Param("alpha_w", "α_w", "Powerplant α_w", "kg/kW", 15.0, minimum=0.0,
          min_exclusive=True, maximum=1000.0, optional=True,
          help="For the least thrusting time at zero payload (blank: skip)."),
)

# ---------------------------------------------------------------------------- offsets
OFFSETS_PARAMS = (
    Param("planet", "", "Planet", choices=_PLANET_CHOICES, default="earth",
          help="Gravitational parameter μ from the planet table."),
    Param("v_inf", "V∞", "Hyperbolic excess", "km/s", 1.0, minimum=0.0, maximum=100.0,
          help="Initial hyperbolic excess speed V∞0 (after a high-thrust burn)."),
    Param("accel", "f", "Thrust acceleration", "m/s²", 1e-3, minimum=0.0,
          min_exclusive=True, maximum=100.0,
          help="Thrust acceleration F/m (departure: F/m₀; capture: F/m at arrival)."),
    Param("C", "C", "Exhaust velocity", "km/s", 50.0, minimum=0.0, min_exclusive=True,
          maximum=1000.0, help="For the mass fractions μ₁D, μ₁C."),
)

# ---------------------------------------------------------------------------- approach
_PLANET_LABELS = dict(_PLANET_CHOICES)

APPROACH_PARAMS = (  # all but the plot choice are mission-file fields ([approach])
    Param.from_field("approach.E1"),
    Param.from_field("approach.Rp1"),
    Param.from_field("approach.R"),
    Param("plot_x", "", "Plot against", choices=(("R", "range R"), ("alpha_2", "angle α₂")),
          default="R", help="Impulse against the correction range R (every direction) "
                            "or against the corrected angle α₂ (Fig. 2)."),
    Param.from_field("approach.planet", _PLANET_LABELS),
    Param.from_field("approach.r_p2"),
)

#: the approach command's dimensional inputs (``lowthrust approach``), beside the
#: calculator's normalised E1, Rp1, R: the same Param rule, one range each
APPROACH_DIMENSIONAL_PARAMS = (
    # Phobos (7e-4 km^3/s^2) divided by 7 to the Sun (1.327e11) times 7.5
    Param("mu_km3_s2", "μ", "Gravitational parameter", "km³/s²", minimum=1e-4, maximum=1e12,
          help="gravitational parameter [km^3/s^2]"),
    # a 1-km asteroid to the Sun (696,000 km)
    Param("radius_km", "r_planet", "Planet radius", "km", minimum=1.0, maximum=1e6,
          help="planet radius [km] (with --mu-km3-s2)"),
    Param("perigee_altitude_km", "h_p₂", "Target perigee altitude", "km", minimum=0.0,
          maximum=1e9, help="target perigee altitude [km]"),
    Param("perigee_radius_km", "r_p₂", "Target perigee radius", "km", minimum=1.0,
          maximum=1e9, help="target perigee radius [km]"),
    # checked in km/s after the unit conversion (VINF_KM_S_RANGE)
    Param("v_inf", "V∞", "Hyperbolic excess speed", "", minimum=0.0,
          help="hyperbolic excess speed [--speed-unit]"),
    Param("initial_perigee_altitude_km", "h_p₁", "Initial perigee altitude", "km",
          minimum=0.0, maximum=1e9, help="perigee altitude of the initial trajectory [km]"),
    # 0: a collision course
    Param("initial_perigee_radius_km", "r_p₁", "Initial perigee radius", "km", minimum=0.0,
          maximum=1e9, help="perigee radius of the initial trajectory [km]"),
    # beyond any planet's sphere of influence (Jupiter's: 4.8e7 km) by a factor of 20
    Param("range_km", "r", "Correction range", "km", minimum=1.0, maximum=1e9,
          help="distance from the planet's centre where the impulse is applied [km]"),
    Param("R_entry", "R_e", "Entry radius", "÷ r_p₂", maximum=1e4,  # >= 1: _entry says why
          help="entry radius / target perigee (>= 1)"),
    Param("entry_altitude_km", "h_e", "Entry altitude", "km", minimum=0.0, maximum=1e4,
          help="altitude of the top of the atmosphere [km] (dimensional inputs)"),
)

# ---------------------------------------------------------------------------- escape
#: what the escape plot shows: key -> (label, x field, y field, x label, y label)
ESCAPE_PLOTS = {
    "rho": ("radius ρ(τ)", "tau", "rho", "τ [1/n₀]", "ρ [r₀]"),
    "energy": ("energy E(τ)", "tau", "energy", "τ [1/n₀]", "E"),
    "eh": ("E–h trace", "momentum", "energy", "h = ρ v sin φ", "E"),
    "path": ("path x–y", "x", "y", "x [r₀]", "y [r₀]"),
}

ESCAPE_PARAMS = (  # all but the plot choice are mission-file fields ([escape_spiral])
    Param.from_field("escape_spiral.alpha"),
    Param.from_field("escape_spiral.steering", {"circumferential": "circumf.",
                                                "fixed-angle": "fixed angle"}),
    Param.from_field("escape_spiral.psi_deg"),
    Param("plot_y", "", "Plot", choices=tuple((k, v[0]) for k, v in ESCAPE_PLOTS.items()),
          default="rho", help="Radius or energy against time, the E–h trace, or the "
                              "spiral's path."),
)

# ---------------------------------------------------------------------------- capture
#: what the capture plot shows: key -> (label, x field, y field, x label, y label)
CAPTURE_PLOTS = {
    "path": ("path x–y", "x", "y", "x [r]", "y [r]"),
    "rho": ("radius ρ(τ)", "tau", "rho", "τ [1/n]", "ρ [r]"),
    "eh": ("E–h trace", "momentum", "energy", "h = ρ v sin φ", "E"),
}

CAPTURE_PARAMS = (  # all but the plot choice are mission-file fields ([capture_guidance])
    *(Param.from_field(f"capture_guidance.{key}")
      for key in ("alpha", "rho_c", "phi_c_deg", "K1", "gain")),
    Param("plot_y", "", "Plot", choices=tuple((k, v[0]) for k, v in CAPTURE_PLOTS.items()),
          default="path", help="The capture path, radius against time or the E–h trace."),
)
