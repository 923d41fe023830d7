"""The ``lowthrust`` command.

::

    lowthrust                      open the app on the Saturn preset
    lowthrust FILE                 open the app on a mission file (or a preset by name)
    lowthrust solve FILE [--json | --markdown | --csv | --csv-wide]
    lowthrust sweep FILE [--field PATH] [--from A --to B --steps N | --values LIST]
                         [--variation A|B|C|D] [--csv|--json]
    lowthrust presets              list the presets
    lowthrust fields [--markdown]  the mission-file fields, from the schema

plus the calculator subcommands (``approach``, ``escape``, ``staging``) when their modules
are present.
A bad file or bad arguments exit with status 2 and a one-line message on stderr (one line
per problem of a refused file); an infeasible mission is an answer (reported, status 0).
``lowthrust FILE`` opens a file with refused values in the app, those cells marked; only a
file that can't be read or isn't TOML is refused before the app opens.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import importlib
import io
import math
import os
import sys
import warnings

from lowthrust_tui import __version__, missionfile, schema
from lowthrust_tui.engine.budget import SolveInterrupted
from lowthrust_tui.errors import LowThrustError, MissionError, UsageError
from lowthrust_tui.quantities import SECTION_TITLES, json_safe

__all__ = [
    "CALCULATOR_MODULES", "UsageError", "build_parser", "fields_markdown", "fields_table", "main",
]

CALCULATOR_MODULES = (
    "lowthrust_tui.commands.approach",
    "lowthrust_tui.commands.bodies",
    "lowthrust_tui.commands.constants",
    "lowthrust_tui.commands.escape",
    "lowthrust_tui.commands.staging",
    "lowthrust_tui.commands.thrusters",
    "lowthrust_tui.commands.transfer",
    "lowthrust_tui.commands.porkchop",
)
_COMMANDS = {"solve", "sweep", "presets", "fields", "open"}


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line on stderr, never argparse's usage block
        raise UsageError(f"{message} (try '{self.prog} --help')")


def _calculators() -> list:
    """The calculator command modules (``commands.*``)."""
    return [importlib.import_module(name) for name in CALCULATOR_MODULES]


def _number_arg(text: str) -> float:
    """An option's number in ASCII notation (:func:`schema.parse_number`)."""
    try:
        return schema.parse_number(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, not {text!r}") from None


def _count_arg(text: str) -> int:
    """A whole number of things (ASCII digits)."""
    value = _number_arg(text)
    if not value.is_integer():
        raise argparse.ArgumentTypeError(f"must be a whole number, not {text!r}")
    return int(value)


#: the default time budget of a command's solve [s] (``--time-limit``)
DEFAULT_TIME_LIMIT_S = 1800.0


def _add_run_options(command) -> None:
    """``--progress``/``--no-progress`` and ``--time-limit``."""
    group = command.add_mutually_exclusive_group()
    group.add_argument("--progress", dest="progress", action="store_true", default=None,
                       help="report progress on stderr (the default when stderr is a "
                            "terminal)")
    group.add_argument("--no-progress", dest="progress", action="store_false",
                       help="no progress on stderr")
    command.add_argument("--time-limit", dest="time_limit", type=_number_arg,
                         default=DEFAULT_TIME_LIMIT_S, metavar="SECONDS",
                         help=f"stop a solve after this many seconds (default "
                              f"{DEFAULT_TIME_LIMIT_S:g}; 0: no limit)")


def build_parser(calculators=()) -> argparse.ArgumentParser:
    """The argument parser (subcommands: open, solve, presets, fields, calculators)."""
    parser = _Parser(
        prog="lowthrust",
        description="Size power-limited (electric-propulsion) spacecraft after NASA "
                    "CR-121086 (1968). 'lowthrust FILE' opens the app on FILE.",
    )
    parser.add_argument("--version", action="version", version=f"lowthrust {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    opener = sub.add_parser("open", help="open the app on a mission file (the default)")
    opener.add_argument("file", nargs="?", default=None,
                        help=f"mission file or preset name (default: {missionfile.DEFAULT_PRESET})")

    solve = sub.add_parser("solve", help="analyse a mission file and print the results")
    solve.add_argument("file", help="mission file (TOML) or preset name")
    fmt = solve.add_mutually_exclusive_group()
    fmt.add_argument("--json", dest="format", action="store_const", const="json",
                     help="one JSON object (NaN as null)")
    fmt.add_argument("--markdown", dest="format", action="store_const", const="markdown",
                     help="Markdown tables")
    fmt.add_argument("--csv", dest="format", action="store_const", const="csv",
                     help="CSV rows: section, quantity, value, unit")
    fmt.add_argument("--csv-wide", dest="format", action="store_const", const="csv-wide",
                     help="CSV for a spreadsheet: one row per variation, one column per "
                          "quantity (trajectory, variation, inputs, warnings)")
    solve.set_defaults(format="text")

    sweep = sub.add_parser("sweep", help="a variation's optimum C, mu_w, mu_L, masses and time "
                                         "split against one input (as Figs. VI-3 and VI-4)")
    sweep.add_argument("file", help="mission file (TOML) or preset name")
    sweep.add_argument("--field", default="powerplant.specific_mass_kg_per_kw",
                       help="the mission-file key to vary (default: alpha_w)")
    sweep.add_argument("--from", dest="start", type=_number_arg, help="first value")
    sweep.add_argument("--to", dest="stop", type=_number_arg, help="last value")
    sweep.add_argument("--steps", type=_count_arg, default=12,
                       help="number of values (default 12)")
    sweep.add_argument("--values", help="explicit values, comma-separated")
    sweep.add_argument("--variation", default="A", type=str.upper, choices=list("ABCD"),
                       help="the system variation whose C, mu_w, mu_L, mu_1, m0, mL are "
                            "shown (default A; B-D need their masses in the file)")
    sfmt = sweep.add_mutually_exclusive_group()
    sfmt.add_argument("--json", dest="format", action="store_const", const="json")
    sfmt.add_argument("--csv", dest="format", action="store_const", const="csv")
    sweep.set_defaults(format="text")
    for command in (solve, sweep):
        _add_run_options(command)

    sub.add_parser("presets", help="list the shipped mission presets")

    fields = sub.add_parser("fields", help="the mission-file fields (from the schema)")
    fields.add_argument("--markdown", action="store_true",
                        help="as the Markdown reference docs/mission-file.md")

    parser.calculator_commands = {}
    for module in calculators:
        before = set(sub.choices)
        module.add_parser(sub)
        for name in set(sub.choices) - before:
            parser.calculator_commands[name] = module
    return parser


# --- subcommands ------------------------------------------------------------------------------

def _load(name: str | None) -> tuple[str, dict]:
    path = missionfile.resolve(name if name is not None else missionfile.DEFAULT_PRESET)
    if not path.exists():
        names = [p.name for p in missionfile.presets()]
        starts = [n for n in names if n.startswith(path.stem)]
        hint = (f" (did you mean {starts[0]!r}?)" if starts else schema.suggest(path.stem, names)) \
            or " (see 'lowthrust presets')"
        raise missionfile.MissionFileError(path, message="no such file or preset" + hint)
    return str(path), missionfile.load(path)


def _solve(mission: dict, source: str, progress=None) -> dict:
    """The mission's report as a dict; ``progress(done, total, what)`` while a cold computed
    curve is solved."""
    from lowthrust_tui import analysis

    try:
        result = analysis.solve(mission, progress=progress)
    except MissionError as exc:
        raise missionfile.MissionFileError(source, exc.path or None, message=exc.message) \
            from None
    return result.to_dict()


def _cmd_solve(args) -> int:
    from lowthrust_tui import report

    source, mission = _load(args.file)
    with _progress(args, "solved") as shown:
        result = _solve(mission, source, shown.curve)
    sys.stdout.write(report.render(result, args.format))
    return 0


#: the columns of ``sweep`` after the swept value (the first five are the original columns)
SWEEP_COLUMNS = ("C_km_s", "mu_w", "mu_L", "mu_1", "J", "m_0_kg", "m_L_kg", "delta_v_km_s",
                 "T_D_days", "T_H_days", "T_C_days", "T_p_days")
_TRAJECTORY_COLUMNS = ("J", "T_D_days", "T_H_days", "T_C_days", "T_p_days")


def _sweep_rows(out: dict, values, variation: str) -> list[list]:
    block = out.get(variation) or {}
    rows = []
    for i, value in enumerate(values):
        row = [value]
        for name in SWEEP_COLUMNS:
            source = out["trajectory"] if name in _TRAJECTORY_COLUMNS else block
            row.append(float(source[name][i]) if name in source else math.nan)
        rows.append(row)
    return json_safe(rows)


def _grouped_warnings(values, warnings) -> list[tuple[str, list]]:
    """Each distinct warning once, with the swept values it occurs at."""
    seen: dict[str, list] = {}
    for value, notes in zip(values, warnings):
        for note in notes:
            seen.setdefault(note, []).append(value)
    return list(seen.items())


def _print_sweep_text(args, field, rows, out, values, note: str, variation: str) -> None:
    head = f"{field.symbol or field.key} [{field.unit}]" if field.unit else field.key
    print(f"{SECTION_TITLES.get(variation, variation)}, as {args.field} varies")
    units = ("km/s", "", "", "", "m²/s³", "kg", "kg", "km/s", "d", "d", "d", "d")
    names = ("C", "μ_w", "μ_L", "μ₁", "J", "m₀", "m_L", "ΔV", "T_D", "T_H", "T_C", "T_p")
    formats = (".3f", ".5f", ".5f", ".5f", ".4f", ",.0f", ",.0f", ".3f", ".1f", ".1f", ".1f",
               ".1f")
    cells = [f"{n} [{u}]" if u else n for n, u in zip(names, units)]
    print(f"{head:>16} " + " ".join(f"{c:>11}" for c in cells))
    for row in rows:
        shown = ["—" if x is None else format(x, f) for x, f in zip(row[1:], formats)]
        print(f"{row[0]:16.6g} " + " ".join(f"{c:>11}" for c in shown))
    if variation not in out:
        print(f"(variation {args.variation} needs its masses in the file: "
              "B a powerplant mass or power, C a gross mass, D a net mass)")
    if note:
        print(f"Note: {args.field} {note}")
    grouped = _grouped_warnings(values, out.get("warnings", []))
    if grouped:
        print("Warnings")
        for text, where in grouped:
            at = "every value" if len(where) == len(values) else \
                "at " + ", ".join(f"{v:g}" for v in where)
            print(f"  - {text} ({at})")


def _cmd_sweep(args) -> int:
    import json

    from lowthrust_tui import analysis

    source, mission = _load(args.file)
    field = schema.FIELDS_BY_PATH.get(args.field)
    if field is None or field.kind != "float" or args.field in schema.CALCULATOR_PATHS:
        numeric = [f.path for f in schema.FIELDS if f.kind == "float"]
        raise UsageError(f"--field {args.field!r} is not a numeric mission-file key"
                         f"{schema.suggest(args.field, numeric)}")
    values = analysis.sweep_values(field, mission, args.values, args.start, args.stop,
                                   args.steps)
    with _progress(args, "values") as shown:
        # a mission that can't be analysed is refused as a file error
        _solve(mission, source, shown.curve)
        out = analysis.sweep_variations(
            mission, args.field, values,
            on_point=lambda i: bool(shown.step(i + 1, len(values))), progress=shown.curve)
    variation = args.variation
    if "thrusters" in out and variation == "A":  # flown with real thrusters
        variation = "thrusters"
    note = analysis.field_effect(mission, args.field)
    rows = _sweep_rows(out, values, variation)
    if not note and len(values) > 1 and out.get(variation) is not None:
        if all(r[1:] == rows[0][1:] for r in rows) and rows[0][1] is not None:
            note = "has no effect on these results: every row is the same"
    warnings = [list(w) for w in out.get("warnings", [])]
    columns = [args.field, *SWEEP_COLUMNS]
    best = _payload_optimum(values, out.get("thrusters") or {})
    if args.format == "json":
        extra = {"m_L_kg": json_safe(out["thrusters"]["m_L_kg"]),
                 "optimum": json_safe(best)} if best else {}
        print(json.dumps({"field": args.field, "unit": field.unit, "variation": variation,
                          "columns": columns, "rows": rows, "warnings": warnings,
                          "no_effect": note, **extra}, allow_nan=False, ensure_ascii=False))
    elif args.format == "csv":
        writer = csv.writer(sys.stdout, lineterminator="\n")
        writer.writerow([*columns, "warnings"])
        for row, notes in zip(rows, warnings):
            writer.writerow(["" if x is None else f"{x:.10g}" for x in row]
                            + [" | ".join(notes)])
    else:
        _print_sweep_text(args, field, rows, out, values, note, variation)
        if best:
            print(f"largest payload m_L = {best['m_L_kg']:,.1f} kg at {args.field} = "
                  f"{best['value']:.4g} (parabola through the best point and its neighbours)")
    return 0


def _isatty(stream) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


class _Progress:
    """Progress on stderr: one line rewritten in place on a terminal, a line per step
    otherwise (when asked for with ``--progress``)."""

    def __init__(self, prog: str, enabled: bool, what: str = "done"):
        self.prog, self.enabled, self.what = prog, enabled, what
        self.tty = enabled and _isatty(sys.stderr)
        self._open = False

    def show(self, text: str) -> None:
        if not self.enabled:
            return
        if self.tty:
            sys.stderr.write(f"\r\x1b[K{self.prog}: {text}")
            self._open = True
        else:
            sys.stderr.write(f"{self.prog}: {text}\n")
        sys.stderr.flush()

    def step(self, done: int, total: int) -> bool:
        """The command's own loop: ``done`` of ``total`` (False: go on)."""
        self.show(f"{done}/{total} {self.what}")
        return False

    def curve(self, done: int, total: int, case: str) -> None:
        """A cold computed curve being solved, node by node."""
        self.show(f"computing {case}: {done}/{total} trip times")

    def close(self) -> None:
        if self._open:
            sys.stderr.write("\n")
            sys.stderr.flush()
            self._open = False


@contextlib.contextmanager
def _progress(args, what: str):
    """A :class:`_Progress`: ``step(done, total)`` for the command's own loop, ``curve``
    for every cold computed curve solved meanwhile (node by node). On by default when
    stderr is a terminal; ``--progress`` forces it, ``--no-progress`` silences it."""
    wanted = getattr(args, "progress", None)
    shown = _Progress(f"lowthrust {args.command}",
                      _isatty(sys.stderr) if wanted is None else bool(wanted), what)
    try:
        yield shown
    finally:
        shown.close()


def _payload_optimum(values, out: dict) -> dict | None:
    """A real-thruster sweep's largest payload m_L [kg] and where (None otherwise)."""
    if "m_L_kg" not in out:
        return None
    from lowthrust_tui.solar_mission import payload_optimum

    value, m_L = payload_optimum(values, out["m_L_kg"])
    return {"value": value, "m_L_kg": m_L}


def _new_file(name: str | None) -> bool:
    """A .toml path that doesn't exist yet in an existing folder: the app starts a new
    mission there (from the default preset) and Save creates the file."""
    if name is None or not name.endswith(".toml"):
        return False
    path = os.path.abspath(name)
    return not os.path.exists(path) and os.path.isdir(os.path.dirname(path))


def _cmd_open(args) -> int:
    from lowthrust_tui.app import LowThrustApp

    if _new_file(args.file):
        return _run_app(LowThrustApp(mission_path=args.file))
    # a file that can't be read or isn't TOML is refused before anything opens; one with
    # refused values opens, those cells marked with their reasons (as a spreadsheet does)
    return _run_app(LowThrustApp(mission_path=_opened(args.file)))


def _run_app(app) -> int:
    """Run the app; its exit status: Textual's return code (1 after a crash), else 0."""
    app.run()
    return int(app.return_code or 0)


def _opened(name: str | None) -> str:
    """The file ``lowthrust FILE`` opens, read as the app will read it (values refused are
    the app's to show); MissionFileError when it can't be read or isn't TOML."""
    path = missionfile.resolve(name if name is not None else missionfile.DEFAULT_PRESET)
    if not path.exists():
        return _load(name)[0]  # no such file or preset: _load says so
    missionfile.read(path)
    return str(path)


def _cmd_presets(args) -> int:
    items = missionfile.presets()
    width = max((len(p.name) for p in items), default=0)
    for preset in items:
        print(f"{preset.name:<{width}}  {preset.title}")
    return 0


_COLUMNS = ("key", "symbol", "unit", "range", "default", "help")


def _field_row(field: schema.Field) -> tuple[str, ...]:
    if field.required:
        default = "required"
    elif field.default is not None:
        default = repr(field.default) if isinstance(field.default, str) else f"{field.default:g}"
    else:
        default = "(optional)"
    help_text = field.help + (f" [{field.reference}]" if field.reference else "")
    return (field.path, field.symbol, field.unit, field.range_text(), default, help_text)


def fields_table() -> str:
    """The schema as an aligned text table: key, symbol, unit, range, default, help."""
    rows = [_COLUMNS] + [_field_row(f) for f in schema.FILE_FIELDS]
    widths = [min(max(len(r[i]) for r in rows), 40) for i in range(len(_COLUMNS) - 1)]
    lines = []
    for row in rows:
        cells = [f"{c:<{w}}" for c, w in zip(row, widths)] + [row[-1]]
        lines.append("  ".join(cells).rstrip())
    return "\n".join(lines) + "\n"


def fields_markdown() -> str:
    """``docs/mission-file.md``: the mission-file reference generated from the schema."""
    esc = lambda text: str(text).replace("|", "\\|")  # noqa: E731
    out = [
        "# Mission files",
        "",
        "<!-- Generated by `python -m lowthrust_tui.cli fields --markdown > docs/mission-file.md`"
        " from lowthrust_tui/schema.py: do not edit by hand. -->",
        "",
        "A mission file is TOML with one table per section below. Values are validated "
        "against the ranges given; unknown sections or keys are errors (with a suggestion). "
        "Absent fields take their default; optional fields without a default switch a "
        "feature off when absent (e.g. a system variation). Required fields must be given. "
        "The presets (`lowthrust presets`) are worked examples.",
        "",
        "```toml",
        "[mission]",
        "duration_days = 1000.0",
        "target = \"saturn\"",
        "",
        "[powerplant]",
        "specific_mass_kg_per_kw = 20.0",
        "```",
    ]
    calculators = {v: k for k, v in schema.CALCULATOR_SECTIONS.items()}
    for section in schema.FILE_SECTIONS:
        out += ["", f"## [{section}]: {schema.SECTION_TITLES.get(section, section)}"]
        if section in calculators:
            out += ["", f"Inputs of the {calculators[section]} calculator (F8) that belong to "
                        "the mission: not used by the sizing; the calculator opens on them and "
                        "its edits are saved here (only values that differ from the defaults)."]
        out += ["",
                "| key | symbol | unit | range | default | help |",
                "|---|---|---|---|---|---|"]
        for field in schema.file_section_fields(section):
            key, symbol, unit, rng, default, help_text = _field_row(field)
            out.append("| " + " | ".join(esc(c) for c in (
                f"`{field.key}`", symbol, unit, rng, default, help_text)) + " |")
    return "\n".join(out) + "\n"


def _cmd_fields(args) -> int:
    sys.stdout.write(fields_markdown() if args.markdown else fields_table())
    return 0


_HANDLERS = {"solve": _cmd_solve, "sweep": _cmd_sweep, "open": _cmd_open, "presets": _cmd_presets,
             "fields": _cmd_fields}


# --- entry point ------------------------------------------------------------------------------

def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``lowthrust`` console script; returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(_calculators())
    calculators = parser.calculator_commands
    if not argv or (argv[0] not in _COMMANDS | set(calculators) and not argv[0].startswith("-")):
        argv = ["open", *argv]
    try:
        args = parser.parse_args(argv)
        with _quiet_numerics(), _time_budget(args):
            if args.command in _HANDLERS:
                return _HANDLERS[args.command](args)
            if args.command in calculators:
                return int(calculators[args.command].run(args) or 0)
        parser.print_help(sys.stderr)
        return 2
    except SolveInterrupted as exc:
        print(f"lowthrust {args.command}: the solve {_one_line(exc)} and gave no answer "
              "(--time-limit SECONDS allows more; 0 for none)", file=sys.stderr)
        return 2
    except SystemExit as exc:  # --help, --version
        return exc.code if isinstance(exc.code, int) else 0
    except LowThrustError as exc:
        # every problem of a refused file, one per line (the first is the exception's own)
        for problem in getattr(exc, "problems", None) or [exc]:
            print(f"lowthrust: error: {_one_line(problem)}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # e.g. `lowthrust fields | head`: stop quietly
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        except (OSError, ValueError, io.UnsupportedOperation):
            pass
        return 0


@contextlib.contextmanager
def _time_budget(args):
    """Run the command under its ``--time-limit`` (:data:`DEFAULT_TIME_LIMIT_S` for the
    commands without the option; engine/budget.py;)."""
    from lowthrust_tui.engine import budget

    limit = getattr(args, "time_limit", DEFAULT_TIME_LIMIT_S)
    if args.command in (None, "open") or limit is None or not limit > 0 \
            or not math.isfinite(limit):  # the app: its jobs have budgets of their own
        yield
        return
    with budget.solve_budget(seconds=float(limit)):
        yield


@contextlib.contextmanager
def _quiet_numerics():
    """No numpy/scipy RuntimeWarning on stderr: an overflow or a NaN inside the engine is
    already an answer (infeasible, with its reason, or null in JSON); the user reads the
    report's own warnings, not Python's."""
    import numpy as np

    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)
        yield


def _one_line(exc: Exception) -> str:
    return " ".join(str(exc).split())


if __name__ == "__main__":
    raise SystemExit(main())
