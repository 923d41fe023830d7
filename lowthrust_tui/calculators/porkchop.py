"""Porkchop: the dated minimum-J heliocentric transfer over launch date × trip time.

The one porkchop calculator of the app's porkchop view (F9) and the CLI's ``lowthrust
porkchop``, Textual-free: the request (:class:`PorkchopRequest`: bodies, kind, the launch
vehicle's C₃, launch dates, trip times, thrust program, αw and d of constant thrust, worker
processes) and its one validation (:func:`make_request`, from values or their texts, each
refusal naming the value; :func:`parse_request`, the app's form of first, last and step,
each refusal naming the control; the command parses its own ``--launch``/``--days`` syntaxes
and then calls :func:`make_request`), the solve (:func:`compute`,
:func:`lowthrust_tui.engine.porkchop` warm-started, two worker processes for 24 cells or
more unless told, cancel and progress through the job runner), the contour bands of the
heat map (:func:`band_of`, :data:`BANDS`), one cell's figures (:func:`cell`,
:func:`cell_text`) and the mission values that fly a cell (:func:`use_values`).

Trip times are :data:`TRIP_DAYS` for both, 5 to 20,000 days: the engine's shortest, and
the longest mission (``mission.duration_days``), since a cell goes into the mission as its
duration.

Units: dates ISO (TDB) or MJD2000 days, days, C₃ in km²/s², αw in kg/kW, d in km/s, J in
m²/s³, V∞ in km/s.
"""

from __future__ import annotations

import datetime as _dt
import math
from dataclasses import dataclass
from typing import Any

from lowthrust_tui import schema
from lowthrust_tui.engine.ranges import (
    EFFICIENCY_PARAMETER_KM_S,
    LAUNCH_C3_KM2_S2,
    SPECIFIC_MASS_KG_PER_KW,
    TRIP_TIME_DAYS,
)
from lowthrust_tui.errors import FieldError, LowThrustError
from lowthrust_tui.schema import NumberRange, OutOfRange

__all__ = ["ALPHA_W", "BANDS", "C3", "Cell", "D", "KINDS", "MAX_CELLS", "PALETTE",
           "PorkchopRequest", "STEP_DAYS", "THRUSTS", "TRIP_DAYS", "WORKERS", "band_of",
           "bands_text", "bodies", "cell", "cell_text", "compute", "make_request",
           "parse_request", "use_values"]

#: most launch dates × trip times one porkchop solves (a cell is 0.05-0.5 s of CPU)
MAX_CELLS = 1600
#: the launch C3 accepted [km²/s²]: the engine's (``engine.ranges.LAUNCH_C3_KM2_S2``)
C3 = NumberRange(LAUNCH_C3_KM2_S2.minimum, LAUNCH_C3_KM2_S2.maximum)
_DURATION = schema.FIELDS_BY_PATH["mission.duration_days"]
#: trip times [days]: the engine's shortest (``engine.ranges.TRIP_TIME_DAYS``) to the
#: longest mission (``mission.duration_days``, 20,000 d): a cell goes into the mission
TRIP_DAYS = NumberRange(TRIP_TIME_DAYS.minimum, _DURATION.maximum)
_TRIP_WHY = (f"a cell goes into the mission, whose duration is at most "
             f"{_DURATION.maximum:g} days")
#: a step of the launch dates or trip times [days]
STEP_DAYS = NumberRange(0.0, 10000.0, min_exclusive=True)
#: constant thrust's powerplant αw [kg/kW] and thruster d [km/s]: the engine's ranges
ALPHA_W = NumberRange(SPECIFIC_MASS_KG_PER_KW.minimum, SPECIFIC_MASS_KG_PER_KW.maximum)
D = NumberRange(EFFICIENCY_PARAMETER_KM_S.minimum, EFFICIENCY_PARAMETER_KM_S.maximum)
#: worker processes one may ask for (None: the engine's choice, two for 24 cells or more)
WORKERS = NumberRange(1, 8)
KINDS = ("rendezvous", "flyby")
THRUSTS = ("variable", "constant")
#: contour levels of the heat map: J / J_min at the top of each band
BANDS = (1.05, 1.1, 1.25, 1.5, 2.0, 3.0, 5.0, 10.0, 30.0)
#: the bands' colours, xterm-256 numbers, low J (blue) → high (red)
PALETTE = (21, 27, 33, 39, 45, 51, 226, 214, 202, 196)

_LAUNCH = schema.FIELDS_BY_PATH["mission.launch"]


