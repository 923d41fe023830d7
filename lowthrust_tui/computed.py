"""Computed heliocentric curves J_H(T_H), T_HP(T_H) for the mission time split.

A mission with ``[heliocentric] source = "computed"`` (or a target Table IV-1 does not cover)
has its heliocentric J and powered time solved by
:func:`lowthrust_tui.engine.transfers.heliocentric_table` instead of read from the handbook's
fit. The split (:func:`lowthrust_tui.engine.optimum_time_split`) evaluates J_H(T_H) many times,
so the transfer is solved once per case on a fixed logarithmic grid of trip times
(:data:`NODES_PER_DECADE` nodes per decade, the same nodes for every mission so that a sweep
over the duration reuses them) over the range the split needs, and interpolated between the
converged nodes (PCHIP in log J - log T_H, which is exact for a power law). Every node is cached
in memory and on disk, in ``$XDG_CACHE_HOME/lowthrust`` (default ``~/.cache/lowthrust``), one
JSON file per case keyed by the inputs, the program version and a fingerprint of the solver's
source, so a second run is instant and a changed solver never reuses stale numbers.

A cache entry is data from outside: it is used only if it is a regular file
(not followed through a symbolic link, opened without blocking: a FIFO or ``/dev/zero`` in its
place is refused), at most :data:`MAX_ENTRY_BYTES`, read within :data:`READ_TIMEOUT_S`, and
its SHA-256 over the case it answers, the program fingerprint and every node (``sha256``)
matches, and every node is a possible answer (J and the powered time positive and finite, the
powered time within the trip time). Anything else is solved again and the entry replaced;
an empty directory in its place is replaced too, a directory with files in it is left alone
and said once (:attr:`ComputedCurve.cache_note`). Temporary files of writes that were killed
(``.tmp-*.json`` older than :data:`STALE_TMP_S`) are removed on the next write. A relative
``XDG_CACHE_HOME`` is ignored, as the XDG base-directory specification says.

Not part of the engine: this module reads and writes files. Units: days, AU, J in m²/s³,
V∞ in km/s, αw in kg/kW, d in km/s.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import inspect
import json
import math
import os
import stat
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np

from lowthrust_tui import __version__
from lowthrust_tui.engine.budget import SolveInterrupted, check_budget
from lowthrust_tui.errors import LowThrustError
from lowthrust_tui.untrusted import UnreadableFile, read_limited

__all__ = [
    "MAX_ENTRY_BYTES",
    "NODES_PER_DECADE",
    "READ_TIMEOUT_S",
    "STALE_TMP_S",
    "ComputedCurve",
    "CurveUnavailable",
    "FailedNode",
    "solver_days",
    "ALPHA_FACTORS",
    "ALPHA_INTERPOLATION_ERROR",
    "AlphaShiftedCurve",
    "alpha_reference",
    "alpha_shifted_curve",
    "current_alpha_reference",
    "cache_dir",
    "computed_curve",
    "clear_memory_cache",
    "write_entry",
    "grid_nodes",
    "describe",
]

#: Trip-time grid density (nodes per decade of T_H); 16 gives a 15.5 % step.
NODES_PER_DECADE = 16
#: Extra nodes solved beyond each end of the needed range (for the interpolant's slope there).
MARGIN_NODES = 2

#: the largest cache entry read [bytes] (a 40-node entry is about 5 kB)
MAX_ENTRY_BYTES = 1_000_000
#: a cache entry not read within this time is solved again [s]
READ_TIMEOUT_S = 2.0
#: a write's temporary file older than this was left by a killed process [s]
STALE_TMP_S = 3600.0
#: the layout of a cache entry (an entry of another layout is solved again)
ENTRY_FORMAT = 3

_LOCK = threading.Lock()
_MEMORY: dict[str, dict[int, tuple]] = {}
#: the paths (r [AU], θ [rad] arrays) of the transfers solved in this process, by case
#: digest and repr(trip time [days]): a transfer's rows are cached on disk, its path here
_PATHS: dict[str, dict[str, tuple]] = {}


class FailedNode(NamedTuple):
    """A trip time of a computed curve that has no answer: ``T_days`` [days], the solver's
    ``reason`` in words, and ``no_payload``, True when it failed only for want of payload
    (:attr:`~lowthrust_tui.engine.transfers.TransferResult.no_payload`)."""

    T_days: float
    reason: str
    no_payload: bool = False


class CurveUnavailable(LowThrustError):
    """The computed curve cannot be had (no solver in this build, or no converged point);
    ``failed`` holds the :class:`FailedNode` of each trip time solved without an answer.

    A cancel or a time budget running out while the nodes are solved is the budget's
    :class:`~lowthrust_tui.engine.budget.SolveInterrupted` instead; the nodes solved before
    it are kept in the cache."""

    def __init__(self, message: str, failed: tuple = ()):
        super().__init__(message)
        self.failed = tuple(failed)


#: ``progress(done, total, what)``: ``done`` of ``total`` nodes of the case ``what`` solved
Progress = Callable[[int, int, str], None]


def cache_dir() -> Path:
    """The user's cache directory for lowthrust: ``$XDG_CACHE_HOME/lowthrust``, or
    ``~/.cache/lowthrust`` when ``XDG_CACHE_HOME`` is unset, empty or relative (the XDG
    base-directory specification: "all paths ... must be absolute")."""
    base = os.environ.get("XDG_CACHE_HOME", "")
    root = Path(base) if base and Path(base).is_absolute() else \
        Path(os.path.expanduser("~")) / ".cache"
    return root / "lowthrust"


def clear_memory_cache() -> None:
    """Forget the in-memory nodes and transfer paths (the disk cache stays)."""
    with _LOCK:
        _MEMORY.clear()
        _PATHS.clear()


def grid_nodes(T_lo_days: float, T_hi_days: float, margin: int = MARGIN_NODES) -> np.ndarray:
    """Grid indices k (T_k = 10^(k/N) days, N = :data:`NODES_PER_DECADE`) covering
    [T_lo, T_hi] with ``margin`` more nodes beyond each end.

    >>> k = grid_nodes(500.0, 600.0)
    >>> bool(10 ** (k[0] / NODES_PER_DECADE) < 500 < 600 < 10 ** (k[-1] / NODES_PER_DECADE))
    True
    """
    n = NODES_PER_DECADE
    lo = math.floor(n * math.log10(T_lo_days) + 1e-9) - margin
    hi = math.ceil(n * math.log10(T_hi_days) - 1e-9) + margin
    return np.arange(lo, hi + 1)


def solver_days() -> tuple[float, float]:
    """The trip times [days] the transfer solver accepts, ``engine.ranges.TRIP_TIME_DAYS``
    (a grid node outside them is never asked for: it would refuse the whole curve)."""
    from lowthrust_tui.engine.ranges import TRIP_TIME_DAYS

    return (TRIP_TIME_DAYS.minimum, TRIP_TIME_DAYS.maximum)


def _node_days(k) -> np.ndarray:
    return 10.0 ** (np.asarray(k, dtype=float) / NODES_PER_DECADE)


def _solver() -> Callable:
    from lowthrust_tui.engine import transfers

    return transfers.heliocentric_table


@functools.cache
def _fingerprint() -> str:
    """Program version + a hash of the transfer solvers' source (invalidates the disk cache)."""
    digest = hashlib.sha256(__version__.encode())
    engine = Path(__file__).resolve().parent / "engine"
    for path in sorted(engine.glob("transfers/*.py")) + [engine / "constants.py"]:
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return f"{__version__}+{digest.hexdigest()[:12]}"


