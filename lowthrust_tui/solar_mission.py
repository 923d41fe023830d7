"""Solar-electric missions: the handbook's sizing on the power an array gives, and
missions flown with real thrusters. Pure: no Textual. :mod:`lowthrust_tui.analysis` calls in
here through small hooks.

Two cases, by the mission file:

- ``[powerplant] kind = "solar"`` with the handbook's ideal thruster (``[thruster] model =
  "ideal"``): the trajectory characteristic becomes J_eff = ∫a²/s(r) dt, with s(r) the power
  the array gives at r over its power at 1 AU (bus power and margin included), so that
  1/μ1 = 1 + α_w J_eff/(2 η μ_w) with α_w per kW at 1 AU: the handbook's sizing unchanged.
  The heliocentric J_eff(T_H) is computed (``engine.solar_transfers``) on the grid of trip
  times the computed curves use; a spiral stays at its planet's distance, so its J is the
  handbook's divided by s there.
- ``[thruster] model = "nstar"`` (any library thruster, or ``"custom"``): the mission is
  flown with ``count`` of them on the array ``power_1au_kw``: a departure spiral (or a launch
  excess speed), the heliocentric transfer (``engine.thruster_transfers``) and a capture
  spiral, each on the power there; the payload is what is left of the gross mass after the
  propellant, the array (α_w P0), the thrusters and the tanks. A sweep of ``power_1au_kw`` is
  the payload against array power (:func:`payload_optimum` finds its maximum).
"""

from __future__ import annotations

import math
from collections import OrderedDict

from .engine.constants import STANDARD_GRAVITY_M_S2
from .schema import solar_value

__all__ = ["SECTIONS", "is_solar", "uses_thrusters", "power_system", "thruster_model",
           "spiral_weight", "solar_curve", "describe_power", "solve_thruster_mission",
           "payload_optimum", "inner_orbit_warning", "flight_histories", "HISTORY_KEYS"]

#: the report sections of a mission flown with real thrusters
SECTIONS = ("thrusters", "flight_departure", "flight_heliocentric", "flight_capture")


def is_solar(m: dict) -> bool:
    """True for ``[powerplant] kind = "solar"``."""
    return solar_value(m, "powerplant.kind") == "solar"


def uses_thrusters(m: dict) -> bool:
    """True when the mission is flown with a real thruster (``[thruster] model`` not
    "ideal")."""
    return solar_value(m, "thruster.model") != "ideal"


def power_system(m: dict):
    """The mission's :class:`~lowthrust_tui.engine.PowerSystem` (P0 = power_1au_kw, else the
    powerplant's power, else 1 kW: s(r) does not depend on it)."""
    from .engine import PowerSystem

    p0 = m.get("powerplant", {}).get("power_1au_kw") or m.get("powerplant", {}).get(
        "power_kw") or 1.0
    bus = tuple(float(solar_value(m, f"powerplant.{k}") or 0.0)
                for k in ("bus_kw", "bus_kw_au", "bus_kw_au2"))
    return PowerSystem(solar_value(m, "powerplant.kind"), float(p0), bus_kw=bus,
                       margin=float(solar_value(m, "powerplant.margin")),
                       decay_per_year=float(solar_value(m, "powerplant.decay_per_year")),
                       decay_law=solar_value(m, "powerplant.decay_law"),
                       coefficients=solar_value(m, "powerplant.solar_coefficients"))


def thruster_model(m: dict):
    """The mission's thruster: a library model, or the file's own fit or table."""
    from . import engine

    name = solar_value(m, "thruster.model")
    if name != "custom":
        return engine.electric_thruster(name)
    t = m["thruster"]
    if t.get("table_power_kw") is not None:
        return engine.electric_thruster_from_table(
            t["table_power_kw"], t["table_thrust_mN"], isp_s=t["table_isp_s"],
            path=solar_value(m, "thruster.table_path"), name="custom",
            label="the mission file's throttle table", source="the mission file")
    return engine.electric_thruster_from_coefficients(
        t["thrust_coefficients_mN"], t["mass_flow_coefficients_mg_s"], t["min_power_kw"],
        t["max_power_kw"], power_unit=solar_value(m, "thruster.coefficient_power_unit"),
        order=solar_value(m, "thruster.coefficient_order"), name="custom",
        label="the mission file's fit", source="the mission file")


