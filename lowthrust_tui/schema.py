"""The mission schema: one description of every mission-file field.

The TOML validator, the app's form labels, units, validators and help, the CLI help and the
docs are all generated from :data:`FIELDS`. A new input is one entry here.

Keys are dotted paths ``section.key``; the app's widget id for a field is its path with the
dot replaced by a hyphen (``powerplant-specific_mass_kg_per_kw``).
"""

from __future__ import annotations

import csv
import difflib
import functools
import math
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .engine import ranges
from .errors import FieldError
from .quantities import (
    SECTION_TITLES,  # noqa: F401 (the sections' titles live there)
    format_value,
)

# Choices come from the engine's tables, read from its data files without importing the
# engine (numpy and the solvers are not needed to show a form: the app starts without them);
# tests/test_schema.py checks they are the engine's own.
_DATA = Path(__file__).with_name("engine") / "data"


@functools.cache
def _data_toml(name: str) -> dict:
    return tomllib.loads((_DATA / name).read_text("utf-8"))


@functools.cache
def heliocentric_fits() -> dict:
    """Table IV-1's targets by kind: {"rendezvous"|"flyby": {target: parameters}}."""
    data = _data_toml("table_iv1.toml")
    return {kind: data[kind] for kind in ("rendezvous", "flyby")}


def _planet_names() -> list[str]:
    lines = (_DATA / "planets.csv").read_text("utf-8").splitlines()
    return [row["name"] for row in csv.DictReader(ln for ln in lines if not ln.startswith("#"))]


def _thruster_mass_models() -> tuple[str, ...]:
    data = _data_toml("thruster_mass.toml")
    named = [*data["exponential"], *data["damped-cosine"]]
    return ("none", *named, *(f"{name}-polynomial" for name in data["polynomial-nodes"]))


def _small_bodies() -> tuple[str, ...]:
    """The built-in small bodies' keys (engine/data/small_bodies.toml), read as data."""
    return tuple(_data_toml("small_bodies.toml"))


HELIOCENTRIC_TARGETS = tuple(dict.fromkeys(
    target for kind in heliocentric_fits().values() for target in kind))  # Table IV-1
#: mission targets: every body of the planet table but the Sun, or "orbit" (a circular
#: heliocentric orbit of radius mission.target_radius_au); dated missions also reach the
#: built-in small bodies and "elements" (the orbit of [target_elements])
PLANET_TARGETS = tuple(name.casefold() for name in _planet_names() if name != "Sun")
SMALL_BODY_TARGETS = _small_bodies()
#: targets of dated missions only (a launch date needed: docs/dated.md)
DATED_TARGETS = SMALL_BODY_TARGETS + ("elements",)
#: the sizing form's list of targets ("elements", whose orbit only a file's
#: [target_elements] gives, is listed when the mission has it: ``Field.extra_choices``)
TARGETS = PLANET_TARGETS + ("orbit",) + SMALL_BODY_TARGETS
#: the span of JPL's approximate planet positions (dates of dated missions)
DATE_RANGE = ("1800-01-01", "2050-12-31")
HELIOCENTRIC_SOURCES = ("auto", "table", "computed")
SPIRAL_PLANETS = tuple(k for k, v in _data_toml("table_iv3.toml").items()
                       if isinstance(v, dict))  # Table IV-3
THRUSTER_MASS_MODELS = _thruster_mass_models()  # Tables III-1, III-3
#: [thruster] model: the handbook's ideal thruster, the library's real ones
#: (engine/data/electric_thrusters.toml), or the file's own curve
THRUSTER_MODELS = ("ideal", *_data_toml("electric_thrusters.toml"), "custom")


@functools.cache
def _planet_labels() -> dict[str, str]:
    return {name.casefold(): name for name in _planet_names()}


def choice_label(choice: str) -> str:
    """A choice as the app shows it: planet and small-body names as names (``saturn`` ->
    ``Saturn``, ``67p`` -> ``67P/Churyumov-Gerasimenko``), the others as written; the file
    keeps the value (``saturn``).

    >>> choice_label("saturn"), choice_label("flyby"), choice_label("vesta")
    ('Saturn', 'flyby', 'Vesta')
    """
    key = str(choice).casefold()
    small = _data_toml("small_bodies.toml").get(key)
    if small is not None:
        return small["name"]
    return _planet_labels().get(key, str(choice))


#: ASCII decimal notation: optional sign, digits with an optional point, optional exponent
#: (and the words inf, infinity, nan, which the callers refuse as not finite, saying so)
_NUMBER_SYNTAX = re.compile(r"[+-]?(?:(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
                            r"|(?i:inf|infinity|nan))")


def parse_number(text: str) -> float:
    """A number from its text in ASCII decimal notation (``12``, ``-2.5e3``, ``.5``, ``3.``;
    spaces around it allowed), the one parser of every typed number (the schema's fields,
    the calculators and every command); ValueError("must be a number") for anything else.

    Python's ``float()`` also takes ``1_000`` and the digits of other scripts (``١٢``,
    ``１２``): a calculator should not guess what those meant. ``inf``, ``nan`` and a number
    too large for a float (``1e999``) are returned as they read, for the caller to refuse as
    not finite.

    >>> parse_number(" 1.5e3 "), parse_number(".5")
    (1500.0, 0.5)
    >>> parse_number("1_000")
    Traceback (most recent call last):
    ...
    ValueError: must be a number
    """
    stripped = str(text).strip(" \t\r\n")
    if not _NUMBER_SYNTAX.fullmatch(stripped):
        raise ValueError("must be a number")
    return float(stripped)


class OutOfRange(ValueError):
    """A number outside its :class:`NumberRange` (the message names the range)."""


@dataclass(frozen=True)
class NumberRange:
    """An inclusive (or exclusive) range of numbers; the one rule for every numeric input."""

    minimum: float | None = None
    maximum: float | None = None
    min_exclusive: bool = False
    max_exclusive: bool = False

    def text(self) -> str:
        """The range in words, e.g. ``0 < value <= 500`` (``a number`` when unbounded)."""
        parts = []
        if self.minimum is not None:
            low = format_value(self.minimum, "g")
            parts.append(f"{low} {'<' if self.min_exclusive else '<='} ")
        parts.append("value")
        if self.maximum is not None:
            high = format_value(self.maximum, "g")
            parts.append(f" {'<' if self.max_exclusive else '<='} {high}")
        return "".join(parts) if len(parts) > 1 else "a number"

    def parse(self, value: Any) -> float:
        """A finite number in the range, from a number or its text; ValueError says why not."""
        if isinstance(value, bool):
            raise ValueError("must be a number")
        if isinstance(value, str):
            value = parse_number(value)
        if not isinstance(value, int | float):
            raise ValueError("must be a number")
        number = float(value)
        if not math.isfinite(number):
            raise ValueError("must be a finite number")
        low_bad = self.minimum is not None and (
            number < self.minimum or (self.min_exclusive and number == self.minimum))
        high_bad = self.maximum is not None and (
            number > self.maximum or (self.max_exclusive and number == self.maximum))
        if low_bad or high_bad:
            raise OutOfRange(f"out of range: allowed {self.text()}")
        return number


