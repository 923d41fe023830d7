"""Shared pieces of the dated commands (``porkchop``, ``transfer --launch``, ``bodies``):
launch-date ranges, the checked dated options, and the porkchop's terminal heat map.

Not a command itself (``cli.CALCULATOR_MODULES`` lists the commands).
"""

from __future__ import annotations

import math

from lowthrust_tui.calculators.porkchop import BANDS, MAX_CELLS, PALETTE, band_of
from lowthrust_tui.engine.ranges import (
    EFFICIENCY_PARAMETER_KM_S,
    LAUNCH_C3_KM2_S2,
    SPECIFIC_MASS_KG_PER_KW,
)
from lowthrust_tui.errors import LowThrustError, UsageError

__all__ = ["BANDS", "MAX_CELLS", "band_of", "check_body", "heat_map", "parse_c3",
           "parse_launches", "run_dated_transfer"]


def parse_launches(text: str) -> list[float]:
    """Launch epochs [MJD2000 days] from START:STOP:STEP (dates or MJD2000 days, STEP in
    days, STOP included when on the grid), a comma list, or one date."""
    from lowthrust_tui.engine.epochs import mjd2000

    text = str(text).strip()
    try:
        if text.count(":") == 2 and "T" not in text:
            start, stop, step = (part.strip() for part in text.split(":"))
            t0, t1 = mjd2000(start), mjd2000(stop)
            dt = _step(step)
            if t1 < t0:
                raise UsageError(f"--launch needs STOP on or after START, got {text!r}")
            count = (t1 - t0) / dt
            if count >= MAX_CELLS:
                raise UsageError(f"--launch gives {int(min(count, 1e9)) + 1} launch dates; at "
                                 f"most {MAX_CELLS}")
            return [t0 + i * dt for i in range(int(math.floor(count + 1e-9)) + 1)]
        values = [mjd2000(part.strip()) for part in text.split(",") if part.strip()]
    except LowThrustError as exc:
        raise UsageError(f"--launch: {exc.message}") from None
    if not values:
        raise UsageError("--launch is empty")
    if len(values) > MAX_CELLS:
        raise UsageError(f"--launch gives {len(values)} launch dates; at most {MAX_CELLS}")
    return values


def _step(text: str) -> float:
    from lowthrust_tui.schema import parse_number

    try:
        value = parse_number(text)
    except (TypeError, ValueError):
        raise UsageError(f"--launch STEP must be a number of days, got {text!r}") from None
    if not (math.isfinite(value) and value > 0):
        raise UsageError(f"--launch STEP must be a positive number of days, got {text!r}")
    return value


def parse_c3(text) -> float:
    """The launch C3 [km²/s²] in its range (``engine.ranges.LAUNCH_C3_KM2_S2``), else a
    UsageError naming it."""
    from .options import ranged

    return ranged("--c3", str(text), LAUNCH_C3_KM2_S2)


def check_body(option: str, text: str) -> str:
    """A planet or built-in small body by name (refused with the list of the known)."""
    from lowthrust_tui.engine.ephemeris import resolve_body

    try:
        return resolve_body(text).key
    except LowThrustError as exc:
        raise UsageError(f"{option}: {exc.message}") from None


# ----------------------------------------------------------------------------------------
# The heat map
# ----------------------------------------------------------------------------------------

def heat_map(result, *, color: bool) -> list[str]:
    """The porkchop as text lines: one row per launch date, one column per trip time; each
    cell its band's digit (the digits' edges are the contour lines), colour behind it on a
    terminal, ◆ on the least J, · where no transfer converged; the legend under it."""
    best = result.best()
    if best is None:
        return ["no transfer converged anywhere on the grid"]
    J_min = float(result.J[best])
    width = 2 if color else 1
    lines = _axis(result.T_days, width)
    for i, launch in enumerate(result.launches):
        cells = []
        for j in range(len(result.T_days)):
            band = band_of(float(result.J[i, j]), J_min)
            mark = "◆" if (i, j) == best else ("·" if band is None else str(band))
            if color and band is not None:
                cells.append(f"\x1b[48;5;{PALETTE[band]}m\x1b[30m{mark:<{width}}\x1b[0m")
            else:
                cells.append(f"{mark:<{width}}")
        lines.append(f"{launch}  " + "".join(cells))
    return lines + _legend(J_min)


def _axis(T_days, width: int) -> list[str]:
    """Trip-time labels over the columns (every column that has room for its label)."""
    label_row = [" "] * (len(T_days) * width + 8)
    last = -10
    for j, T in enumerate(T_days):
        text = f"{T:g}"
        start = j * width
        if start - last >= len(text) + 1:
            label_row[start:start + len(text)] = text
            last = start + len(text) - 1
    return ["launch      trip time [days] →", " " * 12 + "".join(label_row).rstrip()]


def _legend(J_min: float) -> list[str]:
    parts = [f"◆ least J = {J_min:.4g} m²/s³"]
    low = 0.0
    for i, level in enumerate(BANDS):
        parts.append(f"{i}: ≤{level:g}× ({level * J_min:.3g})")
        low = level
    parts.append(f"{len(BANDS)}: >{low:g}×")
    parts.append("·: no converged transfer")
    return ["", "bands of J / J_min (their edges are the contour lines): " + ", ".join(parts)]


