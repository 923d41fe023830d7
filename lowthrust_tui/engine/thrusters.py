"""Thruster models: efficiency eta(C) and specific mass alpha_F(C) (Sections II-III).

Every model answers its value and its derivative with respect to C, which the
constant-thrust optima need (Eqs. 15 and 21 of Section II use eta' and alpha_F').

Units: C and d in km/s, alpha_F in kg/kW, derivatives per km/s.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np

from ._common import plain

__all__ = [
    "Efficiency",
    "HypotheticalEfficiency",
    "CallableEfficiency",
    "TabulatedEfficiency",
    "as_efficiency",
    "fit_efficiency_parameter",
    "thruster_efficiency",
    "thruster_efficiency_derivative",
    "ThrusterMass",
    "ExponentialThrusterMass",
    "DampedCosineThrusterMass",
    "PolynomialThrusterMass",
    "CallableThrusterMass",
    "ZERO_THRUSTER_MASS",
    "THRUSTER_MASS_MODEL_NAMES",
    "thruster_mass_model",
    "as_thruster_mass",
    "thruster_specific_mass",
    "thruster_mass_polynomial",
    "TABLE_III_2_NODES_KM_S",
]

TABLE_III_2_NODES_KM_S = (20.0, 40.0, 60.0, 80.0, 100.0)


def thruster_efficiency(C, d):
    """Hypothetical thruster efficiency eta = 1/(1 + (d/C)^2) (Section II, Fig. II-1).

    C : exhaust velocity [km/s]
    d : efficiency parameter [km/s]

    >>> round(thruster_efficiency(56.268, 20.0), 5)
    0.88783
    """
    C = np.asarray(C, dtype=float)
    d = np.asarray(d, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        C2 = C * C
        eta = C2 / (C2 + d * d)
    if d.ndim or d == 0:
        eta = np.where(d == 0, 1.0, eta)
    return plain(eta)


def thruster_efficiency_derivative(C, d):
    """d eta/dC [1/(km/s)] of the hypothetical efficiency: 2 C d^2 / (C^2 + d^2)^2.

    >>> round(thruster_efficiency_derivative(20.0, 20.0), 6)
    0.025
    """
    C = np.asarray(C, dtype=float)
    d = np.asarray(d, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        out = 2.0 * C * d**2 / (C**2 + d**2) ** 2
    return plain(np.where(d == 0, 0.0, out))


class Efficiency:
    """A thruster efficiency curve eta(C): value and slope, on arrays of C [km/s]."""

    def eta(self, C):
        """Efficiency eta(C) [-]."""
        raise NotImplementedError

    def deta_dC(self, C):
        """Slope d eta/dC [1/(km/s)]."""
        raise NotImplementedError

    def __call__(self, C):
        return self.eta(C)

    def log_slope(self, C):
        """eta' C / eta, the combination Eqs. (14), (15) and (21) of Section II use."""
        C = np.asarray(C, dtype=float)
        return self.deta_dC(C) * C / self.eta(C)


@dataclass(frozen=True)
class HypotheticalEfficiency(Efficiency):
    """eta = 1/(1 + (d/C)^2) with efficiency parameter ``d`` [km/s] (Fig. II-1)."""

    d: float

    def eta(self, C):
        return thruster_efficiency(C, self.d)

    def deta_dC(self, C):
        return thruster_efficiency_derivative(C, self.d)

    def log_slope(self, C):
        # eta' C / eta = 2 (1 - eta) for this curve
        return 2.0 * (1.0 - thruster_efficiency(C, self.d))


def _central_difference(func: Callable, C):
    C = np.asarray(C, dtype=float)
    h = 1e-6 * np.maximum(np.abs(C), 1e-3)
    return (np.asarray(func(C + h)) - np.asarray(func(C - h))) / (2.0 * h)


@dataclass(frozen=True)
class CallableEfficiency(Efficiency):
    """Any vectorised callable eta(C); slope from ``derivative`` or central differences."""

    func: Callable
    derivative: Callable | None = None

    def eta(self, C):
        return np.asarray(self.func(np.asarray(C, dtype=float)), dtype=float)

    def deta_dC(self, C):
        if self.derivative is not None:
            return np.asarray(self.derivative(np.asarray(C, dtype=float)), dtype=float)
        return _central_difference(self.eta, C)


