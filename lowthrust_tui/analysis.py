"""Whole-mission analysis: a validated mission (nested dict, see :mod:`.schema`) in, a report out.

The same path serves the CLI, the app and scripts, as deck F668 did: the optimum split of
the mission time (Section V), the total J and powered time, then the propulsion system for
every system variation the inputs allow (A always; B with a powerplant mass; C with a gross
mass too; D with a net mass). Pure: no Textual.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import engine, solar_mission
from .engine.budget import check_budget
from .engine.mission import PowerLaw, _infeasible_split
from .errors import FieldError, MissionError, UsageError
from .quantities import VARIATION_QUANTITIES, VARIATION_TITLES  # noqa: F401 (re-exported)
from .schema import (
    CALCULATOR_SECTIONS,
    FILE_FIELDS,
    cross_check,
    defaults,
    heliocentric_source,
    parse_number,
    solar_value,
)


@dataclass
class Report:
    """Results of one mission: trajectory, variations, warnings (see :meth:`to_dict`)."""

    mission: dict
    trajectory: dict
    variations: dict[str, dict] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    #: {field path: why it cannot change a result of this mission} (:func:`field_effect`)
    no_effect: dict[str, str] = field(default_factory=dict)

    def to_dict(self) -> dict:
        """The ``lowthrust solve --json`` object."""
        out: dict[str, Any] = {"mission": self.mission, "trajectory": self.trajectory}
        out.update(self.variations)
        out["warnings"] = list(self.warnings)
        out["no_effect"] = dict(self.no_effect)
        return out


def _merged(mission: dict) -> dict:
    full = defaults()
    for section, values in mission.items():
        full.setdefault(section, {}).update(values)
    return full


def _fit(section: dict) -> PowerLaw | None:
    if section.get("J_ref") is None:
        return None
    return PowerLaw(section["J_ref"], section["T_ref_days"], section["m"])


#: Shortest heliocentric time the split searches, as fractions of the mission time: the
#: computed curve covers [f T, T]; the wider range is tried if the optimum sits at the edge.
_COMPUTED_RANGES = (0.25, 0.08)


def _origin_target(m: dict):
    """(origin, target) of the heliocentric transfer: planet names or a radius [AU]."""
    radius = m["mission"].get("target_radius_au")
    target = radius if radius is not None else m["mission"]["target"]
    return m["departure"]["planet"], target


def _computed_sizing(m: dict) -> dict:
    """Constant thrust is sized at the mission's own αw [kg/kW] and d [km/s] (not at Table
    IV-1's 5 kg/kW and 20 km/s)."""
    if m["heliocentric"]["thrust"] != "constant":
        return {}
    alpha_w, d = constant_thrust_sizing(m)
    return {"alpha_w": alpha_w, "d": d}


def constant_thrust_sizing(mission: dict) -> tuple[float, float]:
    """(αw [kg/kW], d [km/s]) a computed constant-thrust transfer of ``mission`` is sized
    at: the mission's own αw and d, d fitted to its efficiency table where it has one
    (Section III). The mission's computed curve and the Transfers screen's sweep use it."""
    m = _merged(mission)
    return (float(m["powerplant"]["specific_mass_kg_per_kw"]),
            float(_efficiency_parameter(m)))


def _computed_curve(m: dict, lo_fraction: float, planetocentric: bool, progress=None):
    """The computed (cached) curve over the range the split needs, and its T_H bounds; in a
    sweep over α_w (:class:`computed.alpha_reference`) a constant-thrust curve is the
    reference α_w's, shifted in α_w."""
    from .computed import alpha_shifted_curve, computed_curve, current_alpha_reference

    T = m["mission"]["duration_days"]
    origin, target = _origin_target(m)
    lo = lo_fraction * T if planetocentric else T
    if solar_mission.is_solar(m):  # the ideal engine on the array's power: J_eff
        curve = solar_mission.solar_curve(m, lo, T)
        return curve, (max(lo, curve.T_min_days), min(T, curve.T_max_days))
    sizing, ref = _computed_sizing(m), current_alpha_reference()
    kind = m["mission"]["heliocentric"]
    if sizing and ref is not None and not math.isclose(sizing["alpha_w"], ref):
        curve = alpha_shifted_curve(origin, target, kind, lo, T, alpha_w=sizing["alpha_w"],
                                    alpha_ref=ref, d=sizing["d"], progress=progress)
    else:
        curve = computed_curve(origin, target, kind, lo, T,
                               thrust=m["heliocentric"]["thrust"], progress=progress,
                               **sizing)
    return curve, (max(lo, curve.T_min_days), min(T, curve.T_max_days))


def _phase_curves(m: dict, warnings: list[str]):
    """J(T) callables for each phase: the file's own fit constants, the built-in tables or
    (heliocentric) the computed transfers; plus what each came from."""
    target = m["mission"]["target"]
    kind = m["mission"]["heliocentric"]
    helio = m.get("heliocentric", {})
    source = heliocentric_source(m)
    sources = {}
    if source == "fit":
        J_H = PowerLaw(helio["J_ref"], helio["T_ref_days"], helio["m"])
        T_HP = PowerLaw(helio["Tp_ref_days"], helio["T_ref_days"], helio["m_p"])
        helio_check = None
        sources["J_H"] = "own fit constants ([heliocentric] J_ref ...)"
    elif source == "table":
        def J_H(t):
            return engine.heliocentric_requirement(target, kind, t).J_H

        def T_HP(t):
            return engine.heliocentric_requirement(target, kind, t).T_HP

        def helio_check(t):
            return engine.heliocentric_requirement(target, kind, t)
        sources["J_H"] = f"Table IV-1 ({target.capitalize()} {kind})"
    else:
        J_H = T_HP = helio_check = None  # filled per range by _interplanetary

    def spiral(section: str, planet: str):
        own = _fit(m[section])
        r_p = m[section]["parking_radius"]
        name = "J_D" if section == "departure" else "J_C"
        if own is not None:
            sources[name] = "own fit constants"
            return own, None
        sources[name] = f"Table IV-3 ({planet.capitalize()}, r_p = {r_p:g})"
        weight = solar_mission.spiral_weight(m, planet)  # J_eff = J/s at the planet
        if weight != 1.0:
            sources[name] += f" / s = {weight:.4g} (solar power at {planet.capitalize()})"
        return (lambda t: engine.spiral_requirement(planet, r_p, t).J / weight,
                _SpiralCheck(planet, float(r_p), "departure" if section == "departure"
                             else "capture", float(weight)))

    J_D = check_D = J_C = check_C = None
    if m["departure"]["mode"] == "spiral":
        J_D, check_D = spiral("departure", m["departure"]["planet"])
    if m["arrival"]["mode"] == "spiral":
        J_C, check_C = spiral("arrival", target)
    return J_H, T_HP, J_D, J_C, (helio_check, check_D, check_C), sources


#: the exhaust velocity [km/s] an integrated spiral's J(T) is computed at: J barely depends
#: on C (Table IV-2; 3 % over 30-80 km/s) and the handbook's average J "always occurs at an
#: exhaust velocity of approximately 40 km/sec" (Sec. IV, Table IV-4)
SPIRAL_C_KM_S = 40.0