#: The heliocentric trip time T_H a request may ask for [days] (the engine's one range,
#: ``engine.ranges.TRIP_TIME_DAYS``; the mission's duration has its own field).
TRIP_TIME_RANGE = NumberRange(ranges.TRIP_TIME_DAYS.minimum, ranges.TRIP_TIME_DAYS.maximum)


@dataclass(frozen=True)
class Field:
    """One mission-file input.

    ``kind`` is ``"float"``, ``"floats"`` (a list of numbers, e.g. a tabulated curve; typed as
    comma-separated numbers), ``"str"``, ``"choice"``, ``"date"`` (an ISO date, TDB, within
    :data:`DATE_RANGE`) or ``"dates"`` (two dates, first to last; typed comma-separated).
    Numeric ranges (for ``floats``: of every element) are inclusive unless
    ``min_exclusive``/``max_exclusive``. ``default is None`` with ``required=False`` means the
    field is optional and, when absent, switches something off (e.g. a system variation).
    """

    section: str
    key: str
    label: str
    kind: str = "float"
    symbol: str = ""
    unit: str = ""
    default: Any = None
    required: bool = False
    minimum: float | None = None
    maximum: float | None = None
    min_exclusive: bool = False
    max_exclusive: bool = False
    choices: tuple[str, ...] = ()
    #: further accepted choices, listed in the form only when the value is one of them
    #: (target 'elements': its orbit is in a file's [target_elements])
    extra_choices: tuple[str, ...] = ()
    help: str = ""
    reference: str = ""
    increasing: bool = False  # floats: values must increase

    @property
    def path(self) -> str:
        """Dotted key path, e.g. ``powerplant.specific_mass_kg_per_kw``."""
        return f"{self.section}.{self.key}"

    @property
    def widget_id(self) -> str:
        """The app's id for this field's input: ``section-key``."""
        return f"{self.section}-{self.key}"

    def range_text(self) -> str:
        """The allowed values in words, e.g. ``0 < value <= 500``."""
        if self.kind == "choice":
            return "one of " + ", ".join(repr(c) for c in self.choices + self.extra_choices)
        if self.kind == "floats":
            order = ", increasing" if self.increasing else ""
            return f"2 or more numbers, each {self._number_range()}{order}"
        if self.kind == "date":
            return f"a date YYYY-MM-DD, {DATE_RANGE[0]} to {DATE_RANGE[1]}"
        if self.kind == "dates":
            return f"two dates YYYY-MM-DD, first to last, {DATE_RANGE[0]} to {DATE_RANGE[1]}"
        if self.kind != "float":
            return "text"
        return self._number_range()

    @property
    def number_range(self) -> NumberRange:
        """The allowed numbers (of every element, for ``floats``)."""
        return NumberRange(self.minimum, self.maximum, self.min_exclusive, self.max_exclusive)

    def _number_range(self) -> str:
        return self.number_range.text()

    def validate(self, value: Any) -> Any:
        """The value converted to its type, or :class:`FieldError` saying why it is refused."""
        raw = value
        if self.kind == "choice":
            text = str(value).strip()
            lowered = {c.lower(): c for c in self.choices + self.extra_choices}
            if text.lower() in lowered:
                return lowered[text.lower()]
            hint = difflib.get_close_matches(text.lower(), list(lowered), n=1)
            extra = f" (did you mean {lowered[hint[0]]!r}?)" if hint else ""
            raise FieldError(self, value, f"must be {self.range_text()}{extra}")
        if self.kind == "str":
            if not isinstance(value, str):
                raise FieldError(self, value, "must be text")
            return value
        if self.kind == "floats":
            return self._validate_list(value)
        if self.kind == "date":
            return self._validate_date(value, value)
        if self.kind == "dates":
            return self._validate_dates(value)
        return self._validate_number(value, raw)

    def _validate_date(self, value: Any, raw: Any) -> str:
        """An ISO date string (from text or a TOML date) within DATE_RANGE."""
        import datetime as _dt

        if isinstance(value, _dt.date):
            value = value.isoformat()[:10]
        if not isinstance(value, str):
            raise FieldError(self, raw, f"must be {self.range_text()}")
        text = value.strip().strip('"').strip()
        try:
            day = _dt.date.fromisoformat(text)
        except ValueError:
            raise FieldError(self, raw, f"must be {self.range_text()}") from None
        if not DATE_RANGE[0] <= day.isoformat() <= DATE_RANGE[1]:
            raise FieldError(self, raw, f"out of range: allowed {DATE_RANGE[0]} to "
                             f"{DATE_RANGE[1]} (JPL's approximate planet positions)")
        return day.isoformat()

    def _validate_dates(self, value: Any) -> list[str]:
        items = value.replace(",", " ").split() if isinstance(value, str) else value
        if not isinstance(items, list | tuple) or len(items) != 2:
            raise FieldError(self, value, f"must be {self.range_text()}")
        days = [self._validate_date(item, value) for item in items]
        if days[1] < days[0]:
            raise FieldError(self, value, "the last date is before the first")
        return days

    def _validate_list(self, value: Any) -> list[float]:
        """A list of numbers from a list or a comma/space-separated text."""
        items = value.replace(",", " ").split() if isinstance(value, str) else value
        if not isinstance(items, list | tuple) or len(items) < 2:
            raise FieldError(self, value, f"must be {self.range_text()}")
        numbers = []
        for item in items:
            try:
                numbers.append(self._validate_number(item, item))
            except FieldError as exc:
                raise FieldError(self, value, f"{item!r}: {exc.message}") from None
        if self.increasing and any(b <= a for a, b in zip(numbers, numbers[1:])):
            raise FieldError(self, value, "values must increase")
        return numbers

    def _validate_number(self, value: Any, raw: Any) -> float:
        try:
            return self.number_range.parse(value)
        except ValueError as exc:
            raise FieldError(self, raw, str(exc),
                             out_of_range=isinstance(exc, OutOfRange)) from None


_FIT_HELP = "Own fit constants instead of the built-in table (as deck F668 takes them)"
_J_RANGE = ("; 0.001 to 100,000 m²/s³ (the printed Ĵ run from 0.2, a spiral from 8 Mercury "
            "radii, to 180, a Mercury rendezvous).")
_T_RANGE = "; 1 to 20,000 days, like the mission duration."
_M_RANGE = ("; -6 to -0.1 (negative: a longer trip needs less J; the printed fits have -0.67 "
            "to -2.9).")