class TabulatedEfficiency(Efficiency):
    """eta(C) from a table, interpolated smoothly (monotone cubic, PCHIP).

    C_km_s : table exhaust velocities [km/s], increasing
    eta    : efficiencies there (0 < eta <= 1)

    Outside the table the end values are held (slope 0).

    >>> curve = TabulatedEfficiency([20, 40, 60, 80], [0.5, 0.8, 0.9, 0.94])
    >>> round(float(curve.eta(40.0)), 6)
    0.8
    """

    def __init__(self, C_km_s, eta):
        C = np.asarray(C_km_s, dtype=float)
        e = np.asarray(eta, dtype=float)
        if C.ndim != 1 or C.size < 2 or C.shape != e.shape:
            raise ValueError("an efficiency table needs two equal-length lists of 2+ values")
        if np.any(np.diff(C) <= 0):
            raise ValueError("efficiency table: C values must increase")
        if np.any((e <= 0) | (e > 1)):
            raise ValueError("efficiency table: eta values must lie in (0, 1]")
        self.C_km_s = C
        self.table_eta = e
        from scipy.interpolate import PchipInterpolator

        self._spline = PchipInterpolator(C, e, extrapolate=False)
        self._slope = self._spline.derivative()

    def eta(self, C):
        Cc = np.clip(np.asarray(C, dtype=float), self.C_km_s[0], self.C_km_s[-1])
        return self._spline(Cc)

    def deta_dC(self, C):
        C = np.asarray(C, dtype=float)
        inside = (C >= self.C_km_s[0]) & (C <= self.C_km_s[-1])
        Cc = np.clip(C, self.C_km_s[0], self.C_km_s[-1])
        return np.where(inside, self._slope(Cc), 0.0)


def as_efficiency(obj) -> Efficiency:
    """An :class:`Efficiency` from ``d`` [km/s], a callable, a (C, eta) table or a curve."""
    if isinstance(obj, Efficiency):
        return obj
    if isinstance(obj, int | float | np.floating | np.integer):
        return HypotheticalEfficiency(float(obj))
    if callable(obj):
        return CallableEfficiency(obj)
    if isinstance(obj, dict):
        return TabulatedEfficiency(obj["C_km_s"], obj["eta"])
    if isinstance(obj, tuple | list) and len(obj) == 2:
        return TabulatedEfficiency(obj[0], obj[1])
    raise ValueError(f"cannot make an efficiency curve from {obj!r}")


def fit_efficiency_parameter(C_km_s, eta) -> float:
    """d [km/s] of the hypothetical curve closest (least squares) to a tabulated eta(C).

    Section III: "the efficiency parameter, d, is estimated by fitting (approximately) the
    hypothetical efficiency functions to the given thruster curve".

    >>> C = [20.0, 40.0, 60.0, 80.0]
    >>> round(fit_efficiency_parameter(C, [thruster_efficiency(c, 25.0) for c in C]), 6)
    25.0
    """
    from scipy.optimize import minimize_scalar

    C = np.asarray(C_km_s, dtype=float)
    e = np.asarray(eta, dtype=float)

    def misfit(d):
        return float(np.sum((thruster_efficiency(C, d) - e) ** 2))

    upper = 10.0 * float(C.max())
    return float(minimize_scalar(misfit, bounds=(0.0, upper), method="bounded",
                                 options={"xatol": 1e-10 * upper}).x)


# --------------------------------------------------------------------------------------
# Thruster specific mass alpha_F(C)


class ThrusterMass:
    """A thruster specific-mass curve alpha_F(C) [kg/kW] with its slope [kg/kW per km/s].

    The handbook's fits (Tables III-1, III-3) cover C = 20 ... 100 km/s; extrapolated they
    go negative (contact-1 beyond ~127 km/s, contact-2 beyond ~193 km/s), which the optimum
    C would exploit (mu_L + mu_w above mu_1): they are clipped at zero mass there.
    """

    def alpha_f(self, C):
        raise NotImplementedError

    def dalpha_f_dC(self, C):
        raise NotImplementedError

    def __call__(self, C):
        return self.alpha_f(C)