def bodies() -> tuple[tuple[str, str], ...]:
    """(label, key) of every body a porkchop flies between: the planets, the small
    bodies."""
    return tuple((schema.choice_label(b), b) for b in (*schema.PLANET_TARGETS,
                                                       *schema.SMALL_BODY_TARGETS))


@dataclass(frozen=True)
class PorkchopRequest:
    """One grid: the bodies, kind, C₃ [km²/s²], launch dates (ISO dates or MJD2000 days)
    and trip times [days]; the thrust program, constant thrust's αw [kg/kW] and d [km/s]
    (Table IV-1's 5 and 20, the command's defaults), the worker processes (None: the
    engine's choice). Made by :func:`make_request` (checked)."""

    origin: str
    target: str
    kind: str
    c3_km2_s2: float
    launches: tuple[str | float, ...]
    T_days: tuple[float, ...]
    thrust: str = "variable"
    alpha_w_kg_per_kw: float = 5.0
    d_km_s: float = 20.0
    workers: int | None = None

    @property
    def cells(self) -> int:
        return len(self.launches) * len(self.T_days)


def _number(value: Any, rng: NumberRange, name: str, unit: str = "", why: str = "") -> float:
    """A number (or its text) in ``rng``; a LowThrustError whose path is ``name``."""
    try:
        return rng.parse(value)
    except OutOfRange as exc:
        got = value.strip() if isinstance(value, str) else f"{value:g}"
        unit = f" {unit}" if unit else ""
        why = f" ({why})" if why else ""
        raise LowThrustError(f"{exc}{unit}, got {got}{why}", name) from None
    except ValueError as exc:
        raise LowThrustError(f"{exc}, got {value!r}", name) from None


def _trip(value: Any, name: str) -> float:
    return _number(value, TRIP_DAYS, name, "days", _TRIP_WHY)


def _date(text: str, name: str) -> _dt.date:
    try:
        return _dt.date.fromisoformat(_LAUNCH.validate(text))
    except FieldError as exc:
        raise LowThrustError(exc.message, name) from None


def _count(span: float, step: float, what: str, name: str) -> int:
    count = math.floor(span / step + 1e-9) + 1
    if count > MAX_CELLS:
        raise LowThrustError(f"{count:,} {what}; at most {MAX_CELLS} cells in all", name)
    return count


def _choice(value: Any, choices: tuple[str, ...], name: str) -> str:
    word = str(value).strip().casefold()
    if word not in choices:
        raise LowThrustError(f"must be one of {', '.join(choices)}, got {value!r}", name)
    return word


def _workers(value: Any) -> int | None:
    if value is None or (isinstance(value, str) and not value.strip()):
        return None
    text = str(value).strip()
    if not text.isdigit() or not WORKERS.minimum <= int(text) <= WORKERS.maximum:
        raise LowThrustError(f"must be {WORKERS.minimum:g} to {WORKERS.maximum:g}, got "
                             f"{value!r}", "workers")
    return int(text)


def _epochs(launches) -> list[float]:
    """The launch epochs [MJD2000 days], each a day of the launch field's range."""
    from lowthrust_tui.engine.epochs import iso_date, mjd2000

    epochs = []
    for t in launches:
        try:
            epochs.append(mjd2000(t))
            _LAUNCH.validate(iso_date(math.floor(epochs[-1])))
        except FieldError as exc:
            raise LowThrustError(f"{exc.message}, got {exc.value}", "launches") from None
        except LowThrustError as exc:
            raise LowThrustError(exc.message, "launches") from None
    if not epochs:
        raise LowThrustError("give at least one launch date", "launches")
    return epochs


