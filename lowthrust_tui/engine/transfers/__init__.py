"""Computed heliocentric transfers between coplanar circular orbits (replaces Table IV-1).

The public façade of the transfer solvers:

- :func:`min_J_transfer`: one transfer at a trip time, variable thrust (power-limited, min
  J = ∫a² dt, the indirect solver of :mod:`.variable`) or constant thrust with optimum coast
  (the handbook's deck F615 problem, :mod:`.constant`, seeded by the variable-thrust answer);
- :func:`heliocentric_table`: a sweep over trip times, each point warm-started from its
  neighbour, with Table IV-1's power-law fit;
- :func:`resolve_radius_au` and the other input checks, the result types
  (:class:`TransferResult`, :class:`TransferTable`, :class:`PowerLawFit`): :mod:`.common`.

The modules, lowest first (none imports one above it): ``common`` (results, input checks),
``variable`` (the Euler-Lagrange BVP), ``nlp`` (the CasADi/IPOPT programs), ``constant``
(the F615 solver and the direct variable-thrust estimate), this façade.

Units at the interface: radii in AU, times in days, angles in degrees, J in m²/s³, speeds in
km/s, miss distances in km and m/s. The solvers' canonical units are in ``engine.constants``
(``TU_DAYS``, ``VU_KM_S``, ``AU_M_S2``, ``JU_M2_S3``; reachable here too).

Options are keyword-only and each goes to the solver that reads it (``alpha_w`` and ``d`` to
the constant-thrust sizing); a new option (a launch date, a C3, a power model) is one more
keyword passed on by :func:`_solve_point`.
"""

from __future__ import annotations

import numpy as np

from ..budget import check_budget

# the names of the modules below stay reachable from here (they were before the split)
from ..constants import AU_KM, AU_M_S2, JU_M2_S3, MU_SUN_KM3_S2, TU_DAYS, VU_KM_S  # noqa: F401
from .common import (  # noqa: F401
    DEFAULT_BUDGET_S,
    KINDS,
    THRUSTS,
    PowerLawFit,
    TransferResult,
    TransferTable,
    check_kind_thrust,
    check_phase_deg,
    check_trip_days,
    failed_result,
    fit_power_law,
    resolve_radius_au,
    within_budget,
)
from .constant import (  # noqa: F401
    MISS_TOL_KM,
    MISS_TOL_M_S,
    constant_thrust_transfer,
    j_quadrature,
    variable_thrust_estimate,
)
from .variable import SCAN_EVERY, solve_variable

__all__ = ["min_J_transfer", "heliocentric_table"]