@dataclass(frozen=True)
class _Case:
    origin: str | float
    target: str | float
    kind: str
    thrust: str
    alpha_w: float
    d: float

    def key(self) -> dict:
        out = {"origin": self.origin, "target": self.target, "kind": self.kind,
               "thrust": self.thrust, "nodes_per_decade": NODES_PER_DECADE}
        if self.thrust == "constant":
            out.update(alpha_w_kg_per_kw=self.alpha_w, d_km_s=self.d)
        return out

    def digest(self, fingerprint: str) -> str:
        text = json.dumps({"case": self.key(), "program": fingerprint}, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:24]


@dataclass(frozen=True)
class ComputedCurve:
    """J_H(T_H) and T_HP(T_H) from computed transfers, interpolated between grid nodes.

    Attributes
    ----------
    T_days, J, T_powered_days, v_inf_km_s : numpy arrays
        The converged nodes: trip time [days], J_H [m²/s³], powered time T_HP [days],
        arrival V∞ [km/s].
    T_min_days, T_max_days : float
        The converged span; outside it the curve is NaN.
    failed : tuple of FailedNode
        Nodes in the requested range that did not converge.
    solved, cached : int
        How many nodes were solved now and how many came from the cache.
    cache_note : str
        Said once per process when the disk cache cannot keep this curve (a directory with
        files in it where its entry goes); empty otherwise.
    """

    T_days: np.ndarray
    J: np.ndarray
    T_powered_days: np.ndarray
    v_inf_km_s: np.ndarray
    failed: tuple = ()
    solved: int = 0
    cached: int = 0
    case: dict = field(default_factory=dict)
    cache_note: str = ""

    @property
    def T_min_days(self) -> float:
        return float(self.T_days[0])

    @property
    def T_max_days(self) -> float:
        return float(self.T_days[-1])

    def __post_init__(self) -> None:
        from scipy.interpolate import PchipInterpolator

        x = np.log(self.T_days)
        splines = {name: PchipInterpolator(x, np.log(getattr(self, name)), extrapolate=False)
                   for name in ("J", "T_powered_days")}
        splines["v_inf_km_s"] = PchipInterpolator(x, self.v_inf_km_s, extrapolate=False)
        object.__setattr__(self, "_splines", splines)  # built once: the split calls often

    def _interp(self, name: str, T_days, log: bool = True) -> np.ndarray:
        spline = self._splines[name]
        t = np.asarray(T_days, dtype=float)
        with np.errstate(invalid="ignore", divide="ignore"):
            out = spline(np.log(np.where(t > 0, t, np.nan)))
        out = np.exp(out) if log else out
        return out if out.ndim else float(out)

    def J_H(self, T_days):
        """Heliocentric J_H [m²/s³] at trip time T_H [days] (NaN outside the span)."""
        return self._interp("J", T_days)

    def T_HP(self, T_days):
        """Heliocentric powered time T_HP [days] at trip time T_H [days]."""
        return self._interp("T_powered_days", T_days)

    def v_inf(self, T_days):
        """Arrival V∞ [km/s] at T_H [days] (0 for a rendezvous)."""
        return self._interp("v_inf_km_s", T_days, log=False)