@dataclass(frozen=True)
class _SpiralCheck:
    """Table IV-3 at one parking orbit: the fit's answer (with its validity) at T [days]."""

    planet: str
    r_p: float
    direction: str
    #: the solar power at the planet over that at 1 AU: the J used is J/s
    weight: float = 1.0

    def __call__(self, T_days):
        return engine.spiral_requirement(self.planet, self.r_p, T_days)

    def why_invalid(self, T_days: float) -> str:
        """Why the fit does not hold at T [days], in words ("" where it holds)."""
        r = self(T_days)
        if bool(r.valid):
            return ""
        fit = engine.spiral_fits()[self.planet]
        radii = fit["r_p"]
        if not radii[0] * (1 - 1e-12) <= self.r_p <= radii[-1] * (1 + 1e-12):
            return f"r_p = {self.r_p:g} outside its {radii[0]:g}-{radii[-1]:g} radii"
        if not fit["T_min"] <= T_days <= fit["T_max"]:
            return (f"T = {T_days:.1f} d outside its {fit['T_min']:g}-{fit['T_max']:g} d")
        return (f"thrust/gravity {float(r.thrust_to_gravity):.2g} above "
                f"{engine.SPIRAL_FIT_MAX_THRUST_TO_GRAVITY:g}")


def _integrated_spiral(m: dict, check: _SpiralCheck):
    """J(T) of the integrated spiral where Table IV-3's fit does not hold,
    over the solar power at the planet as the fit's is (J_eff = J/s)."""
    curve = engine.IntegratedSpiralCurve(check.planet, check.r_p, check.direction,
                                         C_km_s=SPIRAL_C_KM_S,
                                         d_km_s=float(_efficiency_parameter(m)))
    if check.weight == 1.0:
        return curve
    return lambda t: curve(t) / check.weight


def _replace_invalid_spirals(m: dict, split, checks, curves: dict, sources: dict,
                             skip=()) -> dict:
    """Replace in ``curves`` ({"J_D": J(T), "J_C": J(T)}) each Table IV-3 fit whose split
    time lies outside its validity by the integrated spiral; {name: (check, why)} of those
    replaced (empty: the split stands); phases in ``skip`` are left as they are."""
    replaced = {}
    for name, check, t in (("J_D", checks[1], split.T_D_days),
                           ("J_C", checks[2], split.T_C_days)):
        if name in skip:
            continue
        if isinstance(check, _SpiralCheck) and (why := check.why_invalid(t)):
            curves[name] = _integrated_spiral(m, check)
            replaced[name] = (check, why)
            sources[name] = (
                f"integrated spiral (Melbourne's method with its Γ integrated, tangential "
                f"steering to escape, at C = {SPIRAL_C_KM_S:g} km/s): Table IV-3 "
                f"({check.planet.capitalize()}, r_p = {check.r_p:g}) does not hold there")
    return replaced


def _fit_beside(split, replaced: dict, warnings: list[str], extra: dict) -> None:
    """The fit's J beside each integrated spiral, and a warning naming why."""
    for name, (check, why) in replaced.items():
        t = split.T_D_days if name == "J_D" else split.T_C_days
        phase = "departure" if name == "J_D" else "capture"
        fit = float(check(t).J) / check.weight  # in the J the split uses (J/s if solar)
        extra[f"{name}_fit"] = fit
        used = float(getattr(split, name))
        here = check.why_invalid(t)
        if here:
            warnings.append(
                f"{phase} spiral: Table IV-3's fit is outside its validity at T = {t:.1f} d "
                f"({here}); {name} = {used:.4g} m²/s³ is the integrated spiral's, the fit "
                f"would give {fit:.4g} (not used)")
        else:  # replaced on an earlier pass; the split then moved to where the fit holds
            warnings.append(
                f"{phase} spiral: {name} = {used:.4g} m²/s³ is the integrated spiral's, kept "
                f"from an earlier pass of the split ({why}); at T = {t:.1f} d Table IV-3's "
                f"fit would give {fit:.4g} (not used)")


def _range_warnings(split, checks, warnings: list[str], replaced=()) -> None:
    """Warnings for the fits used at the split's times: Table IV-1 extrapolated (checks[0],
    None where J_H is not the table's), a Table IV-3 spiral interpolated between its radii
    (the phases in ``replaced`` use the integrated spiral instead)."""
    helio_check, check_D, check_C = checks
    if helio_check is not None:
        r = helio_check(split.T_H_days)
        if not r.in_range:
            warnings.append(f"heliocentric fit extrapolated: T_H = {split.T_H_days:.1f} d "
                            f"outside the fitted {r.T_min:g}-{r.T_max:g} d (Table IV-1)")
    for name, check, t in (("departure", check_D, split.T_D_days),
                           ("capture", check_C, split.T_C_days)):
        if check is None or ("J_D" if name == "departure" else "J_C") in replaced:
            continue
        r = check(t)
        if bool(r.interpolated):
            warnings.append(f"{name} spiral fit interpolated between Table IV-3 radii")


def _computed_source(m: dict, sources: dict, warnings: list[str]) -> None:
    """Where a computed J_H comes from, in words (the case, its sizing, an interpolation in
    α_w of a sweep, a solar power model), and the warnings that go with it."""
    from .computed import (
        ALPHA_FACTORS,
        ALPHA_INTERPOLATION_ERROR,
        current_alpha_reference,
        describe,
    )

    origin, target = _origin_target(m)
    kind, thrust = m["mission"]["heliocentric"], m["heliocentric"]["thrust"]
    sizing = _computed_sizing(m)
    sized = (f" sized at α_w = {sizing['alpha_w']:g} kg/kW, d = {sizing['d']:.4g} km/s"
             if sizing else "")
    sources["J_H"] = f"computed: {describe(origin, target, kind, thrust)}{sized}, free phase"
    ref = current_alpha_reference()
    if sizing and ref is not None and not math.isclose(sizing["alpha_w"], ref):
        sources["J_H"] += (f" (interpolated in α_w from the curve at α_w = {ref:g} kg/kW and "
                           f"trip times solved at {ref * ALPHA_FACTORS[0]:g} and "
                           f"{ref * ALPHA_FACTORS[1]:g} kg/kW; within "
                           f"{100 * ALPHA_INTERPOLATION_ERROR:g} %)")
    if solar_mission.is_solar(m):
        sources["J_H"] = (f"computed: {describe(origin, target, kind, 'variable')}, "
                          f"solar-electric J_eff = ∫a²/s dt ({solar_mission.describe_power(m)})"
                          ", free phase")
        warnings.extend(solar_mission.solar_warnings(m))


def _computed_split(m: dict, T: float, J_D, J_C, sources: dict, warnings: list[str],
                    extra: dict, progress=None):
    """The time split with the computed J_H(T_H), T_HP(T_H): the curve covers
    [0.25 T, T] (planetocentric phases) or T alone, widened once if the optimum is at its
    edge; an unsolvable transfer is an infeasible split with the solver's reason."""
    from .computed import CurveUnavailable

    planetocentric = J_D is not None or J_C is not None
    _computed_source(m, sources, warnings)
    for fraction in _COMPUTED_RANGES:
        try:
            curve, bounds = _computed_curve(m, fraction, planetocentric, progress)
        except CurveUnavailable as exc:
            if _no_payload(exc.failed):  # a payload limit, not a solver failure
                return _infeasible_split(_payload_limit(m, T))
            return _infeasible_split(str(exc))
        if bounds[0] > bounds[1]:  # the grid's nodes beyond the range converged, none in it
            lo = fraction * T if planetocentric else T
            if _no_payload(curve.failed):
                return _infeasible_split(_payload_limit(m, T, curve.T_min_days))
            return _infeasible_split(
                f"the computed transfer converged only at T_H = {curve.T_min_days:.0f}-"
                f"{curve.T_max_days:.0f} d, none of {lo:.0f}-{T:.0f} d")
        split = engine.optimum_time_split(T, curve.J_H, curve.T_HP, J_D, J_C,
                                          T_H_bounds=bounds)
        at_edge = planetocentric and split.feasible and (
            split.T_H_days <= bounds[0] * (1 + 1e-6))
        # widen only when the edge is the range's, not where the solver stopped converging
        if not at_edge or bounds[0] > fraction * T * (1 + 1e-9):
            break
    if not split.feasible:
        return split
    if not math.isfinite(float(curve.J_H(split.T_H_days))):
        return _infeasible_split(f"no converged computed transfer at T_H = "
                                 f"{split.T_H_days:.1f} d")
    if at_edge:
        warnings.append(f"the optimum T_H = {split.T_H_days:.1f} d is at "
                        + _edge_words(bounds[0], fraction * T, curve))
    clipped = _clipped_words(fraction * T if planetocentric else T, curve)
    if clipped:
        warnings.append(clipped)
    if curve.cache_note:
        warnings.append(curve.cache_note)
    if curve.failed:
        first = curve.failed[0]  # e.g. "no payload at this trip time"
        warnings.append(f"computed transfer: no answer at {len(curve.failed)} trip times "
                        f"(at {first.T_days:.0f} d: {_short(first.reason)}; used "
                        f"{curve.T_min_days:.0f}-{curve.T_max_days:.0f} d)")
    if m["mission"]["heliocentric"] == "flyby":
        extra["v_inf_km_s"] = float(curve.v_inf(split.T_H_days))
    return split