def _radius_au(body) -> float:
    from .engine.transfers import resolve_radius_au

    return resolve_radius_au(body)


def spiral_weight(m: dict, planet: str) -> float:
    """s at the planet's distance for the ideal engine on solar power (1 on nuclear): a
    spiral's J_eff is its J over this."""
    if not is_solar(m):
        return 1.0
    return float(power_system(m).s(_radius_au(planet)))


def describe_power(m: dict) -> str:
    """The power model in words, for the sources line."""
    p = power_system(m)
    if p.kind == "nuclear":
        parts = ["constant (nuclear) power"]
    else:
        parts = ["array s(r) of GMAT/EMTG" if p.coefficients == (
            1.32077, -0.10848, -0.11665, 0.10843, -0.01279) else "own array curve"]
    if any(p.bus_kw):
        parts.append("bus power")
    if p.margin:
        parts.append(f"margin {p.margin:g}")
    return ", ".join(parts)


# --------------------------------------------------------------------------------------
# The ideal engine on solar power: the computed J_eff(T_H) curve
# --------------------------------------------------------------------------------------

_CURVES: OrderedDict = OrderedDict()
_MAX_CURVES = 32


def power_key(p) -> tuple:
    """What the ideal engine's J_eff depends on of a PowerSystem (s(r): not the decay)."""
    return (p.kind, p.bus_kw, p.margin, p.coefficients, p.power_1au_kw if any(p.bus_kw)
            else None)


def solar_curve(m: dict, T_lo_days: float, T_hi_days: float):
    """J_eff(T_H) (and T_HP = T_H, V∞) of the ideal engine on the mission's array, covering
    [T_lo, T_hi] days, as a :class:`~lowthrust_tui.computed.ComputedCurve` (nodes cached in
    memory). Raises :class:`~lowthrust_tui.computed.CurveUnavailable` when fewer than two
    nodes converge."""
    import numpy as np

    from .computed import NODES_PER_DECADE, ComputedCurve, CurveUnavailable, FailedNode, grid_nodes
    from .engine.solar_transfers import solar_J_transfer
    from .engine.transfers import heliocentric_table

    power = power_system(m)
    radius = m["mission"].get("target_radius_au")
    origin = m["departure"]["planet"]
    target = radius if radius is not None else m["mission"]["target"]
    kind = m["mission"]["heliocentric"]
    ks = [int(k) for k in grid_nodes(T_lo_days, T_hi_days)]
    key = (str(origin), str(target), kind, power_key(power))
    nodes = _CURVES.setdefault(key, {})
    _CURVES.move_to_end(key)
    while len(_CURVES) > _MAX_CURVES:
        _CURVES.popitem(last=False)
    missing = [k for k in ks if k not in nodes]
    if missing:
        T = 10.0 ** (np.asarray(missing, dtype=float) / NODES_PER_DECADE)
        bases = heliocentric_table(origin, target, kind, T).results
        for k, t, base in zip(missing, T, bases, strict=True):
            res = solar_J_transfer(origin, target, float(t), kind=kind, power_system=power,
                                   base=base)
            nodes[k] = (float(res.J), float(res.v_inf_km_s), bool(res.converged), res.reason,
                        res.no_payload)
    good = [k for k in ks if nodes[k][2]]
    failed = tuple(FailedNode(10 ** (k / NODES_PER_DECADE), nodes[k][3], nodes[k][4])
                   for k in ks if not nodes[k][2])
    if len(good) < 2:
        why = failed[0].reason if failed else "no node converged"
        raise CurveUnavailable(f"the solar-electric J_eff did not converge: {why}", failed)
    T = 10.0 ** (np.asarray(good, dtype=float) / NODES_PER_DECADE)
    return ComputedCurve(T_days=T, J=np.array([nodes[k][0] for k in good]),
                         T_powered_days=T.copy(),
                         v_inf_km_s=np.array([nodes[k][1] for k in good]), failed=failed)