def _disk_path(case: _Case, fingerprint: str) -> Path:
    return cache_dir() / f"heliocentric-{case.digest(fingerprint)}.json"


def _entry_hash(case_key: dict, program: str, nodes: dict) -> str:
    """SHA-256 (hex) over the case an entry answers, the program fingerprint and its nodes."""
    text = json.dumps({"case": case_key, "program": program, "nodes": nodes},
                      sort_keys=True, separators=(",", ":"), allow_nan=True)
    return hashlib.sha256(text.encode()).hexdigest()


def _number(x) -> bool:
    return isinstance(x, int | float) and not isinstance(x, bool)


def _valid_row(k: int, row) -> bool:
    """A node as it could have come from the solver: [J, T_HP, V∞, converged, reason,
    no_payload] with a converged node's J [m²/s³] and T_HP [days] positive, T_HP within the
    trip time (and no_payload False)."""
    if not (isinstance(row, list) and len(row) == 6 and all(map(_number, row[:3]))
            and isinstance(row[3], bool) and isinstance(row[4], str) and len(row[4]) < 2000
            and isinstance(row[5], bool)):
        return False
    J, Tp, vinf, ok = row[:4]
    if not ok:
        return True
    if row[5]:
        return False
    return (math.isfinite(J) and J > 0 and math.isfinite(vinf) and vinf >= 0
            and math.isfinite(Tp) and 0 < Tp <= float(_node_days(k)) * (1 + 1e-6))


def _checked_nodes(body, case: _Case, fingerprint: str) -> dict[int, tuple] | None:
    """The nodes of a parsed entry, or None when it fails any check."""
    if not (isinstance(body, dict) and body.get("format") == ENTRY_FORMAT
            and body.get("case") == case.key() and body.get("program") == fingerprint
            and isinstance(body.get("nodes"), dict) and isinstance(body.get("sha256"), str)):
        return None
    nodes = body["nodes"]
    if body["sha256"] != _entry_hash(body["case"], body["program"], nodes):
        return None
    out = {}
    for key, row in nodes.items():
        if not (isinstance(key, str) and key.lstrip("-").isdecimal() and key.isascii()
                and len(key) <= 5):
            return None
        if not _valid_row(int(key), row):
            return None
        out[int(key)] = tuple(row)
    return out


def _read_disk(path: Path, case: _Case, fingerprint: str) -> tuple[dict[int, tuple], str]:
    """(nodes, why not) of the entry at ``path``: its nodes when it passes every check (see
    the module's docstring), else ``{}`` and the reason in words (empty when none is there).
    Never raises."""
    try:
        raw = read_limited(path, MAX_ENTRY_BYTES, READ_TIMEOUT_S, follow_symlinks=False)
    except UnreadableFile as exc:
        return {}, "" if exc.missing else str(exc)
    try:
        nodes = _checked_nodes(json.loads(raw.decode("utf-8")), case, fingerprint)
    except (ValueError, RecursionError, MemoryError):  # not UTF-8, not JSON, nested too deep
        return {}, "not a cache entry"
    if nodes is None:
        return {}, "fails its integrity check"
    return nodes, ""


_SAID: set[str] = set()


def _clean_stale_tmp(folder: Path) -> None:
    """Remove the temporary files (``.tmp-*.json``) of writes killed over an hour ago."""
    now = time.time()
    try:
        for tmp in folder.glob(".tmp-*.json"):
            with contextlib.suppress(OSError):
                info = tmp.lstat()
                if stat.S_ISREG(info.st_mode) and now - info.st_mtime > STALE_TMP_S:
                    tmp.unlink()
    except OSError:
        pass


def _clear_the_way(path: Path) -> str:
    """Make room for the entry at ``path``: an empty directory there is removed; a directory
    with files in it is left and said (once per process). Returns the note, or ""."""
    if not (path.is_dir() and not path.is_symlink()):
        return ""
    try:
        path.rmdir()
        return ""
    except OSError:
        pass
    if str(path) in _SAID:
        return ""
    _SAID.add(str(path))
    return (f"the computed-curve cache entry {path} is a directory with files in it, so this "
            "curve is solved again on every run: remove that directory to keep it")


