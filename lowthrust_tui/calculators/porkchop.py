"""Porkchop: the dated minimum-J heliocentric transfer over launch date × trip time.

What the app's porkchop view (F9) and the CLI's ``lowthrust porkchop`` share, Textual-free:
the grid a form describes (:func:`parse_request`: bodies, kind, the launch vehicle's C₃, the
launch dates first, last and step, the trip times from, to and step; each refusal names the
control), the solve (:func:`compute`, :func:`lowthrust_tui.engine.porkchop` warm-started, two
worker processes for 24 cells or more, cancel and progress through the job runner), the
contour bands of the heat map (:func:`band_of`, :data:`BANDS`), one cell's figures
(:func:`cell`, :func:`cell_text`) and the mission values that fly a cell
(:func:`use_values`).

Units: dates ISO (TDB), days, C₃ in km²/s², J in m²/s³, V∞ in km/s.
"""

from __future__ import annotations

import datetime as _dt
import math
from dataclasses import dataclass
from typing import Any

from lowthrust_tui import schema
from lowthrust_tui.engine.ranges import LAUNCH_C3_KM2_S2
from lowthrust_tui.errors import LowThrustError
from lowthrust_tui.schema import NumberRange

__all__ = ["BANDS", "C3", "Cell", "KINDS", "MAX_CELLS", "PALETTE", "PorkchopRequest",
           "STEP_DAYS", "TRIP_DAYS", "band_of", "bands_text", "bodies", "cell", "cell_text",
           "compute", "parse_request", "use_values"]

#: most launch dates × trip times one porkchop solves (a cell is 0.05-0.5 s of CPU)
MAX_CELLS = 1600
#: the launch C3 accepted [km²/s²]: the engine's (``engine.ranges.LAUNCH_C3_KM2_S2``)
C3 = NumberRange(LAUNCH_C3_KM2_S2.minimum, LAUNCH_C3_KM2_S2.maximum)
#: trip times [days] (a mission's duration is at most 20,000 days)
TRIP_DAYS = NumberRange(5.0, 20000.0)
#: a step of the launch dates or trip times [days]
STEP_DAYS = NumberRange(0.0, 10000.0, min_exclusive=True)
KINDS = ("rendezvous", "flyby")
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
    """One grid: the bodies, kind, C₃ [km²/s²], launch dates (ISO) and trip times [days]."""

    origin: str
    target: str
    kind: str
    c3_km2_s2: float
    launches: tuple[str, ...]
    T_days: tuple[float, ...]

    @property
    def cells(self) -> int:
        return len(self.launches) * len(self.T_days)


def _number(text: str, rng: NumberRange, name: str) -> float:
    try:
        return rng.parse(text)
    except ValueError as exc:
        raise LowThrustError(str(exc), name) from None


def _date(text: str, name: str) -> _dt.date:
    try:
        return _dt.date.fromisoformat(_LAUNCH.validate(text))
    except LowThrustError as exc:
        raise LowThrustError(exc.message.removeprefix(f"{_LAUNCH.path} = "), name) from None


def _count(span: float, step: float, what: str, name: str) -> int:
    count = math.floor(span / step + 1e-9) + 1
    if count > MAX_CELLS:
        raise LowThrustError(f"{count:,} {what}; at most {MAX_CELLS} cells in all", name)
    return count


def parse_request(origin: str, target: str, kind: str, c3_text: str, launch_from: str,
                  launch_to: str, launch_step: str, trip_from: str, trip_to: str,
                  trip_step: str) -> PorkchopRequest:
    """The grid a form describes; a :class:`~lowthrust_tui.errors.LowThrustError` whose
    ``path`` names the control otherwise. The last launch date and trip time are included
    when the step lands on them; the last arrival must be by 2050-12-31 (the ephemeris).

    >>> r = parse_request("earth", "mars", "rendezvous", "0", "2028-06-01", "2028-07-01",
    ...                   "15", "200", "300", "50")
    >>> r.launches, r.T_days, r.cells
    (('2028-06-01', '2028-06-16', '2028-07-01'), (200.0, 250.0, 300.0), 9)
    """
    known = {key for _, key in bodies()}
    for name, body in (("from", origin), ("to", target)):
        if body not in known:
            raise LowThrustError(f"no body {body!r}", name)
    if origin == target:
        raise LowThrustError("the target is the departure body", "to")
    if kind not in KINDS:
        raise LowThrustError(f"kind must be one of {', '.join(KINDS)}", "kind")
    c3 = _number(c3_text, C3, "C3")
    first, last = _date(launch_from, "launch from"), _date(launch_to, "launch to")
    if last < first:
        raise LowThrustError("the last launch date is before the first", "launch to")
    step = _number(launch_step, STEP_DAYS, "launch step")
    n_launch = _count((last - first).days, step, "launch dates", "launch step")
    T0 = _number(trip_from, TRIP_DAYS, "trip from")
    T1 = _number(trip_to, TRIP_DAYS, "trip to")
    if T1 < T0:
        raise LowThrustError("the longest trip time is below the shortest", "trip to")
    dT = _number(trip_step, STEP_DAYS, "trip step")
    n_T = _count(T1 - T0, dT, "trip times", "trip step")
    if n_launch * n_T > MAX_CELLS:
        raise LowThrustError(f"{n_launch} launch dates × {n_T} trip times = "
                             f"{n_launch * n_T:,} cells; at most {MAX_CELLS}", "launch step")
    launches = tuple(dict.fromkeys(
        (first + _dt.timedelta(days=round(i * step))).isoformat() for i in range(n_launch)))
    T_days = tuple(T0 + i * dT for i in range(n_T))
    arrival = _dt.date.fromisoformat(launches[-1]) + _dt.timedelta(days=T_days[-1])
    if arrival.isoformat() > schema.DATE_RANGE[1]:
        raise LowThrustError(f"the last arrival, {arrival.isoformat()}, is after "
                             f"{schema.DATE_RANGE[1]} (the end of JPL's approximate "
                             "planet positions)", "trip to")
    return PorkchopRequest(origin, target, kind, c3, launches, T_days)


def compute(request: PorkchopRequest, progress=None):
    """The porkchop (:class:`lowthrust_tui.engine.PorkchopResult`) of a request;
    ``progress(done_cells, total_cells, "cells")`` after each launch date (a cancel stops
    it there, or within a cell)."""
    from lowthrust_tui.engine.porkchop_grid import porkchop

    report = None if progress is None else (lambda done, total: progress(done, total,
                                                                         "cells"))
    return porkchop(request.origin, request.target, list(request.launches),
                    list(request.T_days), kind=request.kind, c3=request.c3_km2_s2,
                    progress=report)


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
