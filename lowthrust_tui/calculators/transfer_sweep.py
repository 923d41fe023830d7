"""Transfer sweep: computed minimum-J heliocentric transfers over a range of trip times.

A Table IV-1 column for any target: minimum-J transfers between coplanar circular orbits
(free phase, the optimum central angle, as Table IV-1 assumes, or a given departure phase)
for a :class:`SweepRequest` (origin and target planet or circular orbit [AU], rendezvous or
flyby, variable or constant thrust sized at αw [kg/kW] and d [km/s], trip times T_H
[days]). :func:`compute` is the one way to it, for the app's Transfers screen and for
``lowthrust transfer`` alike: the transfers solved and cached by
:func:`lowthrust_tui.computed.transfer_rows` (only trip times not solved before are solved,
continued from one to the next), Table IV-1's power-law fit of the sweep, the table's own J
beside it where it has the case, and for constant thrust the payload fraction. Also here:
the mission values that put the result into a mission (:func:`fit_values`,
:func:`computed_values`) and the plot data (:func:`J_plot`, :func:`path_plot`).

Units: days, AU, J in m²/s³, V∞ in km/s, angles in degrees, αw in kg/kW, d in km/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from lowthrust_tui import schema
from lowthrust_tui.engine.ranges import (
    EFFICIENCY_PARAMETER_KM_S,
    ORBIT_RADIUS_AU,
    SPECIFIC_MASS_KG_PER_KW,
    Range,
)
from lowthrust_tui.errors import LowThrustError
from lowthrust_tui.schema import NumberRange

__all__ = ["DAYS", "FIT_PATHS", "MAX_POINTS", "NAMES", "PHASE_DEG", "POINTS", "RADIUS",
           "SweepRequest", "SweepResult", "J_plot", "check_request", "compute", "clipped",
           "computed_values", "days_around", "default_days", "fit_ok", "fit_values",
           "mission_sizing",
           "parse_case", "parse_request", "path_plot", "target_values"]

#: the trip times a sweep may ask for [days]: the solver's own (engine.ranges)
DAYS = schema.TRIP_TIME_RANGE
#: how many trip times the Transfers screen solves (its table shows one row each)
POINTS = NumberRange(2, 60)
#: most trip times one sweep solves (``lowthrust transfer``; 200 points to 100 AU are
#: about 40 s of CPU)
MAX_POINTS = 200
#: a circular target orbit's radius [AU]: the solver's own (engine.ranges)
RADIUS = NumberRange(ORBIT_RADIUS_AU.minimum, ORBIT_RADIUS_AU.maximum)
#: a given departure phase, target minus spacecraft [deg]
PHASE_DEG = Range(-360.0, 360.0, "deg", "departure phase, target minus spacecraft")
#: what :func:`check_request` calls the request's numbers in a refusal
NAMES = {"alpha_w": "alpha_w", "d": "d", "phase_deg": "departure phase"}
#: the mission's heliocentric fit constants (replaced by "use computed")
FIT_PATHS = tuple(f"heliocentric.{k}" for k in schema.FIT_GROUPS["heliocentric"])


@dataclass(frozen=True)
class SweepRequest:
    """One sweep: origin and target (a planet name, or a circular orbit's radius [AU] as a
    number or its text), kind ("rendezvous"/"flyby"), thrust ("variable"/"constant"), the
    trip times [days]; constant thrust is sized at ``alpha_w`` [kg/kW] and ``d`` [km/s]
    (Table IV-1's 5 and 20); ``phase_deg`` [deg] a given departure phase (None: the optimum
    phase)."""

    origin: str | float
    target: str | float
    kind: str
    thrust: str
    T_days: tuple[float, ...]
    alpha_w: float = 5.0
    d: float = 20.0
    phase_deg: float | None = None

    @property
    def origin_name(self) -> str:
        return _body_name(self.origin)

    @property
    def target_name(self) -> str:
        return _body_name(self.target)


def _body_name(body) -> str:
    """``Mars``, or ``2.8 AU orbit`` for a radius."""
    if isinstance(body, str):
        try:
            return f"{float(body):g} AU orbit"
        except ValueError:
            return body.capitalize()
    return f"{body:g} AU orbit"


def _number(text, rng: NumberRange, name: str) -> float:
    try:
        return rng.parse(text)
    except ValueError as exc:
        raise LowThrustError(str(exc), name) from None


def parse_case(origin, target, radius_text, kind, thrust) -> SweepRequest:
    """The case the form describes (origin, target, kind, thrust; no trip times): what
    "Use computed" puts into the mission; a
    :class:`~lowthrust_tui.errors.LowThrustError` with a one-line reason."""
    if target == "orbit":
        target = _number(radius_text, RADIUS, "target radius (AU)")
    elif target == origin:
        raise LowThrustError("the target is the origin")
    return SweepRequest(origin, target, kind, thrust, ())


def parse_request(origin, target, radius_text, kind, thrust, lo_text, hi_text, n_text
                  ) -> SweepRequest:
    """A :class:`SweepRequest` from the form's values, or a
    :class:`~lowthrust_tui.errors.LowThrustError` with a one-line reason.

    >>> request = parse_request("earth", "orbit", "2.8", "flyby", "variable", "200", "800",
    ...                         "3")
    >>> request.target, [round(t, 6) for t in request.T_days]
    (2.8, [200.0, 400.0, 800.0])
    """
    lo = _number(lo_text, DAYS, "from (days)")
    hi = _number(hi_text, DAYS, "to (days)")
    n = _number(n_text, POINTS, "points")
    if n != int(n):
        raise LowThrustError("must be a whole number", "points")
    if hi <= lo:
        raise LowThrustError("to (days) must be above from (days)")
    case = parse_case(origin, target, radius_text, kind, thrust)
    T = tuple(float(t) for t in np.geomspace(lo, hi, int(n)))
    return SweepRequest(case.origin, case.target, kind, thrust, T)


def default_days(target: str) -> tuple[float, float]:
    """Table IV-1's trip-time range [days] where it has the target, else 0.6-2 Hohmann
    times (a planet of the table, else a 2.8 AU orbit)."""
    from lowthrust_tui.engine import DAYS_PER_YEAR, PLANETS, heliocentric_fits

    for kind in ("rendezvous", "flyby"):
        fit = heliocentric_fits()[kind].get(target)
        if fit:
            return fit["T_min"], fit["T_max"]
    r = PLANETS[target].distance_au if target in PLANETS else 2.8
    hohmann = DAYS_PER_YEAR * 0.5 * ((1.0 + r) / 2.0) ** 1.5
    return clipped(round(0.6 * hohmann, -1), round(2.0 * hohmann, -1))


def clipped(lo: float, hi: float) -> tuple[float, float]:
    """A trip-time range [days] inside the one a sweep takes (:data:`DAYS`): Neptune's
    0.6-2 Hohmann times reached 22360 d, past the sweep's own 20000."""
    lo = min(max(lo, DAYS.minimum), DAYS.maximum / 2)
    return lo, max(min(hi, DAYS.maximum), lo * 2)


