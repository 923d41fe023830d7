"""What the calculator commands share: an option per calculator :class:`Param`, parsed by its
rule and refused in one line.

A command is a thin adapter (argparse → the calculator's ``Param`` rules → the calculator's
``record``/``compute`` → rendering): it adds one option per parameter (:func:`add_option`:
the parameter's help and range), reads the text given with :func:`number` or :func:`choice`
(a :class:`~lowthrust_tui.errors.UsageError` naming the option, its rule and the value), and
names the option in a calculator's own refusal (:func:`on_option`: a
:class:`~lowthrust_tui.errors.LowThrustError` whose ``path`` is a parameter key).
"""

from __future__ import annotations

from lowthrust_tui.calculators import Param
from lowthrust_tui.errors import LowThrustError, UsageError
from lowthrust_tui.schema import OutOfRange

__all__ = ["add_option", "allowed", "choice", "finite_number", "flag", "number", "on_option",
           "ranged", "refusal"]


def flag(key: str) -> str:
    """The option of a parameter: ``--E1``, ``--mu-km3-s2``, ``--R-entry``.

    >>> flag("coast_at_rev")
    '--coast-at-rev'
    """
    return "--" + key.replace("_", "-")


def add_option(group, param: Param, option: str | None = None, *, also: str = "",
               **kwargs) -> None:
    """``option`` (default :func:`flag` of the key) on an argparse parser or group, its dest
    the parameter's key, its help (``help=`` to word it otherwise) followed by the allowed
    values: ``(allowed: 0 <= value <= 180 deg)``, ``(tangential, circumferential)``, and
    ``also`` inside the brackets."""
    text = kwargs.pop("help", param.help)
    kwargs.setdefault("dest", param.key)
    group.add_argument(option or flag(param.key), help=f"{text} ({allowed(param)}{also})",
                       **kwargs)


def allowed(param: Param) -> str:
    """The values ``param`` takes, in words, with its unit.

    >>> allowed(Param("psi_deg", "ψ", "Angle", "deg", minimum=0.0, maximum=180.0))
    'allowed: 0 <= value <= 180 deg'
    """
    if param.is_choice:
        return ", ".join(str(value) for value, _ in param.choices)
    unit = f" {param.unit}" if param.unit and not param.unit.startswith("÷") else ""
    return f"allowed: {param.range_text()}{unit}"


def refusal(option: str, param: Param, text: str, error: ValueError) -> str:
    """One line naming the option, the rule and the value.

    >>> refusal("--R", Param("R", "R", "Range", minimum=0.0, min_exclusive=True), "-1",
    ...         OutOfRange("out of range"))
    '--R must be positive, got -1'
    """
    if isinstance(error, OutOfRange):
        low, high = param.minimum, param.maximum
        if low == 0.0 and high is None:
            rule = "be positive" if param.min_exclusive else "not be negative"
        else:
            rule = f"lie in {param.range_text()}"
        unit = f" {param.unit}" if param.unit and not param.unit.startswith("÷") else ""
        return f"{option} must {rule}{unit}, got {text.strip()}"
    return f"{option} {str(error).replace('a finite number', 'finite')}, got {text!r}"


def number(param: Param, text: str | None, option: str | None = None) -> float | None:
    """The number given for ``param`` by its rule (None where the option was not given); a
    :class:`UsageError` naming ``option`` (default :func:`flag` of the key) if refused."""
    if text is None:
        return None
    try:
        return param.number_range.parse(text)
    except ValueError as exc:
        raise UsageError(refusal(option or flag(param.key), param, text, exc)) from None


def choice(param: Param, text: str, option: str | None = None):
    """The choice given for ``param`` (one of its values); a :class:`UsageError` naming
    ``option`` and the choices if it is none of them."""
    values = [value for value, _ in param.choices]
    if text not in values:
        raise UsageError(f"{option or flag(param.key)} must be one of "
                         f"{', '.join(map(str, values))}, got {text!r}")
    return text


def on_option(error: LowThrustError, options: dict[str, str]) -> LowThrustError:
    """A calculator's refusal of one input (``path`` a parameter key of ``options``, which
    maps keys to the command's options) as the command's: ``--coast-at-rev must be below
    ...``. Any other refusal is returned as it is."""
    if error.path not in options:
        return error
    return UsageError(f"{options[error.path]} {error.message}")


def finite_number(name: str, text: str) -> float:
    """The finite number an option's text is (the package's number syntax), else a
    UsageError naming the option."""
    from lowthrust_tui.schema import NumberRange

    try:
        return NumberRange().parse(text)
    except ValueError as exc:
        words = str(exc).replace("a finite number", "finite")
        raise UsageError(f"{name} {words}, got {text!r}") from None


def ranged(name: str, text: str, rng) -> float:
    """The number an option's text is, inside ``rng`` (an :class:`engine.ranges.Range`),
    else a UsageError "NAME must be between ..."."""
    try:
        return rng.check(finite_number(name, text), name)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
