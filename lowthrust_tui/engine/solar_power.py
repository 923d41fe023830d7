"""Solar-electric power: the array's power against distance from the Sun, bus power, margin and
decay, with the handbook's constant (nuclear) power as the special case.

The array model is the one NASA's GMAT (``SolarPowerSystem``) and EMTG (power supply curve
type 0, "Sauer") both use for the power produced at r AU, as a fraction of the power at 1 AU:

    s(r) = (1/r²) (γ0 + γ1/r + γ2/r²) / (1 + γ3 r + γ4 r²)                      (1)

with the default coefficients of both programs, γ = (1.32077, −0.10848, −0.11665, 0.10843,
−0.01279) (GMAT ``SolarPowerSystem`` constructor, ``SolarCoeff1..5``; EMTG
``PyEMTG/MissionOptions.py``, ``solar_power_gamma``). With them s(1 AU) = 1.09564/1.09564 = 1:
their numerator and denominator sums are equal. Beyond the 1/r² of the sunlight, the curve
holds the array's rise in efficiency as it cools far out and its fall near the Sun.

The power the thrusters can use (EMTG's ``PowerSystem::evaluate_available_power``, GMAT's
``PowerSystem::GetThrustPower``, Englander's Eq. 16) is

    P_avail(r, t) = (1 − margin) (P_produced(r, t) − P_bus(r)),   never below 0      (2)
    P_produced(r, t) = P0 s(r) D(t),   P_bus(r) = B1 + B2/r + B3/r²                 (3)

with P0 the array's power at 1 AU at the start (t = 0). The yearly decay D(t) is one of two
laws, by name:

- ``"exponential"`` (EMTG): D = exp(−d t), d the decay rate per year, t in years (365.25 days);
- ``"compound"`` (GMAT): D = (1 − d)^t (GMAT's ``AnnualDecayRate`` is d in per cent).

For small d they agree to first order (d = 0.01: 0.99005 against 0.99 after a year).

Nuclear (the handbook's) power: P_produced = P0 D(t), the same at every distance.

Units: r in AU, powers in kW, t in years (days where the name says so), margin and decay as
fractions (not per cent).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._common import plain

__all__ = [
    "SOLAR_COEFFICIENTS_GMAT_EMTG", "DECAY_LAWS", "POWER_KINDS",
    "solar_power_fraction", "solar_power_fraction_derivative", "bus_power_kw",
    "power_decay_factor", "PowerSystem",
]

#: γ0 ... γ4 of Eq. (1): GMAT's SolarPowerSystem defaults (SolarCoeff1..5) and EMTG's
#: solar_power_gamma defaults (its γ5, γ6 are 0 and unused by this curve).
SOLAR_COEFFICIENTS_GMAT_EMTG = (1.32077, -0.10848, -0.11665, 0.10843, -0.01279)
DECAY_LAWS = ("exponential", "compound")
POWER_KINDS = ("solar", "nuclear")


def _coefficients(coefficients) -> tuple[float, float, float, float, float]:
    """γ0 ... γ4 as floats (None: the GMAT/EMTG defaults); ValueError if not five numbers."""
    if coefficients is None:
        return SOLAR_COEFFICIENTS_GMAT_EMTG
    try:
        values = tuple(float(c) for c in coefficients)
    except (TypeError, ValueError):
        raise ValueError(f"solar coefficients must be five numbers γ0 ... γ4, "
                         f"got {coefficients!r}") from None
    if len(values) != 5 or not all(math.isfinite(v) for v in values):
        raise ValueError(f"solar coefficients must be five finite numbers γ0 ... γ4, "
                         f"got {coefficients!r}")
    return values


def solar_power_fraction(r_au, coefficients=None):
    """Array power at r as a fraction of its power at 1 AU, s(r) (Eq. 1).

    Parameters
    ----------
    r_au : float or array
        Distance from the Sun [AU] (> 0; NaN elsewhere).
    coefficients : sequence of 5 floats, optional
        γ0 ... γ4 [-]; None = GMAT's and EMTG's defaults.

    Returns
    -------
    float or array
        s(r) [-]; 1 at 1 AU with the default coefficients.

    >>> round(solar_power_fraction(1.0), 12)
    1.0
    >>> round(solar_power_fraction(2.36), 4)    # Vesta's mean distance (1/r²: 0.1795)
    0.19
    >>> round(solar_power_fraction(2.0, (1.0, 0, 0, 0, 0)), 6)    # plain 1/r²
    0.25
    """
    g0, g1, g2, g3, g4 = _coefficients(coefficients)
    r = np.asarray(r_au, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (g0 + g1 / r + g2 / r**2) / (1.0 + g3 * r + g4 * r**2) / r**2
        s = np.where(r > 0, s, np.nan)
    return plain(s)


def solar_power_fraction_derivative(r_au, coefficients=None):
    """ds/dr of Eq. (1) [1/AU] (exact, by the quotient rule).

    >>> round(solar_power_fraction_derivative(1.0, (1.0, 0, 0, 0, 0)), 12)    # d(1/r²)/dr
    -2.0
    """
    g0, g1, g2, g3, g4 = _coefficients(coefficients)
    r = np.asarray(r_au, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        num = g0 / r**2 + g1 / r**3 + g2 / r**4
        dnum = -2.0 * g0 / r**3 - 3.0 * g1 / r**4 - 4.0 * g2 / r**5
        den = 1.0 + g3 * r + g4 * r**2
        dden = g3 + 2.0 * g4 * r
        out = np.where(r > 0, (dnum * den - num * dden) / den**2, np.nan)
    return plain(out)


def bus_power_kw(r_au, coefficients=(0.0, 0.0, 0.0)):
    """Bus (housekeeping) power P_bus = B1 + B2/r + B3/r² [kW] (Eq. 3; GMAT BusCoeff1..3,
    EMTG's quadratic bus model), the power that never reaches the thrusters.

    >>> bus_power_kw(2.0, (0.3, 0.2, 0.4))
    0.5
    """
    b1, b2, b3 = (float(b) for b in coefficients)
    r = np.asarray(r_au, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return plain(b1 + b2 / r + b3 / r**2)


def power_decay_factor(t_years, decay_per_year, law="exponential"):
    """Yearly decay D(t) of the power produced [-] (Eq. 3): ``"exponential"`` (EMTG)
    exp(−d t), ``"compound"`` (GMAT) (1 − d)^t; t in years, d as a fraction per year.

    >>> round(power_decay_factor(1.0, 0.01), 6), round(power_decay_factor(1.0, 0.01, "compound"), 6)
    (0.99005, 0.99)
    """
    if law not in DECAY_LAWS:
        raise ValueError(f"decay law must be one of {', '.join(DECAY_LAWS)}, got {law!r}")
    t = np.asarray(t_years, dtype=float)
    d = float(decay_per_year)
    if law == "exponential":
        return plain(np.exp(-d * t))
    return plain((1.0 - d) ** t)


@dataclass(frozen=True)
class PowerSystem:
    """A power plant: the solar array of Eqs. (1)-(3) or the handbook's constant (nuclear)
    power, with bus power, margin and decay. It is the power-weight object the solar-electric
    transfers take: :meth:`s` and :meth:`ds_dr`.

    Attributes
    ----------
    kind : {"solar", "nuclear"}
    power_1au_kw : float
        P0: the array's power at 1 AU at the start (nuclear: the plant's power) [kW].
    bus_kw : tuple of 3 floats
        B1 [kW], B2 [kW·AU], B3 [kW·AU²] of the bus power (Eq. 3).
    margin : float
        Power margin, the fraction of (produced − bus) held back [-], 0 ≤ margin < 1.
    decay_per_year : float
        d, the yearly decay rate [1/yr] (a fraction: 0.01 is 1 % a year).
    decay_law : {"exponential", "compound"}
        EMTG's or GMAT's decay law.
    coefficients : tuple of 5 floats
        γ0 ... γ4 of Eq. (1) (solar only).

    >>> p = PowerSystem("solar", 10.0)
    >>> round(p.available_kw(1.0), 6), round(p.available_kw(2.36), 3)
    (10.0, 1.9)
    >>> PowerSystem("nuclear", 10.0, bus_kw=(1.0, 0, 0)).s(5.0)
    0.9
    """

    kind: str = "solar"
    power_1au_kw: float = 1.0
    bus_kw: tuple = (0.0, 0.0, 0.0)
    margin: float = 0.0
    decay_per_year: float = 0.0
    decay_law: str = "exponential"
    coefficients: tuple = SOLAR_COEFFICIENTS_GMAT_EMTG

    def __post_init__(self):
        if self.kind not in POWER_KINDS:
            raise ValueError(f"power kind must be 'solar' or 'nuclear', got {self.kind!r}")
        if not (math.isfinite(self.power_1au_kw) and self.power_1au_kw > 0):
            raise ValueError(f"power at 1 AU must be a positive number of kW, "
                             f"got {self.power_1au_kw!r}")
        bus = tuple(float(b) for b in np.atleast_1d(self.bus_kw))
        bus = (bus + (0.0, 0.0, 0.0))[:3]
        if not all(math.isfinite(b) for b in bus):
            raise ValueError(f"bus power coefficients must be finite, got {self.bus_kw!r}")
        object.__setattr__(self, "bus_kw", bus)
        if not 0.0 <= self.margin < 1.0:
            raise ValueError(f"power margin must be a fraction in [0, 1), got {self.margin!r}")
        if not 0.0 <= self.decay_per_year < 1.0:
            raise ValueError(f"decay must be a fraction per year in [0, 1), "
                             f"got {self.decay_per_year!r}")
        if self.decay_law not in DECAY_LAWS:
            raise ValueError(f"decay law must be one of {', '.join(DECAY_LAWS)}, "
                             f"got {self.decay_law!r}")
        object.__setattr__(self, "coefficients", _coefficients(self.coefficients))

    def produced_kw(self, r_au, t_years=0.0):
        """Power produced at r [AU] after t years [kW] (Eq. 3)."""
        shape = self.power_1au_kw * power_decay_factor(t_years, self.decay_per_year,
                                                       self.decay_law)
        if self.kind == "nuclear":
            return plain(shape * np.ones_like(np.asarray(r_au, dtype=float)))
        return plain(shape * np.asarray(solar_power_fraction(r_au, self.coefficients)))

    def available_kw(self, r_au, t_years=0.0):
        """Power left for the thrusters at r [AU] after t years [kW] (Eq. 2), ≥ 0."""
        raw = (1.0 - self.margin) * (np.asarray(self.produced_kw(r_au, t_years))
                                     - np.asarray(bus_power_kw(r_au, self.bus_kw)))
        return plain(np.maximum(raw, 0.0))

    def s(self, r_au):
        """The power weight P_avail(r, 0)/P0 [-]: the solar-electric J's s(r)."""
        return plain(np.asarray(self.available_kw(r_au)) / self.power_1au_kw)

    def ds_dr(self, r_au):
        """d s/dr [1/AU] of :meth:`s` (0 where the available power is clipped at 0)."""
        r = np.asarray(r_au, dtype=float)
        b1, b2, b3 = self.bus_kw
        with np.errstate(divide="ignore", invalid="ignore"):
            dbus = -b2 / r**2 - 2.0 * b3 / r**3
        if self.kind == "nuclear":
            dprod = np.zeros_like(r)
        else:
            dprod = self.power_1au_kw * np.asarray(
                solar_power_fraction_derivative(r, self.coefficients))
        out = (1.0 - self.margin) * (dprod - dbus) / self.power_1au_kw
        return plain(np.where(np.asarray(self.s(r)) > 0, out, 0.0))

    def s_symbolic(self, r):
        """s(r) as an algebraic expression of r (a CasADi symbol, for direct methods; no
        clamp at zero power)."""
        g0, g1, g2, g3, g4 = self.coefficients
        b1, b2, b3 = self.bus_kw
        P0 = self.power_1au_kw
        produced = P0 if self.kind == "nuclear" else \
            P0 * (g0 + g1 / r + g2 / r**2) / (1 + g3 * r + g4 * r**2) / r**2
        return (1.0 - self.margin) * (produced - (b1 + b2 / r + b3 / r**2)) / P0

    @property
    def is_constant(self) -> bool:
        """True when s(r) ≡ 1 (nuclear without bus power or margin): the handbook's case."""
        return (self.kind == "nuclear" and self.bus_kw == (0.0, 0.0, 0.0)
                and self.margin == 0.0)
