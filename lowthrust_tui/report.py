"""Formatting a mission report (the ``Report.to_dict()`` layout) as text, Markdown, CSV, JSON.

The report dict has a ``mission`` echo, a ``trajectory`` section, one section per system
variation (``A`` .. ``D``, and any others the analysis adds), and ``warnings``. Result cells are
labelled from the result schema :mod:`lowthrust_tui.quantities` (symbol, label, unit, format)
and the sections titled from its ``SECTION_TITLES``; keys it doesn't know are shown by name.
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
from lowthrust_tui.quantities import (
    QUANTITIES,
    SECTION_TITLES,
    Quantity,
    format_value,
    json_safe,
    quantity,
)

__all__ = [
    "FORMATS",
    "format_value",
    "json_safe",
    "render",
    "to_csv",
    "to_json",
    "to_markdown",
    "to_text",
]

_META_KEYS = ("mean", "feasible", "reason", "profile")


def _is_missing(value: Any) -> bool:
    return value is None or (isinstance(value, float) and math.isnan(value))


def _result_sections(report: dict) -> list[str]:
    return [k for k, v in report.items()
            if k not in ("mission", "warnings") and isinstance(v, dict)]


def _section_title(name: str, body: dict) -> str:
    title = SECTION_TITLES.get(name, name)
    if body.get("mean"):
        title += f" ({body['mean']})"
    if name == "trajectory" and body.get("profile"):
        title += f": {body['profile']}"
    return title


def _rows(name: str, body: dict) -> list[tuple[Quantity, Any]]:
    """(quantity, value) rows of one section, in the result schema's order (keys it doesn't
    know last, in the report's order); metadata left out."""
    order = {key: i for i, (section, key) in enumerate(QUANTITIES) if section == name}
    keys = [k for k, v in body.items() if k not in _META_KEYS and not isinstance(v, dict | list)]
    keys.sort(key=lambda k: order.get(k, len(order)))
    return [(quantity(name, key), body[key]) for key in keys]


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
        rows = [(q.symbol, q.label, q.format(v), q.unit) for q, v in _rows(name, body)]
        sections.append((name, body, rows))
    every = [r for _, body, rows in sections if _infeasible(body) is None for r in rows]
    ws, wl, wv = (max((len(r[i]) for r in every), default=0) for i in range(3))
    for name, body, rows in sections:
        out += ["", _section_title(name, body)]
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
    out = [f"# {_md(_name(report))}"]
    for name in _result_sections(report):
        body = report[name]
        out += ["", f"## {_section_title(name, body)}", ""]
        reason = _infeasible(body)
        if reason is not None:
            out.append(f"**Infeasible:** {_md(reason)}")
            continue
        out += ["| Quantity | Symbol | Value | Unit |", "|---|---|--:|---|"]
        for q, value in _rows(name, body):
            out.append(f"| {_md(q.label)} | {_md(q.symbol)} | {q.format(value)} | "
                       f"{_md(q.unit)} |")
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
        for q, value in _rows(name, body):
            writer.writerow([name, q.key, _csv_value(value), q.unit])
    for warning in report.get("warnings") or []:
        writer.writerow(["warnings", "warning", warning, ""])
    return buffer.getvalue()


def to_json(report: dict) -> str:
    """The report as one JSON object (NaN written as null; strict JSON, ``allow_nan=False``)."""
    return json.dumps(json_safe(report), indent=2, ensure_ascii=False, allow_nan=False) + "\n"


FORMATS = {"text": to_text, "markdown": to_markdown, "csv": to_csv, "json": to_json}


def render(report: dict, fmt: str = "text") -> str:
    """The report in one of :data:`FORMATS` (``text``, ``markdown``, ``csv``, ``json``)."""
    text = FORMATS[fmt](report)
    return text if text.endswith("\n") else text + "\n"
