"""The app's doorway to the rest of the package: solve, files, exports, result labels.

No textual here and no physics: the app asks :mod:`lowthrust_tui.analysis` for numbers,
:mod:`lowthrust_tui.missionfile` for files and :mod:`lowthrust_tui.report` for exports.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from lowthrust_tui import analysis, missionfile, schema, session
from lowthrust_tui.analysis import VARIATION_TITLES  # noqa: F401 (re-exported)

PRESET_NAME = missionfile.DEFAULT_PRESET

#: Variations in display order; "trajectory" is the shared trajectory block.
VARIATIONS = ("A", "B", "C", "D")

#: One line per result quantity for the help screen (handbook terms, equation numbers).
RESULT_HELP: dict[str, str] = {
    "T_D_days": "Time spent spiralling out of the departure parking orbit (Sec. V Eq. 1).",
    "T_H_days": "Time on the heliocentric transfer; T = T_D + T_H + T_C (Sec. V Eq. 1).",
    "T_C_days": "Time spent spiralling down into the arrival parking orbit (Sec. V Eq. 1).",
    "T_HP_days": "Powered part of the heliocentric time, T_HP = T̂_HP (T_H/T̂_H)^m_HP "
                 "(Table IV-1 fit).",
    "T_p_days": "Total thrusting time T_p = T_D + T_HP + T_C: the T_c of the sizing equations.",
    "J_D": "Departure trajectory characteristic J_D = ∫a² dt of the spiral (Table IV-3 fit).",
    "J_H": "Heliocentric J_H = Ĵ_H (T_H/T̂_H)^m_H (Table IV-1 fit).",
    "J_C": "Capture-spiral J_C (Table IV-3 fit).",
    "J": "Mission trajectory characteristic J = J_D + J_H + J_C [m²/s³].",
    "C_km_s": "Optimum exhaust velocity C (closed-form GM optimum: Sec. II Eq. 16).",
    "isp_s": "Specific impulse Isp = C/g₀ [s].",
    "eta": "Thruster efficiency at the optimum, η(C) = 1/(1 + (d/C)²) (or your table).",
    "mu_w": "Powerplant mass fraction μw = m_w/m_0 (GM optimum: Sec. II Eq. 17).",
    "mu_1": "Terminal mass fraction μ1 = m_1/m_0, the power-limited rocket equation "
            "1/μ1 = 1 + αw J/(2 η μw) (Sec. II Eq. 1; GM optimum Eq. 18).",
    "mu_L": "Net (payload) fraction μL = m_L/m_0 = μ1 - μw (Sec. II Eq. 2; improved "
            "definition Eq. 3; GM optimum Eq. 19).",
    "alpha_w_max": "The specific mass αw at which the best payload vanishes (Sec. II Eq. 20).",
    "m_0_kg": "Gross (initial) mass m_0 [kg], when a mass is given (Sec. V B-D).",
    "m_L_kg": "Net spacecraft mass m_L = μL m_0 [kg], when a mass is given (Sec. V B-D).",
}

class MissionProblem(Exception):
    """The mission can't be analysed at all (a cross-check failed): names the field."""

    def __init__(self, path: str, message: str):
        super().__init__(f"{path}: {message}")
        self.path = path
        self.message = message


# --------------------------------------------------------------------------------------
# Result labels


def quantities() -> dict[tuple[str, str], tuple[str, str, str, str]]:
    """Result labels (symbol, label, unit, format) keyed by (variation, key)."""
    return dict(analysis.QUANTITIES)


def quantity(variation: str, key: str, table=None):
    """(symbol, label, unit, format) of one result; variations share A's labels."""
    table = quantities() if table is None else table
    for probe in ((variation, key), ("A", key), ("trajectory", key)):
        if probe in table:
            return table[probe]
    return (key, key, "", ".5g")


def trajectory_keys(table=None) -> list[str]:
    table = quantities() if table is None else table
    return [k for (v, k) in table if v == "trajectory"]


def variation_keys(table=None) -> list[str]:
    table = quantities() if table is None else table
    return list(dict.fromkeys(k for (v, k) in table if v in VARIATIONS))