def _short(reason: str) -> str:
    """The head of a solver's reason: up to its first colon or parenthesis."""
    return str(reason).split(":")[0].split(" (")[0].strip()


def _no_payload(failed) -> bool:
    """Every failed trip time of a computed curve (:class:`~.computed.FailedNode`) failed for
    want of payload."""
    return bool(failed) and all(node.no_payload for node in failed)


def _payload_limit(m: dict, T: float, shortest: float | None = None) -> str:
    """A constant-thrust transfer with no payload at the trip times this mission allows, in
    words: the shortest trip time with a payload at this α_w and d (probed up to 4 T when
    not known yet)."""
    from .computed import CurveUnavailable, computed_curve

    sizing = _computed_sizing(m)
    at = (f"at α_w = {sizing.get('alpha_w', 5.0):g} kg/kW (d = {sizing.get('d', 20.0):.4g} "
          "km/s)")
    if shortest is None:
        origin, target = _origin_target(m)
        try:
            shortest = computed_curve(origin, target, m["mission"]["heliocentric"], T,
                                      4.0 * T, thrust=m["heliocentric"]["thrust"],
                                      **sizing).T_min_days
        except CurveUnavailable:
            return (f"no payload at any T_H up to {4.0 * T:.0f} d {at}: the power plant is "
                    "too heavy for this transfer (a lower α_w carries one)")
    return (f"no payload below T_H = {shortest:.0f} d {at}: the constant-thrust transfer "
            f"carries none at shorter trip times, and this mission allows T_H <= {T:.0f} d "
            "(a longer mission or a lower α_w)")


def _edge_words(edge: float, searched: float, curve) -> str:
    """Which edge a split at the shortest T_H [days] of its bounds sits at, in words."""
    from .computed import solver_days

    if edge <= searched * (1 + 1e-9):
        return f"the shortest trip time searched ({searched:.1f} d)"
    if curve.failed and min(node.T_days for node in curve.failed) < edge:
        return (f"the shortest converged computed trip time ({edge:.1f} d; shorter ones "
                "did not converge)")
    return f"the shortest trip time of the solver's grid ({edge:.1f} d; it takes " \
           f"{solver_days()[0]:g} d and longer)"


def _clipped_words(lowest: float, curve) -> str:
    """A warning when the range searched reaches below what the solver takes [days]."""
    from .computed import solver_days

    low = solver_days()[0]
    if lowest >= low:
        return ""
    return (f"the computed transfer is solved for T_H from {curve.T_min_days:.1f} d only "
            f"(the solver takes {low:g} d and longer), not from {lowest:.1f} d")


def _variable_bound(m: dict, T_H: float) -> float:
    """The computed variable-thrust J_H [m²/s³] at T_H [days]: a lower bound for every thrust
    program (NaN when it cannot be had)."""
    from .computed import CurveUnavailable, computed_curve

    origin, target = _origin_target(m)
    try:
        curve = computed_curve(origin, target, m["mission"]["heliocentric"], T_H, T_H,
                               thrust="variable")
    except CurveUnavailable:
        return math.nan
    return float(curve.J_H(T_H))


def _table_outside(m: dict, split, helio_check) -> dict | None:
    """Why Table IV-1 is not used at the split's T_H, or None: ``auto``
    computes outside the table's range; ``table`` keeps an extrapolation unless it is below
    the computed variable-thrust optimum."""
    r = helio_check(split.T_H_days)
    if bool(r.in_range):
        return None
    fitted = f"{r.T_min:g}-{r.T_max:g} d"
    if (m["heliocentric"].get("source") or "auto") == "auto":
        return {"why": f"Table IV-1's fit covers T_H = {fitted}"}
    bound = _variable_bound(m, split.T_H_days)
    if not (math.isfinite(bound) and float(r.J_H) < bound):
        return None
    return {"why": (f"Table IV-1 extrapolated to T_H = {split.T_H_days:.1f} d (fitted "
                    f"{fitted}) gives J_H = {float(r.J_H):.4g}, below the computed "
                    f"variable-thrust optimum {bound:.4g} m²/s³, a lower bound for any "
                    "thrust program")}


def _table_beside(split, note: dict, helio_check, warnings: list[str], extra: dict) -> None:
    """The table's J_H beside the computed one, and why it is not used."""
    fit = float(helio_check(split.T_H_days).J_H)
    extra["J_H_fit"] = fit
    warnings.append(f"{note['why']}: J_H = {split.J_H:.4g} m²/s³ is computed at T_H = "
                    f"{split.T_H_days:.1f} d; the table's fit would give {fit:.4g} (not used)")


def _split_until_valid(m: dict, J_H, T_HP, curves: dict, checks, sources: dict,
                       progress=None):
    """The optimum split, again each time a fit turns out to be used where it does not
    hold (Table IV-1 outside its range, a Table IV-3 spiral outside its validity); a phase
    once replaced stays replaced. Returns (split, notes, extra)."""
    T = m["mission"]["duration_days"]
    replaced: dict = {}
    table_note = None
    for _ in range(4):
        notes, extra = [], {}
        if J_H is None:  # computed heliocentric curve
            split = _computed_split(m, T, curves["J_D"], curves["J_C"], sources, notes, extra,
                                    progress)
        else:
            split = engine.optimum_time_split(T, J_H, T_HP, curves["J_D"], curves["J_C"])
        if not split.feasible:
            break
        changed = False
        if J_H is not None and checks[0] is not None and table_note is None:
            table_note = _table_outside(m, split, checks[0])
            if table_note is not None:
                J_H, changed = None, True
        new = _replace_invalid_spirals(m, split, checks, curves, sources, skip=replaced)
        replaced.update(new)
        if not (changed or new):
            break
    if split.feasible:
        _fit_beside(split, replaced, notes, extra)
        if table_note is not None:
            _table_beside(split, table_note, checks[0], notes, extra)
    if split.feasible:  # Table IV-1's range only where its J_H is used (not computed)
        _range_warnings(split, checks if J_H is not None else (None, *checks[1:]), notes,
                        replaced)
    return split, notes, extra


def _dated_until_valid(m: dict, curves: dict, checks, sources: dict, progress=None):
    """The dated split (the real orbits at dates, dated_mission.py), again with the
    integrated spiral each time a Table IV-3 fit turns out to be used outside its validity
    (a phase once replaced stays replaced). Returns (split, notes, extra)."""
    from . import dated_mission

    replaced: dict = {}
    for _ in range(3):
        notes: list[str] = []
        split, extra = dated_mission.dated_split(
            m, m["mission"]["duration_days"], curves["J_D"], curves["J_C"], sources, notes,
            payload=lambda J, T_p: float(_variation_a(m, J, T_p).mu_L), progress=progress)
        if not split.feasible:
            break
        new = _replace_invalid_spirals(m, split, checks, curves, sources, skip=replaced)
        replaced.update(new)
        if not new:
            break
    if split.feasible:  # the spirals' ranges as the circular split's (J_H: the real orbits)
        _fit_beside(split, replaced, notes, extra)
        _range_warnings(split, (None, *checks[1:]), notes, replaced)
    return split, notes, extra