@dataclass(frozen=True)
class ZeroThrusterMass(ThrusterMass):
    """No thruster mass: the simplified payload definition."""

    def alpha_f(self, C):
        return np.zeros_like(np.asarray(C, dtype=float))

    def dalpha_f_dC(self, C):
        return np.zeros_like(np.asarray(C, dtype=float))


ZERO_THRUSTER_MASS = ZeroThrusterMass()


@dataclass(frozen=True)
class ExponentialThrusterMass(ThrusterMass):
    """Table III-1: alpha_F = a1 exp(-s1 x) + a2 exp(-s2 x), x = C/20 - 1 (C in km/s)."""

    a1: float
    s1: float
    a2: float
    s2: float

    def _raw(self, C):
        x = np.asarray(C, dtype=float) / 20.0 - 1.0
        return self.a1 * np.exp(-self.s1 * x) + self.a2 * np.exp(-self.s2 * x)

    def alpha_f(self, C):
        return np.maximum(self._raw(C), 0.0)  # extrapolated fits go negative: no mass

    def dalpha_f_dC(self, C):
        x = np.asarray(C, dtype=float) / 20.0 - 1.0
        slope = -(self.a1 * self.s1 * np.exp(-self.s1 * x)
                  + self.a2 * self.s2 * np.exp(-self.s2 * x)) / 20.0
        return np.where(self._raw(C) > 0.0, slope, 0.0)


@dataclass(frozen=True)
class DampedCosineThrusterMass(ThrusterMass):
    """Table III-1, contact 2: exp(-s x) [c cos(w x) + b sin(w x)], x = C/20 - 1, w [rad]."""

    s: float
    c: float
    b: float
    w: float

    def _raw(self, C):
        x = np.asarray(C, dtype=float) / 20.0 - 1.0
        return np.exp(-self.s * x) * (self.c * np.cos(self.w * x) + self.b * np.sin(self.w * x))

    def alpha_f(self, C):
        return np.maximum(self._raw(C), 0.0)  # negative beyond ~190 km/s: no mass

    def dalpha_f_dC(self, C):
        x = np.asarray(C, dtype=float) / 20.0 - 1.0
        e = np.exp(-self.s * x)
        cos, sin = np.cos(self.w * x), np.sin(self.w * x)
        d_dx = e * ((-self.s * self.c + self.w * self.b) * cos
                    + (-self.s * self.b - self.w * self.c) * sin)
        return np.where(self._raw(C) > 0.0, d_dx / 20.0, 0.0)


@dataclass(frozen=True)
class PolynomialThrusterMass(ThrusterMass):
    """Tables III-2/III-3: alpha_F = sum a_k (C/20)^k, k = 0..4 (C in km/s)."""

    coefficients: tuple[float, ...]

    def _raw(self, C):
        u = np.asarray(C, dtype=float) / 20.0
        return np.polynomial.polynomial.polyval(u, self.coefficients)

    def alpha_f(self, C):
        return np.maximum(self._raw(C), 0.0)  # extrapolated fits go negative: no mass

    def dalpha_f_dC(self, C):
        u = np.asarray(C, dtype=float) / 20.0
        slope = np.polynomial.polynomial.polyder(self.coefficients)
        return np.where(self._raw(C) > 0.0,
                        np.polynomial.polynomial.polyval(u, slope) / 20.0, 0.0)


@dataclass(frozen=True)
class CallableThrusterMass(ThrusterMass):
    """Any vectorised callable alpha_F(C); slope from ``derivative`` or central differences."""

    func: Callable
    derivative: Callable | None = None

    def alpha_f(self, C):
        return np.asarray(self.func(np.asarray(C, dtype=float)), dtype=float)

    def dalpha_f_dC(self, C):
        if self.derivative is not None:
            return np.asarray(self.derivative(np.asarray(C, dtype=float)), dtype=float)
        return _central_difference(self.alpha_f, C)