def write_entry(path: Path, body: dict) -> str:
    """Write a cache entry atomically (a temporary file, then ``os.replace``), after removing
    the temporary files of killed writes and making room at ``path``; a cache that cannot be
    written is simply not kept. Returns a note for the user when the way is blocked, else
    "". The one writer of the computed curves', the transfers' and the dated surfaces'
    entries."""
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        _clean_stale_tmp(path.parent)
        note = _clear_the_way(path)
        if note:
            return note
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".json")
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            json.dump(body, handle, allow_nan=True)
        os.replace(tmp, path)
    except OSError:
        if tmp is not None:
            with contextlib.suppress(OSError):
                os.unlink(tmp)
    return ""


def _write_disk(path: Path, case: _Case, fingerprint: str, nodes: dict[int, tuple]) -> str:
    """A curve's nodes as an entry (:func:`write_entry`); its note, or ""."""
    rows = {str(k): list(v) for k, v in sorted(nodes.items())}
    return write_entry(path, {"format": ENTRY_FORMAT, "case": case.key(),
                              "program": fingerprint, "nodes": rows,
                              "sha256": _entry_hash(case.key(), fingerprint, rows)})


def _row(res) -> tuple:
    """A node from one transfer: (J [m²/s³], T_HP [days], V∞ [km/s], ok, reason,
    no_payload)."""
    ok = bool(res.converged) and math.isfinite(res.J) and res.J > 0 and math.isfinite(
        res.T_powered_days)
    return _node(res.J, res.T_powered_days, res.v_inf_km_s, ok, res.reason,
                 getattr(res, "no_payload", False))


def _node(J, Tp, vinf, ok: bool, reason, no_payload) -> tuple:
    return (float(J), float(Tp), float(vinf), ok,
            "" if ok else str(reason or "did not converge"), bool(no_payload) and not ok)


def _solve_nodes(case: _Case, ks: list[int], done: dict | None = None,
                 progress: Progress | None = None, spent: set | None = None
                 ) -> dict[int, tuple]:
    """Solve the grid nodes ``ks``; with ``progress``, report before the first node and
    after each one, and put each node into ``done`` as it is solved (what a cancel keeps);
    the nodes stopped at their time budget go into ``spent`` too (not to be cached)."""
    spent = set() if spent is None else spent
    table = _solver()
    kwargs = {"thrust": case.thrust}
    params = inspect.signature(table).parameters
    takes_any = any(p.kind is p.VAR_KEYWORD for p in params.values())
    if case.thrust == "constant":
        for name, value in (("alpha_w", case.alpha_w), ("d", case.d)):
            if takes_any or name in params:
                kwargs[name] = value
    T = _node_days(ks)
    if "on_result" in params:  # the real sweep; a stand-in without it is solved whole
        what = describe(case.origin, case.target, case.kind, case.thrust)
        index = {float(t): int(k) for t, k in zip(T, ks, strict=True)}
        if progress is not None:
            progress(0, len(ks), what)

        def on_result(count, total, res):
            if float(res.T_days) in index and getattr(res, "timed_out", False):
                spent.add(index[float(res.T_days)])
            if done is not None and float(res.T_days) in index:
                done[index[float(res.T_days)]] = _row(res)
            if progress is not None:
                progress(count, total, what)
            check_budget()  # a cancel or a spent time budget stops here

        kwargs["on_result"] = on_result
    try:
        res = table(case.origin, case.target, case.kind, T, **kwargs)
    except ValueError as exc:  # a case the solver refuses: say so
        raise CurveUnavailable(str(exc)) from None
    J = np.asarray(res.J, dtype=float).ravel()
    Tp = np.asarray(res.T_powered_days, dtype=float).ravel()
    vinf = np.asarray(res.v_inf_km_s, dtype=float).ravel()
    conv = np.asarray(res.converged, dtype=bool).ravel()
    reasons = list(np.broadcast_to(np.asarray(res.reason, dtype=object), J.shape))
    no_payload, timed_out = (_flags(res, name, J.shape) for name in ("no_payload", "timed_out"))
    out = {}
    for i, k in enumerate(ks):
        ok = bool(conv[i]) and math.isfinite(J[i]) and J[i] > 0 and math.isfinite(Tp[i])
        out[int(k)] = _node(J[i], Tp[i], vinf[i], ok, reasons[i], no_payload[i])
        if timed_out[i]:
            spent.add(int(k))
    return out


def _flags(table, name: str, shape) -> np.ndarray:
    """A sweep's per-point flag ``name`` (False everywhere for a solver without it)."""
    flags = getattr(table, name, None)
    return np.broadcast_to(np.asarray(False if flags is None else flags, dtype=bool), shape)


def _norm_body(body) -> str | float:
    if isinstance(body, str):
        return body.strip().casefold()
    return float(body)