FIELDS: tuple[Field, ...] = (
    # --- mission -----------------------------------------------------------------------
    Field("mission", "name", "Mission name", kind="str", default="Untitled mission",
          help="A label for the mission; printed on reports."),
    Field("mission", "kind", "Mission kind", kind="choice", default="interplanetary",
          choices=("interplanetary", "orbit-transfer"),
          help="interplanetary: departure, heliocentric transfer, arrival; orbit-transfer: "
               "spiral between two circular orbits of the departure planet.",
          reference="Sec. IV, V"),
    Field("mission", "duration_days", "Mission duration", symbol="T", unit="days",
          default=1000.0, required=True, minimum=1.0, maximum=20000.0,
          help="Total duration T = T_D + T_H + T_C (orbit transfer: the thrusting time). "
               "1 day (a short orbit raising) to 20,000 days (55 years, beyond any probe's "
               "design life).",
          reference="Sec. V Eq. 1"),
    Field("mission", "target", "Target", kind="choice", default="saturn",
          choices=TARGETS, extra_choices=("elements",),
          help="Destination of the heliocentric transfer: a planet, or 'orbit' (a circular "
               "orbit of radius target_radius_au). Table IV-1 covers Mercury, Jupiter, "
               "Saturn and Uranus (flyby); other targets are computed. Small bodies (Ceres "
               "... 9P/Tempel 1) and 'elements' ([target_elements]) need a launch date.",
          reference="Table IV-1; computed transfers; docs/dated.md"),
    Field("mission", "target_radius_au", "Target orbit radius", symbol="r_T", unit="AU",
          minimum=ranges.ORBIT_RADIUS_AU.minimum, maximum=ranges.ORBIT_RADIUS_AU.maximum,
          help="Radius of the circular heliocentric orbit to reach (target = 'orbit'), e.g. "
               "2.8 for the middle of the asteroid belt; 0.05 AU (Parker Solar Probe's perihelion: "
               "0.046 AU) to 200 AU (interstellar-precursor range, beyond the heliopause).",
          reference="computed transfers"),
    Field("mission", "launch", "Launch date", kind="date", symbol="t_L",
          help="Makes the heliocentric phase dated: the real orbits of the bodies at their "
               "dates (JPL approximate positions, 1800-2050), starting when the departure "
               "spiral ends. YYYY-MM-DD (TDB).", reference="docs/dated.md"),
    Field("mission", "launch_window", "Launch window", kind="dates", symbol="t_L",
          help="First and last launch date: the launch date of best payload (variation A) "
               "is chosen in it (instead of launch).", reference="docs/dated.md"),
    Field("mission", "heliocentric", "Heliocentric mode", kind="choice", default="flyby",
          choices=("flyby", "rendezvous"),
          help="Flyby: pass the target; rendezvous: arrive at its position and velocity.",
          reference="Table IV-1"),
    # --- departure ---------------------------------------------------------------------
    Field("departure", "mode", "Departure mode", kind="choice", default="spiral",
          choices=("spiral", "escape", "launch"),
          help="spiral: electric spiral from the parking orbit; escape: high-thrust escape.",
          reference="Sec. V"),
    Field("departure", "c3_km2_s2", "Launch energy", symbol="C₃", unit="km²/s²",
          minimum=ranges.LAUNCH_C3_KM2_S2.minimum, maximum=ranges.LAUNCH_C3_KM2_S2.maximum,
          help="C3 = V∞² the launch vehicle gives (mode = 'launch'); its direction is "
               "optimised. 0 to 225 km²/s² (V∞ = 15 km/s; New Horizons: 158).",
          reference="docs/dated.md"),
    Field("departure", "planet", "Departure planet", kind="choice", default="earth",
          choices=SPIRAL_PLANETS, help="Planet the spiral leaves.", reference="Table IV-3"),
    Field("departure", "parking_radius", "Departure parking radius", symbol="r_p",
          unit="planet radii", default=1.05,
          minimum=ranges.PARKING_RADIUS_PLANET_RADII.minimum,
          maximum=ranges.PARKING_RADIUS_PLANET_RADII.maximum,
          help="Circular parking-orbit radius in planet radii: from the surface (1) to 100 "
               "(beyond the Moon's orbit, 60 Earth radii).", reference="Table IV-3"),
    Field("departure", "J_ref", "Departure reference J", symbol="Ĵ_D", unit="m²/s³",
          minimum=1e-3, maximum=1e5, help=_FIT_HELP + ": J = Ĵ (T/T̂)^m" + _J_RANGE,
          reference="Table IV-3"),
    Field("departure", "T_ref_days", "Departure reference time", symbol="T̂_D", unit="days",
          minimum=1.0, maximum=20000.0, help=_FIT_HELP + _T_RANGE, reference="Table IV-3"),
    Field("departure", "m", "Departure fit exponent", symbol="m_D", minimum=-6.0,
          maximum=-0.1, help=_FIT_HELP + _M_RANGE,
          reference="Table IV-3"),
    # --- arrival -----------------------------------------------------------------------
    Field("arrival", "mode", "Arrival mode", kind="choice", default="none",
          choices=("none", "spiral", "escape"),
          help="none: flyby or no capture; spiral: electric capture spiral; escape: "
               "high-thrust capture from escape (parabolic) conditions.",
          reference="Sec. V"),
    Field("arrival", "parking_radius", "Arrival parking radius", symbol="r_p",
          unit="planet radii", default=1.05,
          minimum=ranges.PARKING_RADIUS_PLANET_RADII.minimum,
          maximum=ranges.PARKING_RADIUS_PLANET_RADII.maximum,
          help="Circular parking-orbit radius at the target, in planet radii (orbit "
               "transfer: the final orbit of the departure planet).",
          reference="Table IV-3"),
    Field("arrival", "J_ref", "Capture reference J", symbol="Ĵ_C", unit="m²/s³",
          minimum=1e-3, maximum=1e5, help=_FIT_HELP + ": J = Ĵ (T/T̂)^m" + _J_RANGE,
          reference="Table IV-3"),
    Field("arrival", "T_ref_days", "Capture reference time", symbol="T̂_C", unit="days",
          minimum=1.0, maximum=20000.0, help=_FIT_HELP + _T_RANGE, reference="Table IV-3"),
    Field("arrival", "m", "Capture fit exponent", symbol="m_C", minimum=-6.0, maximum=-0.1,
          help=_FIT_HELP + _M_RANGE, reference="Table IV-3"),
    # --- heliocentric transfer ----------------------------------------------------------
    Field("heliocentric", "source", "Heliocentric J source", kind="choice", default="auto",
          choices=HELIOCENTRIC_SOURCES,
          help="table: Table IV-1's fit; computed: minimum-J transfers solved for this case "
               "(circular coplanar orbits, free phase; cached); auto: the table where it has "
               "the target and mode (from Earth, constant thrust) and the split's T_H is in "
               "its range, computed otherwise (the table's J_H shown beside it); table: an "
               "extrapolation below the computed variable-thrust optimum is not used. Own fit "
               "constants below replace both.", reference="Table IV-1; computed transfers"),
    Field("heliocentric", "thrust", "Heliocentric thrust program", kind="choice",
          default="constant", choices=("constant", "variable"),
          help="constant: thrust on/off with optimum coast (Table IV-1's kind; computed "
               "at the mission's α_w and d, the table at 5 kg/kW, 20 km/s); variable: "
               "power-limited, acceleration unbounded, T_HP = T_H.",
          reference="Sec. IV; computed transfers"),
    Field("heliocentric", "J_ref", "Heliocentric reference J", symbol="Ĵ_H", unit="m²/s³",
          minimum=1e-3, maximum=1e5,
          help=_FIT_HELP + ": J_H = Ĵ_H (T_H/T̂_H)^m_H" + _J_RANGE, reference="Table IV-1"),
    Field("heliocentric", "T_ref_days", "Heliocentric reference time", symbol="T̂_H",
          unit="days", minimum=1.0, maximum=20000.0, help=_FIT_HELP + _T_RANGE,
          reference="Table IV-1"),
    Field("heliocentric", "m", "Heliocentric J exponent", symbol="m_H", minimum=-6.0,
          maximum=-0.1, help=_FIT_HELP + _M_RANGE,
          reference="Table IV-1"),
    Field("heliocentric", "Tp_ref_days", "Reference powered time", symbol="T̂_HP",
          unit="days", minimum=1.0, maximum=20000.0,
          help=_FIT_HELP + ": T_HP = T̂_HP (T_H/T̂_H)^m_HP" + _T_RANGE, reference="Table IV-1"),
    Field("heliocentric", "m_p", "Powered-time exponent", symbol="m_HP", minimum=0.1,
          maximum=3.0, help=_FIT_HELP + " (positive; the printed fits have 0.89 to 1.29).",
          reference="Table IV-1"),
    # --- power plant -------------------------------------------------------------------
    Field("powerplant", "specific_mass_kg_per_kw", "Powerplant specific mass", symbol="α_w",
          unit="kg/kW", default=20.0, required=True,
          minimum=ranges.SPECIFIC_MASS_KG_PER_KW.minimum,
          maximum=ranges.SPECIFIC_MASS_KG_PER_KW.maximum,
          help="Powerplant mass per unit output power, α_w = m_w/P: 0.1 kg/kW (beyond any "
               "foreseen nuclear-electric plant; the handbook studies 3-30) to 1000 kg/kW "
               "(heavier than the first solar arrays).",
          reference="Sec. II"),
    Field("powerplant", "mass_kg", "Powerplant mass", symbol="m_w", unit="kg", minimum=1.0,
          maximum=1e7,
          help="Given powerplant mass: enables variation B (fixed power system). 1 kg to "
               "10,000 t.",
          reference="Sec. V, B"),
    Field("powerplant", "power_kw", "Powerplant power", symbol="P", unit="kW", minimum=0.01,
          maximum=1e5,
          help="Output power; with the mass it is checked against α_w = m_w/P. 10 W (a "
               "cubesat) to 100 MW (far beyond any flown or designed plant).",
          reference="Sec. V, B"),
    # --- thruster ----------------------------------------------------------------------
    Field("thruster", "efficiency_parameter_km_s", "Efficiency parameter", symbol="d",
          unit="km/s", default=20.0, minimum=ranges.EFFICIENCY_PARAMETER_KM_S.minimum,
          maximum=ranges.EFFICIENCY_PARAMETER_KM_S.maximum,
          help="η(C) = 1/(1 + (d/C)²); d = 0 is a perfect thruster. Up to 200 km/s (η = 1/2 "
               "at C = 200 km/s; ion and arc jets of the handbook have 10-30).",
          reference="Sec. II"),
    Field("thruster", "efficiency_table_C_km_s", "Efficiency table: exhaust velocities",
          symbol="C_i", unit="km/s", kind="floats", minimum=1.0, maximum=1000.0, increasing=True,
          help="Your thruster's η(C) as a table (with the η values); replaces the "
               "hypothetical curve in variation A. 1 km/s (a resistojet, Isp 100 s) to "
               "1000 km/s (Isp 100,000 s).", reference="Sec. II, Fig. II-1"),
    Field("thruster", "efficiency_table_eta", "Efficiency table: efficiencies", symbol="η_i",
          kind="floats", minimum=0.01, maximum=1.0,
          help="η at each tabulated C (interpolated smoothly, PCHIP); d is fitted to it for "
               "B-D. 0.01 to 1.", reference="Sec. III"),
    Field("thruster", "specific_mass_model", "Thruster specific-mass model", symbol="α_F(C)",
          kind="choice", default="none", choices=THRUSTER_MASS_MODELS,
          help="α_F(C) for the improved payload definition (Tables III-1, III-3).",
          reference="Tables III-1, III-3"),
    # --- vehicle -----------------------------------------------------------------------
    Field("vehicle", "gross_mass_kg", "Gross mass", symbol="m₀", unit="kg", minimum=1.0,
          maximum=1e8,
          help="Given gross mass (with the powerplant mass): enables variation C. 1 kg to "
               "100,000 t.",
          reference="Sec. V, C"),
    Field("vehicle", "net_mass_kg", "Net mass", symbol="m_L", unit="kg", minimum=1.0,
          maximum=1e8,
          help="Given net spacecraft mass (with the powerplant mass): enables variation D. "
               "1 kg to 100,000 t.",
          reference="Sec. V, D"),
    Field("vehicle", "tank_fraction", "Tank propellant fraction", symbol="ρ", default=1.0,
          minimum=0.5, maximum=1.0,
          help="ρ = m_p/(m_p + m_t); 1 means no tankage. Down to 0.5 (tanks as heavy as the "
               "propellant; real tankage is a few per cent).", reference="Sec. II Eq. 3"),
    Field("vehicle", "structure_factor", "Structure factor", symbol="σ", default=0.0,
          minimum=0.0, maximum=0.5,
          help="σ = m_s/(m_f + m_t + m_p + m_w); 0 means no structure. Up to 0.5 (structure "
               "half of what it carries; typical is 0.05-0.15).",
          reference="Sec. II Eq. 3"),
    # --- options -----------------------------------------------------------------------
    Field("options", "mean", "Average-acceleration mean", kind="choice", default="GM",
          choices=("GM", "AM"),
          help="GM: geometric mean (closed form, Sec. VI); AM: arithmetic mean (iterative).",
          reference="Sec. II Eqs. 13-22"),
)

