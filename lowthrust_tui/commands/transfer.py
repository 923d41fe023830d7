"""``lowthrust transfer``: computed minimum-J heliocentric transfers.

::

    lowthrust transfer --from earth --to mars --kind rendezvous --days 150:400:10
                       [--thrust variable|constant] [--phase-deg 40] [--json | --csv | --toml]

A thin adapter over the Transfers calculator
(:func:`lowthrust_tui.calculators.transfer_sweep.compute`, the app's Transfers screen's own
computation): the options → a :class:`~lowthrust_tui.calculators.transfer_sweep.SweepRequest`
→ ``compute`` → text, JSON, CSV or TOML.

``--days`` takes START:STOP:STEP (STOP included), a comma list or one value [days], each
5-40000 days and at most :data:`MAX_POINTS` of them (a solve is 0.1-0.2 s of CPU; 400 points
to 100 AU took 83 s); ``--progress`` reports each point on stderr. Every option is checked
before any solve (exit 2, one line naming its range). Prints
per trip time J [m²/s³], the powered time T_HP [days], the departure phase and the transfer
angle [deg], the arrival V∞ [km/s], the forward-integration miss [km, m/s], and the
Table IV-1 power-law fit of the sweep (with the table's own J beside it where it has the
case); ``--toml`` prints the ``[heliocentric]`` block to paste into a mission file.
"""

from __future__ import annotations

import argparse
import json
import math
import sys

from lowthrust_tui.calculators import transfer_sweep
from lowthrust_tui.calculators.transfer_sweep import MAX_POINTS, SweepRequest
from lowthrust_tui.commands.options import finite_number
from lowthrust_tui.errors import LowThrustError, UsageError
from lowthrust_tui.quantities import csv_rows_text, format_value, json_safe

#: the options that carry the request's numbers (named in a refusal)
OPTION_NAMES = {"alpha_w": "--alpha-w", "d": "--d", "phase_deg": "--phase-deg"}


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register the ``transfer`` subcommand on an argparse ``subparsers`` object."""
    p = subparsers.add_parser(
        "transfer",
        help="computed minimum-J heliocentric transfers and their Table IV-1 fit",
        description="Minimum-J transfers between coplanar circular orbits (variable thrust: "
        "Euler-Lagrange solve; constant thrust: optimum coast), swept over trip times.",
    )
    p.add_argument("--from", dest="origin", default="earth",
                   help="departure planet or orbit radius [AU] (default earth)")
    p.add_argument("--to", dest="target", required=True, help="target planet or radius [AU]")
    p.add_argument("--kind", default="rendezvous", help="rendezvous or flyby")
    p.add_argument("--days", required=True,
                   help="trip times [days]: START:STOP:STEP, a comma list, or one value")
    p.add_argument("--thrust", default="variable", help="variable or constant")
    p.add_argument("--phase-deg", default=None,
                   help="departure phase, target minus spacecraft [deg] (default: optimum)")
    p.add_argument("--alpha-w", default="5", help="constant thrust: alpha_w [kg/kW]")
    p.add_argument("--d", default="20", help="constant thrust: efficiency parameter d [km/s]")
    progress = p.add_mutually_exclusive_group()
    progress.add_argument("--progress", dest="progress", action="store_true", default=None,
                          help="report each trip time on stderr (the default on a terminal)")
    progress.add_argument("--no-progress", dest="progress", action="store_false",
                          help="no progress on stderr")
    p.add_argument("--time-limit", dest="time_limit", type=_seconds, default=1800.0,
                   metavar="SECONDS",
                   help="stop the solves after this many seconds (default 1800; 0: none)")
    p.add_argument("--launch", default=None,
                   help="a launch date (YYYY-MM-DD): the dated 3D transfer between the "
                   "bodies' real orbits (lowthrust bodies lists them)")
    p.add_argument("--c3", default="0", help="with --launch: launch energy C3 [km²/s²]")
    out = p.add_mutually_exclusive_group()
    out.add_argument("--json", action="store_true", help="one JSON object")
    out.add_argument("--csv", action="store_true", help="one CSV row per trip time")
    out.add_argument("--toml", action="store_true",
                     help="only the [heliocentric] block of the fit, for a mission file")
    p.set_defaults(handler=run)
    return p


def _seconds(text: str) -> float:
    """``--time-limit``'s seconds, in ASCII notation (argparse reports a refusal)."""
    try:
        return finite_number("--time-limit", text)
    except UsageError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def parse_days(text: str) -> list[float]:
    """START:STOP:STEP (STOP included when on the grid), a comma list, or one value."""
    text = str(text).strip()
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise UsageError(f"--days range must be START:STOP:STEP, got {text!r}")
        start, stop, step = (finite_number("--days", part) for part in parts)
        if step <= 0 or stop < start:
            raise UsageError(f"--days needs STOP >= START and STEP > 0, got {text!r}")
        count = (stop - start) / step
        if not count < MAX_POINTS:  # also a count that overflows to inf
            raise UsageError(f"--days gives {_count_text(count + 1)} trip times; "
                             f"at most {MAX_POINTS}")
        n = int(math.floor(count + 1e-9)) + 1
        if n > MAX_POINTS:
            raise UsageError(f"--days gives {n} trip times; at most {MAX_POINTS}")
        return [start + i * step for i in range(n)]
    values = [finite_number("--days", part) for part in text.split(",") if part.strip()]
    if not values:
        raise UsageError("--days is empty")
    if len(values) > MAX_POINTS:
        raise UsageError(f"--days gives {len(values)} trip times; at most {MAX_POINTS}")
    return values


