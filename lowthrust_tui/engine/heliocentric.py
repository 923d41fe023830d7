"""Heliocentric trajectory requirements: the power-law fits of Table IV-1 (Section IV).

    J_H  = J_hat_H  (T_H / T_hat_H) ** m_H      [m^2/s^3]
    T_HP = T_hat_HP (T_H / T_hat_H) ** m_HP     [days]

The text's equation repeats the exponent m_H in the powered-time law; the table header's
m_HP is the right one (with m_H the Section VI-A example would give T_HP far below 453.20 d).
The fits were made for constant-thrust, constant-power trajectories with optimal coast,
alpha_w = 5 kg/kW and d = 20 km/s, over the trip-time ranges stored with each fit.
"""

from __future__ import annotations

import functools
import tomllib
from dataclasses import dataclass
from importlib import resources

import numpy as np

from ._common import EngineResult, as_arrays, describe_infeasible, finish

__all__ = ["HeliocentricResult", "heliocentric_requirement", "heliocentric_fits"]

KINDS = ("rendezvous", "flyby")


@functools.cache
def heliocentric_fits() -> dict:
    """Table IV-1 as stored in ``data/table_iv1.toml``: {kind: {target: parameters}}.

    >>> heliocentric_fits()["flyby"]["saturn"]["J_hat_H"]
    30.23
    """
    path = resources.files("lowthrust_tui.engine").joinpath("data/table_iv1.toml")
    data = tomllib.loads(path.read_text("utf-8"))
    return {kind: data[kind] for kind in KINDS}


@dataclass(frozen=True)
class HeliocentricResult(EngineResult):
    """Heliocentric J and powered time from Table IV-1.

    J_H [m^2/s^3], T_HP [days]; ``in_range`` is False outside the trip-time range the fit
    was made on (the value is still returned); ``feasible`` is False for a combination the
    table has no data for (Uranus rendezvous) or a non-positive trip time.
    """

    J_H: float | np.ndarray
    T_HP: float | np.ndarray
    in_range: bool | np.ndarray
    T_min: float
    T_max: float
    feasible: bool | np.ndarray
    reason: str


_MESSAGES = {
    1: "trip time must be positive",
    2: "Table IV-1 has no data for this combination",
}


def heliocentric_requirement(target: str, kind: str = "rendezvous", T_H=None) -> HeliocentricResult:
    """Heliocentric J_H and powered time T_HP (Section IV, Table IV-1).

    Parameters
    ----------
    target : str
        "Mercury", "Jupiter", "Saturn" or "Uranus" (case-insensitive).
    kind : str
        "rendezvous" or "flyby". Uranus rendezvous is not in the table: the answer is NaN
        with ``feasible=False`` and a reason (an unknown target or kind raises ValueError).
    T_H : float or array
        Heliocentric travel time [days].

    Returns
    -------
    HeliocentricResult
        J_H [m^2/s^3], T_HP [days], in_range, T_min/T_max [days] of the fit.

    >>> r = heliocentric_requirement("Saturn", "flyby", 884.73)
    >>> round(r.J_H, 3), round(r.T_HP, 1), r.in_range
    (13.558, 453.2, True)
    """
    kind_key = str(kind).strip().casefold()
    if kind_key not in KINDS:
        raise ValueError(f"unknown trajectory kind {kind!r}; choose 'rendezvous' or 'flyby'")
    name = str(target).strip().casefold()
    known = set(heliocentric_fits()["flyby"]) | set(heliocentric_fits()["rendezvous"])
    if name not in known:
        raise ValueError(
            f"unknown heliocentric target {target!r}; Table IV-1 covers "
            + ", ".join(sorted(n.capitalize() for n in known))
        )
    if T_H is None:
        raise ValueError("T_H (heliocentric travel time, days) is required")
    (t,), scalar = as_arrays(T_H)
    fit = heliocentric_fits()[kind_key].get(name)
    if fit is None:
        nan = np.full(t.shape, np.nan)
        feasible = np.zeros(t.shape, dtype=bool)
        reason = f"Table IV-1 has no data for {name.capitalize()} {kind_key}"
        if not scalar:
            reason += f" (infeasible at {t.size} of {t.size} points)"
        values = {"J_H": nan, "T_HP": nan.copy(), "in_range": feasible.copy(),
                  "feasible": feasible}
        values = finish(scalar, values)
        return HeliocentricResult(T_min=np.nan, T_max=np.nan, reason=reason, **values)
    ok = np.isfinite(t) & (t > 0)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        ratio = np.where(ok, t, np.nan) / fit["T_hat_H"]
        J_H = fit["J_hat_H"] * ratio ** fit["m_H"]
        T_HP = fit["T_hat_HP"] * ratio ** fit["m_HP"]
    in_range = ok & (t >= fit["T_min"]) & (t <= fit["T_max"])
    codes = np.where(ok, 0, 1)
    reason = describe_infeasible(ok, codes, _MESSAGES, scalar)
    values = finish(scalar, {"J_H": J_H, "T_HP": T_HP, "in_range": in_range, "feasible": ok})
    return HeliocentricResult(T_min=fit["T_min"], T_max=fit["T_max"], reason=reason, **values)