def days_around(T_H: float) -> tuple[float, float]:
    """The sweep's range [days] around a mission's heliocentric time ``T_H`` [days]:
    T_H/1.5 to 1.5 T_H, rounded to 10 d, inside :data:`DAYS` (a 4000-day
    Neptune mission was offered 6710-22360 d).

    >>> days_around(2187.2)
    (1460.0, 3280.0)
    """
    return clipped(round(T_H / 1.5, -1), round(1.5 * T_H, -1))


def mission_sizing(values) -> tuple[float, float, str]:
    """(αw [kg/kW], d [km/s], whose) a constant-thrust sweep is sized at for the mission
    ``values`` (flat, ``section.key``): the mission's own (its computed curve's,
    :func:`lowthrust_tui.analysis.constant_thrust_sizing`), else Table IV-1's 5 kg/kW and
    20 km/s when the mission's cannot be read; ``whose`` says which."""
    from lowthrust_tui.analysis import constant_thrust_sizing
    from lowthrust_tui.session import nest

    try:
        alpha_w, d = constant_thrust_sizing(nest(dict(values)))
    except (LowThrustError, KeyError, TypeError, ValueError):
        return 5.0, 20.0, "Table IV-1's"
    if not (SPECIFIC_MASS_KG_PER_KW.contains(alpha_w) and EFFICIENCY_PARAMETER_KM_S.contains(d)):
        return 5.0, 20.0, "Table IV-1's"
    return alpha_w, d, "the mission's"