def _count_text(count: float) -> str:
    return f"{int(count)}" if count < 1e15 else f"{count:.3g}"


def _radius_syntax(option: str, text: str) -> None:
    """A body given as a number is in ASCII notation (the engine reads a planet name or any
    text Python's float() takes)."""
    try:
        float(text)
    except (TypeError, ValueError):
        return  # a name: the calculator checks it
    finite_number(option, text)


def validate(args) -> SweepRequest:
    """Every option of ``transfer`` checked before any solve: the sweep to compute. Raises
    :class:`UsageError` for an option's syntax, the calculator's LowThrustError naming the
    option and the solver's range otherwise."""
    for option, body in (("--from", args.origin), ("--to", args.target)):
        _radius_syntax(option, body)
    days = parse_days(args.days)
    phase = None if args.phase_deg is None else finite_number("--phase-deg", args.phase_deg)
    request = SweepRequest(str(args.origin), str(args.target), args.kind, args.thrust,
                           tuple(days), alpha_w=finite_number("--alpha-w", args.alpha_w),
                           d=finite_number("--d", args.d), phase_deg=phase)
    return transfer_sweep.check_request(request, OPTION_NAMES)


def _progress(i: int, n: int) -> None:
    print(f"lowthrust transfer: {i}/{n} trip times", file=sys.stderr, flush=True)


def _tty_progress(i: int, n: int) -> None:
    sys.stderr.write(f"\r\x1b[Klowthrust transfer: {i}/{n} trip times")
    if i == n:
        sys.stderr.write("\n")
    sys.stderr.flush()


def _progress_for(args):
    """Progress on stderr: on by default when stderr is a terminal (one line rewritten),
    ``--progress`` forces a line per trip time, ``--no-progress`` silences it."""
    wanted = getattr(args, "progress", None)
    try:
        tty = sys.stderr.isatty()
    except (AttributeError, ValueError):
        tty = False
    if wanted is None:
        return _tty_progress if tty else None
    return (_tty_progress if tty else _progress) if wanted else None


def _compute(args):
    """(the JSON payload, the power-law fit) of the sweep the options ask for."""
    result = transfer_sweep.compute(validate(args), progress=_progress_for(args))
    return result.payload(), result.fit


def _fmt(value, spec=".5g") -> str:
    """A number as the package formats them, a missing one as "-"."""
    return format_value(value, spec, missing="-")