def min_J_transfer(origin, target, T_days, *, kind="rendezvous", thrust="variable",
                   phase_deg=None, alpha_w=5.0, d=20.0, launch=None, c3=0.0, power=None,
                   ephemeris=None, budget_s=DEFAULT_BUDGET_S):
    """Minimum-J heliocentric transfer between two coplanar circular orbits, or (with a
    ``launch`` date) between the real orbits of two bodies at dates.

    With ``launch`` (MJD2000 days or an ISO date) the transfer is the dated 3D one of
    :func:`lowthrust_tui.engine.dated.dated_transfer` between the bodies' states at launch
    and launch + T (planets, small bodies by name, or ``Elements``): ``c3`` [km²/s²] a
    launch V∞ whose direction is optimised, ``ephemeris`` the planet ephemeris; it returns a
    ``DatedTransferResult`` (``.revolutions``, ``.miss_km``, ...). Without it, ``c3`` and
    ``ephemeris`` must stay at their defaults.

    Parameters
    ----------
    origin, target : str or float
        Planet names of the planet table (mean distance) or circular-orbit radii [AU].
    T_days : float
        Trip time T_H [days].
    kind : {"rendezvous", "flyby"}
        Match the target's position and velocity, or its position only (V∞ reported).
    thrust : {"variable", "constant"}
        "variable": power-limited, acceleration unbounded, J = ∫a² dt minimised
        (:mod:`.variable`). "constant": constant thrust with optimum coast (:mod:`.constant`),
        seeded by the variable-thrust solution.
    phase_deg : float or None
        Departure phase (target's polar angle minus the spacecraft's) [deg]; None = the
        optimum phase (free final angle, as Table IV-1 assumes).
    alpha_w : float
        Powerplant specific mass [kg/kW] (constant thrust only: sizing of C and μw).
    d : float
        Thruster efficiency parameter [km/s] (constant thrust only).
    power : None, "constant", "solar" or a power weight
        None or "constant": the handbook's constant power, J = ∫a² dt (today's J, the same
        call exactly). "solar" (GMAT's and EMTG's array curve) or an object with
        ``s(r_au)`` and ``ds_dr(r_au)`` (e.g. ``engine.PowerSystem``): the ideal engine on
        the power an array gives, J_eff = ∫a²/s(r) dt, variable thrust only
        (:mod:`lowthrust_tui.engine.solar_transfers`; dated: :mod:`..dated`).
    budget_s : float or None
        Wall-time budget of the solve [s] (default :data:`DEFAULT_BUDGET_S`; None: the
        caller's budget only). When it runs out the answer is NaN with the reason
        "stopped at its time budget of N s"; a cancel or the caller's own budget
        (``engine.budget.solve_budget``) raises ``SolveInterrupted``.

    Returns
    -------
    TransferResult
        J [m²/s³] (NaN with a ``reason`` if the solve or its forward check fails); with a
        power weight on circular orbits a ``SolarTransferResult`` whose J is J_eff.
    """
    if launch is not None:
        if phase_deg is not None:
            raise ValueError("a dated transfer has no free phase to give: the launch date "
                             "fixes it (leave phase_deg out)")
        from ..dated import dated_transfer

        return dated_transfer(origin, target, launch, T_days, c3=c3, kind=kind,
                              thrust=thrust, power=power, ephemeris=ephemeris,
                              alpha_w=alpha_w, d=d)
    if c3 != 0.0 or ephemeris is not None:
        raise ValueError("c3 and ephemeris need a launch date (launch=...): the "
                         "circular-orbit transfer leaves with C3 = 0")
    r0 = resolve_radius_au(origin)
    r1 = resolve_radius_au(target)
    T = check_trip_days(T_days)
    kind, thrust = check_kind_thrust(kind, thrust)
    phase_deg = check_phase_deg(phase_deg)
    weight = _power_weight(power)
    if weight is not None:
        if thrust != "variable":
            raise ValueError("a power weight (power='solar' or an object) is the ideal "
                             "engine on the array's power: use thrust='variable'")
        from ..solar_transfers import solar_J_transfer

        base = _solve_point(r0, r1, T, kind, "variable", phase_deg, budget_s=budget_s)[0]
        return solar_J_transfer(r0, r1, T, kind=kind, phase_deg=phase_deg,
                                power_system=weight, base=base)
    return _solve_point(r0, r1, T, kind, thrust, phase_deg, budget_s=budget_s,
                        alpha_w=alpha_w, d=d)[0]


def _power_weight(power):
    """None for constant power (None, "constant"), else the weight object ("solar" is the
    GMAT/EMTG array curve); anything else is refused."""
    from ...errors import LowThrustError
    from ..power import resolve_power

    try:
        return resolve_power(power)
    except LowThrustError as exc:  # the transfers' interface speaks ValueError
        raise ValueError(exc.message) from None


def _solve_point(r0, r1, T, kind, thrust, phase_deg, *, budget_s, warm=None, scan=True,
                 **options):
    """One checked point within its budget: ``(TransferResult, warm start of the next
    point)``. The variable-thrust solve comes first (the answer, or the seed of constant
    thrust); the ``options`` go to the solver of ``thrust``."""
    state = {"warm": None}

    def solve():
        seed, state["warm"] = solve_variable(r0, r1, T, kind, phase_deg, warm=warm, scan=scan)
        if thrust == "variable":
            return seed
        return _constant(r0, r1, T, kind, phase_deg, options["alpha_w"], options["d"],
                         seed if seed.converged else None)

    result = within_budget(budget_s, solve,
                           lambda reason: failed_result(r0, r1, T, kind, thrust, reason))
    return result, state["warm"]