SECTIONS: tuple[str, ...] = tuple(dict.fromkeys(f.section for f in FIELDS))

_PLANETS = PLANET_TARGETS  # every body of the planet table but the Sun
#: the capture guidance's gain laws K(E) (engine.CAPTURE_GAINS; tests/test_schema.py checks)
CAPTURE_GAINS = ("constant", "sqrt", "linear", "quadratic")

#: Calculator inputs that describe the mission: the approach correction at
#: the target, the escape spiral and the capture guidance. Saved in the mission file (only
#: when they differ from the defaults), not in the sizing form: the calculator (F8) of the
#: same name shows and edits them, and :mod:`lowthrust_tui.calculators` builds its inputs
#: from these entries. The other calculators' inputs (plot choices, the spirals' and orbit
#: transfer's what-ifs) are kept while the app runs, not in the file.
CALCULATOR_FIELDS: tuple[Field, ...] = (
    # --- approach (Friedlander & Harry, TN D-255) -------------------------------------------
    # E1 < 0: an elliptic approach (the engine says when its apogee is short of R);
    # 1e8 = (100 km/s / 0.01 km/s)^2, a fast pass of a rock
    Field("approach", "E1", "Initial energy", symbol="E₁", default=0.0, minimum=-1.0,
          maximum=1e8, help="E₁ = (V∞/v*)² for a hyperbola, 0 for a parabola.",
          reference="TN D-255 Eq. 2"),
    Field("approach", "Rp1", "Initial perigee", symbol="R_p₁", unit="÷ r_p₂", default=5.0,
          minimum=0.0, maximum=1e8,
          help="Perigee of the approach trajectory before the correction.",
          reference="TN D-255"),
    Field("approach", "R", "Correction range", symbol="R", unit="÷ r_p₂", default=50.0,
          minimum=1e-6, maximum=1e9, help="Radius at which the impulse is applied.",
          reference="TN D-255"),
    Field("approach", "planet", "Planet", kind="choice", default="none",
          choices=("none", *_PLANETS),
          help="With a target perigee radius: impulses in km/s too.", reference="Table IV-2"),
    Field("approach", "r_p2", "Target perigee radius", symbol="r_p₂", unit="km", minimum=0.0,
          min_exclusive=True, maximum=1e9,
          help="Radius of the target perigee (planet radius + altitude).",
          reference="TN D-255"),
    # --- escape spiral (Auelmann & Lane) ---------------------------------------------------
    # from 1e-5 (the handbook's ion-propulsion values): the secular spiral below 2e-4
    Field("escape_spiral", "alpha", "Thrust acceleration", symbol="α", default=0.01,
          minimum=ranges.ESCAPE_ALPHA.minimum, maximum=ranges.ESCAPE_ALPHA.maximum,
          help="Thrust acceleration over the gravity of the circular orbit.",
          reference="Auelmann & Lane Eqs. 3-4 ... 3-7"),
    Field("escape_spiral", "steering", "Steering", kind="choice", default="tangential",
          choices=("tangential", "circumferential", "fixed-angle"),
          help="Thrust along the velocity, perpendicular to the radius, or at a fixed "
               "angle ψ from the outward radial.", reference="Auelmann & Lane"),
    Field("escape_spiral", "psi_deg", "Fixed thrust angle", symbol="ψ", unit="deg",
          default=90.0, minimum=0.0, maximum=180.0,
          help="Thrust angle from the outward radial (fixed-angle steering only).",
          reference="Auelmann & Lane"),
    # --- capture guidance (Auelmann & Lane) ------------------------------------------------
    # from 1e-4: the guidance is integrated over every revolution (no secular form)
    Field("capture_guidance", "alpha", "Thrust acceleration", symbol="α", default=0.01,
          minimum=ranges.CAPTURE_ALPHA.minimum, maximum=ranges.CAPTURE_ALPHA.maximum,
          help="Thrust acceleration over the gravity of the final circular orbit.",
          reference="Auelmann & Lane Sec. 4"),
    Field("capture_guidance", "rho_c", "Capture radius", symbol="ρ_c", unit="r", default=8.78,
          minimum=0.0, min_exclusive=True, maximum=1e4,
          help="Radius where the vehicle is captured (zero energy).",
          reference="Auelmann & Lane Sec. 4"),
    Field("capture_guidance", "phi_c_deg", "Capture heading", symbol="φ_c", unit="deg",
          default=128.9, minimum=0.0, maximum=360.0,
          help="Velocity heading from the outward radial at capture (above 180: "
               "retrograde, the mirror image).", reference="Auelmann & Lane Sec. 4"),
    Field("capture_guidance", "K1", "Gain", symbol="K₁", default=30.0,
          minimum=ranges.CAPTURE_GAIN_K1.minimum, maximum=ranges.CAPTURE_GAIN_K1.maximum,
          help="Gain coefficient of the steering law; 0 is negative-tangential thrust.",
          reference="Auelmann & Lane Eq. 4-14"),
    Field("capture_guidance", "gain", "Gain law", kind="choice", default="linear",
          choices=CAPTURE_GAINS,
          help="K(E): constant (4-9), sqrt (4-11), linear (4-12, 4-14) or quadratic (4-13).",
          reference="Auelmann & Lane Eqs. 4-9 ... 4-14"),
)
#: The orbit of a target by elements (mission.target = "elements"): in the mission
#: file, not in the sizing form (like the calculators' fields).
TARGET_ELEMENT_FIELDS: tuple[Field, ...] = (
    Field("target_elements", "name", "Target name", kind="str", default="target",
          help="What the target is called in reports."),
    Field("target_elements", "a_au", "Semi-major axis", symbol="a", unit="AU", minimum=0.05,
          maximum=1000.0, help="Heliocentric osculating semi-major axis (ecliptic J2000)."),
    Field("target_elements", "e", "Eccentricity", symbol="e", minimum=0.0, maximum=0.99,
          help="Eccentricity (elliptic orbits)."),
    Field("target_elements", "i_deg", "Inclination", symbol="i", unit="deg", minimum=0.0,
          maximum=180.0, help="Inclination to the ecliptic of J2000."),
    Field("target_elements", "raan_deg", "Ascending node", symbol="Ω", unit="deg",
          minimum=-360.0, maximum=360.0, help="Longitude of the ascending node (J2000)."),
    Field("target_elements", "argp_deg", "Argument of perihelion", symbol="ω", unit="deg",
          minimum=-360.0, maximum=360.0, help="Argument of perihelion."),
    Field("target_elements", "M_deg", "Mean anomaly", symbol="M", unit="deg",
          minimum=-360.0, maximum=360.0, help="Mean anomaly at the epoch."),
    Field("target_elements", "epoch", "Epoch", kind="date", symbol="t₀",
          help="Epoch of the elements (YYYY-MM-DD, TDB); propagated two-body with the Sun's "
               "GM."),
)
#: Solar-electric power and real thrusters: mission-file fields read by
#: :mod:`lowthrust_tui.solar_mission` (:func:`solar_value`: a file-only field absent from a
#: file takes its default there). Those of :data:`SOLAR_FORM_PATHS` join :data:`FIELDS`
#: below (the sizing form, the defaults of every mission).
SOLAR_FIELDS: tuple[Field, ...] = (
    Field("departure", "v_inf_km_s", "Launch excess speed", symbol="V∞₀", unit="km/s",
          default=0.0, minimum=ranges.LAUNCH_V_INF_KM_S.minimum,
          maximum=ranges.LAUNCH_V_INF_KM_S.maximum,
          help="Real thrusters without a departure spiral: the launch vehicle's hyperbolic "
               "excess speed, along the departure planet's motion (C3 = V∞²). 0 to 15 km/s.",
          reference="docs/solar-electric.md"),
    Field("powerplant", "kind", "Power source", kind="choice", default="nuclear",
          choices=("nuclear", "solar"),
          help="nuclear: the handbook's constant power; solar: an array whose power falls "
               "with the distance from the Sun, P0 s(r) (GMAT's and EMTG's curve); the "
               "sizing then takes J_eff = ∫a²/s dt and α_w per kW at 1 AU.",
          reference="docs/solar-electric.md"),
    Field("powerplant", "power_1au_kw", "Array power at 1 AU", symbol="P₀", unit="kW",
          minimum=0.01, maximum=1e4,
          help="The solar array's power at 1 AU at launch (nuclear: the plant's power). "
               "Needed with real thrusters. 10 W to 10 MW.", reference="docs/solar-electric.md"),
    Field("powerplant", "bus_kw", "Bus power", symbol="B₁", unit="kW", default=0.0,
          minimum=0.0, maximum=1e3,
          help="Housekeeping power never available to the thrusters, B₁ of B₁ + B₂/r + B₃/r² "
               "(GMAT's BusCoeff1; 0.3 kW is its default).", reference="GMAT PowerSystem"),
    Field("powerplant", "bus_kw_au", "Bus power, 1/r term", symbol="B₂", unit="kW·AU",
          minimum=-1e3, maximum=1e3, help="B₂ of the bus power B₁ + B₂/r + B₃/r².",
          reference="GMAT PowerSystem"),
    Field("powerplant", "bus_kw_au2", "Bus power, 1/r² term", symbol="B₃", unit="kW·AU²",
          minimum=-1e3, maximum=1e3, help="B₃ of the bus power B₁ + B₂/r + B₃/r².",
          reference="GMAT PowerSystem"),
    Field("powerplant", "margin", "Power margin", symbol="δ_P", default=0.0, minimum=0.0,
          maximum=0.9,
          help="Fraction of (produced − bus) power held back: P = (1 − δ)(P_produced − "
               "P_bus). 0 to 0.9 (GMAT's default is 0.05).", reference="EMTG, GMAT"),
    Field("powerplant", "decay_per_year", "Power decay rate", symbol="d_P", unit="1/yr",
          default=0.0, minimum=0.0, maximum=0.5,
          help="Yearly loss of the power produced, as a fraction (0.02 = 2 % a year): "
               "exp(−d t) (EMTG) or (1 − d)^t (GMAT), by decay_law.", reference="EMTG, GMAT"),
    Field("powerplant", "decay_law", "Power decay law", kind="choice", default="exponential",
          choices=("exponential", "compound"),
          help="exponential: P0 exp(−d t) (EMTG); compound: P0 (1 − d)^t (GMAT).",
          reference="EMTG, GMAT"),
    Field("powerplant", "solar_coefficients", "Solar array coefficients", symbol="γ₀…γ₄",
          kind="floats", minimum=-100.0, maximum=100.0,
          help="Your array's γ₀ … γ₄ of s(r) = (γ₀ + γ₁/r + γ₂/r²)/(1 + γ₃r + γ₄r²)/r² "
               "(five numbers; default GMAT's and EMTG's 1.32077, -0.10848, -0.11665, "
               "0.10843, -0.01279).", reference="GMAT SolarPowerSystem, EMTG"),
    Field("thruster", "model", "Thruster model", kind="choice", default="ideal",
          choices=THRUSTER_MODELS,
          help="ideal: the handbook's thruster, any C at η(C); a library thruster (nstar, "
               "next-c, bpt-4000-hisp ...: published thrust and mass flow against input "
               "power, `lowthrust thrusters`); custom: the curve given below.",
          reference="docs/solar-electric.md"),
    Field("thruster", "count", "Thrusters", symbol="n", default=1.0, minimum=1.0,
          maximum=20.0,
          help="Thrusters on board: as many operate as the power keeps above their "
               "minimum, each at its share (a whole number, 1 to 20).",
          reference="docs/solar-electric.md"),
    Field("thruster", "duty_cycle", "Duty cycle", symbol="δ_t", default=1.0, minimum=0.05,
          maximum=1.0,
          help="Fraction of the time the thrusters may fire (navigation, communication "
               "passes): 0.05 to 1.", reference="EMTG engine_duty_cycle"),
    Field("thruster", "mass_per_thruster_kg", "Mass per thruster", symbol="m_F",
          unit="kg", default=0.0, minimum=0.0, maximum=1e4,
          help="Thruster with its power processor and gimbal, counted against the payload "
               "(EMTG's MassPerString).", reference="EMTG"),
    Field("thruster", "thrust_coefficients_mN", "Own fit: thrust coefficients",
          unit="mN", kind="floats", minimum=-1e6, maximum=1e6,
          help="custom: thrust F = Σ a_k P^k [mN], in coefficient_order with P in "
               "coefficient_power_unit.", reference="docs/solar-electric.md"),
    Field("thruster", "mass_flow_coefficients_mg_s", "Own fit: mass-flow coefficients",
          unit="mg/s", kind="floats", minimum=-1e6, maximum=1e6,
          help="custom: mass flow ṁ = Σ b_k P^k [mg/s].", reference="docs/solar-electric.md"),
    Field("thruster", "coefficient_order", "Own fit: coefficient order", kind="choice",
          default="ascending", choices=("ascending", "descending"),
          help="ascending: the constant first (EMTG); descending: the highest power first.",
          reference="docs/solar-electric.md"),
    Field("thruster", "coefficient_power_unit", "Own fit: unit of power", kind="choice",
          default="kW", choices=("kW", "W"),
          help="The unit of P in your coefficients (EMTG's fits: kW for NSTAR, W for "
               "PPS-5000).", reference="docs/solar-electric.md"),
    Field("thruster", "min_power_kw", "Own thruster: minimum power", unit="kW",
          minimum=0.001, maximum=1e3, help="custom fit: the lowest input power [kW].",
          reference="docs/solar-electric.md"),
    Field("thruster", "max_power_kw", "Own thruster: maximum power", unit="kW",
          minimum=0.001, maximum=1e3, help="custom fit: the highest input power [kW].",
          reference="docs/solar-electric.md"),
    Field("thruster", "table_power_kw", "Own table: input powers", unit="kW", kind="floats",
          minimum=0.001, maximum=1e3,
          help="custom: the throttle levels' input powers [kW] (with thrusts and Isp).",
          reference="docs/solar-electric.md"),
    Field("thruster", "table_thrust_mN", "Own table: thrusts", unit="mN", kind="floats",
          minimum=0.001, maximum=1e6, help="custom: thrust at each level [mN].",
          reference="docs/solar-electric.md"),
    Field("thruster", "table_isp_s", "Own table: specific impulses", unit="s", kind="floats",
          minimum=10.0, maximum=1e5, help="custom: specific impulse at each level [s].",
          reference="docs/solar-electric.md"),
    Field("thruster", "table_path", "Own table: throttle path", kind="choice",
          default="thrust", choices=("thrust", "isp"),
          help="thrust: at each power the level of highest thrust; isp: of highest Isp.",
          reference="EMTG SteppedHThrust1D, SteppedHIsp1D"),
)
#: the solar-electric fields the sizing form shows; the array's own curve,
#: the bus power's 1/r and 1/r² terms and a custom thruster's fit or table stay file-only
SOLAR_FORM_PATHS = ("departure.v_inf_km_s", "powerplant.kind", "powerplant.power_1au_kw",
                    "powerplant.bus_kw", "powerplant.margin", "powerplant.decay_per_year",
                    "powerplant.decay_law", "thruster.model", "thruster.count",
                    "thruster.duty_cycle", "thruster.mass_per_thruster_kg")