def _print_text(payload: dict, fit) -> None:
    sized = (f", sized at alpha_w = {payload['alpha_w_kg_per_kw']:g} kg/kW, d = "
             f"{payload['d_km_s']:g} km/s" if "alpha_w_kg_per_kw" in payload else "")
    print(f"{payload['kind']} {payload['origin']} ({payload['r0_au']:g} AU) -> "
          f"{payload['target']} ({payload['r1_au']:g} AU), {payload['thrust']} thrust"
          f"{sized}, circular coplanar orbits")
    has_table = any("J_table_iv1" in row for row in payload["points"])
    constant = "alpha_w_kg_per_kw" in payload
    head = (f"{'T_H d':>8} {'J m2/s3':>10} {'T_HP d':>8} {'phase deg':>9} {'angle deg':>9} "
            f"{'Vinf km/s':>9} {'miss km':>8} {'miss m/s':>8}")
    if constant:
        head += f" {'C km/s':>8} {'mu_w':>7} {'mu_L':>7}"
    if has_table:
        head += f" {'J IV-1':>9}"
    print(head)
    for row in payload["points"]:
        line = (f"{row['T_days']:8.1f} {_fmt(row['J']):>10} {_fmt(row['T_powered_days'], '.1f'):>8}"
                f" {_fmt(row['phase_deg'], '.1f'):>9} {_fmt(row['transfer_angle_deg'], '.1f'):>9}"
                f" {_fmt(row['v_inf_km_s'], '.3f'):>9} {_fmt(row['miss_km'], '.3g'):>8}"
                f" {_fmt(row['miss_m_s'], '.3g'):>8}")
        if constant:
            line += (f" {_fmt(row.get('C_km_s'), '.2f'):>8} {_fmt(row.get('mu_w'), '.4f'):>7}"
                     f" {_fmt(row.get('mu_L'), '.4f'):>7}")
        if has_table:
            line += f" {_fmt(row.get('J_table_iv1')):>9}"
        if not row["converged"]:
            line += f"  not converged: {row['reason']}"
        print(line)
    if fit.reason:
        print(f"fit: none ({fit.reason})")
    else:
        print(f"fit: J_H = {fit.J_ref:.6g} (T_H/{fit.T_ref_days:g})^{fit.m:.5g} m2/s3, "
              f"T_HP = {fit.Tp_ref_days:.6g} (T_H/{fit.T_ref_days:g})^{fit.m_p:.5g} d; "
              f"largest error {100 * fit.max_err_J:.2f} % (J), {100 * fit.max_err_Tp:.2f} % "
              f"(T_HP) over {fit.T_min_days:g}-{fit.T_max_days:g} d")
    table = payload.get("table_iv1")
    if table:
        print(f"Table IV-1 (constant thrust, elliptic orbits, one alignment): J_H = "
              f"{table['J_hat_H']:g} (T_H/{table['T_hat_H']:g})^{table['m_H']:g}, T_HP = "
              f"{table['T_hat_HP']:g} (T_H/{table['T_hat_H']:g})^{table['m_HP']:g}, "
              f"{table['T_min']:g}-{table['T_max']:g} d")


def run(args) -> int:
    """Run ``lowthrust transfer``; returns the exit code (2 for bad input)."""
    if getattr(args, "launch", None) is not None:
        from .dated_cli import run_dated_transfer

        return run_dated_transfer(args)
    try:
        payload, fit = _compute(args)
    except (LowThrustError, ValueError, NotImplementedError) as exc:
        print(f"lowthrust transfer: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    if args.toml:
        if fit.reason:
            print(f"lowthrust transfer: no fit to print: {fit.reason}", file=sys.stderr)
            return 2
        print(fit.toml(f"computed {payload['kind']}, {payload['thrust']} thrust, "
                       f"{payload['origin']} -> {payload['target']}"), end="")
    elif args.json:
        print(json.dumps(json_safe(payload), allow_nan=False))
    elif args.csv:
        print(csv_rows_text(payload["points"]), end="")
    else:
        _print_text(payload, fit)
    return 0
