"""Dated heliocentric J surfaces J_H(start date, T_H) for the dated missions, cached.

A dated mission's heliocentric phase starts when the departure spiral ends, so its J
depends on the start date as well as on the trip time: the time split (and the choice of a
launch date in a window) evaluates J_H(t_start, T_H) many times. The transfer is solved on a
fixed grid of nodes — start dates every :data:`STEP_DAYS` days (MJD2000 = k·STEP_DAYS),
trip times on the logarithmic grid of the circular curves (:data:`NODES_PER_DECADE`
per decade) — only where an evaluation needs them, and interpolated between them (cubic
Lagrange over the 4 × 4 nodes around the point, in log J, log T_H). Every node is kept in
memory and on disk (``$XDG_CACHE_HOME/lowthrust``, one JSON file per case), keyed by the
case, the program version and a hash of the dated solvers' source, like
:mod:`lowthrust_tui.computed`; a second run of the same mission solves nothing.

Not part of the engine: this module reads and writes files. Units: days, J in m²/s³, V∞ in
km/s, C3 in km²/s².
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import threading
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from lowthrust_tui import __version__

__all__ = ["STEP_DAYS", "NODES_PER_DECADE", "DatedCase", "DatedSurface", "surface",
           "clear_memory_cache"]

#: Start-date grid step [days].
STEP_DAYS = 10.0
#: Trip-time grid density (nodes per decade of T_H), as the circular curves.
NODES_PER_DECADE = 16

_LOCK = threading.Lock()
_MEMORY: dict[str, dict] = {}

#: the sources whose change invalidates the cached nodes
_SOURCES = ("engine/dated.py", "engine/dated_direct.py", "engine/ephemeris.py",
            "engine/kepler.py", "engine/epochs.py", "engine/power.py", "engine/constants.py",
            "engine/transfers/nlp.py", "engine/data/standish_table1.csv",
            "engine/data/small_bodies.toml", "dated_curves.py")


@functools.cache
def _fingerprint() -> str:
    digest = hashlib.sha256(__version__.encode())
    root = Path(__file__).resolve().parent
    for name in _SOURCES:
        digest.update(name.encode())
        try:
            digest.update((root / name).read_bytes())
        except OSError:
            digest.update(b"missing")
    return f"{__version__}+{digest.hexdigest()[:12]}"


def clear_memory_cache() -> None:
    """Forget the in-memory nodes (the disk cache stays)."""
    with _LOCK:
        _MEMORY.clear()


@dataclass(frozen=True)
class DatedCase:
    """What a surface's nodes depend on. ``origin``/``target`` are body keys, or
    ``"elements:{...}"`` for an element set (its numbers in the key)."""

    origin: str
    target: str
    kind: str
    thrust: str
    c3_km2_s2: float
    alpha_w: float = 5.0
    d: float = 20.0
    #: the power weight's numbers in words ("" without one: J = ∫a² dt), the surface's
    #: ``power`` the weight itself (J = ∫a²/s dt)
    power: str = ""

    def key(self) -> dict:
        out = {"origin": self.origin, "target": self.target, "kind": self.kind,
               "thrust": self.thrust, "c3_km2_s2": self.c3_km2_s2, "step_days": STEP_DAYS,
               "nodes_per_decade": NODES_PER_DECADE}
        if self.thrust == "constant":
            out.update(alpha_w_kg_per_kw=self.alpha_w, d_km_s=self.d)
        if self.power:
            out["power"] = self.power
        return out

    def digest(self) -> str:
        text = json.dumps({"case": self.key(), "program": _fingerprint()}, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:24]


def body_key(body) -> str:
    """The key of a body for a :class:`DatedCase` (a name, or an element set's numbers)."""
    from lowthrust_tui.engine.kepler import Elements

    if isinstance(body, Elements):
        numbers = [body.a_au, body.e, body.i_deg, body.raan_deg, body.argp_deg, body.M_deg,
                   body.epoch_mjd2000]
        return "elements:" + json.dumps([repr(float(x)) for x in numbers])
    return str(body).strip().casefold()


@dataclass
class DatedSurface:
    """The nodes of one case and their interpolation.

    ``bodies`` are what the solver takes (names or Elements); ``solved``/``cached`` count
    the nodes solved now and read from the caches; ``listener(done, what)`` (optional) is
    called after each node solved.
    """

    case: DatedCase
    bodies: tuple
    use_disk: bool = True
    nodes: dict = field(default_factory=dict)
    solved: int = 0
    listener: object = None
    used: set = field(default_factory=set)
    #: the power weight the transfers take (``case.power`` says its numbers), or None
    power: object = None

    @property
    def cached(self) -> int:
        """Nodes used that came from the caches (not solved now)."""
        return len(self.used) - self.solved

    def __post_init__(self):
        with _LOCK:
            self.nodes.update(_MEMORY.get(self.case.digest(), {}))
        if self.use_disk:
            for k, v in _read_disk(self._path()).items():
                self.nodes.setdefault(k, v)

    def _path(self) -> Path:
        from lowthrust_tui.computed import cache_dir

        return cache_dir() / f"dated-{self.case.digest()}.json"

    def node(self, k: int, m: int) -> tuple:
        """(J, T_HP, V∞, converged, reason, revolutions) at start k·STEP_DAYS, T_H =
        10^(m/N)."""
        return self._solve(f"{k},{m}", k * STEP_DAYS, 10.0 ** (m / NODES_PER_DECADE))

    def exact(self, start_mjd: float, T_days: float) -> dict:
        """The transfer at exactly this start date and trip time (solved once, cached like
        the nodes): what a mission without spirals needs, one solve instead of a stencil."""
        row = self._solve(f"x{start_mjd!r},{T_days!r}", start_mjd, T_days)
        if not row[3]:
            return {"J": math.nan, "T_HP": math.nan, "v_inf": math.nan, "revolutions": -1,
                    "reason": row[4]}
        return {"J": row[0], "T_HP": row[1], "v_inf": row[2], "revolutions": int(row[5])}

    def _solve(self, key: str, start: float, T: float) -> tuple:
        self.used.add(key)
        if key in self.nodes:
            return tuple(self.nodes[key])
        from lowthrust_tui.engine.dated import dated_transfer

        c = self.case
        res = dated_transfer(self.bodies[0], self.bodies[1], start, T,
                             c3=c.c3_km2_s2, kind=c.kind, thrust=c.thrust, alpha_w=c.alpha_w,
                             d=c.d, power=self.power)
        ok = bool(res.converged and math.isfinite(res.J) and res.J > 0)
        row = (float(res.J), float(res.T_powered_days), float(res.v_inf_km_s), ok,
               "" if ok else str(res.reason or "did not converge"), int(res.revolutions))
        self.nodes[key] = row
        self.solved += 1
        if self.listener is not None:
            self.listener(self.solved)
        return row

    def save(self) -> None:
        """Keep the nodes in memory and on disk (atomic; an unwritable cache is skipped)."""
        with _LOCK:
            _MEMORY.setdefault(self.case.digest(), {}).update(self.nodes)
        if self.use_disk:
            _write_disk(self._path(), self.case, self.nodes)

    def _stencil(self, start_mjd: float, T_days: float):
        x = start_mjd / STEP_DAYS
        y = NODES_PER_DECADE * math.log10(T_days)
        k0, m0 = math.floor(x) - 1, math.floor(y) - 1
        return x - k0, y - m0, k0, m0

    def values(self, start_mjd: float, T_days: float) -> dict:
        """J_H [m²/s³], T_HP [days], V∞ [km/s] and the revolutions at a start date
        [MJD2000] and trip time [days], interpolated; NaN where a node of the 4 × 4
        stencil did not converge."""
        if not (math.isfinite(start_mjd) and math.isfinite(T_days) and T_days > 0):
            return {"J": math.nan, "T_HP": math.nan, "v_inf": math.nan, "revolutions": -1}
        u, v, k0, m0 = self._stencil(start_mjd, T_days)
        grid = [[self.node(k0 + i, m0 + j) for j in range(4)] for i in range(4)]
        if not all(cell[3] for row in grid for cell in row):
            return {"J": math.nan, "T_HP": math.nan, "v_inf": math.nan, "revolutions": -1,
                    "reason": next(cell[4] for row in grid for cell in row if not cell[3])}
        wu, wv = _lagrange4(u), _lagrange4(v)

        def interp(index, log=True):
            table = np.array([[cell[index] for cell in row] for row in grid], dtype=float)
            table = np.log(table) if log else table
            value = float(wu @ table @ wv)
            return math.exp(value) if log else value

        nearest = grid[int(round(u))][int(round(v))]
        return {"J": interp(0), "T_HP": interp(1), "v_inf": interp(2, log=False),
                "revolutions": int(nearest[5]) if len(nearest) > 5 else -1}


def _lagrange4(t: float) -> np.ndarray:
    """Cubic Lagrange weights of the nodes 0, 1, 2, 3 at t (1 <= t <= 2 inside)."""
    nodes = np.arange(4.0)
    w = np.ones(4)
    for i in range(4):
        for j in range(4):
            if i != j:
                w[i] *= (t - nodes[j]) / (nodes[i] - nodes[j])
    return w


def surface(case: DatedCase, bodies: tuple, use_disk: bool = True,
            power=None) -> DatedSurface:
    """The surface of ``case`` with every node already known (memory, disk); ``power``: the
    power weight (:mod:`lowthrust_tui.engine.power`) whose numbers ``case.power`` gives."""
    if bool(power is not None) != bool(case.power):
        raise ValueError("a dated surface's power weight and its case's power go together")
    return DatedSurface(case, bodies, use_disk, power=power)


def _read_disk(path: Path) -> dict:
    """The nodes of a cache entry that passes every check (read through the one reader of
    files from outside, :func:`lowthrust_tui.untrusted.read_limited`: a regular file, no
    symbolic link, the size and time limits of the circular curves' cache; the program's
    fingerprint; every node of the right shape and types), else nothing. Never raises."""
    from lowthrust_tui.computed import MAX_ENTRY_BYTES, READ_TIMEOUT_S
    from lowthrust_tui.untrusted import UnreadableFile, read_limited

    try:
        data = json.loads(read_limited(path, MAX_ENTRY_BYTES, READ_TIMEOUT_S,
                                       follow_symlinks=False).decode("utf-8"))
        if data.get("program") != _fingerprint():
            return {}
        nodes = {str(k): tuple(v) for k, v in data["nodes"].items()}
    except (UnreadableFile, OSError, ValueError, KeyError, TypeError, AttributeError):
        return {}
    return nodes if all(_valid_node(v) for v in nodes.values()) else {}


def _valid_node(row: tuple) -> bool:
    return (len(row) == 6 and all(isinstance(x, int | float) and not isinstance(x, bool)
                                  for x in (row[0], row[1], row[2], row[5]))
            and isinstance(row[3], bool) and isinstance(row[4], str))


def _write_disk(path: Path, case: DatedCase, nodes: dict) -> None:
    """The surface's nodes as an entry, by the computed curves' writer."""
    from lowthrust_tui.computed import write_entry

    write_entry(path, {"case": case.key(), "program": _fingerprint(),
                       "nodes": {k: list(v) for k, v in sorted(nodes.items())}})