def _constant(r0, r1, T, kind, phase_deg, alpha_w, d, guess):
    """The constant-thrust solver (:func:`.constant.constant_thrust_transfer`), seeded by
    the variable-thrust ``guess`` (None: its own estimate)."""
    return constant_thrust_transfer(r0, r1, T, kind=kind, phase_deg=phase_deg,
                                    alpha_w=alpha_w, d=d, guess=guess, budget_s=None)


def heliocentric_table(origin, target, kind, T_days_array, thrust="variable", *,
                       alpha_w=5.0, d=20.0, progress=None, on_result=None,
                       budget_s=DEFAULT_BUDGET_S) -> TransferTable:
    """Sweep trip times T_H [days] (free phase), warm-starting each point from its
    neighbour (continuation in trip time), and fit Table IV-1's power laws.

    The final-angle scan runs at the first and last point and at every ``SCAN_EVERY``-th;
    with ``thrust="constant"`` the variable-thrust solution of each point (continued from
    its neighbour) seeds the constant-thrust solve. Each point has its own time budget
    ``budget_s`` [s] (see :func:`min_J_transfer`): a point that runs out is NaN with the
    reason and the sweep goes on; a cancel or the caller's budget stops the sweep between
    points or within one (``SolveInterrupted``). ``progress(i, n)``, if given, is called
    after each point (it may raise to cancel); ``on_result(i, n, result)`` likewise, with
    the point's :class:`TransferResult`.
    """
    r0 = resolve_radius_au(origin)
    r1 = resolve_radius_au(target)
    kind, thrust = check_kind_thrust(kind, thrust)
    T_in = np.atleast_1d(np.asarray(T_days_array, dtype=float))
    if T_in.ndim != 1 or T_in.size == 0:
        raise ValueError("give at least one trip time")
    T_list = [check_trip_days(t) for t in T_in]
    order = np.argsort(T_list, kind="stable")
    results = [None] * len(T_list)
    warm = None
    for count, i in enumerate(order):
        check_budget()
        scan = count % SCAN_EVERY == 0 or count == len(T_list) - 1
        res, loc = _solve_point(r0, r1, T_list[i], kind, thrust, None, budget_s=budget_s,
                                warm=warm, scan=scan, alpha_w=alpha_w, d=d)
        if loc is not None:
            warm = loc
        results[i] = res
        if on_result is not None:
            on_result(count + 1, len(T_list), res)
        if progress is not None:
            progress(count + 1, len(T_list))
    return _table(origin, target, kind, thrust, r0, r1, T_list, results)


def _table(origin, target, kind, thrust, r0, r1, T_list, results) -> TransferTable:
    """The sweep's results as a :class:`TransferTable` with its power-law fit."""

    def col(name):
        return np.array([getattr(r, name) for r in results], dtype=float)

    J, Tp = col("J"), col("T_powered_days")
    return TransferTable(
        origin=str(origin), target=str(target), kind=kind, thrust=thrust, r0_au=r0, r1_au=r1,
        T_days=np.array(T_list), J=J, T_powered_days=Tp, v_inf_km_s=col("v_inf_km_s"),
        phase_deg=col("phase_deg"), transfer_angle_deg=col("transfer_angle_deg"),
        miss_km=col("miss_km"), miss_m_s=col("miss_m_s"),
        converged=np.array([r.converged for r in results], dtype=bool),
        reason=tuple(r.reason for r in results), results=tuple(results),
        fit=fit_power_law(T_list, J, Tp),
        no_payload=np.array([r.no_payload for r in results], dtype=bool),
        timed_out=np.array([r.timed_out for r in results], dtype=bool))