def _interplanetary(m: dict, warnings: list[str], progress=None) -> dict:
    from . import dated_mission

    J_H, T_HP, J_D, J_C, checks, sources = _phase_curves(m, warnings)
    curves = {"J_D": J_D, "J_C": J_C}
    # a fit used where it does not hold is replaced (Table IV-1, Table IV-3 spirals)
    if dated_mission.is_dated(m):
        split, notes, extra = _dated_until_valid(m, curves, checks, sources, progress)
    else:
        split, notes, extra = _split_until_valid(m, J_H, T_HP, curves, checks, sources,
                                                 progress)
    warnings.extend(notes)
    profile = {
        ("spiral", "none"): "spiral departure + flyby" if m["mission"]["heliocentric"] ==
        "flyby" else "spiral departure + rendezvous",
        ("spiral", "spiral"): "spiral departure + rendezvous + capture spiral",
        ("spiral", "escape"): "spiral departure + rendezvous + high-thrust capture",
        ("escape", "spiral"): "high-thrust escape + rendezvous + capture spiral",
        ("escape", "none"): "high-thrust escape + " + m["mission"]["heliocentric"],
        ("escape", "escape"): "high-thrust escape + rendezvous + high-thrust capture",
        ("launch", "none"): "launch vehicle (C3) + " + m["mission"]["heliocentric"],
        ("launch", "spiral"): "launch vehicle (C3) + rendezvous + capture spiral",
        ("launch", "escape"): "launch vehicle (C3) + rendezvous + high-thrust capture",
    }[(m["departure"]["mode"], m["arrival"]["mode"])]
    if sources["J_H"].startswith("computed"):
        profile += " · J_H computed"
    elif sources["J_H"].startswith("dated"):
        profile += " · dated"
    out = split.as_dict()
    out.pop("feasible")
    reason = out.pop("reason")
    out.update(extra)
    out["T_coast_days"] = max(0.0, out["T_H_days"] - out["T_HP_days"])  # never -0.00
    if not math.isfinite(out["T_H_days"] - out["T_HP_days"]):
        out["T_coast_days"] = math.nan
    out["profile"] = profile
    out["sources"] = sources
    if not split.feasible:
        warnings.append(reason)
    return out


def _orbit_transfer(m: dict, warnings: list[str], size: Callable) -> dict:
    """Planetocentric orbit raising/lowering (Eqs. 10-11): J at the self-consistent C."""
    planet = m["departure"]["planet"]
    rho_0, rho_1 = m["departure"]["parking_radius"], m["arrival"]["parking_radius"]
    T = m["mission"]["duration_days"]
    C = 40.0  # the handbook's representative exhaust velocity (Table IV-4 discussion)
    J = math.nan
    for _ in range(8):  # J depends only weakly on C: a few substitutions settle it
        J = float(engine.orbit_transfer(planet, rho_0, rho_1, T, C).J)
        C_new = size(J, T)
        if not math.isfinite(C_new):
            break
        if abs(C_new - C) <= 1e-9 * C:
            break
        C = C_new
    return {"T_D_days": T, "T_H_days": 0.0, "T_C_days": 0.0, "T_HP_days": 0.0, "T_p_days": T,
            "J_D": J, "J_H": 0.0, "J_C": 0.0, "J": J,
            "profile": f"orbit transfer {rho_0:g} -> {rho_1:g} {planet} radii"}


def _sizing_options(m: dict) -> dict:
    vehicle, thruster = m["vehicle"], m["thruster"]
    model = thruster.get("specific_mass_model", "none")
    return dict(rho=vehicle.get("tank_fraction", 1.0), sigma=vehicle.get("structure_factor", 0.0),
                thruster_mass=None if model in (None, "none") else model)


def _is_simplified(options: dict) -> bool:
    """The simplified payload definition (Eq. 2): no tanks, structure or thruster mass."""
    return options["rho"] == 1.0 and options["sigma"] == 0.0 and not options["thruster_mass"]


def _efficiency_table(m: dict):
    thruster = m["thruster"]
    if thruster.get("efficiency_table_C_km_s") is None:
        return None
    return thruster["efficiency_table_C_km_s"], thruster["efficiency_table_eta"]


def _efficiency_parameter(m: dict) -> float:
    """d [km/s]: as given, or fitted to the efficiency table (Section III)."""
    table = _efficiency_table(m)
    if table is None:
        return m["thruster"]["efficiency_parameter_km_s"]
    return engine.fit_efficiency_parameter(*table)


def _variation_a(m: dict, J, T_p):
    alpha_w = m["powerplant"]["specific_mass_kg_per_kw"]
    mean = m["options"]["mean"]
    options = _sizing_options(m)
    table = _efficiency_table(m)
    simplified = _is_simplified(options)
    if table is not None:
        return engine.constant_thrust_optimum_iterative(
            alpha_w, J, T_c=T_p, mean=mean, efficiency=engine.TabulatedEfficiency(*table),
            **options)
    d = m["thruster"]["efficiency_parameter_km_s"]
    if mean == "GM" and simplified:
        return engine.constant_thrust_optimum(alpha_w, J, T_p, d)
    return engine.constant_thrust_optimum_iterative(alpha_w, J, T_c=T_p, mean=mean, d=d,
                                                    **options)


def _system_dict(result, keys, mean: str) -> dict:
    data = result.as_dict()
    out: dict[str, Any] = {"mean": mean, "feasible": bool(data["feasible"]),
                           "reason": data["reason"]}
    for key, value in data.items():
        if key in keys:
            out[key] = value
    return out


#: The sections the interplanetary time split (Sec. V Eq. 1) reads: a change anywhere else
#: (powerplant, thruster, vehicle, options) re-sizes without re-splitting.
SPLIT_SECTIONS = ("mission", "departure", "arrival", "heliocentric")


def _split_key(m: dict):
    key = [sorted((k, v) for k, v in m.get(s, {}).items() if (s, k) != ("mission", "name"))
           for s in SPLIT_SECTIONS]
    if heliocentric_source(m) == "computed":  # a constant-thrust curve depends on αw and d
        key.append(sorted(_computed_sizing(m).items()))
    from .dated_mission import is_dated

    if is_dated(m):  # dated: constant thrust is sized at αw, d; a window by the payload
        key.append(sorted(_computed_sizing(m).items()))
        key.append(sorted((k, repr(v)) for s in m.values() if isinstance(s, dict)
                          for k, v in s.items()) if m["mission"].get("launch_window") else [])
        key.append(sorted(m.get("target_elements", {}).items()))
    if solar_mission.is_solar(m):  # J_eff depends on the power model
        key.append(repr(solar_mission.power_system(m)))
    return repr(key)


def _cached_interplanetary(m: dict, warnings: list[str], cache: dict | None,
                           progress=None) -> dict:
    """:func:`_interplanetary`, reusing ``cache`` (a dict the caller keeps) when given."""
    if cache is None:
        return _interplanetary(m, warnings, progress)
    key = _split_key(m)
    if key not in cache:
        split_warnings: list[str] = []
        cache.clear()  # one entry: the split of the mission being edited
        cache[key] = (_interplanetary(m, split_warnings, progress), split_warnings)
    trajectory, split_warnings = cache[key]
    warnings.extend(split_warnings)
    return dict(trajectory)