def make_request(origin: str, target: str, kind: str, c3: Any, launches, T_days, *,
                 thrust: str = "variable", alpha_w: Any = 5.0, d: Any = 20.0,
                 workers: Any = None) -> PorkchopRequest:
    """The request of these values, every one checked before anything is solved (a number
    may be its text; kind and thrust in any case); a
    :class:`~lowthrust_tui.errors.LowThrustError` whose ``path`` names the value ("from",
    "to", "kind", "C3", "launches", "trip times", "thrust", "alpha_w", "d", "workers")
    otherwise. ``launches``: ISO dates or MJD2000 days; the last arrival must be by
    2050-12-31 (the ephemeris).

    >>> r = make_request("earth", "mars", "Flyby", "4", ["2028-06-01"], [200, 300],
    ...                  thrust="constant", workers="1")
    >>> r.kind, r.c3_km2_s2, r.T_days, r.thrust, r.alpha_w_kg_per_kw, r.workers
    ('flyby', 4.0, (200.0, 300.0), 'constant', 5.0, 1)
    """
    from lowthrust_tui.engine.epochs import iso_date

    known = {key for _, key in bodies()}
    for name, body in (("from", origin), ("to", target)):
        if body not in known:
            raise LowThrustError(f"no body {body!r}", name)
    if origin == target:
        raise LowThrustError("the target is the departure body", "to")
    kind = _choice(kind, KINDS, "kind")
    c3_value = _number(c3, C3, "C3", "km²/s²")
    epochs = _epochs(launches)
    days = tuple(_trip(T, "trip times") for T in T_days)
    if not days:
        raise LowThrustError("give at least one trip time", "trip times")
    if len(epochs) * len(days) > MAX_CELLS:
        raise LowThrustError(f"{len(epochs)} launch dates × {len(days)} trip times = "
                             f"{len(epochs) * len(days):,} cells; at most {MAX_CELLS}",
                             "launches")
    arrival = iso_date(math.floor(max(epochs) + max(days)))
    if arrival > schema.DATE_RANGE[1]:
        raise LowThrustError(f"the last arrival, {arrival}, is after {schema.DATE_RANGE[1]} "
                             "(the end of JPL's approximate planet positions)", "trip times")
    return PorkchopRequest(
        origin, target, kind, c3_value, tuple(launches), days,
        thrust=_choice(thrust, THRUSTS, "thrust"),
        alpha_w_kg_per_kw=_number(alpha_w, ALPHA_W, "alpha_w", "kg/kW"),
        d_km_s=_number(d, D, "d", "km/s"), workers=_workers(workers))


#: the controls of the app's form that a value of :func:`make_request` comes from
_CONTROLS = {"launches": "launch step", "trip times": "trip to"}


def parse_request(origin: str, target: str, kind: str, c3_text: str, launch_from: str,
                  launch_to: str, launch_step: str, trip_from: str, trip_to: str,
                  trip_step: str, *, thrust: str = "variable", alpha_w_text: str = "5",
                  d_text: str = "20", workers_text: str = "") -> PorkchopRequest:
    """The grid a form describes (:func:`make_request` of its dates and trip times); a
    :class:`~lowthrust_tui.errors.LowThrustError` whose ``path`` names the control
    otherwise. The last launch date and trip time are included when the step lands on them.

    >>> r = parse_request("earth", "mars", "rendezvous", "0", "2028-06-01", "2028-07-01",
    ...                   "15", "200", "300", "50")
    >>> r.launches, r.T_days, r.cells, r.thrust
    (('2028-06-01', '2028-06-16', '2028-07-01'), (200.0, 250.0, 300.0), 9, 'variable')
    """
    first, last = _date(launch_from, "launch from"), _date(launch_to, "launch to")
    if last < first:
        raise LowThrustError("the last launch date is before the first", "launch to")
    step = _number(launch_step, STEP_DAYS, "launch step")
    n_launch = _count((last - first).days, step, "launch dates", "launch step")
    T0 = _trip(trip_from, "trip from")
    T1 = _trip(trip_to, "trip to")
    if T1 < T0:
        raise LowThrustError("the longest trip time is below the shortest", "trip to")
    dT = _number(trip_step, STEP_DAYS, "trip step")
    n_T = _count(T1 - T0, dT, "trip times", "trip step")
    launches = tuple(dict.fromkeys(
        (first + _dt.timedelta(days=round(i * step))).isoformat() for i in range(n_launch)))
    try:
        return make_request(origin, target, kind, c3_text, launches,
                            tuple(T0 + i * dT for i in range(n_T)), thrust=thrust,
                            alpha_w=alpha_w_text, d=d_text, workers=workers_text)
    except LowThrustError as exc:
        raise LowThrustError(exc.message, _CONTROLS.get(exc.path, exc.path)) from None


def compute(request: PorkchopRequest, progress=None):
    """The porkchop (:class:`lowthrust_tui.engine.PorkchopResult`) of a request;
    ``progress(done_cells, total_cells, "cells")`` after each launch date (a cancel stops
    it there, or within a cell)."""
    from lowthrust_tui.engine.porkchop_grid import porkchop

    report = None if progress is None else (lambda done, total: progress(done, total,
                                                                         "cells"))
    return porkchop(request.origin, request.target, list(request.launches),
                    list(request.T_days), kind=request.kind, c3=request.c3_km2_s2,
                    thrust=request.thrust, alpha_w=request.alpha_w_kg_per_kw,
                    d=request.d_km_s, workers=request.workers, progress=report)