def format_number(value: Any, fmt: str) -> str:
    """A result number as the app and exports show it; '—' for missing or NaN."""
    if value is None or isinstance(value, bool):
        return "—"
    try:
        number = float(value)
    except (TypeError, ValueError):
        return str(value)
    if not math.isfinite(number):
        return "—"
    return format(number, fmt)


def format_input(field: schema.Field, value: Any) -> str:
    """A committed value as its cell shows it (blank for absent)."""
    if value is None:
        return ""
    if field.kind == "float":
        return f"{float(value):.10g}"
    if field.kind == "floats":
        return ", ".join(f"{float(v):.10g}" for v in value)
    return str(value)


# --------------------------------------------------------------------------------------
# Missions


nest, flatten = session.nest, session.flatten


def preset_named(name: str) -> Path | None:
    """The file of a shipped preset by name (``jupiter-orbiter``), or None."""
    try:
        return missionfile.preset_path(name)
    except KeyError:
        return None


def shipped_preset_name(path: Path) -> str | None:
    """The preset's name when ``path`` is one of the shipped preset files, else None."""
    try:
        if Path(path).resolve().parent == missionfile.PRESET_DIR.resolve():
            return Path(path).stem
    except OSError:
        pass
    return None


def preset_path() -> Path | None:
    """The Saturn preset the app opens on, if the presets are installed."""
    return preset_named(PRESET_NAME)


class FileProblem(Exception):
    """A mission file could not be read or written; ``key`` names the field when known."""

    def __init__(self, message: str, key: str | None = None):
        super().__init__(message)
        self.key = key
        self.message = message


def load_mission(path: str | Path) -> dict[str, dict[str, Any]]:
    """Read and validate a mission file (:func:`lowthrust_tui.missionfile.load`)."""
    try:
        return missionfile.load(path)
    except missionfile.MissionFileError as error:
        raise FileProblem(str(error), error.key) from error
    except OSError as error:
        raise FileProblem(f"{path}: {error.strerror or error}") from error


def save_mission(mission: dict[str, dict[str, Any]], path: str | Path) -> None:
    """Write a mission file (:func:`lowthrust_tui.missionfile.save`; keeps its comments)."""
    try:
        missionfile.save(mission, path)
    except missionfile.MissionFileError as error:
        raise FileProblem(str(error), error.key) from error
    except OSError as error:
        raise FileProblem(f"{path}: {error.strerror or error}") from error


# --------------------------------------------------------------------------------------
# Solving


def solve(mission: dict[str, dict[str, Any]], split_cache: dict | None = None
          ) -> dict[str, Any]:
    """The report dict of :func:`lowthrust_tui.analysis.solve` (contract layout).

    Raises :class:`MissionProblem` when the mission can't be analysed at all (the
    cross-check runs once, in ``analysis.solve``). ``split_cache``: see there.
    """
    try:
        report = analysis.solve(mission, split_cache=split_cache)
    except analysis.MissionError as error:
        raise MissionProblem(getattr(error, "path", ""),
                             getattr(error, "message", str(error))) from error
    return report.to_dict() if hasattr(report, "to_dict") else dict(report)


def sweep(mission: dict[str, dict[str, Any]], path: str, values) -> dict[str, Any]:
    """Variation A as one field varies (:func:`lowthrust_tui.analysis.sweep`)."""
    try:
        return analysis.sweep(mission, path, values)
    except analysis.MissionError as error:
        raise MissionProblem(error.path, error.message) from error


# --------------------------------------------------------------------------------------
# Exports

EXPORT_FORMATS = {"markdown": ".md", "csv": ".csv", "json": ".json"}


def export_text(report: dict[str, Any], fmt: str) -> str:
    """The results as Markdown, CSV or JSON text (:mod:`lowthrust_tui.report`)."""
    from lowthrust_tui import report as report_module

    return {"markdown": report_module.to_markdown, "csv": report_module.to_csv,
            "json": report_module.to_json}[fmt](report)
