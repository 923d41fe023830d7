"""Formatting a mission report (the ``Report.to_dict()`` layout) as text, Markdown, CSV, JSON.

The report dict has a ``mission`` echo, a ``trajectory`` section, one section per system
variation (``A`` .. ``D``, and any others the analysis adds), and ``warnings``. Result cells are
labelled from :data:`lowthrust_tui.analysis.QUANTITIES` (symbol, label, unit, format), the
variations titled from ``analysis.VARIATION_TITLES``; keys they don't know are shown by name.
An infeasible variation prints its reason instead of numbers; NaN prints as an em dash.

>>> report = {"mission": {"name": "Demo"}, "trajectory": {"J": 17.645, "T_H_days": 884.73},
...           "A": {"mean": "GM", "feasible": True, "reason": "", "mu_L": 0.30279},
...           "B": {"mean": "GM", "feasible": False, "reason": "no real root", "mu_L": None},
...           "warnings": []}
>>> print(to_text(report))
Demo
<BLANKLINE>
Trajectory
  T_H  heliocentric travel time   884.73  days
  J    total J                   17.6450  m²/s³
<BLANKLINE>
A. Maximum net mass fraction (GM)
  μL   net (payload) fraction    0.30279
<BLANKLINE>
B. Fixed power system (optimum C and gross mass) (GM)
  infeasible: no real root
"""

from __future__ import annotations

import csv
import io
import json
import math
from typing import Any

from lowthrust_tui import schema

__all__ = [
    "SECTION_TITLES",
    "quantities",
    "section_titles",
    "format_value",
    "to_text",
    "to_markdown",
    "to_csv",
    "to_json",
    "sanitize",
    "FORMATS",
    "render",
]

#: Titles of the report's non-variation sections (variations come from the analysis).
SECTION_TITLES = {
    "mission": "Mission",
    "trajectory": "Trajectory",
}

_META_KEYS = ("mean", "feasible", "reason", "profile")


def quantities() -> dict[tuple[str, str], tuple[str, str, str, str]]:
    """Labels for result cells, ``analysis.QUANTITIES``: (section, key) -> (symbol, label,
    unit, format). Empty if the analysis can't be imported (cells are then labelled by key)."""
    try:
        from lowthrust_tui.analysis import QUANTITIES
    except ImportError:
        return {}
    return dict(QUANTITIES)


def section_titles() -> dict[str, str]:
    """Section headings: ours for trajectory/mission, ``analysis.VARIATION_TITLES`` for the
    variations (e.g. ``"A. Maximum net mass fraction"``)."""
    try:
        from lowthrust_tui.analysis import VARIATION_TITLES
    except ImportError:
        VARIATION_TITLES = {}
    return {**SECTION_TITLES, **VARIATION_TITLES}


def _spec(table, section: str, key: str) -> tuple[str, str, str, str]:
    if (section, key) in table:
        return table[(section, key)]
    for (_, other_key), spec in table.items():
        if other_key == key:
            return spec
    return (key, key.replace("_", " "), "", "")


def _is_missing(value: Any) -> bool:
    return value is None or (isinstance(value, float) and math.isnan(value))


def format_value(value: Any, fmt: str = "") -> str:
    """A cell's text: numbers by ``fmt``, NaN/None as an em dash, booleans as yes/no.

    >>> format_value(19600.4, ",.0f"), format_value(float("nan"), ".3f"), format_value(True)
    ('19,600', '—', 'yes')
    """
    if _is_missing(value):
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int | float):
        try:
            return format(float(value), fmt) if fmt else f"{float(value):.6g}"
        except ValueError:
            return f"{float(value):.6g}"
    if isinstance(value, list | tuple):
        return ", ".join(format_value(v, fmt) for v in value)
    return str(value)


def _result_sections(report: dict) -> list[str]:
    return [k for k, v in report.items()
            if k not in ("mission", "warnings") and isinstance(v, dict)]


def _section_title(name: str, body: dict, titles: dict[str, str]) -> str:
    title = titles.get(name, name)
    if body.get("mean"):
        title += f" ({body['mean']})"
    if name == "trajectory" and body.get("profile"):
        title += f": {body['profile']}"
    return title


def _rows(table, name: str, body: dict) -> list[tuple]:
    """(key, symbol, label, value, unit, fmt) rows of one section, in the table's order
    (keys the table doesn't know last, in the report's order); metadata left out."""
    order = {key: i for i, (section, key) in enumerate(table) if section == name}
    keys = [k for k, v in body.items() if k not in _META_KEYS and not isinstance(v, dict | list)]
    keys.sort(key=lambda k: order.get(k, len(order)))
    rows = []
    for key in keys:
        symbol, label, unit, fmt = _spec(table, name, key)
        rows.append((key, symbol, label, body[key], unit, fmt))
    return rows


def _infeasible(body: dict) -> str | None:
    if body.get("feasible", True) is False:
        return body.get("reason") or "infeasible"
    return None


def _mission_lines(mission: dict) -> list[tuple[str, str, str]]:
    """(label, value, unit) lines of the input echo (nested by section or flat)."""
    lines = []
    for key, value in mission.items():
        if key == "name":
            continue
        if isinstance(value, dict):
            for sub, item in value.items():
                field = schema.FIELDS_BY_PATH.get(f"{key}.{sub}")
                lines.append(_echo(field, f"{key}.{sub}", item))
        else:
            lines.append(_echo(_field_for(key), key, value))
    return lines