# --------------------------------------------------------------------------------------
# Missions flown with real thrusters
# --------------------------------------------------------------------------------------

_FLIGHTS: OrderedDict = OrderedDict()
_MAX_FLIGHTS = 64


def _fly(origin, target, T_days: float, **kwargs):
    """engine.thruster_transfer, memoised (the app solves the same case on every redraw)."""
    from .engine import thruster_transfer

    key = (str(origin), str(target), round(float(T_days), 9),
           tuple(sorted((k, repr(v)) for k, v in kwargs.items())))
    if key not in _FLIGHTS:
        _FLIGHTS[key] = thruster_transfer(origin, target, T_days, **kwargs)
        while len(_FLIGHTS) > _MAX_FLIGHTS:
            _FLIGHTS.popitem(last=False)
    _FLIGHTS.move_to_end(key)
    return _FLIGHTS[key]


def _spiral(m: dict, which: str, planet: str, model, power, mass: float, t_years: float):
    from .engine import thruster_spiral

    section = "departure" if which == "departure" else "arrival"
    available = float(power.available_kw(_radius_au(planet), t_years))
    return thruster_spiral(planet, float(m[section]["parking_radius"]),
                           direction=which, thruster=model,
                           count=int(solar_value(m, "thruster.count")),
                           power_kw=max(available, 1e-9), m_kg=mass,
                           duty_cycle=float(solar_value(m, "thruster.duty_cycle")))


def _spiral_section(s) -> dict:
    out = {"feasible": bool(s.feasible), "reason": s.reason, "power_kw": s.power_kw,
           "n_operating": s.n_operating, "thrust_mN": s.thrust_mN, "isp_s": s.isp_s,
           "delta_v_km_s": s.delta_v_km_s, "propellant_kg": s.propellant_kg,
           "burn_days": s.burn_days, "elapsed_days": s.elapsed_days,
           "throughput_kg": s.throughput_kg}
    return out


def _transfer_section(t) -> dict:
    import numpy as np

    return {"feasible": bool(t.converged), "reason": t.reason,
            "power_kw": float(t.power_kw[0]) if len(t.power_kw) else math.nan,
            "n_operating": float(np.max(t.n_operating)) if len(t.n_operating) else math.nan,
            "delta_v_km_s": t.delta_v_km_s, "propellant_kg": t.propellant_kg,
            "burn_days": t.burn_days, "elapsed_days": t.T_days,
            "throughput_kg": t.throughput_kg, "m_final_ideal_kg": t.m_final_ideal_kg,
            "miss_km": t.miss_km}


def _heliocentric(m: dict, model, power, m_start: float, T_H: float, t0_years: float):
    """The flown heliocentric transfer from the departure planet, its power decayed by the
    time already spent (exact for both decay laws: D(t0 + t) = D(t0) D(t)); a dated
    mission flies the 3D transfer between the bodies' real orbits, starting when the
    departure spiral ends (its first launch date + t0), with the launch vehicle's
    V∞ = √C3 for ``departure.mode = "launch"``."""
    from . import dated_mission  # (it imports this module)
    from .engine import power_decay_factor
    from .engine.constants import DAYS_PER_YEAR

    radius = m["mission"].get("target_radius_au")
    target = radius if radius is not None else m["mission"]["target"]
    decay = float(power_decay_factor(t0_years, power.decay_per_year, power.decay_law))
    dated, v_inf = {}, float(solar_value(m, "departure.v_inf_km_s"))
    if dated_mission.is_dated(m):
        target = dated_mission.target_body(m)
        dated["launch"] = dated_mission.launch_range(m)[0] + t0_years * DAYS_PER_YEAR
        if m["departure"]["mode"] == "launch":
            v_inf = math.sqrt(float(m["departure"].get("c3_km2_s2") or 0.0))
    return _fly(m["departure"]["planet"], target, T_H, **dated, thruster=model,
                count=int(solar_value(m, "thruster.count")),
                power_1au_kw=power.power_1au_kw * decay, m0_kg=m_start,
                bus_kw=power.bus_kw, margin=power.margin,
                duty_cycle=float(solar_value(m, "thruster.duty_cycle")),
                kind=m["mission"]["heliocentric"],
                v_inf_km_s=v_inf,
                decay_per_year=power.decay_per_year, decay_law=power.decay_law,
                solar_coefficients=power.coefficients, power_kind=power.kind)