def _nodes(case: _Case, wanted: list[int], use_disk: bool = True,
           progress: Progress | None = None):
    """The grid nodes ``wanted`` of ``case`` (memory, then disk, else solved and cached):
    (every node known {k: row}, the ks solved now, a note for the user or ""). A node
    stopped at its time budget is answered but not cached (solved again next time: on an
    idle machine it may converge)."""
    fingerprint = _fingerprint()
    digest = case.digest(fingerprint)
    path = _disk_path(case, fingerprint)
    with _LOCK:
        nodes = dict(_MEMORY.get(digest, {}))
    if use_disk and any(k not in nodes for k in wanted):
        on_disk, _why = _read_disk(path, case, fingerprint)  # a bad entry: solved again
        nodes.update({k: v for k, v in on_disk.items() if k not in nodes})
    missing = [k for k in wanted if k not in nodes]
    note = ""
    spent: set[int] = set()
    if missing:
        done: dict[int, tuple] = {}
        try:
            nodes.update(_solve_nodes(case, missing, done, progress, spent))
        except SolveInterrupted:
            nodes.update(done)  # keep what was solved: the next run starts from there
            raise
        finally:
            kept = {k: v for k, v in nodes.items() if k not in spent}
            with _LOCK:
                _MEMORY.setdefault(digest, {}).update(kept)
            if use_disk:
                note = _write_disk(path, case, fingerprint, kept)
    with _LOCK:  # the nodes read from disk, for the next call
        _MEMORY.setdefault(digest, {}).update({k: v for k, v in nodes.items() if k not in spent})
    return nodes, missing, note


def computed_curve(origin, target, kind: str, T_lo_days: float, T_hi_days: float, *,
                   thrust: str = "variable", alpha_w: float = 5.0, d: float = 20.0,
                   use_disk: bool = True, progress: Progress | None = None) -> ComputedCurve:
    """The computed J_H(T_H), T_HP(T_H) curve covering [T_lo, T_hi] days (cached).

    Parameters
    ----------
    origin, target : str or float
        Planet names of the planet table, or circular-orbit radii [AU].
    kind : "rendezvous" or "flyby"
    T_lo_days, T_hi_days : float
        Trip-time range the caller needs [days].
    thrust : "variable" or "constant"
    alpha_w, d : float
        Constant thrust only: the specific mass [kg/kW] and efficiency parameter [km/s] the
        transfer is sized at (Table IV-1's were 5 kg/kW and 20 km/s).
    progress : callable, optional
        ``progress(done, total, what)`` before the first node solved and after each one
        (nothing for a curve wholly cached); it may raise to stop (a cancel).

    Raises :class:`CurveUnavailable` when no solver is installed or fewer than two nodes in
    the range converge; a cancel or a spent time budget
    (:func:`~lowthrust_tui.engine.budget.solve_budget`) keeps the nodes solved so far.
    """
    case = _Case(_norm_body(origin), _norm_body(target), str(kind), str(thrust),
                 float(alpha_w), float(d))
    low, high = solver_days()
    wanted = [int(k) for k in grid_nodes(T_lo_days, T_hi_days)
              if low <= float(_node_days(k)) <= high]  # inside the solver's range
    nodes, missing, note = _nodes(case, wanted, use_disk, progress)
    cached = len(wanted) - len(missing)
    rows = [(k, *nodes[k]) for k in wanted]
    good = [r for r in rows if r[4]]
    failed = tuple(FailedNode(float(_node_days(r[0])), r[5], r[6]) for r in rows if not r[4])
    if len(good) < 2:
        why = failed[0][1] if failed else "no trip times"
        raise CurveUnavailable(
            f"the computed transfer did not converge over T_H = {T_lo_days:.0f}-"
            f"{T_hi_days:.0f} d ({len(good)} of {len(rows)} trip times): {why}", failed)
    ks = np.array([r[0] for r in good])
    return ComputedCurve(
        T_days=_node_days(ks), J=np.array([r[1] for r in good]),
        T_powered_days=np.array([r[2] for r in good]),
        v_inf_km_s=np.array([r[3] for r in good]), failed=failed,
        solved=len(missing), cached=cached, case=case.key(), cache_note=note)


# --- one constant-thrust curve for every α_w of a sweep -------------------

#: the α_w of the correction nodes, as factors of the reference α_w: J moves a few per cent
#: over α_w 5-40 kg/kW and almost linearly, so a quadratic in α_w through the reference and
#: these two holds it within 0.1 % between them (measured: tests/test_alpha_sweep.py)
ALPHA_FACTORS = (0.25, 2.0)
#: where the higher correction α_w has no payload (the short trip times), the correction is
#: also solved at this factor, so that α_w below the reference keeps a quadratic
FALLBACK_FACTOR = 0.5
#: every CORRECTION_STEP-th trip-time node of the reference carries the α_w correction, and
#: the SHORT_END shortest ones all do (where J, and its change with α_w, is steepest)
CORRECTION_STEP = 2
SHORT_END = 3
#: the error the α_w interpolation is held to against direct solves (tested)
ALPHA_INTERPOLATION_ERROR = 0.005