def check_request(request: SweepRequest, names: dict[str, str] | None = None
                  ) -> SweepRequest:
    """The request with its kind and thrust normalised, every value checked against the
    solver's ranges (engine.ranges) before anything is solved; a
    :class:`~lowthrust_tui.errors.LowThrustError` naming the range otherwise ("NAME must be
    between ...", NAME from ``names`` over :data:`NAMES`: the command line's options)."""
    from lowthrust_tui.engine import transfers

    names = {**NAMES, **(names or {})}
    checks = [(SPECIFIC_MASS_KG_PER_KW, request.alpha_w, names["alpha_w"]),
              (EFFICIENCY_PARAMETER_KM_S, request.d, names["d"])]
    if request.phase_deg is not None:
        checks.append((PHASE_DEG, request.phase_deg, names["phase_deg"]))
    try:
        for body in (request.origin, request.target):
            transfers.resolve_radius_au(body)
        kind, thrust = transfers.check_kind_thrust(request.kind, request.thrust)
        days = tuple(transfers.check_trip_days(T) for T in request.T_days)
        for rng, value, name in checks:
            rng.check(value, name)
    except ValueError as exc:
        raise LowThrustError(str(exc)) from None
    if not days:
        raise LowThrustError("give at least one trip time")
    if len(days) > MAX_POINTS:
        raise LowThrustError(f"{len(days)} trip times; at most {MAX_POINTS}")
    return SweepRequest(request.origin, request.target, kind, thrust, days,
                        float(request.alpha_w), float(request.d), request.phase_deg)


@dataclass(frozen=True)
class SweepResult:
    """A computed sweep: ``rows``, one dict per trip time (the keys of
    :data:`lowthrust_tui.computed.TRANSFER_ROW_KEYS`; constant thrust adds ``mu_L``, and
    ``J_table_iv1`` [m²/s³] is Table IV-1's J where it has the case), the power-law ``fit``
    (:class:`~lowthrust_tui.engine.transfers.PowerLawFit`), the orbit radii [AU], Table
    IV-1's constants for the case (``table_iv1``, or None) and each trip time's path
    (r [AU], θ [rad] arrays; None when not converged or not kept)."""

    request: SweepRequest
    r0_au: float
    r1_au: float
    rows: tuple[dict, ...]
    fit: Any
    table_iv1: dict | None = None
    paths: tuple = ()

    def column(self, name: str) -> np.ndarray:
        """One column of the rows as floats (NaN where missing)."""
        return np.array([row.get(name, math.nan) for row in self.rows], dtype=float)

    T_days = property(lambda self: self.column("T_days"))
    J = property(lambda self: self.column("J"))

    @property
    def converged(self) -> np.ndarray:
        return np.array([bool(row["converged"]) for row in self.rows], dtype=bool)

    def payload(self) -> dict[str, Any]:
        """The sweep as ``lowthrust transfer --json`` writes it (rows without paths)."""
        req = self.request
        out = {"origin": str(req.origin), "target": str(req.target), "kind": req.kind,
               "thrust": req.thrust, "r0_au": self.r0_au, "r1_au": self.r1_au,
               "points": [dict(row) for row in self.rows], "fit": self.fit.as_dict(),
               "table_iv1": self.table_iv1}
        if req.thrust == "constant":
            out.update(alpha_w_kg_per_kw=req.alpha_w, d_km_s=req.d)
        return out


