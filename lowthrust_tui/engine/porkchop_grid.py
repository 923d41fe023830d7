"""Porkchop plots: the dated minimum-J transfer over a grid of launch dates × trip times.

:func:`porkchop` solves :func:`.dated.dated_transfer` at every cell (launch date i, trip time
j): ``.J`` has the shape (len(launches), len(T_days)). Each row (one launch date) is solved
in order of trip time, every cell warm-started from its neighbour's solution of each
winding (one collocation stage instead of a first path's three; a failing warm start falls
back to the first path, so each cell is the same global search as a single solve). Rows go
to two worker processes when the grid is large enough to pay for starting them
(:data:`PARALLEL_MIN_CELLS`); a cancel or a time budget (:mod:`.budget`) stops the workers
within a cell, and ``progress(done, total)`` is called as cells finish.
"""

from __future__ import annotations

import math
import multiprocessing
import os
import sys
import time
from dataclasses import dataclass, field

import numpy as np

from ._common import EngineResult
from .budget import check_budget
from .dated import _check_thrust, _inputs, solve_checked
from .ephemeris import body_state
from .epochs import EpochError, iso_date, mjd2000
from .power import resolve_power
from .ranges import TRIP_TIME_DAYS

__all__ = ["PorkchopResult", "porkchop", "PARALLEL_MIN_CELLS", "MAX_CELLS"]

#: Grids with fewer cells are solved in this process (starting workers costs ~1 s).
PARALLEL_MIN_CELLS = 24
#: The largest grid one call solves (a 60 × 60 porkchop).
MAX_CELLS = 3600


@dataclass(frozen=True)
class PorkchopResult(EngineResult):
    """J over launch date × trip time.

    Attributes
    ----------
    origin, target, kind, thrust : str
    launch_mjd2000 : numpy array (n_launch,)
        Launch epochs [MJD2000 days]; ``launches`` the ISO dates.
    T_days : numpy array (n_T,)
        Trip times [days].
    J : numpy array (n_launch, n_T)
        Minimum J [m²/s³] (NaN where no transfer converged).
    v_inf_km_s : numpy array (n_launch, n_T)
        Arrival V∞ [km/s] (0 for a rendezvous).
    revolutions : numpy int array (n_launch, n_T)
        Revolutions of the winning winding (−1 where none converged).
    converged : numpy bool array (n_launch, n_T)
    reason : tuple of tuples of str
        Per cell ('' when converged).
    c3_km2_s2 : float
    elapsed_s : float
        Wall time of the computation [s].
    workers : int
        Processes used (1: this one).
    """

    origin: str
    target: str
    kind: str
    thrust: str
    launch_mjd2000: np.ndarray
    T_days: np.ndarray
    J: np.ndarray
    v_inf_km_s: np.ndarray
    revolutions: np.ndarray
    converged: np.ndarray
    reason: tuple
    c3_km2_s2: float
    elapsed_s: float = 0.0
    workers: int = 1
    extra: dict = field(default_factory=dict, repr=False)

    @property
    def launches(self) -> list[str]:
        return [iso_date(t) for t in self.launch_mjd2000]

    def best(self) -> tuple[int, int] | None:
        """(i, j) of the least J, or None when no cell converged."""
        if not np.any(np.isfinite(self.J)):
            return None
        flat = int(np.nanargmin(self.J))
        return divmod(flat, self.J.shape[1])


def _epochs(launches) -> np.ndarray:
    values = np.array([mjd2000(t, path="launches") for t in np.atleast_1d(
        np.asarray(launches, dtype=object))], dtype=float)
    if values.ndim != 1 or values.size == 0:
        raise EpochError("give at least one launch date", "launches")
    return values


def _trip_times(T_days) -> np.ndarray:
    try:
        values = np.atleast_1d(np.asarray(T_days, dtype=float))
    except (TypeError, ValueError):
        raise EpochError(f"trip times must be numbers of days, got {T_days!r}",
                         "T_days") from None
    if values.ndim != 1 or values.size == 0:
        raise EpochError("give at least one trip time", "T_days")
    if not all(TRIP_TIME_DAYS.contains(float(T)) for T in values):
        raise EpochError(f"trip times must be {TRIP_TIME_DAYS.text()}", "T_days")
    return values


def _row(job):
    """One launch date over all trip times (ascending), each cell warm-started from the
    previous: [(J, V∞, revolutions, converged, reason)] in the order of ``T_days``."""
    body_a, body_b, t0, T_days, c3, kind, thrust, power, ephemeris, alpha_w, d = job
    order = np.argsort(T_days, kind="stable")
    warm: dict = {}
    out = [None] * len(T_days)
    for j in order:
        check_budget()
        res = solve_checked(body_a, body_b, t0, float(T_days[j]), c3, kind, thrust, power,
                            ephemeris, alpha_w, d, warm=warm)
        out[j] = (res.J, res.v_inf_km_s, res.revolutions, res.converged, res.reason)
    return out


def _worker_row(args):
    """A worker process's task: (row index, the row's cells); the deadline of the caller's
    budget is honoured with a budget of the remaining seconds."""
    index, job, seconds = args
    from .budget import solve_budget

    if seconds is None:
        return index, _row(job)
    with solve_budget(seconds=max(seconds, 1e-3)):
        return index, _row(job)