def _legs(m: dict, model, power, warnings: list[str]):
    """(departure spiral or None, heliocentric transfer, capture spiral or None, T_D, T_C):
    the capture spiral's time depends on the mass that arrives, so the split is iterated
    (the heliocentric time is what the spirals leave of the mission's)."""
    from .engine.constants import DAYS_PER_YEAR

    T = float(m["mission"]["duration_days"])
    m0 = float(m["vehicle"]["gross_mass_kg"])
    dep = None
    T_D, m1 = 0.0, m0
    if m["departure"]["mode"] == "spiral":
        dep = _spiral(m, "departure", m["departure"]["planet"], model, power, m0, 0.0)
        if not dep.feasible:
            return dep, None, None, math.nan, math.nan
        T_D, m1 = dep.elapsed_days, dep.m_end_kg
    capture = m["arrival"]["mode"] == "spiral"
    T_C, cap, helio = 0.0, None, None
    for _ in range(4):
        T_H = T - T_D - T_C
        if T_H < 5.0:
            warnings.append(f"the spirals take {T_D + T_C:.0f} of the {T:.0f} days: no time "
                            "is left for the heliocentric transfer")
            return dep, None, cap, T_D, T_C
        helio = _heliocentric(m, model, power, m1, T_H, T_D / DAYS_PER_YEAR)
        if not capture or not helio.converged:
            break
        cap = _spiral(m, "capture", m["mission"]["target"], model, power, helio.m_final_kg,
                      (T - T_C) / DAYS_PER_YEAR)
        if not cap.feasible or abs(cap.elapsed_days - T_C) <= 0.5:
            break
        T_C = cap.elapsed_days
    return dep, helio, cap, T_D, T_C


def _flight_words(m: dict, T_D: float, T: float, warnings: list[str]) -> str:
    """How the heliocentric flight is placed: free phase between circular orbits, or the
    dated 3D flight (its dates; a launch window's first date, with a warning)."""
    from . import dated_mission
    from .engine.epochs import iso_date

    if not dated_mission.is_dated(m):
        return "free phase"
    first, last = dated_mission.launch_range(m)
    if last > first:
        warnings.append(f"the launch window is not searched for a mission flown with real "
                        f"thrusters: flown from its first date, {iso_date(first)} (the ideal "
                        "engine, thruster.model = 'ideal', finds the best date in it)")
    return (f"dated 3D flight between the bodies' real orbits, launch {iso_date(first)}, "
            f"heliocentric start {iso_date(first + T_D)}, arrival {iso_date(first + T)}")