def band_of(J: float, J_min: float) -> int | None:
    """The contour band of a cell: 0 (within 5 % of the least J) ... len(BANDS) (beyond the
    last level); None where no transfer converged.

    >>> band_of(10.4, 10.0), band_of(19.0, 10.0), band_of(500.0, 10.0), band_of(math.nan, 1)
    (0, 4, 9, None)
    """
    if not (math.isfinite(J) and math.isfinite(J_min) and J_min > 0):
        return None
    ratio = J / J_min
    for i, level in enumerate(BANDS):
        if ratio <= level:
            return i
    return len(BANDS)


def bands_text() -> str:
    """The legend of the bands in one line."""
    parts = [f"{i} ≤{level:g}×" for i, level in enumerate(BANDS)]
    return "J/J_min: " + ", ".join(parts) + f", {len(BANDS)} more; ◆ least J, · none"


@dataclass(frozen=True)
class Cell:
    """One cell of a porkchop: launch and arrival (ISO), trip time [days], J [m²/s³] (NaN:
    none converged), arrival V∞ [km/s], the winding's revolutions, why it failed."""

    launch: str
    arrival: str
    T_days: float
    J: float
    v_inf_km_s: float
    revolutions: int
    converged: bool
    reason: str


def cell(result, i: int, j: int) -> Cell:
    """Cell (launch i, trip time j) of a porkchop result."""
    launch = result.launches[i]
    T = float(result.T_days[j])
    arrival = (_dt.date.fromisoformat(launch) + _dt.timedelta(days=T)).isoformat()
    return Cell(launch, arrival, T, float(result.J[i, j]), float(result.v_inf_km_s[i, j]),
                int(result.revolutions[i, j]), bool(result.converged[i, j]),
                str(result.reason[i][j]))


def cell_text(result, i: int, j: int) -> str:
    """The cell's figures in one line (what the cursor shows)."""
    c = cell(result, i, j)
    head = f"launch {c.launch}, {c.T_days:g} d (arrive {c.arrival}): "
    if not (c.converged and math.isfinite(c.J)):
        return head + f"no transfer ({c.reason or 'not converged'})"
    best = result.best()
    ratio = "" if best is None else f" ({c.J / float(result.J[best]):.3g}× the least)"
    revs = "1 revolution" if c.revolutions == 1 else f"{c.revolutions} revolutions"
    return (head + f"J = {c.J:.4g} m²/s³{ratio}, arrival V∞ {c.v_inf_km_s:.3g} km/s, "
            f"{revs}")


def use_values(request: PorkchopRequest, result, i: int, j: int,
               mission: dict[str, Any]) -> dict[str, Any]:
    """The mission values that fly cell (i, j) (one edit): the launch date (no window), the
    trip time as the duration, the target and kind, the porkchop's thrust program (variable),
    departure mode 'launch' with the grid's C₃ from the origin planet (the porkchop's
    transfer leaves the body at launch), own fit constants blanked (a dated mission computes
    J_H), no capture spiral at a small body or on a flyby.
    ``mission``: the current values by path. A cell without a transfer, or a grid that
    does not leave a planet, is a :class:`~lowthrust_tui.errors.LowThrustError`."""
    c = cell(result, i, j)
    if not (c.converged and math.isfinite(c.J)):
        raise LowThrustError("no transfer at this cell to use")
    if request.origin not in schema.SPIRAL_PLANETS:
        raise LowThrustError("a mission leaves a planet, not "
                             f"{schema.choice_label(request.origin)}")
    values: dict[str, Any] = {
        "mission.launch": c.launch, "mission.launch_window": None,
        "mission.duration_days": c.T_days, "mission.target": request.target,
        "mission.target_radius_au": None, "mission.heliocentric": request.kind,
        "departure.planet": request.origin, "departure.mode": "launch",
        "departure.c3_km2_s2": request.c3_km2_s2,
        "heliocentric.thrust": str(getattr(result, "thrust", "variable"))}
    values.update(dict.fromkeys(f"heliocentric.{k}"
                                for k in schema.FIT_GROUPS["heliocentric"]))
    no_capture = request.target in schema.SMALL_BODY_TARGETS or request.kind == "flyby"
    if no_capture and mission.get("arrival.mode") in ("spiral", "escape"):
        values["arrival.mode"] = "none"
    return values
