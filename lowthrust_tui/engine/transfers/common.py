"""What every heliocentric transfer solver shares: the result types and the input checks.

The lowest module of ``engine.transfers``: the solvers (``variable``, ``constant``) and the
façade (``engine.transfers``) import it; it imports no solver.

- :class:`TransferResult`: one computed transfer (J [m²/s³], times [days], the forward
  re-integration's miss [km, m/s], histories);
- :class:`TransferTable` and :class:`PowerLawFit`: a sweep over trip times and its Table IV-1
  power-law fit (:func:`fit_power_law`);
- the input checks: :func:`resolve_radius_au` (a planet name or a radius [AU]),
  :func:`check_trip_days` [days], :func:`check_kind_thrust`, :func:`check_phase_deg` [deg].
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from .._common import EngineResult, history_field
from ..budget import BudgetExceeded, current_budget, solve_budget
from ..ranges import ORBIT_RADIUS_AU, TRIP_TIME_DAYS

__all__ = ["TransferResult", "TransferTable", "PowerLawFit", "fit_power_law",
           "resolve_radius_au", "check_trip_days", "check_kind_thrust", "check_phase_deg",
           "KINDS", "THRUSTS", "DEFAULT_BUDGET_S"]

#: Default wall-time budget of one computed transfer [s] (``budget_s`` of the public
#: solvers). The slowest cases measured take 5-30 s of CPU (Neptune beyond 7 years, a Mercury
#: flyby beyond 2 years, a spiral to 0.05 AU in 300 days: 27 s on the loaded 2-core
#: machine); a minute is twice the worst, and a point that needs more is answered with NaN
#: and the reason instead of an open-ended wait.
DEFAULT_BUDGET_S = 60.0

#: What a transfer matches at arrival: position and velocity, or position only.
KINDS = ("rendezvous", "flyby")
#: Thrust programs: power-limited with unbounded acceleration, or constant thrust with coast.
THRUSTS = ("variable", "constant")


@dataclass(frozen=True)
class TransferResult(EngineResult):
    """One computed heliocentric transfer between circular orbits.

    Attributes
    ----------
    J : float
        Trajectory characteristic ∫a² dt over the powered time [m²/s³]; NaN if not converged.
    T_days : float
        Trip (travel) time T_H [days].
    T_powered_days : float
        Powered time T_HP [days] (= T_days for variable thrust).
    phase_deg : float
        Departure phase: target's polar angle minus the spacecraft's at departure [deg].
    transfer_angle_deg : float
        Heliocentric central angle travelled, extra revolutions included [deg].
    v_inf_km_s : float
        Arrival speed relative to the target, V∞ [km/s] (0 for a rendezvous).
    miss_km, miss_m_s : float
        Arrival position and velocity miss of the forward re-integration of the found
        control [km], [m/s] (velocity miss is of the matched components only).
    converged : bool
        True only when the solver converged *and* the re-integration hits the target.
    reason : str
        Empty when converged; otherwise what went wrong, in words.
    no_payload : bool
        True when the transfer failed only for want of payload: at the αw [kg/kW] and d
        [km/s] it was sized at, the powerplant outweighs what is left (constant thrust);
        what a caller tests instead of reading ``reason``.
    timed_out : bool
        True when the solve was stopped at its own time budget (``budget_s``): an answer
        that depends on the machine's load, which a cache must not keep.
    kind : str
        "rendezvous" or "flyby".
    thrust : str
        "variable" or "constant".
    r0_au, r1_au : float
        Radii of the departure and target circular orbits [AU].
    n_burns, n_coasts : int
        Switching structure (variable thrust: 1 burn, 0 coasts).
    C_km_s, mu_w : float
        Constant thrust only: exhaust velocity [km/s] and powerplant fraction chosen for
        maximum payload at the given αw and d (NaN for variable thrust).
    t_days, r_au, theta_rad, a_m_s2, steer_rad : numpy arrays
        Histories: time [days], radius [AU], polar angle [rad], thrust acceleration
        magnitude [m/s²], thrust direction from the local horizontal (prograde) [rad].
    """

    J: float
    T_days: float
    T_powered_days: float
    phase_deg: float
    transfer_angle_deg: float
    v_inf_km_s: float
    miss_km: float
    miss_m_s: float
    converged: bool
    reason: str
    kind: str
    thrust: str
    r0_au: float
    r1_au: float
    n_burns: int = 1
    n_coasts: int = 0
    C_km_s: float = float("nan")
    mu_w: float = float("nan")
    no_payload: bool = False
    timed_out: bool = False
    t_days: np.ndarray = history_field()
    r_au: np.ndarray = history_field()
    theta_rad: np.ndarray = history_field()
    a_m_s2: np.ndarray = history_field()
    steer_rad: np.ndarray = history_field()


# --------------------------------------------------------------------------------------
# Inputs
# --------------------------------------------------------------------------------------

def resolve_radius_au(body) -> float:
    """Circular-orbit radius [AU] of a planet name (the planet table's mean distance) or a
    radius in AU (a number, or a string that reads as one); ValueError otherwise."""
    from ..planets import PLANETS, get_planet

    if isinstance(body, str):
        text = body.strip()
        try:
            value = float(text)
        except ValueError:
            if text.casefold() == "sun":
                raise ValueError("the Sun has no circular orbit to transfer from or to") from None
            if text not in PLANETS:
                raise ValueError(f"unknown body {body!r}; give a planet "
                                 f"({', '.join(n for n in PLANETS if n != 'Sun')}) "
                                 "or a radius in AU") from None
            return float(get_planet(text).distance_au)
    else:
        try:
            value = float(body)
        except (TypeError, ValueError):
            raise ValueError(
                f"body must be a planet name or a radius in AU, got {body!r}") from None
    return ORBIT_RADIUS_AU.check(value, "orbit radius")


def check_kind_thrust(kind: str, thrust: str) -> tuple[str, str]:
    """``(kind, thrust)`` normalised (stripped, lower case); ValueError naming the choices."""
    k = str(kind).strip().casefold()
    t = str(thrust).strip().casefold()
    if k not in KINDS:
        raise ValueError(f"kind must be 'rendezvous' or 'flyby', got {kind!r}")
    if t not in THRUSTS:
        raise ValueError(f"thrust must be 'variable' or 'constant', got {thrust!r}")
    return k, t


def check_trip_days(T_days) -> float:
    """The trip time T_H [days] as a float; ValueError outside ``ranges.TRIP_TIME_DAYS``."""
    try:
        T = float(T_days)
    except (TypeError, ValueError):
        raise ValueError(f"trip time must be a number of days, got {T_days!r}") from None
    return TRIP_TIME_DAYS.check(T, "trip time")


def check_phase_deg(phase_deg) -> float | None:
    """A departure phase [deg] as a float (None: the optimum phase); ValueError if not a
    finite number."""
    if phase_deg is None:
        return None
    try:
        value = float(phase_deg)
    except (TypeError, ValueError):
        raise ValueError(f"phase must be a number of degrees, got {phase_deg!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"phase must be finite, got {phase_deg!r}")
    return value


# --------------------------------------------------------------------------------------
# Trip-time sweeps and their Table IV-1 power-law fit
# --------------------------------------------------------------------------------------

@dataclass(frozen=True)
class PowerLawFit(EngineResult):
    """Table IV-1's fit of a computed sweep (Section IV):

        J_H  = J_ref (T_H / T_ref)^m          [m²/s³]
        T_HP = Tp_ref (T_H / T_ref)^m_p       [days]

    least squares in log-log over the converged points, T_ref = the shortest trip time.

    Attributes
    ----------
    J_ref : float
        Ĵ_H [m²/s³].
    T_ref_days : float
        T̂_H [days].
    m : float
        m_H [-].
    Tp_ref_days : float
        T̂_HP [days].
    m_p : float
        m_HP [-].
    max_err_J, max_err_Tp : float
        Largest |fit/computed − 1| over the points fitted [-].
    T_min_days, T_max_days : float
        Range of the points fitted [days].
    n_points : int
        Converged points used.
    reason : str
        Why there is no fit (fewer than two converged points), else empty.
    """

    J_ref: float
    T_ref_days: float
    m: float
    Tp_ref_days: float
    m_p: float
    max_err_J: float
    max_err_Tp: float
    T_min_days: float
    T_max_days: float
    n_points: int
    reason: str = ""

    def J(self, T_days):
        """Fitted J_H [m²/s³] at trip time(s) T_days."""
        return self.J_ref * (np.asarray(T_days, dtype=float) / self.T_ref_days) ** self.m

    def T_powered(self, T_days):
        """Fitted T_HP [days] at trip time(s) T_days."""
        return self.Tp_ref_days * (np.asarray(T_days, dtype=float) / self.T_ref_days) ** self.m_p

    def toml(self, comment: str = "") -> str:
        """The ``[heliocentric]`` block a mission file takes (schema section "heliocentric")."""
        if self.reason:
            raise ValueError(f"no fit to print: {self.reason}")
        lines = []
        if comment:
            lines += [f"# {line}" for line in comment.splitlines()]
        lines += [
            f"# fitted over {self.T_min_days:g}-{self.T_max_days:g} days ({self.n_points} points); "
            f"largest error {100 * self.max_err_J:.2f} % in J_H, "
            f"{100 * self.max_err_Tp:.2f} % in T_HP",
            "[heliocentric]",
            f"J_ref = {self.J_ref:.6g}",
            f"T_ref_days = {self.T_ref_days:.6g}",
            f"m = {self.m:.6g}",
            f"Tp_ref_days = {self.Tp_ref_days:.6g}",
            f"m_p = {self.m_p:.6g}",
        ]
        return "\n".join(lines) + "\n"


def fit_power_law(T_days, J, T_powered_days) -> PowerLawFit:
    """Fit Table IV-1's power laws to a sweep (NaN points are left out)."""
    T = np.asarray(T_days, dtype=float)
    J = np.asarray(J, dtype=float)
    Tp = np.asarray(T_powered_days, dtype=float)
    ok = np.isfinite(T) & np.isfinite(J) & np.isfinite(Tp) & (J > 0) & (Tp > 0)
    nan = math.nan
    if ok.sum() < 2 or np.ptp(T[ok]) <= 0:
        return PowerLawFit(nan, nan, nan, nan, nan, nan, nan, nan, nan, int(ok.sum()),
                           reason="fewer than two converged trip times to fit")
    T, J, Tp = T[ok], J[ok], Tp[ok]
    T_ref = float(T.min())
    x = np.log(T / T_ref)
    m, c = np.polyfit(x, np.log(J), 1)
    mp, cp = np.polyfit(x, np.log(Tp), 1)
    J_ref, Tp_ref = math.exp(c), math.exp(cp)
    errJ = float(np.max(np.abs(J_ref * np.exp(m * x) / J - 1.0)))
    errT = float(np.max(np.abs(Tp_ref * np.exp(mp * x) / Tp - 1.0)))
    return PowerLawFit(J_ref, T_ref, float(m), Tp_ref, float(mp), errJ, errT,
                       T_ref, float(T.max()), int(ok.sum()))


@dataclass(frozen=True)
class TransferTable(EngineResult):
    """A sweep over trip times: one computed Table IV-1 column.

    Attributes
    ----------
    origin, target : str
        As given (planet names or radii).
    kind, thrust : str
    r0_au, r1_au : float
        Orbit radii [AU].
    T_days, J, T_powered_days, v_inf_km_s, phase_deg, transfer_angle_deg, miss_km, miss_m_s :
        numpy arrays, one entry per trip time [days, m²/s³, days, km/s, deg, deg, km, m/s].
    converged : numpy bool array
    reason : tuple of str
        Per point ('' when converged).
    no_payload, timed_out : numpy bool arrays
        Per point: failed only for want of payload, stopped at its time budget
        (:attr:`TransferResult.no_payload`, :attr:`TransferResult.timed_out`).
    results : tuple of TransferResult
        The full results (histories included).
    fit : PowerLawFit
        Ĵ_H, T̂_H, m_H, T̂_HP, m_HP over the converged points, with the largest error.
    """

    origin: str
    target: str
    kind: str
    thrust: str
    r0_au: float
    r1_au: float
    T_days: np.ndarray
    J: np.ndarray
    T_powered_days: np.ndarray
    v_inf_km_s: np.ndarray
    phase_deg: np.ndarray
    transfer_angle_deg: np.ndarray
    miss_km: np.ndarray
    miss_m_s: np.ndarray
    converged: np.ndarray
    reason: tuple
    results: tuple = field(repr=False)
    fit: PowerLawFit = None
    no_payload: np.ndarray = None
    timed_out: np.ndarray = None

    def toml(self) -> str:
        """The fit's ``[heliocentric]`` block, with the case named in a comment."""
        return self.fit.toml(f"computed {self.kind}, {self.thrust} thrust, "
                             f"{self.origin} ({self.r0_au:g} AU) -> {self.target} "
                             f"({self.r1_au:g} AU)")

    def rows(self) -> list[dict]:
        """One dict per trip time (for CSV/JSON output)."""
        keys = ("T_days", "J", "T_powered_days", "v_inf_km_s", "phase_deg",
                "transfer_angle_deg", "miss_km", "miss_m_s", "converged")
        out = []
        for i in range(len(self.T_days)):
            row = {k: (bool(getattr(self, k)[i]) if k == "converged"
                       else float(getattr(self, k)[i])) for k in keys}
            row["reason"] = self.reason[i]
            out.append(row)
        return out


def failed_result(r0_au, r1_au, T_days, kind, thrust, reason, **extra) -> TransferResult:
    """A transfer that has no answer: NaN everywhere, ``converged`` False and the
    ``reason`` in words (``extra``: the miss_km and miss_m_s measured, if any, and
    ``no_payload=True`` for a transfer that carries no payload)."""
    nan = float("nan")
    return TransferResult(J=nan, T_days=T_days, T_powered_days=nan, phase_deg=nan,
                          transfer_angle_deg=nan, v_inf_km_s=nan,
                          miss_km=extra.get("miss_km", nan), miss_m_s=extra.get("miss_m_s", nan),
                          converged=False, reason=reason, kind=kind, thrust=thrust,
                          r0_au=r0_au, r1_au=r1_au, n_burns=0, n_coasts=0,
                          no_payload=bool(extra.get("no_payload", False)))


def within_budget(seconds, solve, failed):
    """``solve()`` with a time budget of ``seconds`` [s] of its own (None: the caller's
    only). When that budget runs out the answer is ``failed(reason)``, the reason being
    "stopped at its time budget of N s" and ``timed_out`` True, instead of the exception; a
    cancel, or the caller's own budget running out, propagates (the caller stops its work)."""
    if seconds is None:
        return solve()
    outer = current_budget()
    try:
        with solve_budget(seconds=seconds):
            return solve()
    except BudgetExceeded as exc:
        if outer is not None and outer.remaining_s() <= 0:
            raise
        return replace(failed(str(exc)), timed_out=True)