def solve(mission: dict, split_cache: dict | None = None,
          progress: Callable[[int, int, str], None] | None = None) -> Report:
    """Analyse a validated mission: time split, J, and every system variation it allows.

    Raises :class:`MissionError` only when the inputs contradict each other
    (:func:`lowthrust_tui.schema.cross_check`); infeasible missions are reported.
    ``split_cache``: a dict kept between calls (the app's session) to reuse the time split
    while only fields outside :data:`SPLIT_SECTIONS` change. ``progress(done, total,
    what)``: called while a cold computed heliocentric curve is solved
    (:func:`lowthrust_tui.computed.computed_curve`).
    """
    problems = cross_check(mission)
    if problems:
        raise MissionError(*problems[0])
    m = _merged(mission)
    if solar_mission.uses_thrusters(m):  # flown with real thrusters
        return _thruster_report(m)
    warnings: list[str] = []
    alpha_w = m["powerplant"]["specific_mass_kg_per_kw"]
    d = _efficiency_parameter(m)
    mean = m["options"]["mean"]

    if m["mission"]["kind"] == "orbit-transfer":
        def size(J, T):
            r = _variation_a(m, J, T)
            return float(r.C_km_s) if r.feasible else math.nan

        trajectory = _orbit_transfer(m, warnings, size)
    else:
        trajectory = _cached_interplanetary(m, warnings, split_cache, progress)
    J, T_p = trajectory["J"], trajectory["T_p_days"]
    report = Report(mission=_echo(m), trajectory=trajectory, warnings=warnings,
                    no_effect=inert_fields(mission, partial=True))
    if not (math.isfinite(J) and math.isfinite(T_p)):
        report.variations["A"] = {"mean": mean, "feasible": False,
                                  "reason": "no trajectory: the time split failed"}
        return report

    power = m["powerplant"]
    m_w = power.get("mass_kg")
    if m_w is None and power.get("power_kw") is not None:
        m_w = alpha_w * power["power_kw"]
    if power.get("mass_kg") is not None and power.get("power_kw") is not None:
        ratio = power["mass_kg"] / power["power_kw"]
        if abs(ratio - alpha_w) > 0.005 * alpha_w:
            warnings.append(f"α_w = {alpha_w:g} kg/kW is used; the power system's mass/power "
                            f"is {ratio:.3g} kg/kW")

    a = _variation_a(m, J, T_p)
    A = _system_dict(a, VARIATION_QUANTITIES["A"], a.mean)
    A["alpha_w_max"] = float(a.alpha_w_max)
    if m_w is not None and A["feasible"]:
        A["m_0_kg"] = m_w / A["mu_w"]
        A["m_L_kg"] = A["mu_L"] * A["m_0_kg"]
    report.variations["A"] = A
    _sized_variations(m, report, J, T_p, m_w, alpha_w, d, mean)
    for block in report.variations.values():
        _propulsion(block, alpha_w)
    return report


def _propulsion(block: dict, alpha_w: float) -> None:
    """ΔV [km/s], a₀ [m/s²], and with a gross mass the propellant [kg] and thrust [N] of a
    feasible variation: ΔV = C ln(1/μ₁), a₀ = 2 η μ_w/(α_w C),
    m_p = (1 - μ₁) m₀, F = a₀ m₀ (= 2 η P/C, P = μ_w m₀/α_w)."""
    if not block.get("feasible"):
        return
    C, mu_1, mu_w, eta = (block.get(k) for k in ("C_km_s", "mu_1", "mu_w", "eta"))
    if not all(isinstance(v, int | float) and math.isfinite(v) for v in (C, mu_1, mu_w, eta)):
        return
    block["delta_v_km_s"] = C * math.log(1.0 / mu_1)
    block["a_0_m_s2"] = 2.0 * eta * mu_w / (alpha_w * C)
    m_0 = block.get("m_0_kg")
    if isinstance(m_0, int | float) and math.isfinite(m_0):
        block["m_p_kg"] = (1.0 - mu_1) * m_0
        block["thrust_N"] = block["a_0_m_s2"] * m_0


def _sized_variations(m: dict, report: Report, J: float, T_p: float, m_w, alpha_w: float,
                      d: float, mean: str) -> Report:
    """Variations B-D (a powerplant mass given): Sec. V, Eqs. 12-34."""
    warnings = report.warnings

    simplified = _is_simplified(_sizing_options(m))
    if m_w is None:
        return report
    if not simplified:
        warnings.append("variations B-D use the simplified payload definition (Eq. 2)")
    if _efficiency_table(m) is not None:
        warnings.append(f"variations B-D use the hypothetical η(C) with d = {d:.2f} km/s "
                        "fitted to the efficiency table (Section III)")
    timing = {"T_p": T_p} if mean == "GM" else {"a_bar": _am_average(m, J, T_p)}
    b = engine.fixed_power_system(alpha_w, J, m_w, d, mean=mean, **timing)
    report.variations["B"] = _system_dict(b, VARIATION_QUANTITIES["B"], mean)
    gross = m["vehicle"].get("gross_mass_kg")
    if gross is not None:
        c = engine.fixed_power_and_gross_mass(alpha_w, J, m_w, gross, d, mean=mean, **timing)
        report.variations["C"] = _variation_c(c, alpha_w, J, m_w, gross, d, mean, timing)
        if report.variations["C"]["feasible"]:
            report.variations["C"]["m_0_kg"] = float(gross)
        b_gross = report.variations["B"].get("m_0_kg")
        if b_gross is not None and math.isfinite(b_gross) and gross < b_gross:
            warnings.append(f"the gross-mass limit {gross:,.0f} kg is below the fixed power "
                            f"system's optimum {b_gross:,.0f} kg (variation B)")
    net = m["vehicle"].get("net_mass_kg")
    if net is not None:
        dd = engine.given_powerplant_and_net_mass(alpha_w, J, m_w, net, d, mean=mean, **timing)
        report.variations["D"] = _system_dict(dd, VARIATION_QUANTITIES["D"], mean)
        report.variations["D"]["m_L_kg"] = float(net)  # given: shown beside the m_0 it needs
    return report


def _variation_c(c, alpha_w, J, m_w, gross, d, mean, timing) -> dict:
    """Variation C's block, with the largest gross mass the power system carries a payload
    at; when the given gross mass is beyond it, the reason says so."""
    out = _system_dict(c, VARIATION_QUANTITIES["C"], mean)
    largest = float(engine.largest_gross_mass(alpha_w, J, m_w, d, mean=mean, **timing))
    out["m_0_max_kg"] = largest
    if not out["feasible"] and math.isfinite(largest) and gross > largest:
        out["reason"] = (f"the power P = {m_w / alpha_w:.4g} kW (m_w = {m_w:,.0f} kg) is too "
                         f"low for the gross mass m₀ = {gross:,.0f} kg: the largest gross "
                         f"mass it carries a payload at is {largest:,.0f} kg")
    elif not out["feasible"] and not math.isfinite(largest):
        out["reason"] = (f"the power P = {m_w / alpha_w:.4g} kW (m_w = {m_w:,.0f} kg) "
                         "carries no payload at any gross mass for this J and T_p")
    return out


def _thruster_report(m: dict) -> Report:
    """A mission flown with real thrusters (:mod:`.solar_mission`): its legs and payload."""
    trajectory, sections, warnings = solar_mission.solve_thruster_mission(m)
    report = Report(mission=_echo(m), trajectory=trajectory, warnings=warnings,
                    no_effect=inert_fields(m, partial=True))
    report.variations.update(sections)
    return report


def _am_average(m: dict, J: float, T_p: float) -> float:
    """a_bar for the AM variations: that of the variation-A AM optimum."""
    r = engine.constant_thrust_optimum_iterative(
        m["powerplant"]["specific_mass_kg_per_kw"], J, T_c=T_p, mean="AM",
        d=_efficiency_parameter(m))
    value = float(r.a_bar_m_s2)
    if math.isfinite(value):
        return value
    return float(engine.average_acceleration(J, T_p))


