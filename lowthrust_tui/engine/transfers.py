"""Computed heliocentric transfers between coplanar circular orbits (replaces Table IV-1).

Interface module shared by the solvers (work in progress, see issue 9):

- variable thrust, power-limited, minimum J = ∫a² dt (acceleration unbounded): this module;
- constant thrust with optimum coast (the handbook's deck F615 problem): ``transfers_coast``.

Units at the interface: radii in AU, times in days, angles in degrees, J in m²/s³,
speeds in km/s, miss distances in km and m/s. Internally the solvers use canonical units
(1 AU, the Sun's μ, time unit = 1 yr / 2π).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ._common import EngineResult

__all__ = ["TransferResult", "AU_KM", "MU_SUN_KM3_S2"]

#: Astronomical unit [km] (IAU 2012).
AU_KM = 149_597_870.7
#: Sun's gravitational parameter [km³/s²] (DE440).
MU_SUN_KM3_S2 = 1.32712440041e11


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
    t_days: np.ndarray = field(default_factory=lambda: np.empty(0), repr=False)
    r_au: np.ndarray = field(default_factory=lambda: np.empty(0), repr=False)
    theta_rad: np.ndarray = field(default_factory=lambda: np.empty(0), repr=False)
    a_m_s2: np.ndarray = field(default_factory=lambda: np.empty(0), repr=False)
    steer_rad: np.ndarray = field(default_factory=lambda: np.empty(0), repr=False)