def _into_sections(fields: tuple[Field, ...], more) -> tuple[Field, ...]:
    """``fields`` with each of ``more`` after the last field of its section: the order of
    the form (a section's rows, then the next section's), which Tab follows."""
    out = list(fields)
    for f in more:
        out.insert(max(i for i, g in enumerate(out) if g.section == f.section) + 1, f)
    return tuple(out)


FIELDS = _into_sections(FIELDS, (f for f in SOLAR_FIELDS if f.path in SOLAR_FORM_PATHS))
#: calculator name (F8) -> its mission-file section
CALCULATOR_SECTIONS: dict[str, str] = {
    "approach": "approach", "escape": "escape_spiral", "capture": "capture_guidance"}
#: every field a mission file may hold: the sizing form's, then the calculators'
FILE_FIELDS: tuple[Field, ...] = FIELDS + TARGET_ELEMENT_FIELDS + CALCULATOR_FIELDS + \
    tuple(f for f in SOLAR_FIELDS if f.path not in SOLAR_FORM_PATHS)
FILE_SECTIONS: tuple[str, ...] = tuple(dict.fromkeys(f.section for f in FILE_FIELDS))
FIELDS_BY_PATH: dict[str, Field] = {f.path: f for f in FILE_FIELDS}
#: paths of the fields not in the sizing form: the calculators' and [target_elements] (the
#: solar-electric ones, in the form or not: SOLAR_PATHS)
CALCULATOR_PATHS: frozenset[str] = frozenset(
    f.path for f in CALCULATOR_FIELDS + TARGET_ELEMENT_FIELDS)