def _echo(m: dict) -> dict:
    """The inputs as solved (defaults filled in), flat by mission-file key path
    (``{"mission.name": ..., "powerplant.specific_mass_kg_per_kw": ...}``): one shape for
    the JSON, CSV and Markdown exports (:mod:`lowthrust_tui.report`)."""
    return {f"{section}.{key}": value for section, values in m.items()
            for key, value in values.items()}


def flight_histories(mission: dict, progress: Callable[[int, int, str], None] | None = None
                     ) -> dict:
    """Power, thrusters operating, thrust and Isp along a mission flown with real thrusters
    (:func:`lowthrust_tui.solar_mission.flight_histories`: the app's Plots screen). Raises
    :class:`MissionError` for inputs that contradict each other and for the
    handbook's ideal thruster (nothing is flown). ``progress`` is accepted for the app's job
    runner; the flight is the one the solve flew (memoised), so there is nothing to report.
    """
    problems = cross_check(mission)
    if problems:
        raise MissionError(*problems[0])
    m = _merged(mission)
    if not solar_mission.uses_thrusters(m):
        raise MissionError("thruster.model", "the handbook's ideal thruster flies no path: "
                           "choose a real thruster (thruster.model) to see one")
    return solar_mission.flight_histories(m)


#: the quantities :func:`sweep_variations` returns for every variation
SWEEP_KEYS = ("C_km_s", "mu_w", "mu_L", "mu_1", "m_0_kg", "m_L_kg", "delta_v_km_s", "m_p_kg",
              "thrust_N")
#: the trajectory quantities :func:`sweep_variations` returns
SWEEP_TRAJECTORY_KEYS = ("J", "T_p_days", "T_D_days", "T_H_days", "T_C_days", "T_HP_days")
#: the blocks of results :func:`sweep_variations` may return beside the trajectory: the
#: handbook's variations, or ``thrusters`` for a mission flown with real thrusters (its
#: masses, payload and totals; it has no variations)
SWEEP_BLOCKS = (*VARIATION_TITLES, "thrusters")


def sweep_variations(mission: dict, path: str, values,
                     on_point: Callable[[int], bool] | None = None,
                     progress: Callable[[int, int, str], None] | None = None
                     ) -> dict[str, dict]:
    """Every variation's C [km/s], mu_w, mu_L, mu_1, m_0 and m_L [kg] as one field varies.

    Returns ``{"trajectory": {"J": [m^2/s^3], "T_p_days": [days], "T_D_days", "T_H_days",
    "T_C_days", "T_HP_days": [days]}, "A": {...}, "B": ...,
    "warnings": [[...], ...]}``, arrays over ``values``, NaN where a point is infeasible or
    refused (inputs that contradict each other), with a variation present when any point
    reports it, and each point's warnings (a refusal's reason for a refused point). The time
    split is solved once while only fields outside :data:`SPLIT_SECTIONS` vary.
    ``on_point(i)`` is called after value ``i``; returning True stops (the rest stay NaN).
    ``progress(done, total, what)``: as for :func:`solve`, while a cold computed curve is
    solved.
    """
    values = np.asarray(values, dtype=float)
    section, key = path.split(".", 1)
    nan = np.full(values.shape, np.nan)
    out: dict[str, dict] = {"trajectory": {k: nan.copy() for k in SWEEP_TRAJECTORY_KEYS}}
    notes: list[list[str]] = [[] for _ in range(values.size)]
    cache: dict = {}
    with _sweep_reference(mission, path):
        _sweep_points(mission, section, key, values, on_point, out, notes, cache, progress)
    result: dict = {name: out[name] for name in ("trajectory", *SWEEP_BLOCKS) if name in out}
    result["warnings"] = notes
    return result


def sweep_optimum(values, swept: dict) -> dict | None:
    """The largest payload of a sweep of a mission flown with real thrusters (``swept``:
    :func:`sweep_variations`'s result): ``{"value": the swept value there, "m_L_kg": the
    payload [kg]}``, refined by the parabola through the best point and its neighbours
    (:func:`lowthrust_tui.solar_mission.payload_optimum`; NaN, NaN when no point has a
    payload); None for the handbook's variations."""
    block = swept.get("thrusters") or {}
    if "m_L_kg" not in block:
        return None
    value, m_L = solar_mission.payload_optimum(values, block["m_L_kg"])
    return {"value": value, "m_L_kg": m_L}


def _sweep_reference(mission: dict, path: str):
    """A sweep over α_w of a mission whose computed constant-thrust curve is sized at α_w
    shares one curve: the mission's own α_w is the reference."""
    import contextlib

    from .computed import alpha_reference

    if path == "powerplant.specific_mass_kg_per_kw" and _sized_by_alpha_w(mission):
        return alpha_reference(float(_merged(mission)["powerplant"][
            "specific_mass_kg_per_kw"]))
    return contextlib.nullcontext()


def _sweep_points(mission, section, key, values, on_point, out, notes, cache,
                  progress=None) -> None:
    nan = np.full(values.shape, np.nan)
    for i, value in enumerate(values):
        check_budget()
        trial = {s: dict(v) for s, v in mission.items()}
        trial.setdefault(section, {})[key] = float(value)
        try:
            report = solve(trial, split_cache=cache, progress=progress)
        except MissionError as exc:
            report = None
            notes[i] = [str(exc)]
        if report is not None:
            notes[i] = list(report.warnings)
            for name in SWEEP_TRAJECTORY_KEYS:  # J: none if flown with real thrusters
                out["trajectory"][name][i] = report.trajectory.get(name, math.nan)
            for variation, result in report.variations.items():
                block = out.setdefault(variation, {k: nan.copy() for k in SWEEP_KEYS})
                if result.get("feasible"):
                    for name in SWEEP_KEYS:
                        if result.get(name) is not None:
                            block[name][i] = result[name]
        if on_point is not None and on_point(i):
            break


def _sized_by_alpha_w(mission: dict) -> bool:
    """A computed constant-thrust J_H(T_H) is sized at αw: the split then depends on it (so
    does a dated one, and a launch window's choice of date, made by the payload)."""
    from .dated_mission import is_dated

    m = _merged(mission)
    if is_dated(m):
        return m["heliocentric"]["thrust"] == "constant" or bool(
            m["mission"].get("launch_window"))
    return heliocentric_source(m) == "computed" and m["heliocentric"]["thrust"] == "constant"


def sweep(mission: dict, path: str, values) -> dict[str, np.ndarray]:
    """Variation A's C [km/s], mu_w, mu_L, mu_1 and J [m^2/s^3] as one field varies.

    ``path`` is a mission-file key path (e.g. ``powerplant.specific_mass_kg_per_kw`` for
    Figs. VI-3/VI-4, or ``mission.duration_days``). The time split does not depend on
    alpha_w (unless a computed constant-thrust J_H is sized at it), so that sweep is one
    vectorised sizing call; other fields re-solve per value (:func:`sweep_variations`).
    """
    values = np.asarray(values, dtype=float)
    out = {name: np.full(values.shape, np.nan) for name in ("C_km_s", "mu_w", "mu_L", "mu_1", "J")}
    if path == "powerplant.specific_mass_kg_per_kw" and mission.get("mission", {}).get(
            "kind", "interplanetary") != "orbit-transfer" and not _sized_by_alpha_w(mission):
        base = solve(mission)
        J, T_p = base.trajectory["J"], base.trajectory["T_p_days"]
        m = _merged(mission)
        m["powerplant"]["specific_mass_kg_per_kw"] = values
        r = _variation_a(m, J, T_p)
        out.update(C_km_s=np.asarray(r.C_km_s, dtype=float), mu_w=np.asarray(r.mu_w, dtype=float),
                   mu_L=np.asarray(r.mu_L, dtype=float), mu_1=np.asarray(r.mu_1, dtype=float),
                   J=np.full(values.shape, J))
        return out
    every = sweep_variations(mission, path, values)
    out["J"] = every["trajectory"]["J"]
    primary = "thrusters" if "thrusters" in every else "A"  # flown with real thrusters
    for name in ("C_km_s", "mu_w", "mu_L", "mu_1"):
        if primary in every:
            out[name] = every[primary][name]
    if primary == "thrusters":
        out["m_L_kg"] = every["thrusters"]["m_L_kg"]
    return out