def solve_thruster_mission(m: dict) -> tuple[dict, dict[str, dict], list[str]]:
    """Fly a complete (defaults-merged) mission with its real thrusters.

    Returns (trajectory, sections, warnings): the trajectory block (times, total ΔV), the
    ``thrusters`` section (masses, payload, totals, throughput beside the qualified one) and
    one ``flight_*`` section per leg (ΔV, propellant, burn time, thrusters, throughput).
    """
    warnings: list[str] = [w for w in (inner_orbit_warning(m),) if w]
    model = thruster_model(m)
    power = power_system(m)
    count = int(solar_value(m, "thruster.count"))
    dep, helio, cap, T_D, T_C = _legs(m, model, power, warnings)
    T = float(m["mission"]["duration_days"])
    sections: dict[str, dict] = {}
    if dep is not None:
        sections["flight_departure"] = _spiral_section(dep)
    if helio is not None:
        sections["flight_heliocentric"] = _transfer_section(helio)
    if cap is not None:
        sections["flight_capture"] = _spiral_section(cap)
    legs = [sections[k] for k in ("flight_departure", "flight_heliocentric", "flight_capture")
            if k in sections]
    trajectory = {"T_D_days": T_D, "T_H_days": T - T_D - T_C, "T_C_days": T_C,
                  "T_p_days": sum(leg["burn_days"] for leg in legs),
                  "delta_v_km_s": sum(leg["delta_v_km_s"] for leg in legs),
                  "profile": _profile(m, model, count), "sources": {"J_H": (
                      f"flown: {model.name} × {count} on {power.power_1au_kw:g} kW at 1 AU "
                      f"({describe_power(m)}), multiple shooting, "
                      + _flight_words(m, T_D, T, warnings))}}
    sections["thrusters"] = _totals(m, model, power, count, legs)
    for leg in legs:
        if not leg["feasible"]:
            warnings.append(leg["reason"])
            break
    if helio is not None and helio.note:
        warnings.append(f"heliocentric transfer: {helio.note}")
    totals = sections["thrusters"]
    if totals["throughput_kg"] > model.throughput_kg:   # False when either is NaN
        warnings.append(f"the most-used {model.name} processes {totals['throughput_kg']:,.0f} "
                        f"kg of xenon, beyond its published {model.throughput_kg:,.0f} kg "
                        f"({model.throughput_note}): carry more thrusters or less ΔV")
    return trajectory, {name: _ordered(name, body) for name, body in sections.items()}, warnings


def _ordered(section: str, body: dict) -> dict:
    """The section's keys in the result schema's order (feasible and reason first)."""
    from .quantities import THRUSTER_SECTION_KEYS

    keys = ("feasible", "reason", *THRUSTER_SECTION_KEYS[section])
    return {k: body[k] for k in keys if k in body}


def solar_warnings(m: dict) -> list[str]:
    """The warnings of the ideal engine's J_eff on solar power (the circular and the dated
    splits): constant thrust not used, a power decay not modelled, an orbit inside 0.5 AU."""
    out = []
    if m["heliocentric"].get("thrust") == "constant":
        out.append("solar power: J_eff is computed for the ideal engine (variable thrust); "
                   "heliocentric.thrust = 'constant' is not used")
    decay = float(solar_value(m, "powerplant.decay_per_year") or 0.0)
    if decay > 0.0:
        out.append(f"solar power: the ideal engine's J_eff weighs by the array's s(r) at "
                   f"launch; its decay of {100 * decay:g} %/yr (powerplant.decay_per_year) is "
                   "not modelled: real thrusters (thruster.model) fly it")
    inner = inner_orbit_warning(m)
    if inner:
        out.append(inner)
    return out


def _least_radius_au(m: dict, body) -> float:
    """A body's orbit radius [AU]; a dated target's perihelion ('elements'; a built-in small
    body: its elements' perihelion)."""
    if body == "elements":
        el = m.get("target_elements", {})
        return float(el.get("a_au", math.inf)) * (1.0 - float(el.get("e", 0.0)))
    try:
        return _radius_au(body)
    except ValueError:  # a built-in small body of the dated transfers
        from .engine.ephemeris import small_body_elements

        el = small_body_elements(body)
        return el.a_au * (1.0 - el.e)


def inner_orbit_warning(m: dict) -> str:
    """The array curve is checked against EMTG's output at 0.57-1.67 AU; it peaks at
    0.48 AU and falls inside it (the array's heating): say so for orbits inside 0.5 AU."""
    radius = m["mission"].get("target_radius_au")
    bodies = [m["departure"]["planet"], radius if radius is not None else m["mission"]["target"]]
    inner = [b for b in bodies if _least_radius_au(m, b) < 0.5]
    if not inner or not is_solar(m):
        return ""
    return (f"{_body_words(m, inner[0])} lies inside 0.5 AU, where the array curve (GMAT's and "
            "EMTG's) falls with decreasing distance (its peak is at 0.48 AU): a real array is "
            "off-pointed there; check the power model")