# ----------------------------------------------------------------------------------------
# transfer --launch DATE
# ----------------------------------------------------------------------------------------

def validate_dated_transfer(args) -> dict:
    """``transfer``'s options with ``--launch``: one launch date, dated bodies; every
    option checked before any solve."""
    from .options import ranged
    from .transfer import parse_days

    if args.phase_deg is not None:
        raise UsageError("--phase-deg has no meaning with --launch: the date fixes the phase")
    if getattr(args, "toml", False):
        raise UsageError("--toml fits circular-orbit transfers; with --launch use --json or "
                         "--csv (or lowthrust porkchop for a grid)")
    launches = parse_launches(args.launch)
    if len(launches) != 1:
        raise UsageError("--launch takes one date here; for several use lowthrust porkchop")
    origin = check_body("--from", args.origin)
    target = check_body("--to", args.target)
    if origin == target:
        raise UsageError("--to is the departure body")
    kind = str(args.kind).strip().casefold()
    thrust = str(args.thrust).strip().casefold()
    if kind not in ("rendezvous", "flyby"):
        raise UsageError(f"--kind must be rendezvous or flyby, got {args.kind!r}")
    if thrust not in ("variable", "constant"):
        raise UsageError(f"--thrust must be variable or constant, got {args.thrust!r}")
    return {"origin": origin, "target": target, "launch": launches[0],
            "days": parse_days(args.days), "kind": kind, "thrust": thrust,
            "c3": parse_c3(args.c3),
            "alpha_w": ranged("--alpha-w", args.alpha_w, SPECIFIC_MASS_KG_PER_KW),
            "d": ranged("--d", args.d, EFFICIENCY_PARAMETER_KM_S)}


_DATED_KEYS = ("T_days", "arrival", "J", "T_powered_days", "v_inf_km_s", "revolutions",
               "transfer_angle_deg", "C_km_s", "mu_w", "miss_km", "miss_m_s", "converged",
               "reason")


def dated_transfer_rows(args, progress=None) -> tuple[dict, list[dict]]:
    """The solved rows of ``transfer --launch`` (one per trip time) and the header."""
    from lowthrust_tui.engine.dated import dated_transfer
    from lowthrust_tui.engine.ephemeris import body_state

    v = validate_dated_transfer(args)
    for T in (0.0, max(v["days"])):          # dates outside the ephemeris: refused first
        for body in (v["origin"], v["target"]):
            body_state(body, v["launch"] + T)
    rows = []
    for i, T in enumerate(v["days"]):
        res = dated_transfer(v["origin"], v["target"], v["launch"], T, c3=v["c3"],
                             kind=v["kind"], thrust=v["thrust"], alpha_w=v["alpha_w"],
                             d=v["d"])
        rows.append({k: getattr(res, k) for k in _DATED_KEYS})
        if progress is not None:
            progress(i + 1, len(v["days"]))
    from lowthrust_tui.engine.epochs import iso_date

    head = {"origin": v["origin"], "target": v["target"], "kind": v["kind"],
            "thrust": v["thrust"], "launch": iso_date(v["launch"]), "c3_km2_s2": v["c3"]}
    return head, rows


def print_dated_rows(head: dict, rows: list[dict]) -> None:
    from lowthrust_tui.quantities import format_value

    def fmt(value, spec=".5g"):
        return format_value(value, spec, missing="-")

    print(f"{head['kind']} {head['origin']} -> {head['target']}, launch {head['launch']}, "
          f"C3 = {head['c3_km2_s2']:g} km²/s², {head['thrust']} thrust (dated 3D, ecliptic "
          "J2000)")
    print(f"{'T d':>7} {'arrival':>10} {'J m2/s3':>10} {'T_HP d':>7} {'Vinf km/s':>9} "
          f"{'revs':>4} {'angle°':>7} {'miss km':>8} {'miss m/s':>8}")
    for row in rows:
        line = (f"{row['T_days']:7.1f} {row['arrival']:>10} {fmt(row['J']):>10} "
                f"{fmt(row['T_powered_days'], '.1f'):>7} {fmt(row['v_inf_km_s'], '.3f'):>9} "
                f"{row['revolutions']:>4} {fmt(row['transfer_angle_deg'], '.1f'):>7} "
                f"{fmt(row['miss_km'], '.3g'):>8} {fmt(row['miss_m_s'], '.3g'):>8}")
        if not row["converged"]:
            line += f"  not converged: {row['reason']}"
        print(line)


def run_dated_transfer(args) -> int:
    """``lowthrust transfer ... --launch DATE``: exit code (2 for bad input)."""
    import json
    import sys

    from lowthrust_tui.quantities import csv_rows_text, json_safe

    from .transfer import _progress_for

    progress = _progress_for(args)  # on by default on a terminal, as the circular transfers
    try:
        head, rows = dated_transfer_rows(args, progress)
    except (LowThrustError, ValueError, NotImplementedError) as exc:
        print(f"lowthrust transfer: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(json_safe({**head, "points": rows}), allow_nan=False))
    elif args.csv:
        print(csv_rows_text(rows), end="")
    else:
        print_dated_rows(head, rows)
    return 0
