"""Dated missions: the heliocentric phase between the real orbits at dates.

``[mission] launch = "2028-10-01"`` makes the heliocentric phase dated: it starts when the
departure spiral ends (launch + T_D) and its J_H depends on that date and on T_H
(:mod:`lowthrust_tui.dated_curves`). ``[departure] mode = "launch"`` with ``c3_km2_s2``: a
launch vehicle gives the V∞ (no departure spiral; the transfer's launch V∞ direction is
optimised). ``launch_window = ["2028-06-01", "2029-06-01"]`` also chooses the launch date:
the one of best payload (variation A's μ_L). The time split then works as today: the total
J = J_D + J_H + J_C minimised over the phases' times (nested bounded searches).

:func:`dated_split` is the one hook :mod:`lowthrust_tui.analysis` calls. Pure but for the
curve cache's files.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from lowthrust_tui import solar_mission
from lowthrust_tui.errors import LowThrustError, MissionError

__all__ = ["is_dated", "dated_split", "target_body", "launch_range"]

#: Shortest heliocentric time the split searches, as a fraction of the mission time (as the
#: computed circular curves).
LOWEST_FRACTION = 0.25
#: The shortest heliocentric times searched in turn: the search is widened once when its
#: optimum sits at the shortest (as the circular split's computed curves,
#: ``analysis._COMPUTED_RANGES``), and a warning says so when it still does.
SEARCH_FRACTIONS = (LOWEST_FRACTION, 0.08)
#: The search is not widened below this T_H [days]: the surface's nodes around it (down
#: to 0.75 T_H) stay within the dated solver's trip times (from 5 d, engine.ranges)
WIDEST_DAYS = 8.0
#: An optimum T_H this close [days] to the shortest searched is at that edge (the bounded
#: searches stop within their 0.5 d tolerance of it).
EDGE_DAYS = 1.0
#: Launch dates tried across a window, at most (then a bounded search around the best).
WINDOW_SAMPLES = 40


def is_dated(m: dict) -> bool:
    """True when the mission has a launch date or a launch window."""
    mission = m.get("mission", {})
    return bool(mission.get("launch") or mission.get("launch_window"))


def target_body(m: dict):
    """The target as the dated solvers take it: a name, or Elements from
    ``[target_elements]`` (target = "elements")."""
    target = m["mission"].get("target")
    if target != "elements":
        return target
    from lowthrust_tui.engine.epochs import mjd2000
    from lowthrust_tui.engine.kepler import Elements

    el = m.get("target_elements", {})
    try:
        return Elements(el["a_au"], el["e"], el["i_deg"], el["raan_deg"], el["argp_deg"],
                        el["M_deg"], mjd2000(el["epoch"], path="target_elements.epoch"),
                        name=el.get("name") or "target")
    except KeyError as exc:
        raise MissionError(f"target_elements.{exc.args[0]}",
                           "target = 'elements' needs [target_elements] a_au, e, i_deg, "
                           "raan_deg, argp_deg, M_deg and epoch") from None
    except LowThrustError as exc:
        raise MissionError(f"target_elements.{exc.path}", exc.message) from None


def launch_range(m: dict) -> tuple[float, float]:
    """(first, last) launch date [MJD2000]: the launch date twice, or the window."""
    from lowthrust_tui.engine.epochs import mjd2000

    mission = m["mission"]
    window = mission.get("launch_window")
    if window:
        first = mjd2000(window[0], path="mission.launch_window")
        last = mjd2000(window[1], path="mission.launch_window")
        if last < first:
            raise MissionError("mission.launch_window", "the window's end is before its start")
        return first, last
    t = mjd2000(mission["launch"], path="mission.launch")
    return t, t


def _surface(m: dict):
    from lowthrust_tui.dated_curves import DatedCase, body_key, surface

    origin, target = m["departure"]["planet"], target_body(m)
    c3 = float(m["departure"].get("c3_km2_s2") or 0.0) if m["departure"]["mode"] == \
        "launch" else 0.0
    thrust = m["heliocentric"]["thrust"]
    power, power_key = None, ""
    if solar_mission.is_solar(m):  # J_eff = ∫a²/s dt, of the ideal engine (as circular)
        power = solar_mission.power_system(m)
        power_key = repr(solar_mission.power_key(power))
        thrust = "variable"
    sizing = {}
    if thrust == "constant":
        from lowthrust_tui.analysis import _efficiency_parameter

        sizing = {"alpha_w": float(m["powerplant"]["specific_mass_kg_per_kw"]),
                  "d": float(_efficiency_parameter(m))}
    case = DatedCase(body_key(origin), body_key(target), m["mission"]["heliocentric"], thrust,
                     c3, **sizing, power=power_key)
    return surface(case, (origin, target), power=power)


def _split_at(surf, launch: float, T: float, J_D, J_C, lowest: float = LOWEST_FRACTION):
    """The best split for one launch date, T_H searched from ``lowest`` T to T: (J total,
    T_D, T_H, T_C, node values)."""
    from scipy.optimize import minimize_scalar

    tiny = 1e-6 * T

    def helio(t_d, t_h):
        values = surf.values(launch + t_d, t_h)
        return values["J"] if math.isfinite(values["J"]) else math.inf

    def inner(t_h):
        """Best departure time for a heliocentric time (both spirals)."""
        rest = T - t_h
        if J_D is None:
            return 0.0, helio(0.0, t_h) + (float(J_C(rest)) if J_C is not None else 0.0)
        if J_C is None:
            return rest, float(J_D(rest)) + helio(rest, t_h)

        def total(t_d):
            return float(J_D(t_d)) + helio(t_d, t_h) + float(J_C(rest - t_d))

        res = minimize_scalar(total, bounds=(tiny, rest - tiny), method="bounded",
                              options={"xatol": 0.5})
        return float(res.x), float(res.fun)

    if J_D is None and J_C is None:      # no spirals: the transfer at (launch, T) itself
        values = surf.exact(launch, T)
        total = values["J"] if math.isfinite(values["J"]) else math.inf
        return total, 0.0, T, 0.0, values
    else:
        lo = lowest * T
        res = minimize_scalar(lambda t_h: inner(t_h)[1], bounds=(lo, T - tiny),
                              method="bounded", options={"xatol": 0.5})
        t_h = float(res.x)
    t_d, total = inner(t_h)
    return total, t_d, t_h, T - t_h - t_d, surf.values(launch + t_d, t_h)


def dated_split(m: dict, T: float, J_D, J_C, sources: dict, warnings: list,
                payload: Callable[[float, float], float], progress=None):
    """The time split of a dated mission and its extra results: ``(TimeSplit, extra)``.

    ``J_D``/``J_C``: the spirals' J(T) (None without one); ``payload(J, T_p)`` the
    variation-A payload fraction (to choose a launch date in a window); ``progress(done,
    total, what)`` after each transfer solved (the total an estimate: the nodes are solved
    where the searches need them). An unsolvable case is an infeasible split with the
    reason.
    """
    from lowthrust_tui.engine.epochs import iso_date
    from lowthrust_tui.engine.mission import TimeSplit, _infeasible_split

    surf = _surface(m)
    first, last = launch_range(m)
    if progress is not None:
        estimate = (1 if J_D is None and J_C is None else 48) * (
            WINDOW_SAMPLES if last > first else 1)
        what = f"dated {m['mission']['heliocentric']} to {m['mission']['target']}"
        surf.listener = lambda done: progress(done, max(estimate, done + 1), what)
    try:
        for lowest in SEARCH_FRACTIONS:
            launch, best = _best_launch(surf, first, last, T, J_D, J_C, payload, lowest)
            if not _at_edge(best, lowest * T, J_D, J_C) or lowest == SEARCH_FRACTIONS[-1] \
                    or SEARCH_FRACTIONS[-1] * T < WIDEST_DAYS:
                break
    except LowThrustError as exc:
        return _infeasible_split(f"dated transfer: {exc.message}"), {}
    finally:
        surf.save()
    total, t_d, t_h, t_c, values = best
    if not math.isfinite(total):
        return _infeasible_split("no dated transfer converged for this launch and duration"
                                 + (f" ({values['reason']})" if values.get("reason") else "")
                                 ), {}
    j_d = float(J_D(t_d)) if J_D is not None else 0.0
    j_c = float(J_C(t_c)) if J_C is not None else 0.0
    split = TimeSplit(t_d, t_h, t_c, values["T_HP"], t_d + values["T_HP"] + t_c, j_d,
                      values["J"], j_c, j_d + values["J"] + j_c, True, "")
    extra = {"launch": iso_date(launch), "heliocentric_start": iso_date(launch + t_d),
             "arrival": iso_date(launch + T), "c3_km2_s2": surf.case.c3_km2_s2,
             "revolutions": values["revolutions"]}
    if m["mission"]["heliocentric"] == "flyby":
        extra["v_inf_km_s"] = values["v_inf"]
    _describe(m, surf, first, last, launch, sources, warnings)
    if _at_edge(best, lowest * T, J_D, J_C):
        warnings.append(f"the optimum T_H = {t_h:.1f} d is at the shortest trip time "
                        f"searched ({lowest * T:.1f} d)")
    return split, extra


def _at_edge(best, lo: float, J_D, J_C) -> bool:
    """The split ``best`` (of :func:`_split_at`) has its T_H at the shortest searched, lo
    [days] (only a split with a spiral searches T_H)."""
    total, _, t_h, _, _ = best
    return (J_D is not None or J_C is not None) and math.isfinite(total) and \
        t_h <= lo + EDGE_DAYS


def _best_launch(surf, first, last, T, J_D, J_C, payload, lowest=LOWEST_FRACTION):
    """(launch date, split) of the best payload over [first, last] (one date: itself), T_H
    searched from ``lowest`` T."""
    from scipy.optimize import minimize_scalar

    if last <= first:
        return first, _split_at(surf, first, T, J_D, J_C, lowest)

    def score(launch):
        split = _split_at(surf, launch, T, J_D, J_C, lowest)
        total, t_d, t_h, t_c, values = split
        if not math.isfinite(total):
            return -math.inf, split
        value = payload(total, t_d + values["T_HP"] + t_c)
        return (value if math.isfinite(value) else -math.inf), split

    n = int(min(WINDOW_SAMPLES, max(2, math.ceil((last - first) / 10.0) + 1)))
    step = (last - first) / (n - 1)
    samples = [(first + i * step, *score(first + i * step)) for i in range(n)]
    best = max(samples, key=lambda s: s[1])
    lo, hi = max(first, best[0] - step), min(last, best[0] + step)
    if hi > lo and math.isfinite(best[1]):
        res = minimize_scalar(lambda t: -score(t)[0], bounds=(lo, hi), method="bounded",
                              options={"xatol": 0.5})
        if -res.fun > best[1]:
            return float(res.x), score(float(res.x))[1]
    return best[0], best[2]


def _describe(m, surf, first, last, launch, sources, warnings) -> None:
    from lowthrust_tui.engine.epochs import iso_date

    case = surf.case
    target = m["mission"]["target"]
    label = (m.get("target_elements", {}).get("name") or "target elements") \
        if target == "elements" else str(target).capitalize()
    c3 = f", C3 = {case.c3_km2_s2:g} km²/s²" if case.c3_km2_s2 else ""
    solar = (f", solar-electric J_eff = ∫a²/s dt ({solar_mission.describe_power(m)})"
             if case.power else "")
    sources["J_H"] = (f"dated: {m['departure']['planet'].capitalize()} → {label} "
                      f"{case.kind}, {case.thrust} thrust{c3}{solar} (JPL approximate "
                      f"positions; {surf.solved} transfers solved, {surf.cached} cached)")
    if case.power:
        warnings.extend(solar_mission.solar_warnings(m))
    if last > first:
        sources["launch"] = f"best payload in the window {iso_date(first)} to {iso_date(last)}"
        step = max(1.0, 0.01 * (last - first))
        if launch - first < step or last - launch < step:
            warnings.append(f"the best launch date {iso_date(launch)} is at the edge of the "
                            "launch window (a wider window may do better)")