def _body_words(m: dict, body) -> str:
    """A body of the transfer as the warnings name it: a planet or small body by name, an
    orbit by its radius [AU], an element target by its name and perihelion [AU]."""
    if body == "elements":
        name = m.get("target_elements", {}).get("name") or "the target"
        return f"{name} (perihelion {_least_radius_au(m, body):.3g} AU)"
    if isinstance(body, int | float):
        return f"the target orbit at {body:g} AU"
    return str(body).capitalize()


def _profile(m: dict, model, count: int) -> str:
    start = "spiral departure" if m["departure"]["mode"] == "spiral" else "launch"
    end = {"spiral": " + capture spiral", "none": "", "escape": ""}[m["arrival"]["mode"]]
    return f"{start} + {m['mission']['heliocentric']}{end} · {model.name} × {count}"


def _totals(m: dict, model, power, count: int, legs: list[dict]) -> dict:
    """Masses, payload (Sec. II Eq. 3 with the array and thrusters as the powerplant) and
    totals over the legs."""
    m0 = float(m["vehicle"]["gross_mass_kg"])
    ok = bool(legs) and all(leg["feasible"] for leg in legs)
    reason = next((leg["reason"] for leg in legs if not leg["feasible"]),
                  "" if legs else "no leg could be flown")
    propellant = sum(leg["propellant_kg"] for leg in legs)
    dv = sum(leg["delta_v_km_s"] for leg in legs)
    alpha = float(m["powerplant"]["specific_mass_kg_per_kw"])
    m_power = alpha * power.power_1au_kw + count * float(
        solar_value(m, "thruster.mass_per_thruster_kg"))
    rho = float(m["vehicle"].get("tank_fraction", 1.0))
    sigma = float(m["vehicle"].get("structure_factor", 0.0))
    mu_1 = (m0 - propellant) / m0
    mu_w = m_power / m0
    mu_L = 1.0 - (1.0 + sigma) / rho * (1.0 - mu_1) - (1.0 + sigma) * mu_w
    throughput = sum(leg["throughput_kg"] for leg in legs)
    nan = math.nan
    out = {"feasible": ok and mu_L > 0, "reason": reason or (
        "" if mu_L > 0 else f"no payload: the array and thrusters ({m_power:,.0f} kg) "
                            f"outweigh what the propellant leaves (μ_L = {mu_L:.3g})"),
           "thruster": model.name, "count": count, "power_1au_kw": power.power_1au_kw,
           "delta_v_km_s": dv, "propellant_kg": propellant,
           "burn_days": sum(leg["burn_days"] for leg in legs),
           "C_km_s": dv / math.log(1.0 / mu_1) if 0 < mu_1 < 1 else nan,
           "throughput_kg": throughput, "qualified_throughput_kg": model.throughput_kg,
           "m_0_kg": m0, "m_final_kg": m0 - propellant, "m_power_kg": m_power,
           "mu_1": mu_1, "mu_w": mu_w, "mu_L": mu_L, "m_L_kg": mu_L * m0}
    out["isp_s"] = out["C_km_s"] * 1000.0 / STANDARD_GRAVITY_M_S2 if ok else nan
    if not ok:
        for key in ("delta_v_km_s", "propellant_kg", "burn_days", "C_km_s", "throughput_kg",
                    "m_final_kg", "mu_1", "mu_L", "m_L_kg"):
            out[key] = nan
    return out