def compute(request: SweepRequest, progress=None) -> SweepResult:
    """The sweep (:class:`SweepResult`): one transfer per trip time, solved once and cached
    (:func:`lowthrust_tui.computed.transfer_rows`, with the paths of this process's
    solves), ``progress(done, total)`` after each (a cancel stops it there, the rows solved
    by then kept); a refused case is a :class:`~lowthrust_tui.errors.LowThrustError` saying
    why."""
    from lowthrust_tui.computed import transfer_rows
    from lowthrust_tui.engine import transfers

    req = check_request(request)
    try:
        rows = transfer_rows(req.origin, req.target, req.kind, list(req.T_days),
                             thrust=req.thrust, alpha_w=req.alpha_w, d=req.d,
                             phase_deg=req.phase_deg, progress=progress, paths=True)
    except ValueError as exc:  # a case the solver refuses, in its words
        raise LowThrustError(f"refused: {exc}") from None
    paths = tuple(row.pop("path") for row in rows)
    for row in rows:
        if req.thrust != "constant":
            row.pop("C_km_s", None)
            row.pop("mu_w", None)
        else:
            row["mu_L"] = _mu_L(row, req.alpha_w, req.d)
    table_iv1 = _beside_table_iv1(req, rows)
    fit = transfers.fit_power_law([r["T_days"] for r in rows], [r["J"] for r in rows],
                                  [r["T_powered_days"] for r in rows])
    return SweepResult(req, transfers.resolve_radius_au(req.origin),
                       transfers.resolve_radius_au(req.target), tuple(rows), fit,
                       table_iv1, paths)


def _mu_L(row: dict, alpha_w: float, d: float) -> float:
    """A constant-thrust row's payload fraction μ_L at the α_w [kg/kW] and d [km/s] it was
    sized at: the rocket equation 1/μ₁ = 1 + γ²/(η μ_w), γ² = α_w J/2000, η = 1/(1 +
    (d/C)²) (Sec. II Eqs. 1-2); NaN without a converged C, μ_w and J."""
    C, mu_w, J = row.get("C_km_s"), row.get("mu_w"), row.get("J")
    if not all(isinstance(x, float) and math.isfinite(x) and x > 0 for x in (C, mu_w, J)):
        return math.nan
    eta = 1.0 / (1.0 + (d / C) ** 2)
    return 1.0 / (1.0 + alpha_w * J / 2000.0 / (eta * mu_w)) - mu_w


def _beside_table_iv1(req: SweepRequest, rows: list[dict]) -> dict | None:
    """Table IV-1's constants for an Earth departure to a planet it has, its J [m²/s³] put
    into each row as ``J_table_iv1``; None for any other case."""
    from lowthrust_tui.engine import heliocentric_fits, heliocentric_requirement

    target = str(req.target).strip().casefold()
    handbook = heliocentric_fits().get(req.kind, {}).get(target)
    if handbook is None or str(req.origin).strip().casefold() != "earth":
        return None
    J_table = heliocentric_requirement(target, req.kind, [row["T_days"] for row in rows]).J_H
    for row, value in zip(rows, J_table, strict=True):
        row["J_table_iv1"] = float(value)
    return handbook


def fit_ok(fit) -> bool:
    """The sweep's power-law fit has every constant (two converged points at least)."""
    return fit is not None and all(
        math.isfinite(getattr(fit, k, math.nan)) for k in ("J_ref", "T_ref_days", "m",
                                                           "Tp_ref_days", "m_p"))


def target_values(request: SweepRequest) -> dict[str, Any]:
    """The mission values naming the request's origin, target and kind."""
    values: dict[str, Any] = {"departure.planet": request.origin,
                              "mission.heliocentric": request.kind}
    if isinstance(request.target, str):
        values["mission.target"] = request.target
    else:
        values.update({"mission.target": "orbit", "mission.target_radius_au": request.target})
    return values