_ALPHA_REF = threading.local()


class alpha_reference:  # noqa: N801 - used as a context manager, like contextlib's
    """While active in this thread, a constant-thrust curve asked for at an α_w other than
    ``alpha_w`` [kg/kW] is :func:`alpha_shifted_curve` of the curve at ``alpha_w`` (a sweep
    over α_w, the plots and the sensitivity screen); None switches it off.

    >>> with alpha_reference(20.0):
    ...     current_alpha_reference()
    20.0
    """

    def __init__(self, alpha_w: float | None) -> None:
        self.alpha_w = None if alpha_w is None else float(alpha_w)

    def __enter__(self):
        self._previous = getattr(_ALPHA_REF, "value", None)
        _ALPHA_REF.value = self.alpha_w
        return self

    def __exit__(self, *exc) -> None:
        _ALPHA_REF.value = self._previous


def current_alpha_reference() -> float | None:
    """The reference α_w [kg/kW] of :class:`alpha_reference` in this thread (or None)."""
    return getattr(_ALPHA_REF, "value", None)


def _lagrange(points: list[tuple[float, float]], x: float) -> float:
    total = 0.0
    for j, (xj, yj) in enumerate(points):
        weight = 1.0
        for m, (xm, _) in enumerate(points):
            if m != j:
                weight *= (x - xm) / (xj - xm)
        total += yj * weight
    return total


@dataclass(frozen=True)
class AlphaShiftedCurve:
    """A constant-thrust J_H(T_H), T_HP(T_H), V∞(T_H) at α_w [kg/kW] from the curve solved at
    ``alpha_ref`` [kg/kW] and trip times solved at the α_w of :data:`ALPHA_FACTORS`:
    J(T, α_w) = J(T, α_ref) Q(T, α_w), Q quadratic in α_w through the three α_w at each
    correction trip time, log Q interpolated by PCHIP in log T between them (the same for
    T_HP). The interface of :class:`ComputedCurve` (``J_H``, ``T_HP``, ``v_inf``, the span,
    ``failed``); within :data:`ALPHA_INTERPOLATION_ERROR` of a direct solve (tested)."""

    base: ComputedCurve
    alpha_w: float
    alpha_ref: float
    log_T: np.ndarray
    log_q: dict
    solved: int = 0
    cache_note: str = ""

    @property
    def T_days(self):
        return self.base.T_days

    @property
    def T_min_days(self) -> float:
        return self.base.T_min_days

    @property
    def T_max_days(self) -> float:
        return self.base.T_max_days

    @property
    def failed(self) -> tuple:
        return self.base.failed

    @property
    def case(self) -> dict:
        return dict(self.base.case, alpha_w_kg_per_kw=self.alpha_w,
                    interpolated_from_alpha_w=self.alpha_ref)

    def _q(self, name: str, T_days):
        from scipy.interpolate import PchipInterpolator

        t = np.log(np.clip(np.asarray(T_days, dtype=float), np.exp(self.log_T[0]),
                           np.exp(self.log_T[-1])))
        values = self.log_q[name]
        if self.log_T.size < 2:
            out = np.full(np.shape(t), values[0])
        else:
            out = PchipInterpolator(self.log_T, values)(t)
        out = np.exp(out)
        return out if np.ndim(out) else float(out)

    def J_H(self, T_days):
        return self.base.J_H(T_days) * self._q("J", T_days)

    def T_HP(self, T_days):
        return np.minimum(self.base.T_HP(T_days) * self._q("T_powered_days", T_days),
                          np.asarray(T_days, dtype=float))

    def v_inf(self, T_days):
        return self.base.v_inf(T_days)


def _ratios(base_nodes: dict, shifted: list[tuple[float, dict]], k: int, alpha_ref: float,
            alpha_w: float) -> tuple[float, float]:
    """log Q of J and of T_HP at node k for α_w: a Lagrange polynomial in α_w through the
    reference (Q = 1) and each correction α_w whose node converged."""
    ref = base_nodes[k]
    out = []
    for column in (0, 1):
        points = [(alpha_ref, 1.0)]
        for alpha, nodes in shifted:
            row = nodes.get(k)
            if row is not None and row[3] and ref[3]:
                points.append((alpha, row[column] / ref[column]))
        q = _lagrange(points, alpha_w)
        out.append(math.log(q) if q > 0 else 0.0)
    return out[0], out[1]