SOLAR_PATHS: frozenset[str] = frozenset(f.path for f in SOLAR_FIELDS)


def solar_value(mission: dict, path: str):
    """A solar-electric field's value in ``mission``, or its schema default when absent.

    >>> solar_value({"thruster": {"model": "nstar"}}, "thruster.model")
    'nstar'
    >>> solar_value({}, "powerplant.kind"), solar_value({}, "thruster.count")
    ('nuclear', 1.0)
    """
    section, key = path.split(".", 1)
    value = mission.get(section, {}).get(key)
    return FIELDS_BY_PATH[path].default if value is None else value


def section_fields(section: str) -> tuple[Field, ...]:
    """The fields of one section of the sizing form or a calculator, in schema order (not
    [target_elements], a file's, nor the file-only solar-electric ones: the array's own
    curve, a custom thruster)."""
    return tuple(f for f in FIELDS + CALCULATOR_FIELDS if f.section == section)


def file_section_fields(section: str) -> tuple[Field, ...]:
    """Every field a mission file's section may hold, in schema order."""
    return tuple(f for f in FILE_FIELDS if f.section == section)


def suggest(name: str, candidates) -> str:
    """`` (did you mean 'x'?)`` for the closest candidate, or ''."""
    hint = difflib.get_close_matches(name, list(candidates), n=1, cutoff=0.6)
    return f" (did you mean {hint[0]!r}?)" if hint else ""