def _field_for(key: str):
    """The schema field of an echoed input: a dotted path, or a key unique in the schema."""
    if key in schema.FIELDS_BY_PATH:
        return schema.FIELDS_BY_PATH[key]
    homes = [f for f in schema.FIELDS if f.key == key]
    return homes[0] if len(homes) == 1 else None


def _echo(field, name: str, value) -> tuple[str, str, str]:
    if field is None:
        return name, format_value(value), ""
    numeric = field.kind in ("float", "floats")
    unit = field.unit if numeric else ""
    return field.label, format_value(value, "g" if numeric else ""), unit


def _name(report: dict) -> str:
    mission = report.get("mission") or {}
    name = mission.get("name")
    if isinstance(name, str):
        return name
    nested = mission.get("mission")
    return nested.get("name", "Mission") if isinstance(nested, dict) else "Mission"


def to_text(report: dict, inputs: bool = False) -> str:
    """A readable, aligned report; ``inputs=True`` also lists the echoed inputs."""
    table, titles = quantities(), section_titles()
    out = [_name(report)]
    if inputs and report.get("mission"):
        lines = _mission_lines(report["mission"])
        out += ["", "Inputs"]
        wl = max((len(a) for a, _, _ in lines), default=0)
        wv = max((len(b) for _, b, _ in lines), default=0)
        out += [f"  {a:<{wl}}  {b:>{wv}}  {c}".rstrip() for a, b, c in lines]
    sections = []
    for name in _result_sections(report):
        body = report[name]
        rows = [(s, lab, format_value(v, f), u) for _, s, lab, v, u, f in _rows(table, name, body)]
        sections.append((name, body, rows))
    every = [r for _, body, rows in sections if _infeasible(body) is None for r in rows]
    ws, wl, wv = (max((len(r[i]) for r in every), default=0) for i in range(3))
    for name, body, rows in sections:
        out += ["", _section_title(name, body, titles)]
        reason = _infeasible(body)
        if reason is not None:
            out.append(f"  infeasible: {reason}")
            continue
        out += [f"  {s:<{ws}}  {lab:<{wl}}  {v:>{wv}}  {u}".rstrip() for s, lab, v, u in rows]
    warnings = report.get("warnings") or []
    if warnings:
        out += ["", "Warnings"] + [f"  - {w}" for w in warnings]
    return "\n".join(out)


def _md(text: str) -> str:
    return str(text).replace("|", "\\|")


def to_markdown(report: dict) -> str:
    """The report as Markdown: a heading and a table per section, warnings as a list."""
    table, titles = quantities(), section_titles()
    out = [f"# {_md(_name(report))}"]
    for name in _result_sections(report):
        body = report[name]
        out += ["", f"## {_section_title(name, body, titles)}", ""]
        reason = _infeasible(body)
        if reason is not None:
            out.append(f"**Infeasible:** {_md(reason)}")
            continue
        out += ["| Quantity | Symbol | Value | Unit |", "|---|---|--:|---|"]
        for _, symbol, label, value, unit, fmt in _rows(table, name, body):
            out.append(f"| {_md(label)} | {_md(symbol)} | {format_value(value, fmt)} | "
                       f"{_md(unit)} |")
    warnings = report.get("warnings") or []
    if warnings:
        out += ["", "## Warnings", ""] + [f"- {_md(w)}" for w in warnings]
    return "\n".join(out) + "\n"


def _csv_value(value: Any) -> str:
    if _is_missing(value):
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def to_csv(report: dict) -> str:
    """One row per (section, quantity, value, unit): inputs, results, metadata, warnings.

    Numbers are written in full precision; missing (NaN) values are empty.
    """
    table = quantities()
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["section", "quantity", "value", "unit"])
    for key, value in (report.get("mission") or {}).items():
        if isinstance(value, dict):
            for sub, item in value.items():
                field = schema.FIELDS_BY_PATH.get(f"{key}.{sub}")
                unit = field.unit if field is not None and field.kind == "float" else ""
                writer.writerow(["mission", f"{key}.{sub}", _csv_value(item), unit])
        else:
            field = _field_for(key)
            unit = field.unit if field is not None and field.kind == "float" else ""
            writer.writerow(["mission", key, _csv_value(value), unit])
    for name in _result_sections(report):
        body = report[name]
        for key in _META_KEYS:
            if key in body:
                writer.writerow([name, key, _csv_value(body[key]), ""])
        for key, _, _, value, unit, _ in _rows(table, name, body):
            writer.writerow([name, key, _csv_value(value), unit])
    for warning in report.get("warnings") or []:
        writer.writerow(["warnings", "warning", warning, ""])
    return buffer.getvalue()


def sanitize(value: Any) -> Any:
    """JSON-ready copy: NaN/inf -> None, numpy scalars -> Python numbers, tuples -> lists."""
    if isinstance(value, dict):
        return {str(k): sanitize(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [sanitize(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if hasattr(value, "item") and not isinstance(value, int | float):
        value = value.item()
        if isinstance(value, bool):
            return value
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, int):
        return value
    return str(value)


def to_json(report: dict) -> str:
    """The report as one JSON object (NaN written as null; strict JSON, ``allow_nan=False``)."""
    return json.dumps(sanitize(report), indent=2, ensure_ascii=False, allow_nan=False) + "\n"


FORMATS = {"text": to_text, "markdown": to_markdown, "csv": to_csv, "json": to_json}


def render(report: dict, fmt: str = "text") -> str:
    """The report in one of :data:`FORMATS` (``text``, ``markdown``, ``csv``, ``json``)."""
    text = FORMATS[fmt](report)
    return text if text.endswith("\n") else text + "\n"