def porkchop(origin, target, launches, T_days, *, kind="rendezvous", c3=0.0,
             thrust="variable", power=None, ephemeris=None, alpha_w=5.0, d=20.0,
             workers=None, progress=None) -> PorkchopResult:
    """The dated minimum-J transfer at every launch date × trip time.

    Parameters
    ----------
    origin, target : str or Elements
        As :func:`.dated.dated_transfer`.
    launches : sequence of float or str
        Launch epochs: MJD2000 days or ISO dates.
    T_days : sequence of float
        Trip times [days].
    kind, c3, thrust, power, ephemeris, alpha_w, d :
        As :func:`.dated.dated_transfer` (C3 [km²/s²], αw [kg/kW], d [km/s]).
    workers : int or None
        Processes to use (None: two when the grid has at least PARALLEL_MIN_CELLS cells and
        the machine two cores, else one).
    progress : callable or None
        ``progress(done_cells, total_cells)`` after each row (it may raise to cancel).

    Returns
    -------
    PorkchopResult
    """
    started = time.monotonic()
    t0s, Ts = _epochs(launches), _trip_times(T_days)
    if t0s.size * Ts.size > MAX_CELLS:
        raise EpochError(f"{t0s.size} × {Ts.size} = {t0s.size * Ts.size} cells is more than "
                         f"the {MAX_CELLS} one porkchop solves", "launches")
    body_a, body_b, _, _, c3, kind = _inputs(origin, target, float(t0s[0]), float(Ts[0]),
                                             c3, kind)
    thrust = _check_thrust(thrust, power, alpha_w, d)
    weight = resolve_power(power)
    for t in (t0s.min(), t0s.max() + Ts.max()):    # refuse dates outside the ephemeris now
        for body in (body_a, body_b):
            body_state(body, float(t), ephemeris=ephemeris)
    jobs = [(body_a, body_b, float(t0), Ts, c3, kind, thrust, weight, ephemeris,
             float(alpha_w), float(d)) for t0 in t0s]
    n = _worker_count(workers, t0s.size * Ts.size)
    rows = _solve_rows(jobs, n, progress, Ts.size)
    return _assemble(body_a, body_b, kind, thrust, t0s, Ts, c3, rows,
                     time.monotonic() - started, n)


def _worker_count(workers, cells: int) -> int:
    if workers is not None:
        count = int(workers)
        if count < 1:
            raise EpochError(f"workers must be 1 or more, got {workers!r}", "workers")
        return count
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (
        os.cpu_count() or 1)
    return 2 if cells >= PARALLEL_MIN_CELLS and cores >= 2 else 1


def _solve_rows(jobs, n_workers: int, progress, per_row: int) -> list:
    """Every row's cells, in this process or in ``n_workers`` processes."""
    total = len(jobs) * per_row
    rows = [None] * len(jobs)
    if n_workers == 1 or len(jobs) == 1:
        for i, job in enumerate(jobs):
            rows[i] = _row(job)
            if progress is not None:
                progress((i + 1) * per_row, total)
        return rows
    from .budget import current_budget

    budget = current_budget()
    try:
        pool = _pool(min(n_workers, len(jobs)))
    except (OSError, ValueError):       # no way to start a process here: one process
        return _solve_rows(jobs, 1, progress, per_row)
    try:
        tasks = [(i, job, None if budget is None or not math.isfinite(budget.remaining_s())
                  else budget.remaining_s()) for i, job in enumerate(jobs)]
        pending = pool.imap_unordered(_worker_row, tasks)
        done = 0
        while done < len(jobs):
            try:
                index, cells = pending.next(timeout=0.1)
            except multiprocessing.TimeoutError:
                check_budget()             # a cancel stops the pool within 0.1 s
                continue
            rows[index] = cells
            done += 1
            if progress is not None:
                progress(done * per_row, total)
            check_budget()
        pool.close()
    finally:
        pool.terminate()
        pool.join()
    return rows


def _pool(processes: int):
    """A pool of spawned worker processes. Under a terminal UI sys.stderr is replaced by
    an object without a file descriptor, and spawning (which hands the resource tracker
    stderr's descriptor) fails with "bad value(s) in fds_to_keep": the real stderr is put
    back for the moment the pool starts."""
    context = multiprocessing.get_context("spawn")
    try:
        usable = sys.stderr is not None and sys.stderr.fileno() >= 0
    except (AttributeError, OSError, ValueError):
        usable = False
    if usable or sys.__stderr__ is None:
        return context.Pool(processes=processes)
    saved, sys.stderr = sys.stderr, sys.__stderr__
    try:
        return context.Pool(processes=processes)
    finally:
        sys.stderr = saved


def _assemble(body_a, body_b, kind, thrust, t0s, Ts, c3, rows, elapsed, workers):
    shape = (t0s.size, Ts.size)
    J, vinf = np.full(shape, np.nan), np.full(shape, np.nan)
    revs = np.full(shape, -1, dtype=int)
    conv = np.zeros(shape, dtype=bool)
    reasons = []
    for i, cells in enumerate(rows):
        reasons.append(tuple(cell[4] for cell in cells))
        for j, (Jc, vc, rc, cc, _) in enumerate(cells):
            J[i, j], vinf[i, j], revs[i, j], conv[i, j] = Jc, vc, rc, cc
    return PorkchopResult(origin=body_a.label, target=body_b.label, kind=kind, thrust=thrust,
                          launch_mjd2000=t0s, T_days=Ts, J=J, v_inf_km_s=vinf,
                          revolutions=revs, converged=conv, reason=tuple(reasons),
                          c3_km2_s2=c3, elapsed_s=elapsed, workers=workers)