def fit_values(table, request: SweepRequest) -> dict[str, Any]:
    """"Use fit": the sweep's fit constants as the mission's [heliocentric] fit (one edit;
    a planet target blanks the orbit radius)."""
    fit = table.fit
    values = target_values(request)
    values.update({"heliocentric.J_ref": fit.J_ref, "heliocentric.T_ref_days": fit.T_ref_days,
                   "heliocentric.m": fit.m, "heliocentric.Tp_ref_days": fit.Tp_ref_days,
                   "heliocentric.m_p": fit.m_p, "heliocentric.source": "auto",
                   "heliocentric.thrust": request.thrust})
    if isinstance(request.target, str):
        values["mission.target_radius_au"] = None
    return values


def computed_values(request: SweepRequest) -> dict[str, Any]:
    """"Use computed": ``source = "computed"`` with this case (the split then solves and
    caches the curve itself); the fit constants it replaces are blanked."""
    values = target_values(request)
    values.update({"heliocentric.source": "computed", "heliocentric.thrust": request.thrust})
    values.update(dict.fromkeys(FIT_PATHS))
    if isinstance(request.target, str):
        values["mission.target_radius_au"] = None
    return values


def table_iv1_curve(request: SweepRequest | None):
    """(T [days], J_H [m²/s³]) of Table IV-1's fit for this case (from Earth), or None."""
    from lowthrust_tui.engine import heliocentric_requirement

    if request is None or request.origin != "earth" or not isinstance(request.target, str):
        return None
    if not schema.table_has(request.target, request.kind):
        return None
    fit = heliocentric_requirement(request.target, request.kind, 1.0)
    T = np.geomspace(fit.T_min, fit.T_max, 24)
    return T, np.asarray(heliocentric_requirement(request.target, request.kind, T).J_H)


def J_plot(table, request: SweepRequest | None, point: int) -> dict[str, Any]:
    """J_H against T_H: ``series`` {label: (T, J)} (the computed sweep, Table IV-1's fit
    where it has the case) and ``point`` (T, J) of the point shown, or None."""
    series: dict[str, tuple] = {}
    mark = None
    if table is not None:
        ok = np.asarray(table.converged) & np.isfinite(table.J) & (np.asarray(table.J) > 0)
        if ok.any():
            series["computed"] = (table.T_days[ok], table.J[ok])
            if ok[point]:
                mark = (float(table.T_days[point]), float(table.J[point]))
        iv1 = table_iv1_curve(request)
        if iv1 is not None:
            series["Table IV-1 fit"] = iv1
    return {"series": series, "point": mark}


def orbit(radius_au: float) -> tuple[np.ndarray, np.ndarray]:
    """A circle of ``radius_au`` [AU] about the Sun (x, y) [AU]."""
    phi = np.linspace(0.0, 2.0 * np.pi, 181)
    return radius_au * np.cos(phi), radius_au * np.sin(phi)


def path_plot(result: SweepResult | None, point: int) -> dict[str, Any]:
    """The transfer of ``point`` in the ecliptic plane: ``orbits`` {label: (x, y)},
    ``path`` (label, x, y) or None, ``end`` (x, y) [AU]."""
    out: dict[str, Any] = {"orbits": {}, "path": None, "end": None}
    if result is None:
        return out
    out["orbits"] = {"origin orbit": orbit(result.r0_au), "target orbit": orbit(result.r1_au)}
    path = result.paths[point] if point < len(result.paths) else None
    if path is not None and np.size(path[0]):
        r_au, theta_rad = path
        x = r_au * np.cos(theta_rad)
        y = r_au * np.sin(theta_rad)
        out["path"] = (f"T_H = {result.request.T_days[point]:.0f} d", x, y)
        out["end"] = (float(x[-1]), float(y[-1]))
    return out