def alpha_shifted_curve(origin, target, kind: str, T_lo_days: float, T_hi_days: float, *,
                        alpha_w: float, alpha_ref: float, d: float = 20.0,
                        use_disk: bool = True,
                        progress: Progress | None = None) -> AlphaShiftedCurve:
    """The constant-thrust curve at ``alpha_w`` [kg/kW] over [T_lo, T_hi] days from the one
    at ``alpha_ref`` (:class:`AlphaShiftedCurve`): the reference curve and every
    :data:`CORRECTION_STEP`-th of its trip times at α_ref × :data:`ALPHA_FACTORS`, all
    cached as a mission's curve is, so every α_w of a sweep shares them. ``progress`` and
    the errors raised as for :func:`computed_curve`."""
    from lowthrust_tui import schema

    base = computed_curve(origin, target, kind, T_lo_days, T_hi_days, thrust="constant",
                          alpha_w=alpha_ref, d=d, use_disk=use_disk, progress=progress)
    ks = [int(round(NODES_PER_DECADE * math.log10(t))) for t in base.T_days]
    corrections = sorted({k for k in ks if k % CORRECTION_STEP == 0} | set(ks[:SHORT_END])
                         | {ks[-1]})
    field = schema.FIELDS_BY_PATH["powerplant.specific_mass_kg_per_kw"]
    shifted, solved, note = [], 0, ""

    def correction(factor: float, where: list[int]) -> None:
        nonlocal solved, note
        alpha = min(max(alpha_ref * factor, field.minimum), field.maximum)
        if math.isclose(alpha, alpha_ref) or not where:
            return
        case = _Case(_norm_body(origin), _norm_body(target), str(kind), "constant",
                     float(alpha), float(d))
        nodes, missing, note_here = _nodes(case, where, use_disk, progress)
        shifted.append((alpha, nodes))
        solved, note = solved + len(missing), note or note_here

    for factor in ALPHA_FACTORS:
        correction(factor, corrections)
    high = shifted[-1][1] if shifted else {}
    correction(FALLBACK_FACTOR, [k for k in corrections if not high.get(k, (0, 0, 0, True))[3]])
    ref_case = _Case(_norm_body(origin), _norm_body(target), str(kind), "constant",
                     float(alpha_ref), float(d))
    base_nodes = _nodes(ref_case, corrections, use_disk)[0]
    log_q = {"J": [], "T_powered_days": []}
    for k in corrections:
        q_J, q_Tp = _ratios(base_nodes, shifted, k, float(alpha_ref), float(alpha_w))
        log_q["J"].append(q_J)
        log_q["T_powered_days"].append(q_Tp)
    return AlphaShiftedCurve(
        base=base, alpha_w=float(alpha_w), alpha_ref=float(alpha_ref),
        log_T=np.log(_node_days(corrections)),
        log_q={k: np.array(v) for k, v in log_q.items()}, solved=solved,
        cache_note=note or base.cache_note)


def describe(origin, target, kind: str, thrust: str) -> str:
    """One line naming a computed case, e.g. ``Earth → Mars rendezvous, variable thrust``."""
    def name(body):
        return body.capitalize() if isinstance(body, str) else f"{float(body):g} AU orbit"

    return f"{name(origin)} → {name(target)} {kind}, {thrust} thrust"


# --- `lowthrust transfer` results, cached like a mission's curve ----------

#: the columns of one cached transfer (a :class:`TransferResult`'s scalars)
TRANSFER_ROW_KEYS = ("T_days", "J", "T_powered_days", "v_inf_km_s", "phase_deg",
                     "transfer_angle_deg", "miss_km", "miss_m_s", "converged", "reason",
                     "C_km_s", "mu_w")


def _transfer_key(origin, target, kind, thrust, alpha_w, d, phase_deg) -> dict:
    key = {"what": "transfer", "origin": _norm_body(origin), "target": _norm_body(target),
           "kind": str(kind), "thrust": str(thrust),
           "phase_deg": None if phase_deg is None else float(phase_deg)}
    if thrust == "constant":
        key.update(alpha_w_kg_per_kw=float(alpha_w), d_km_s=float(d))
    return key


def _transfer_row(res) -> dict:
    row = {}
    for name in TRANSFER_ROW_KEYS:
        value = getattr(res, name, math.nan)
        if name == "converged":
            row[name] = bool(value)
        elif name == "reason":
            row[name] = str(value or "")
        else:
            row[name] = float(value) if value is not None else math.nan
    return row


def _valid_transfer_row(row) -> bool:
    if not (isinstance(row, dict) and set(row) == set(TRANSFER_ROW_KEYS)):
        return False
    numbers = [row[k] for k in TRANSFER_ROW_KEYS if k not in ("converged", "reason")]
    if not (all(map(_number, numbers)) and isinstance(row["converged"], bool)
            and isinstance(row["reason"], str) and len(row["reason"]) < 2000):
        return False
    T, J, Tp = row["T_days"], row["J"], row["T_powered_days"]
    if not (math.isfinite(T) and T > 0):
        return False
    return not row["converged"] or (math.isfinite(J) and J > 0 and math.isfinite(Tp)
                                    and 0 < Tp <= T * (1 + 1e-6))


