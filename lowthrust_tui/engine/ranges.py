"""The allowed range of each input quantity that more than one layer checks, defined once.

The engine checks its inputs against these; the input schema (``schema.py``: the mission
file, the app's forms, ``lowthrust fields``) and the command line read the same objects (the
schema may import the engine, the engine never the schema), and a test compares them. Each
range is chosen as a mission analyst would, and says why:

- ``TRIP_TIME_DAYS``, the heliocentric trip time T_H: 5 to 40 000 days. A transfer between
  circular orbits in 5 days already needs J in the thousands of m²/s³ (no electric
  spacecraft flies it, but the solver answers and the mission curve's grid reaches below the
  shortest trip asked for); 40 000 days (110 years) is twice the longest mission a file may
  hold (``mission.duration_days`` ≤ 20 000 d), the margin the computed curve's grid needs
  above it.
- ``ORBIT_RADIUS_AU``, a circular heliocentric orbit (a transfer's departure or target):
  0.05 AU (10.7 solar radii; Parker Solar Probe's perihelion is 0.046 AU) to 200 AU (the
  interstellar-precursor studies' range, beyond the heliopause at ~120 AU; the Kuiper belt
  and Eris's aphelion, 97 AU, lie inside).
- ``ESCAPE_ALPHA`` and ``CAPTURE_ALPHA``, the thrust acceleration over the gravity of the
  circular orbit, α = f r0²/μ (Auelmann & Lane): from 1e-5 (the handbook's ion-propulsion
  values; the escape's secular spiral reaches that far) or 1e-4 (the capture guidance is
  integrated over every revolution) up to 10: at α = 10 the thrust is ten times the local
  gravity and the "spiral" escapes within a tenth of a revolution, an impulsive burn the
  low-thrust model has nothing to add to (100 was allowed on the command line only).
- ``SPECIFIC_MASS_KG_PER_KW``, the powerplant's αw: 0.1 (beyond any projected system) to
  1000 kg/kW (a 1960s solar array is ~100). Also the orbit-transfer calculator's αw of the
  zero-payload limit (it took 0 < αw ≤ 1000; the sizing's 0.1 end is kept).
- ``EFFICIENCY_PARAMETER_KM_S``, the thruster's d in η = 1/(1 + (d/C)²): 0 (ideal) to
  200 km/s (the handbook's thrusters have 10-40; η = 1/2 at C = 200 km/s). The spiral and
  orbit-transfer calculators took up to 500 km/s: η ≤ 0.14 at the handbook's C ≤ 200 km/s,
  no thruster anyone would size a mission with.
- ``PARKING_RADIUS_PLANET_RADII``, a circular planetocentric parking orbit r_p (the spirals'
  start or end): 1 (the surface) to 100 planet radii. The two-body spiral holds inside the
  planet's Hill sphere, which is 90 radii for Mercury, 236 for the Earth and 319 for Mars:
  100 is beyond the Moon (60 Earth radii) and at Mercury's edge, while the 1000 the spirals
  calculator took lay outside the Hill sphere of every terrestrial planet.
- ``CAPTURE_GAIN_K1``, the capture guidance's gain K₁ (Auelmann & Lane Eqs. 4-9 ... 4-14):
  0 (negative-tangential thrust, the nominal capture) to 1000. Every gain law has
  K(E) ≤ K₁ down to the final orbit (|E| - E ≤ 1), and at K = 1000 a heading error of
  0.09° already turns the steering to its limit (β held in [π/2, 3π/2]): a larger gain is
  the same bang-bang steering, only stiffer to integrate (the report flies 10-30; the
  capture form took 1e4, the transition form 0 < K₁ ≤ 1000).
- ``LAUNCH_V_INF_KM_S`` and ``LAUNCH_C3_KM2_S2``, the launch vehicle's hyperbolic excess
  speed V∞ and its C3 = V∞² (one launch: the real-thruster departure takes V∞, the dated
  departure C3): 0 to 15 km/s, 0 to 225 km²/s². The fastest launches flown, New Horizons
  (C3 = 158 km²/s², V∞ = 12.6 km/s) and Parker Solar Probe (154), lie inside; from Earth
  15 km/s along its motion already leaves the solar system (12.3 km/s does). The dated C3
  took up to 400 (20 km/s), the real-thruster V∞ 15 km/s: the same launch, two ends.

>>> TRIP_TIME_DAYS.check(300, "trip time")
300.0
>>> TRIP_TIME_DAYS.check(2, "trip time")
Traceback (most recent call last):
...
ValueError: trip time must be between 5 and 40000 days, got 2
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["Range", "TRIP_TIME_DAYS", "ORBIT_RADIUS_AU", "ESCAPE_ALPHA", "CAPTURE_ALPHA",
           "SPECIFIC_MASS_KG_PER_KW", "EFFICIENCY_PARAMETER_KM_S", "PARKING_RADIUS_PLANET_RADII",
           "CAPTURE_GAIN_K1", "LAUNCH_V_INF_KM_S", "LAUNCH_C3_KM2_S2"]


@dataclass(frozen=True)
class Range:
    """A closed range [minimum, maximum] of one quantity, its unit (as written after a
    number, "" for none) and the reason for its ends."""

    minimum: float
    maximum: float
    unit: str = ""
    why: str = ""

    def contains(self, value: float) -> bool:
        """True for a finite number inside the range (its ends included)."""
        return math.isfinite(value) and self.minimum <= value <= self.maximum

    def text(self) -> str:
        """``between LOW and HIGH UNIT``."""
        unit = f" {self.unit}" if self.unit else ""
        return f"between {self.minimum:g} and {self.maximum:g}{unit}"

    def check(self, value: float, name: str) -> float:
        """``value`` as a float if inside, else ValueError "NAME must be between ..."."""
        number = float(value)
        if not self.contains(number):
            raise ValueError(f"{name} must be {self.text()}, got {number:g}")
        return number


TRIP_TIME_DAYS = Range(5.0, 40000.0, "days", "heliocentric trip time T_H")
ORBIT_RADIUS_AU = Range(0.05, 200.0, "AU", "radius of a circular heliocentric orbit")
ESCAPE_ALPHA = Range(1e-5, 10.0, "", "escape spiral thrust/gravity α")
CAPTURE_ALPHA = Range(1e-4, 10.0, "", "capture guidance thrust/gravity α")
SPECIFIC_MASS_KG_PER_KW = Range(0.1, 1000.0, "kg/kW", "powerplant specific mass αw")
EFFICIENCY_PARAMETER_KM_S = Range(0.0, 200.0, "km/s", "thruster efficiency parameter d")
PARKING_RADIUS_PLANET_RADII = Range(1.0, 100.0, "planet radii", "circular parking radius r_p")
CAPTURE_GAIN_K1 = Range(0.0, 1000.0, "", "capture guidance gain K₁")
LAUNCH_V_INF_KM_S = Range(0.0, 15.0, "km/s", "launch hyperbolic excess speed V∞")
LAUNCH_C3_KM2_S2 = Range(0.0, LAUNCH_V_INF_KM_S.maximum ** 2, "km²/s²", "launch energy C3")
