"""``lowthrust porkchop``: the dated minimum-J transfer over launch date × trip time.

::

    lowthrust porkchop --from earth --to mars --launch 2028-06-01:2029-06-01:10
                       --days 150:400:10 [--kind rendezvous|flyby] [--c3 9]
                       [--thrust variable|constant] [--workers 2] [--progress]
                       [--csv | --json]

A thin adapter over the porkchop calculator (the app's F9 view's own): the options → a
:class:`~lowthrust_tui.calculators.porkchop.PorkchopRequest`
(:func:`~lowthrust_tui.calculators.porkchop.make_request`, the app's checks) →
:func:`~lowthrust_tui.calculators.porkchop.compute` → text, JSON or CSV.

``--launch`` takes START:STOP:STEP (dates, STEP in days), a comma list or one date;
``--days`` START:STOP:STEP, a comma list or one value [days], each 5-20000 days (the app's
range: a cell goes into a mission, whose duration is at most 20000 days); at most
:data:`~lowthrust_tui.calculators.porkchop.MAX_CELLS` cells. Every option is checked before
any solve (exit 2, one line naming the option). The text output is a heat map (a row per
launch date, a column per trip time, contour bands of J/J_min, the least J marked ◆; in
colour on a terminal, plain text otherwise) with the best cell's launch, trip time, J, V∞ and
revolutions; ``--csv`` one row per cell, ``--json`` the grids.
"""

from __future__ import annotations

import argparse
import json
import sys

from lowthrust_tui.calculators import porkchop
from lowthrust_tui.calculators.porkchop import PorkchopRequest
from lowthrust_tui.errors import LowThrustError, UsageError
from lowthrust_tui.quantities import csv_rows_text, json_safe

from . import dated_cli


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register the ``porkchop`` subcommand."""
    p = subparsers.add_parser(
        "porkchop", help="minimum J over launch date x trip time (dated 3D transfers)",
        description="Dated minimum-J transfers between the real orbits of two bodies "
        "(JPL approximate planet positions, 1800-2050; small bodies by elements) over a grid "
        "of launch dates and trip times, drawn as a terminal heat map.")
    p.add_argument("--from", dest="origin", default="earth",
                   help="departure body (default earth; `lowthrust bodies` lists them)")
    p.add_argument("--to", dest="target", required=True, help="target body")
    p.add_argument("--launch", required=True,
                   help="launch dates: START:STOP:STEP (YYYY-MM-DD, STEP in days), a comma "
                   "list, or one date")
    p.add_argument("--days", required=True,
                   help=f"trip times [days], each {porkchop.TRIP_DAYS.minimum:g}-"
                   f"{porkchop.TRIP_DAYS.maximum:g}: START:STOP:STEP, a comma list, or one "
                   "value")
    p.add_argument("--kind", default="rendezvous", help="rendezvous or flyby")
    p.add_argument("--c3", default="0", help="launch energy C3 [km²/s²] (default 0)")
    p.add_argument("--thrust", default="variable", help="variable or constant")
    p.add_argument("--alpha-w", default="5", help="constant thrust: alpha_w [kg/kW]")
    p.add_argument("--d", default="20", help="constant thrust: efficiency parameter d [km/s]")
    p.add_argument("--workers", default=None,
                   help="processes (default: 2 for grids of 24 cells or more)")
    p.add_argument("--progress", action="store_true", help="report progress on stderr")
    out = p.add_mutually_exclusive_group()
    out.add_argument("--json", action="store_true", help="one JSON object with the grids")
    out.add_argument("--csv", action="store_true", help="one CSV row per cell")
    p.set_defaults(handler=run)
    return p


#: the option each value of :func:`lowthrust_tui.calculators.porkchop.make_request` comes from
_OPTIONS = {"from": "--from", "to": "--to", "kind": "--kind", "C3": "--c3",
            "launches": "--launch", "trip times": "--days", "thrust": "--thrust",
            "alpha_w": "--alpha-w", "d": "--d", "workers": "--workers"}


def validate(args) -> PorkchopRequest:
    """Every option checked before any solve (the app's checks:
    :func:`~lowthrust_tui.calculators.porkchop.make_request`): the porkchop to compute.
    Raises :class:`UsageError` naming the option."""
    from .transfer import parse_days

    origin = dated_cli.check_body("--from", args.origin)
    target = dated_cli.check_body("--to", args.target)
    launches = dated_cli.parse_launches(args.launch)
    days = parse_days(args.days)
    try:
        return porkchop.make_request(origin, target, args.kind, args.c3, launches, days,
                                     thrust=args.thrust, alpha_w=args.alpha_w, d=args.d,
                                     workers=args.workers)
    except LowThrustError as exc:
        option = _OPTIONS.get(exc.path, exc.path)
        raise UsageError(f"{option}: {exc.message}" if option else exc.message) from None


def _print_progress(done: int, total: int, unit: str) -> None:
    print(f"lowthrust porkchop: {done}/{total} {unit}", file=sys.stderr, flush=True)


def _compute(args):
    request = validate(args)
    return porkchop.compute(request, progress=_print_progress if args.progress else None)


def _best_line(result) -> str:
    best = result.best()
    if best is None:
        return "best: none"
    i, j = best
    v_inf = result.v_inf_km_s[best]
    return (f"best: launch {result.launches[i]}, {result.T_days[j]:g} days, "
            f"J = {result.J[best]:.5g} m²/s³, arrival V∞ {v_inf:.3g} km/s, "
            f"{int(result.revolutions[best])} revolutions")


def _rows(result) -> list[dict]:
    rows = []
    for i, launch in enumerate(result.launches):
        for j, T in enumerate(result.T_days):
            rows.append({"launch": launch, "T_days": float(T), "J": float(result.J[i, j]),
                         "v_inf_km_s": float(result.v_inf_km_s[i, j]),
                         "revolutions": int(result.revolutions[i, j]),
                         "converged": bool(result.converged[i, j]),
                         "reason": result.reason[i][j]})
    return rows


def run(args) -> int:
    """Run ``lowthrust porkchop``; returns the exit code (2 for bad input)."""
    try:
        result = _compute(args)
    except (LowThrustError, ValueError, NotImplementedError) as exc:
        print(f"lowthrust porkchop: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    if args.json:
        payload = {"origin": result.origin, "target": result.target, "kind": result.kind,
                   "thrust": result.thrust, "c3_km2_s2": result.c3_km2_s2,
                   "launches": result.launches, "T_days": result.T_days.tolist(),
                   "J": result.J.tolist(), "v_inf_km_s": result.v_inf_km_s.tolist(),
                   "revolutions": result.revolutions.tolist(),
                   "converged": result.converged.tolist(), "best": _best_line(result),
                   "elapsed_s": result.elapsed_s, "workers": result.workers}
        print(json.dumps(json_safe(payload), allow_nan=False))
    elif args.csv:
        print(csv_rows_text(_rows(result)), end="")
    else:
        print(f"{result.kind} {result.origin} -> {result.target}, {result.thrust} thrust, "
              f"C3 = {result.c3_km2_s2:g} km²/s² (J [m²/s³], dated 3D transfers)")
        for line in dated_cli.heat_map(result, color=sys.stdout.isatty()):
            print(line)
        print(_best_line(result))
        print(f"{result.J.size} cells in {result.elapsed_s:.1f} s ({result.workers} "
              f"process{'es' if result.workers > 1 else ''})")
    return 0