@cache
def _thruster_data() -> dict:
    text = resources.files("lowthrust_tui.engine").joinpath("data/thruster_mass.toml")
    return tomllib.loads(text.read_text(encoding="utf-8"))


def thruster_mass_polynomial(alpha_f_nodes):
    """Table III-2: polynomial coefficients (a0..a4) from alpha_F at C = 20, 40, ..., 100 km/s.

    alpha_f_nodes : the five alpha_F values [kg/kW] at the nodes (last axis)

    Solves the Vandermonde system in u = C/20 = 1..5 exactly, which is the D-matrix of
    Table III-2 applied to the node values.

    >>> [round(a, 4) for a in thruster_mass_polynomial([0.59, 0.35, 0.20, 0.10, 0.05])]
    [1.0, -0.5317, 0.1433, -0.0233, 0.0017]
    """
    values = np.asarray(alpha_f_nodes, dtype=float)
    if values.shape[-1] != 5:
        raise ValueError("Table III-2 needs exactly five alpha_F values (C = 20..100 km/s)")
    vandermonde = np.vander(np.arange(1.0, 6.0), 5, increasing=True)
    coefficients = np.linalg.solve(vandermonde, values.T).T
    if coefficients.ndim == 1:
        return tuple(float(a) for a in coefficients)
    return coefficients


@cache
def _named_models() -> dict[str, ThrusterMass]:
    data = _thruster_data()
    models: dict[str, ThrusterMass] = {"none": ZERO_THRUSTER_MASS}
    for name, p in data["exponential"].items():
        models[name] = ExponentialThrusterMass(p["a1"], p["s1"], p["a2"], p["s2"])
    for name, p in data["damped-cosine"].items():
        w = math.radians(p["w_deg"] + p["w_arcmin"] / 60.0)
        models[name] = DampedCosineThrusterMass(p["s"], p["c"], p["b"], w)
    for name, nodes in data["polynomial-nodes"].items():
        models[f"{name}-polynomial"] = PolynomialThrusterMass(thruster_mass_polynomial(nodes))
    return models


THRUSTER_MASS_MODEL_NAMES = (
    "none",
    "electron-bombardment-1",
    "electron-bombardment-2",
    "contact-1",
    "contact-2",
    "electron-bombardment-1-polynomial",
    "electron-bombardment-2-polynomial",
    "contact-1-polynomial",
    "contact-2-polynomial",
)


def thruster_mass_model(name: str) -> ThrusterMass:
    """A named alpha_F(C) model: Table III-1 fits by name, Table III-3 with '-polynomial'."""
    models = _named_models()
    key = name.strip().lower()
    if key not in models:
        import difflib

        hint = difflib.get_close_matches(key, list(models), n=1)
        extra = f" (did you mean {hint[0]!r}?)" if hint else ""
        raise ValueError(f"unknown thruster specific-mass model {name!r}{extra}")
    return models[key]


def as_thruster_mass(obj) -> ThrusterMass:
    """A :class:`ThrusterMass` from None (no thruster mass), a model name, or a callable."""
    if obj is None:
        return ZERO_THRUSTER_MASS
    if isinstance(obj, ThrusterMass):
        return obj
    if isinstance(obj, str):
        return thruster_mass_model(obj)
    if callable(obj):
        return CallableThrusterMass(obj)
    raise ValueError(f"cannot make a thruster specific-mass model from {obj!r}")


def thruster_specific_mass(model_name: str, C):
    """Thruster specific mass alpha_F(C) [kg/kW] of a named model (Tables III-1, III-3).

    model_name : "electron-bombardment-1", "electron-bombardment-2", "contact-1",
                 "contact-2" (Table III-1 fits) or the same with "-polynomial" (Table III-3)
    C          : exhaust velocity [km/s]

    >>> round(float(thruster_specific_mass("electron-bombardment-1", 20.0)), 5)
    4.10021
    """
    return plain(thruster_mass_model(model_name).alpha_f(C))