def defaults() -> dict[str, dict[str, Any]]:
    """A complete mission as nested dicts: every field with a default."""
    out: dict[str, dict[str, Any]] = {s: {} for s in SECTIONS}
    for f in FIELDS:
        if f.default is not None:
            out[f.section][f.key] = f.default
    return out


FIT_GROUPS = {
    "departure": ("J_ref", "T_ref_days", "m"),
    "arrival": ("J_ref", "T_ref_days", "m"),
    "heliocentric": ("J_ref", "T_ref_days", "m", "Tp_ref_days", "m_p"),
}


def cross_check(mission: dict[str, dict[str, Any]]) -> list[tuple[str, str]]:
    """Checks between fields of an otherwise valid mission: ``[(path, message), ...]``."""
    problems: list[tuple[str, str]] = []
    get = lambda s, k: mission.get(s, {}).get(k)  # noqa: E731
    for section, keys in FIT_GROUPS.items():
        given = [k for k in keys if get(section, k) is not None]
        if given and len(given) != len(keys):
            missing = [k for k in keys if k not in given]
            problems.append((f"{section}.{missing[0]}",
                             f"own fit constants need all of {', '.join(keys)}; "
                             f"missing {', '.join(missing)}"))
    table_C = get("thruster", "efficiency_table_C_km_s")
    table_eta = get("thruster", "efficiency_table_eta")
    if (table_C is None) != (table_eta is None):
        missing = "efficiency_table_eta" if table_eta is None else "efficiency_table_C_km_s"
        problems.append((f"thruster.{missing}", "an efficiency table needs both "
                         "efficiency_table_C_km_s and efficiency_table_eta"))
    elif table_C is not None and len(table_C) != len(table_eta):
        problems.append(("thruster.efficiency_table_eta",
                         f"{len(table_eta)} efficiencies for {len(table_C)} exhaust velocities"))
    problems += _solar_problems(mission)
    if get("mission", "kind") == "orbit-transfer":
        for key in ("launch", "launch_window"):
            if get("mission", key):
                problems.append((f"mission.{key}", "an orbit transfer has no heliocentric "
                                 "phase to date: remove it"))
        rho_0, rho_1 = get("departure", "parking_radius"), get("arrival", "parking_radius")
        if rho_0 is not None and rho_0 == rho_1:
            problems.append(("arrival.parking_radius",
                             f"the final orbit ({rho_1:g} radii) is the parking orbit: an "
                             "orbit transfer needs a different arrival.parking_radius"))
        return problems
    helio = get("mission", "heliocentric")
    arrival = get("arrival", "mode")
    if helio == "flyby" and arrival in ("spiral", "escape"):
        problems.append(("arrival.mode",
                         f"arrival mode {arrival!r} needs heliocentric = 'rendezvous' "
                         "(a flyby does not stop at the planet)"))
    problems += _target_problems(mission)
    problems += _dated_problems(mission)
    return problems


def table_has(target: str, kind: str) -> bool:
    """True when Table IV-1 has a fit for this target and heliocentric mode."""
    return str(target).casefold() in heliocentric_fits().get(str(kind), {})


def heliocentric_source(mission: dict[str, dict[str, Any]]) -> str:
    """Where the heliocentric J_H(T_H) comes from: ``"fit"`` (the file's own constants),
    ``"table"`` (Table IV-1) or ``"computed"`` (solved transfers,
    :mod:`lowthrust_tui.computed`); ``source = "auto"`` resolves to the table when it has
    the target and mode, from Earth at constant thrust."""
    helio = mission.get("heliocentric", {})
    if helio.get("J_ref") is not None:
        return "fit"
    source = helio.get("source") or "auto"
    if source != "auto":
        return source
    return "table" if not _table_refusal(mission) else "computed"


def _solar(mission) -> bool:
    return mission.get("powerplant", {}).get("kind") == "solar"


def _table_refusal(mission) -> str:
    """Why Table IV-1 cannot serve this mission ('' when it can)."""
    get = lambda s, k: mission.get(s, {}).get(k)  # noqa: E731
    target = get("mission", "target") or "saturn"
    kind = get("mission", "heliocentric") or "flyby"
    if get("mission", "target_radius_au") is not None or target == "orbit":
        return "Table IV-1 has no circular-orbit targets"
    if not table_has(target, kind):
        return f"Table IV-1 has no {target.capitalize()} {kind} data"
    if (get("departure", "planet") or "earth") != "earth":
        return "Table IV-1's transfers start at Earth"
    if (get("heliocentric", "thrust") or "constant") != "constant":
        return "Table IV-1 is for constant thrust"
    if _solar(mission):
        return "Table IV-1 is for constant power (solar power needs the computed J_eff)"
    return ""