def payload_optimum(values, m_L) -> tuple[float, float]:
    """(value, payload) at the largest payload of a sweep, refined by the parabola through
    the best point and its neighbours (NaN, NaN when fewer than three points are feasible)."""
    import numpy as np

    x = np.asarray(values, dtype=float)
    y = np.asarray(m_L, dtype=float)
    ok = np.isfinite(y)
    if ok.sum() < 1:
        return math.nan, math.nan
    i = int(np.nanargmax(np.where(ok, y, -np.inf)))
    if 0 < i < len(x) - 1 and ok[i - 1] and ok[i + 1]:
        a, b, c = np.polyfit(x[i - 1:i + 2], y[i - 1:i + 2], 2)
        if a < 0:
            xv = -b / (2 * a)
            return float(xv), float(np.polyval((a, b, c), xv))
    return float(x[i]), float(y[i])


# --------------------------------------------------------------------------------------
# The flight along its path (the app's plots)
# --------------------------------------------------------------------------------------

#: the histories :func:`flight_histories` returns, each an array over ``t_days``
HISTORY_KEYS = ("t_days", "r_au", "power_kw", "n_operating", "throttle", "thrust_mN",
                "isp_s")


def _spiral_history(s, start_days: float, r_au: float, duty: float) -> dict:
    """A spiral at its planet: constant power, thrusters, thrust and Isp over its elapsed
    time (the thrust averaged over the duty cycle, as the transfer's σ·duty·F)."""
    import numpy as np

    two = np.ones(2)
    return {"t_days": start_days + np.array([0.0, s.elapsed_days]), "r_au": r_au * two,
            "power_kw": s.power_kw * two, "n_operating": s.n_operating * two, "throttle": two,
            "thrust_mN": duty * s.thrust_mN * two, "isp_s": s.isp_s * two}


def flight_histories(m: dict) -> dict:
    """Power available, thrusters operating, thrust and Isp along a complete (defaults-merged)
    mission flown with real thrusters, leg after leg on the mission's clock.

    Returns ``{"t_days", "r_au", "power_kw", "n_operating", "throttle", "thrust_mN",
    "isp_s": arrays (time [days], distance from the Sun [AU], power to the thrusters [kW],
    thrusters operating, throttle σ [-] (1 on a spiral), thrust σ·duty·F [mN], Isp [s]: NaN
    while coasting), "legs": [(name, start,
    end [days], feasible, reason)], "thruster", "count"}``. The legs are those
    :func:`solve_thruster_mission` flies (the same memoised transfer: after a solve this is
    instant); a leg that could not be flown ends the histories, its reason in ``legs``.
    """
    import numpy as np

    model, power = thruster_model(m), power_system(m)
    dep, helio, cap, T_D, T_C = _legs(m, model, power, [])
    duty = float(solar_value(m, "thruster.duty_cycle"))
    radius = m["mission"].get("target_radius_au")
    target = radius if radius is not None else m["mission"]["target"]
    parts, legs = [], []
    if dep is not None:
        legs.append(("departure spiral", 0.0, dep.elapsed_days, bool(dep.feasible), dep.reason))
        if dep.feasible:
            parts.append(_spiral_history(dep, 0.0, _radius_au(m["departure"]["planet"]), duty))
    if helio is not None:
        legs.append(("heliocentric transfer", T_D, T_D + helio.T_days, bool(helio.converged),
                     helio.reason))
        parts.append({"t_days": T_D + np.asarray(helio.t_days, dtype=float),
                      **{k: np.asarray(getattr(helio, k), dtype=float)
                         for k in HISTORY_KEYS[1:]}})
    if cap is not None:
        start = T_D + (helio.T_days if helio is not None else 0.0)
        legs.append(("capture spiral", start, start + cap.elapsed_days, bool(cap.feasible),
                     cap.reason))
        if cap.feasible:
            parts.append(_spiral_history(cap, start, _radius_au(target), duty))
    out = {k: (np.concatenate([p[k] for p in parts]) if parts else np.array([]))
           for k in HISTORY_KEYS}
    return {**out, "legs": legs, "thruster": model.name,
            "count": int(solar_value(m, "thruster.count"))}