# --- inputs that cannot change a result ------------------------------------

_SPIRAL_KEYS = ("parking_radius", "J_ref", "T_ref_days", "m")
#: the fields that change variation A only where a power system is given (B-D then use the
#: simplified payload, which has no tanks, structure or thruster mass model)
_ONLY_A = ("vehicle.tank_fraction", "vehicle.structure_factor", "thruster.specific_mass_model")
_ONLY_A_WHY = ("has no effect on variations B-D: they use the simplified payload definition "
               "(Sec. II Eq. 2); it changes variation A")


def _power_effect(m: dict, key: str) -> str:
    power = m["powerplant"]
    if key == "power_kw" and power.get("mass_kg") is not None:
        return (f"has no effect: the powerplant mass m_w = {power['mass_kg']:,.0f} kg is "
                "given (powerplant.mass_kg), so variations B-D use it whatever the power; the "
                "power only checks α_w against m_w/P")
    return ""


def _vehicle_effect(m: dict, key: str) -> str:
    if solar_mission.uses_thrusters(m):  # the flown payload reads them (not net_mass_kg)
        return ""
    power = m["powerplant"]
    has_power = power.get("mass_kg") is not None or power.get("power_kw") is not None
    if key in ("gross_mass_kg", "net_mass_kg") and not has_power:
        variation = "C" if key == "gross_mass_kg" else "D"
        return (f"has no effect: variation {variation} needs a power system "
                "(powerplant.mass_kg or powerplant.power_kw)")
    if key in ("tank_fraction", "structure_factor") and has_power:
        return _ONLY_A_WHY
    return ""


def _launch_effect(m: dict, key: str) -> str:
    """departure.c3_km2_s2 acts only on a dated mission with departure.mode = 'launch' (the
    ideal engine's launch, or real thrusters' V∞ = √C3); departure.v_inf_km_s only with real
    thrusters (solar_mission), unless that launch's C3 gives the V∞."""
    from .dated_mission import is_dated

    model = solar_value(m, "thruster.model")
    if key == "c3_km2_s2":
        if m["mission"].get("kind") == "orbit-transfer":
            return "has no effect: an orbit transfer has no launch vehicle"
        if not is_dated(m):
            return ("has no effect: the mission has no launch date (a launch vehicle's C3 "
                    "needs mission.launch or launch_window and departure.mode = 'launch')")
        if m["departure"].get("mode") != "launch":
            return (f"has no effect: departure.mode = {m['departure'].get('mode')!r} has no "
                    "launch vehicle (departure.mode = 'launch' has)")
    if key == "v_inf_km_s" and model == "ideal":
        return ("has no effect: thruster.model = 'ideal' (a launch excess speed is flown with "
                "real thrusters; the ideal engine's launch vehicle gives departure.c3_km2_s2)")
    if key == "v_inf_km_s" and is_dated(m) and m["departure"].get("mode") == "launch":
        return ("has no effect: the launch vehicle's departure.c3_km2_s2 gives the V∞ "
                "(V∞ = √C3) of a dated launch")
    return ""


def _phase_effect(m: dict, section: str, key: str) -> str:
    from . import dated_mission

    interplanetary = m["mission"].get("kind", "interplanetary") != "orbit-transfer"
    if section == "departure" and key in ("c3_km2_s2", "v_inf_km_s"):
        return _launch_effect(m, key)
    if section in ("departure", "arrival") and key in _SPIRAL_KEYS and interplanetary:
        mode = m[section].get("mode")
        if mode != "spiral":
            return f"has no effect: {section}.mode = {mode!r} has no spiral"
    if section == "heliocentric" and not interplanetary:
        return "has no effect: an orbit transfer has no heliocentric phase"
    if section == "heliocentric" and key in ("source", "thrust") and \
            m["heliocentric"].get("J_ref") is not None:
        return "has no effect: the file's own fit constants ([heliocentric] J_ref ...) give J_H"
    if section == "heliocentric" and key == "source" and dated_mission.is_dated(m):
        return ("has no effect: a dated mission's J_H is the dated transfer between the real "
                "orbits (mission.launch or launch_window)")
    return ""


def _mission_effect(m: dict, key: str) -> str:
    if key == "target_radius_au" and m["mission"].get("target") != "orbit":
        return "has no effect: the target is a planet (target = 'orbit' uses this radius)"
    if key in ("target", "heliocentric") and m["mission"].get("kind") == "orbit-transfer":
        return "has no effect: an orbit transfer stays at departure.planet"
    return ""


#: why each field a mission flown with real thrusters does not read
#: (:func:`solar_mission.solve_thruster_mission`) cannot change its results: found by reading
#: that path and checked by changing each one (tests/test_field_effects.py). It reads the
#: launch date, window and C3 (a dated flight: :func:`_launch_effect`)
_NOT_FLOWN = {
    **dict.fromkeys(
        (f"target_elements.{k}" for k in ("name", "a_au", "e", "i_deg", "raan_deg",
                                          "argp_deg", "M_deg", "epoch")),
        "[target_elements] is the orbit of mission.target = 'elements' only"),
    **dict.fromkeys(
        (f"{s}.{k}" for s in ("departure", "arrival") for k in ("J_ref", "T_ref_days", "m")),
        "a spiral is flown on the thrusters' own curve, not read from a J(T) fit"),
    **dict.fromkeys(
        (f"heliocentric.{k}" for k in ("source", "thrust", "J_ref", "T_ref_days", "m",
                                       "Tp_ref_days", "m_p")),
        "the heliocentric transfer is flown (multiple shooting), not read from a J_H(T_H) "
        "table, fit or computed curve"),
    **dict.fromkeys(
        ("powerplant.mass_kg", "powerplant.power_kw"),
        "the array is powerplant.power_1au_kw at 1 AU and weighs α_w times that"),
    **dict.fromkeys(
        ("thruster.efficiency_parameter_km_s", "thruster.efficiency_table_C_km_s",
         "thruster.efficiency_table_eta"),
        "the thruster's own curve gives its thrust and Isp at each power, not the "
        "handbook's efficiency η(C)"),
    "thruster.specific_mass_model": "the thrusters weigh thruster.count × "
                                    "thruster.mass_per_thruster_kg",
    "vehicle.net_mass_kg": "the payload is what vehicle.gross_mass_kg leaves (no "
                           "variation D)",
    "options.mean": "no handbook sizing (variations A-D) is done, so no mean acceleration "
                    "(GM or AM) is chosen",
}
#: a custom thruster's fields (schema._CUSTOM_FIT, _CUSTOM_TABLE and their options)
_CUSTOM_FIT_KEYS = ("thrust_coefficients_mN", "mass_flow_coefficients_mg_s", "min_power_kw",
                    "max_power_kw", "coefficient_order", "coefficient_power_unit")
_CUSTOM_TABLE_KEYS = ("table_power_kw", "table_thrust_mN", "table_isp_s", "table_path")