def _read_transfers(path: Path, key: dict, fingerprint: str) -> dict[str, dict]:
    """The cached rows {repr(T): row} of one transfer case; {} when the entry fails any
    check (the same checks as a curve's entry). Never raises."""
    try:
        body = json.loads(read_limited(path, MAX_ENTRY_BYTES, READ_TIMEOUT_S,
                                       follow_symlinks=False).decode("utf-8"))
    except (UnreadableFile, ValueError, RecursionError, MemoryError):
        return {}
    if not (isinstance(body, dict) and body.get("format") == ENTRY_FORMAT
            and body.get("case") == key and body.get("program") == fingerprint
            and isinstance(body.get("rows"), dict)
            and body.get("sha256") == _entry_hash(key, fingerprint, body["rows"])):
        return {}
    rows = body["rows"]
    if not all(isinstance(k, str) and _valid_transfer_row(v) for k, v in rows.items()):
        return {}
    return rows


def _write_transfers(path: Path, key: dict, fingerprint: str, rows: dict) -> None:
    write_entry(path, {"format": ENTRY_FORMAT, "case": key, "program": fingerprint,
                       "rows": rows, "sha256": _entry_hash(key, fingerprint, rows)})


def _solve_transfers(origin, target, kind, days: list[float], thrust: str, alpha_w: float,
                     d: float, phase_deg, on_result: Callable) -> None:
    """Solve ``days`` (ascending; free phase: one continued sweep, which reports in the
    order of its trip times; a given phase: one by one); ``on_result(T, result)``."""
    from lowthrust_tui.engine import transfers

    if phase_deg is None:
        transfers.heliocentric_table(origin, target, kind, days, thrust=thrust,
                                     alpha_w=alpha_w, d=d,
                                     on_result=lambda i, n, res: on_result(days[i - 1], res))
        return
    for T in days:
        on_result(T, transfers.min_J_transfer(origin, target, T, kind=kind, thrust=thrust,
                                              phase_deg=phase_deg, alpha_w=alpha_w, d=d))


def transfer_rows(origin, target, kind: str, days, *, thrust: str = "variable",
                  alpha_w: float = 5.0, d: float = 20.0, phase_deg: float | None = None,
                  progress: Callable[[int, int], None] | None = None,
                  use_disk: bool = True, paths: bool = False) -> list[dict]:
    """One row per trip time [days] of a computed transfer sweep (keys
    :data:`TRANSFER_ROW_KEYS`: J [m²/s³], powered time [days], V∞ [km/s], phase and transfer
    angle [deg], miss [km, m/s], converged, reason, and for constant thrust C [km/s] and
    μ_w), each solved once: cached on disk as a mission's curve is
    (``transfer-<digest>.json``, the same checks), keyed by the case, the phase and the
    program fingerprint. Only the trip times not in the cache are solved (a free-phase sweep
    continues from one to the next).

    ``paths=True`` adds ``path``, the transfer's (r [AU], θ [rad]) arrays (None for one
    that did not converge): paths are kept in memory only, so a converged trip time whose
    path this process has not seen is solved again.
    ``progress(i, n)`` after each trip time, cached ones first; it may raise to stop, and
    so may :func:`check_budget` (the rows solved by then are kept)."""
    key = _transfer_key(origin, target, kind, thrust, alpha_w, d, phase_deg)
    fingerprint = _fingerprint()
    digest = hashlib.sha256(json.dumps({"case": key, "program": fingerprint},
                                       sort_keys=True).encode()).hexdigest()[:24]
    path = cache_dir() / f"transfer-{digest}.json"
    rows = _read_transfers(path, key, fingerprint) if use_disk else {}
    with _LOCK:
        seen = _PATHS.setdefault(digest, {})

    def have(T: float) -> bool:
        row = rows.get(repr(T))
        return row is not None and (not paths or not row["converged"] or repr(T) in seen)

    wanted = [float(T) for T in days]
    missing = sorted({T for T in wanted if not have(T)})
    total = len(set(wanted))
    done = total - len(missing)
    for i in range(done):
        if progress is not None:
            progress(i + 1, total)

    spent: set[str] = set()  # stopped at their time budget: answered, not cached

    def on_result(T: float, res) -> None:
        nonlocal done
        rows[repr(float(T))] = _transfer_row(res)
        if getattr(res, "timed_out", False):
            spent.add(repr(float(T)))
        r_au, theta = getattr(res, "r_au", None), getattr(res, "theta_rad", None)
        if res.converged and np.size(r_au) and np.size(theta):
            with _LOCK:
                seen[repr(float(T))] = (np.asarray(r_au, dtype=float),
                                        np.asarray(theta, dtype=float))
        done += 1
        if progress is not None:
            progress(done, total)
        check_budget()

    try:
        if missing:
            _solve_transfers(origin, target, kind, missing, thrust, alpha_w, d, phase_deg,
                             on_result)
    finally:
        if use_disk and missing:
            _write_transfers(path, key, fingerprint,
                             {k: v for k, v in rows.items() if k not in spent})
    out = [dict(rows[repr(T)]) for T in wanted]
    if paths:
        for T, row in zip(wanted, out, strict=True):
            row["path"] = seen.get(repr(T)) if row["converged"] else None
    return out