def _target_problems(mission) -> list[tuple[str, str]]:
    get = lambda s, k: mission.get(s, {}).get(k)  # noqa: E731
    problems = []
    target, radius = get("mission", "target"), get("mission", "target_radius_au")
    if target == "orbit" and radius is None:
        problems.append(("mission.target_radius_au",
                         "target = 'orbit' needs target_radius_au (AU)"))
    if radius is not None and target not in (None, "orbit"):
        problems.append(("mission.target", f"target_radius_au is given: set target = "
                         f"'orbit' (or remove target_radius_au to go to {target!r})"))
    if (target == "orbit" or radius is not None) and get("arrival", "mode") in ("spiral",
                                                                                "escape"):
        problems.append(("arrival.mode", "a circular-orbit target has no planet to capture "
                         "at: arrival mode must be 'none'"))
    origin = get("departure", "planet") or "earth"
    if radius is None and (target or "saturn") == origin:
        problems.append(("mission.target", f"the target is the departure planet "
                         f"({origin.capitalize()})"))
    helio = mission.get("heliocentric", {})
    source = helio.get("source")
    if helio.get("J_ref") is not None and source in ("table", "computed"):
        problems.append(("heliocentric.source", f"source = {source!r} and own fit constants "
                         "(J_ref ...) are both given: remove one"))
    elif source == "table" and (get("thruster", "model") or "ideal") == "ideal":
        # (real thrusters fly the transfer and do not read the source: no refusal)
        why = _table_refusal(mission)
        if why:
            problems.append(("heliocentric.source", f"{why}: use source = 'computed' or "
                             "'auto', or give [heliocentric] J_ref, T_ref_days, m, "
                             "Tp_ref_days, m_p"))
    return problems


def _dated_problems(mission) -> list[tuple[str, str]]:
    """The dated mission's rules: small bodies and element targets need a date,
    a launch vehicle's C3 needs departure mode 'launch', the dates within the ephemeris."""
    import datetime as _dt

    get = lambda s, k: mission.get(s, {}).get(k)  # noqa: E731
    problems = []
    target = get("mission", "target") or "saturn"
    launch, window = get("mission", "launch"), get("mission", "launch_window")
    dated = bool(launch or window)
    if launch and window:
        problems.append(("mission.launch_window", "launch and launch_window are both given: "
                         "remove one (the window chooses the launch date)"))
    if not dated:
        if target in DATED_TARGETS:
            problems.append(("mission.target", f"target {target!r} is reached by a dated "
                             "transfer: give mission.launch (or launch_window)"))
        if get("departure", "mode") == "launch":
            problems.append(("departure.mode", "mode 'launch' needs a launch date "
                             "(mission.launch or launch_window)"))
        return problems
    if get("departure", "c3_km2_s2") is not None and get("departure", "mode") != "launch":
        problems.append(("departure.c3_km2_s2", "a launch C3 needs departure.mode = "
                         "'launch' (a spiral or escape starts with C3 = 0)"))
    if target == "orbit" or get("mission", "target_radius_au") is not None:
        problems.append(("mission.target", "a dated mission needs a body (a planet, a small "
                         "body or target = 'elements'), not a circular orbit"))
    if target in DATED_TARGETS:
        if get("arrival", "mode") in ("spiral", "escape"):
            problems.append(("arrival.mode", f"{target!r} has no planet data to capture "
                             "at: arrival mode must be 'none'"))
    if target == "elements":
        missing = [f.key for f in TARGET_ELEMENT_FIELDS
                   if f.key != "name" and get("target_elements", f.key) is None]
        if missing:
            problems.append((f"target_elements.{missing[0]}", "target = 'elements' needs "
                             f"[target_elements] {', '.join(missing)}"))
    if get("heliocentric", "J_ref") is not None:
        problems.append(("heliocentric.J_ref", "own fit constants and a launch date are both "
                         "given: a dated mission computes J_H (remove one)"))
    last = (window[1] if window else launch)
    duration = get("mission", "duration_days")
    if last and duration is not None:
        end = _dt.date.fromisoformat(last) + _dt.timedelta(days=float(duration))
        if end.isoformat() > DATE_RANGE[1]:
            problems.append(("mission.duration_days", f"the mission would end on "
                             f"{end.isoformat()}, after {DATE_RANGE[1]} (the end of JPL's "
                             "approximate planet positions)"))
    return problems


_CUSTOM_FIT = ("thrust_coefficients_mN", "mass_flow_coefficients_mg_s", "min_power_kw",
               "max_power_kw")
_CUSTOM_TABLE = ("table_power_kw", "table_thrust_mN", "table_isp_s")


def _solar_problems(mission) -> list[tuple[str, str]]:
    """Checks of the solar-electric and real-thruster fields."""
    get = lambda s, k: mission.get(s, {}).get(k)  # noqa: E731
    problems = []
    coefficients = get("powerplant", "solar_coefficients")
    if coefficients is not None and len(coefficients) != 5:
        problems.append(("powerplant.solar_coefficients", f"the array curve takes five "
                         f"coefficients γ₀ … γ₄, not {len(coefficients)}"))
    count = get("thruster", "count")
    if count is not None and count != int(count):
        problems.append(("thruster.count", f"a whole number of thrusters, not {count:g}"))
    if (get("departure", "v_inf_km_s") or 0.0) > 0 and (get("departure", "mode") or
                                                       "spiral") == "spiral":
        problems.append(("departure.v_inf_km_s", "a launch excess speed replaces the "
                         "departure spiral: set departure.mode = 'escape'"))
    model = get("thruster", "model") or "ideal"
    if model == "ideal":
        if (get("powerplant", "kind") == "solar" and get("mission", "kind")
                != "orbit-transfer"):
            source = get("heliocentric", "source")
            if source == "table" or get("heliocentric", "J_ref") is not None:
                problems.append(("heliocentric.source", "solar power needs the computed "
                                 "J_eff = ∫a²/s dt: use source = 'computed' or 'auto' and no "
                                 "own fit constants"))
        return problems
    if get("mission", "kind") == "orbit-transfer":
        problems.append(("thruster.model", "real thrusters fly interplanetary missions here; "
                         "an orbit transfer uses thruster.model = 'ideal'"))
    for section, key, what in (("powerplant", "power_1au_kw", "the array's power at 1 AU"),
                               ("vehicle", "gross_mass_kg", "the launch mass")):
        if get(section, key) is None:
            problems.append((f"{section}.{key}", f"real thrusters ({model}) need {what}: "
                             f"give {section}.{key}"))
    if model == "custom":
        problems += _custom_thruster_problems(mission)
    return problems


def _custom_thruster_problems(mission) -> list[tuple[str, str]]:
    thruster = mission.get("thruster", {})
    fit = [k for k in _CUSTOM_FIT if thruster.get(k) is not None]
    table = [k for k in _CUSTOM_TABLE if thruster.get(k) is not None]
    if fit and table:
        return [("thruster.table_power_kw", "give the custom thruster as a fit or as a "
                 "table, not both")]
    if not fit and not table:
        return [("thruster.model", "thruster.model = 'custom' needs your curve: "
                 + ", ".join(_CUSTOM_FIT) + " (a fit) or " + ", ".join(_CUSTOM_TABLE)
                 + " (a table)")]
    keys = _CUSTOM_FIT if fit else _CUSTOM_TABLE
    missing = [k for k in keys if thruster.get(k) is None]
    if missing:
        return [(f"thruster.{missing[0]}", f"the custom thruster needs all of "
                 f"{', '.join(keys)}; missing {', '.join(missing)}")]
    if table:
        sizes = {len(thruster[k]) for k in _CUSTOM_TABLE}
        if len(sizes) != 1:
            return [("thruster.table_isp_s", "the throttle table's powers, thrusts and Isp "
                     "must have one value per level each")]
    elif thruster["min_power_kw"] >= thruster["max_power_kw"]:
        return [("thruster.max_power_kw", "the maximum input power must exceed the minimum")]
    return []

