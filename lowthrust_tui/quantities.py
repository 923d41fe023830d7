"""The result schema: every result quantity and section title, one number formatter and one
JSON-safe converter for the whole package.
"""

from __future__ import annotations

import math
from typing import Any

__all__ = ["MISSING", "format_value", "json_safe"]

#: what a missing or NaN number shows as
MISSING = "—"


def format_value(value: Any, fmt: str = ".6g", missing: str = MISSING) -> str:
    """A value as a cell or a report shows it: numbers by ``fmt`` (a format spec), None and NaN
    as ``missing``, ±inf as ∞, booleans as yes/no, strings as they are, lists joined.

    >>> format_value(19600.4, ",.0f"), format_value(float("nan")), format_value(True)
    ('19,600', '—', 'yes')
    >>> format_value(0.302791, ".5g"), format_value(None, missing="-"), format_value(-math.inf)
    ('0.30279', '-', '-∞')
    """
    if value is None:
        return missing
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, str):
        return value
    if isinstance(value, list | tuple):
        return ", ".join(format_value(v, fmt, missing) for v in value)
    try:
        number = float(value)
    except (TypeError, ValueError):
        return str(value)
    if math.isnan(number):
        return missing
    if math.isinf(number):
        return "∞" if number > 0 else "-∞"
    try:
        return format(number, fmt or ".6g")
    except ValueError:  # a spec for another type (e.g. "d")
        return f"{number:.6g}"


def json_safe(value: Any) -> Any:
    """A JSON-ready copy (strict JSON, ``allow_nan=False``): NaN/±inf become None, numpy
    scalars and 0-d arrays Python numbers, arrays and tuples lists, keys strings.

    >>> json_safe({"a": float("nan"), "b": (1, 2.5), "c": float("inf"), "d": True})
    {'a': None, 'b': [1, 2.5], 'c': None, 'd': True}
    """
    if isinstance(value, dict):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_safe(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if hasattr(value, "tolist") and not isinstance(value, int | float):
        return json_safe(value.tolist())  # numpy scalars and arrays
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, int):
        return value
    return str(value)
