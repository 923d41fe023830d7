"""Physical constants and unit factors of the whole engine, each defined once here.

Every engine module takes them from this module; nothing else writes the numbers out.

Physical constants (SI-derived, the handbook's units at the interface):

- ``AU_KM``: the astronomical unit [km] (IAU 2012 Resolution B2, exact).
- ``MU_SUN_KM3_S2``: the Sun's gravitational parameter GM_sun [km³/s²] (DE440; the planet
  table ``data/planets.csv`` carries the same value to more digits, a test compares them).
- ``SECONDS_PER_DAY``: 86 400 s (the handbook's day).
- ``DAYS_PER_YEAR``: the Julian year, 365.25 days (the solar arrays' decay laws: EMTG divides
  by 365.25 × 86 400 s, GMAT by its DAYS_PER_YEAR, 365.25; a Hohmann time in years).
- ``STANDARD_GRAVITY_M_S2``: g0 = 9.806 65 m/s² (exact), for the specific impulse C/g0.

The handbook's unit factors (Section II):

- ``JT_TO_KM2_S2``: J [m²/s³] × T [days] → (km/s)²: 86 400 s/day / 10⁶ (m/km)² = 0.0864.
- ``GAMMA2_PER_ALPHA_J``: γ² = αw J / 2 with αw in kg/kW and J in m²/s³ is αw J / 2000.

Canonical units of the heliocentric transfer solvers (``engine.transfers``): distance 1 AU,
μ_sun = 1, so the time unit is 1 yr / 2π and the speed unit Earth's circular speed:

- ``DU_KM`` = 1 AU [km]; ``TU_S``, ``TU_DAYS``: √(AU³/μ_sun) [s], [days] (58.13 days);
- ``VU_KM_S``, ``VU_M_S``: √(μ_sun/AU) [km/s], [m/s] (29.78 km/s);
- ``AU_M_S2``: the acceleration unit μ_sun/AU² [m/s²] (5.93 mm/s²);
- ``JU_M2_S3``: the J unit (μ_sun/AU²)² × TU [m²/s³] (176.63 m²/s³).

What every heliocentric transfer solver (``engine.transfers``, ``dated``, ``solar_transfers``,
``thruster_transfers``) accepts as a hit when it re-integrates its answer forward:

- ``MISS_KM_PER_AU``: the arrival position within 1000 km per AU of the target's distance
  from the Sun (at least 1000 km);
- ``MISS_M_S``: the arrival velocity within 1 m/s (a rendezvous).

>>> round(TU_DAYS, 4), round(VU_KM_S, 4), round(JU_M2_S3, 2)
(58.1324, 29.7847, 176.63)
>>> JT_TO_KM2_S2 == SECONDS_PER_DAY / 1e6
True
"""

from __future__ import annotations

import math

__all__ = ["AU_KM", "MU_SUN_KM3_S2", "SECONDS_PER_DAY", "DAYS_PER_YEAR",
           "STANDARD_GRAVITY_M_S2", "JT_TO_KM2_S2", "GAMMA2_PER_ALPHA_J", "DU_KM", "TU_S",
           "TU_DAYS", "VU_KM_S", "VU_M_S", "AU_M_S2", "JU_M2_S3", "MISS_KM_PER_AU", "MISS_M_S"]

#: Astronomical unit [km] (IAU 2012, exact).
AU_KM = 149_597_870.7
#: Sun's gravitational parameter [km³/s²] (DE440).
MU_SUN_KM3_S2 = 1.32712440041e11
#: Seconds in a day [s].
SECONDS_PER_DAY = 86_400.0
#: The Julian year [days].
DAYS_PER_YEAR = 365.25
#: Standard gravity g0 [m/s²] (exact): specific impulse Isp = C/g0.
STANDARD_GRAVITY_M_S2 = 9.80665

#: J [m²/s³] × T [days] → (km/s)²: SECONDS_PER_DAY / 1e6 (m/km)².
JT_TO_KM2_S2 = SECONDS_PER_DAY / 1e6
#: γ² = αw [kg/kW] J [m²/s³] / 2000 (Section II, γ² = αw J / 2 with kW = 1000 W).
GAMMA2_PER_ALPHA_J = 1.0 / 2000.0

#: Canonical distance unit: 1 AU [km].
DU_KM = AU_KM
#: Canonical time unit √(AU³/μ_sun) [s] (1 yr / 2π).
TU_S = math.sqrt(AU_KM**3 / MU_SUN_KM3_S2)
#: Canonical time unit [days] (58.13 days).
TU_DAYS = TU_S / SECONDS_PER_DAY
#: Canonical speed √(μ_sun/AU), Earth's circular speed at 1 AU [km/s].
VU_KM_S = math.sqrt(MU_SUN_KM3_S2 / AU_KM)
#: Canonical speed [m/s].
VU_M_S = VU_KM_S * 1e3
#: Canonical acceleration μ_sun/AU² [m/s²].
AU_M_S2 = MU_SUN_KM3_S2 / AU_KM**2 * 1e3
#: Canonical J: (μ_sun/AU²)² × TU [m²/s³].
JU_M2_S3 = AU_M_S2**2 * TU_S

#: A transfer's forward re-integration hits when it arrives within this [km] per AU of the
#: target's distance from the Sun (counted as at least 1 AU) ...
MISS_KM_PER_AU = 1000.0
#: ... and, for a rendezvous, within this of the target's velocity [m/s].
MISS_M_S = 1.0
