"""The calculators' inputs and result rows, Textual-free.

Each calculator (spirals, orbit transfer, offsets, approach, escape, capture, coast-linked,
transition; the Transfers screen's trip-time sweep and the porkchop have request types of
their own) declares its inputs as a tuple of :class:`Param`: key, symbol, label, unit,
default, allowed range or choices, help. The app's calculator forms
(:mod:`lowthrust_tui.app.screens.calculators`) and the CLI's calculator commands
(:mod:`lowthrust_tui.commands`) both read these tables, so a range or a help line is written
once. :class:`Quantity` and :class:`Heading` describe result rows, :class:`CalcResult` what a
calculator's ``compute`` returns. No physics and no Textual here.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from lowthrust_tui.schema import FIELDS_BY_PATH, NumberRange, OutOfRange

__all__ = ["CalcResult", "Heading", "Param", "Quantity", "params_by_key", "planet_choices"]


@dataclass(frozen=True)
class Param:
    """One input of a calculator.

    ``choices`` (value, label) pairs make a choice; otherwise a number in the inclusive (or
    exclusive) range ``minimum``..``maximum``; ``optional`` allows a blank (the value is
    then None).
    """

    key: str
    symbol: str
    label: str
    unit: str = ""
    default: Any = None
    minimum: float | None = None
    maximum: float | None = None
    min_exclusive: bool = False
    max_exclusive: bool = False
    choices: tuple[tuple[str, Any], ...] = ()
    optional: bool = False
    help: str = ""

    @property
    def is_choice(self) -> bool:
        return bool(self.choices)

    @property
    def number_range(self) -> NumberRange:
        """The allowed numbers: the schema's rule, shared with the mission form."""
        return NumberRange(self.minimum, self.maximum, self.min_exclusive, self.max_exclusive)

    def range_text(self) -> str:
        """The allowed values in words, e.g. ``0 < value <= 500``."""
        text = self.number_range.text()
        text = "any number" if text == "a number" else text
        return text + (" (or blank)" if self.optional else "")

    def parse(self, text: str) -> float | None:
        """The number typed (None for an allowed blank); ValueError if it is refused."""
        if not text.strip():
            if self.optional:
                return None
            raise ValueError("a value is needed")
        try:
            return self.number_range.parse(text)
        except OutOfRange:
            raise OutOfRange(f"out of range: allowed {self.range_text()}") from None

    def default_text(self) -> str:
        return "" if self.default is None else f"{self.default:g}"

    @classmethod
    def from_field(cls, path: str, labels: dict[str, str] | None = None) -> Param:
        """The input for a mission-file field (``schema.CALCULATOR_FIELDS``): the schema
        stays the one source of its range, default and help; ``labels`` name choices."""
        f = FIELDS_BY_PATH[path]
        labels = labels or {}
        return cls(f.key, f.symbol, f.label, f.unit, f.default, f.minimum, f.maximum,
                   f.min_exclusive, f.max_exclusive,
                   tuple((c, labels.get(c, c)) for c in f.choices),
                   optional=not f.required and f.default is None, help=f.help)


@dataclass(frozen=True)
class Quantity:
    """One result row: ``key`` (part of the cell id), symbol, name, unit."""

    key: str
    symbol: str
    label: str
    unit: str = ""
    digits: int = 5


@dataclass(frozen=True)
class Heading:
    """A heading row in the results table."""

    text: str


@dataclass
class CalcResult:
    """What a calculator's ``compute`` returns: cell values keyed ``quantity`` or
    ``column-quantity``, notes (infeasibility reasons, warnings), the plot data and, for a
    calculator with a command, the whole result as plain data."""

    cells: dict[str, Any]
    notes: list[str] = field(default_factory=list)
    plot: dict[str, Any] | None = None
    #: the whole result as plain data (what a command prints as JSON), where there is one
    data: dict[str, Any] | None = None


def params_by_key(params: tuple[Param, ...]) -> dict[str, Param]:
    """A parameter table keyed by ``Param.key``."""
    return {p.key: p for p in params}


def planet_choices() -> tuple[tuple[str, str], ...]:
    """(value, label) of every planet of the engine's table but the Sun: ``("earth",
    "Earth")``..."""
    from lowthrust_tui.engine import PLANETS

    return tuple((key.casefold(), key) for key in PLANETS if key != "Sun")