def _flown_effect(m: dict, path: str) -> str:
    """Why ``path`` cannot change a mission flown with real thrusters, or "" (also for a
    mission the handbook's ideal thruster sizes)."""
    model = solar_value(m, "thruster.model")
    if model == "ideal":
        return ""
    head = f"has no effect: the mission is flown with real thrusters (thruster.model = " \
           f"{model!r}): "
    section, key = path.split(".", 1)
    if section == "target_elements" and m["mission"].get("target") == "elements":
        return ""  # the flown path has no element targets (its inner-orbit check reads them)
    if path in _NOT_FLOWN:
        return head + _NOT_FLOWN[path]
    if section != "thruster" or key not in _CUSTOM_FIT_KEYS + _CUSTOM_TABLE_KEYS:
        return ""
    if model != "custom":
        return head + ("a library thruster flies on its published curve; this field "
                       "describes thruster.model = 'custom'")
    table = m["thruster"].get("table_power_kw") is not None
    if table and key in ("coefficient_order", "coefficient_power_unit"):
        return head + "the custom thruster is the throttle table (thruster.table_*), not a fit"
    if not table and key == "table_path":
        return head + ("the custom thruster is the fit (thruster.thrust_coefficients_mN ...), "
                       "not a throttle table")
    return ""


#: the power system's fields that describe a solar array (schema.SOLAR_FIELDS)
_ARRAY_KEYS = ("power_1au_kw", "bus_kw", "bus_kw_au", "bus_kw_au2", "margin",
               "decay_per_year", "decay_law", "solar_coefficients")
_REAL_THRUSTER_KEYS = ("count", "duty_cycle", "mass_per_thruster_kg")


def _ideal_effect(m: dict, path: str) -> str:
    """Why ``path`` cannot change a mission sized with the handbook's ideal thruster
    (thruster.model = 'ideal'), or "": the fields of real thrusters, of a solar array on
    nuclear power, of an element target for a planet, and on solar power the array's decay
    and size (J_eff = ∫a²/s dt weighs by the shape s(r) at launch only) and constant thrust."""
    if solar_value(m, "thruster.model") != "ideal":
        return ""
    section, key = path.split(".", 1)
    if section == "target_elements" and m["mission"].get("target") != "elements":
        return "has no effect: " + _NOT_FLOWN[path]
    if section == "thruster" and key in _REAL_THRUSTER_KEYS + _CUSTOM_FIT_KEYS \
            + _CUSTOM_TABLE_KEYS:
        return ("has no effect: thruster.model = 'ideal' (the handbook's thruster, any C at "
                "η(C)); the field describes real thrusters (a library or custom model)")
    solar = solar_value(m, "powerplant.kind") == "solar"
    if section == "powerplant" and key in _ARRAY_KEYS and not solar:
        return ("has no effect: powerplant.kind = 'nuclear' (the handbook's constant power); "
                "the field describes a solar array (powerplant.kind = 'solar')")
    if not solar:
        return ""
    if path in ("powerplant.decay_per_year", "powerplant.decay_law"):
        return ("has no effect: the ideal engine's J_eff = ∫a²/s dt weighs by the array's "
                "s(r) at launch, not by its decay (real thrusters fly the decay)")
    # the array's size matters only through the bus power (solar_mission.power_key)
    if path == "powerplant.power_1au_kw" and not any(solar_mission.power_system(m).bus_kw):
        return ("has no effect: without bus power J_eff depends on the shape s(r) of the "
                "array's power only, and α_w is per kW at 1 AU")
    if path == "heliocentric.thrust":
        return ("has no effect: on solar power J_eff is computed for the ideal engine "
                "(variable thrust)")
    return ""


def field_effect(mission: dict, path: str) -> str:
    """Why the mission-file field ``path`` cannot change any result of ``mission`` (a
    sentence starting "has no effect: ..."), or which variations it cannot change ("has no
    effect on variations B-D: ..."), or "" when it changes them all. For ``sweep`` (which
    says so beside its rows) and for the form, where the field is edited (the report's
    ``no_effect`` holds them all). Textual-free; cheap (no solve). A mission flown with real
    thrusters reads fewer fields than the handbook's sizing: those it does not read say
    "has no effect: the mission is flown with real thrusters (thruster.model = ...): ..."
    (:data:`_NOT_FLOWN`).

    >>> from lowthrust_tui import missionfile
    >>> m = missionfile.load(missionfile.preset_path("saturn-flyby-snap50"))
    >>> field_effect(m, "powerplant.power_kw")[:38]
    'has no effect: the powerplant mass m_w'
    >>> field_effect(m, "powerplant.specific_mass_kg_per_kw")
    ''
    """
    m = _merged(mission)
    section, key = path.split(".", 1)
    if section in CALCULATOR_SECTIONS.values():
        return ("has no effect on the sizing: an input of the F8 calculator "
                f"({section.replace('_', ' ')}) only")
    model = _flown_effect(m, path) or _ideal_effect(m, path)
    if model:
        return model
    if section == "thruster" and key == "efficiency_parameter_km_s" and \
            _efficiency_table(m) is not None:
        return "has no effect: d is fitted to the efficiency table (thruster.efficiency_table_*)"
    power = m["powerplant"]
    if section == "thruster" and key == "specific_mass_model" and (
            power.get("mass_kg") is not None or power.get("power_kw") is not None):
        return _ONLY_A_WHY
    if section == "powerplant":
        return _power_effect(m, key)
    if section == "vehicle":
        return _vehicle_effect(m, key)
    if section == "mission":
        return _mission_effect(m, key)
    return _phase_effect(m, section, key)


def inert_fields(mission: dict, partial: bool = False) -> dict[str, str]:
    """{path: why} of every mission-file field that cannot change any result of ``mission``
    (:func:`field_effect`); with ``partial``, also those that change only some variations
    ("has no effect on variations B-D: ...")."""
    out = {}
    flown = solar_mission.uses_thrusters(_merged(mission))  # no variations: all or nothing
    for f in FILE_FIELDS:
        why = field_effect(mission, f.path)
        if why and (partial or flown or f.path not in _ONLY_A):  # those change variation A
            out[f.path] = why
    return out


def sweep_values(field, mission: dict, values: str | None = None, start: float | None = None,
                 stop: float | None = None, steps: int = 25) -> list[float]:
    """The values a sweep of ``field`` (a numeric :class:`~lowthrust_tui.schema.Field`)
    takes: ``values`` as text (``"1, 2 5"``), else ``steps`` evenly spaced from ``start``
    to ``stop`` (default: a quarter to three times the mission's value). Each must pass the
    field's rule and the first must go with the rest of the mission
    (:func:`~lowthrust_tui.schema.cross_check`); a
    :class:`~lowthrust_tui.errors.UsageError` names what is wrong. The CLI's ``lowthrust
    sweep`` and the app's Sensitivity screen both ask here.

    >>> from lowthrust_tui.schema import FIELDS_BY_PATH
    >>> sweep_values(FIELDS_BY_PATH["mission.duration_days"], {}, start=1000, stop=2000,
    ...              steps=3)
    [1000.0, 1500.0, 2000.0]
    """
    if values:
        try:
            out = [parse_number(v) for v in values.replace(",", " ").split()]
        except ValueError:
            raise UsageError(f"--values: numbers expected, not {values!r}") from None
    else:
        current = mission.get(field.section, {}).get(field.key, field.default)
        start = start if start is not None else (current or 1.0) / 4.0
        stop = stop if stop is not None else (current or 1.0) * 3.0
        if steps < 2 or steps > 1000:
            raise UsageError("--steps must be between 2 and 1000")
        for option, value in (("--from", start), ("--to", stop)):
            if not math.isfinite(value):
                raise UsageError(f"{option} must be a finite number, not {value!r}")
        out = [start + (stop - start) * i / (steps - 1) for i in range(steps)]
    if not out:
        raise UsageError(f"--values: no numbers in {values!r}")
    for value in out:
        try:
            field.validate(value)
        except FieldError as exc:
            raise UsageError(str(exc)) from None
    trial = {s: dict(v) for s, v in mission.items()}
    trial.setdefault(field.section, {})[field.key] = out[0]
    for path, message in cross_check(trial):  # e.g. one own fit constant of three
        raise UsageError(f"--field {field.path}: {path}: {message}")
    return out
