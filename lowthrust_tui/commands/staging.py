"""``lowthrust staging``: mixed high- and low-thrust staging (handbook Section V, Eqs. 27-29).

Reads a small TOML file: the high-thrust departure stage (and capture stage, if any) and the
electric stage's net mass fraction mu_H tabulated against the hyperbolic excess speeds
(V_D, V_C) the high-thrust stages provide, and prints the (V_D, V_C) that maximise the
overall net fraction mu_L = mu_D mu_H mu_C. See ``examples/staging-example.toml``.
"""

from __future__ import annotations

import argparse
import json
import sys
import tomllib

import numpy as np

from lowthrust_tui.engine import PLANETS, optimum_mixed_staging
from lowthrust_tui.errors import FileError, LowThrustError
from lowthrust_tui.quantities import json_safe

PROG = "lowthrust staging"
_STAGE_KEYS = ("isp_s", "inert_fraction", "planet", "parking_radius")


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register the ``staging`` subcommand on an argparse ``subparsers`` object."""
    p = subparsers.add_parser(
        "staging",
        help="optimum hyperbolic speeds for mixed high/low-thrust staging (Sec. V Eqs. 27-29)",
        description="Maximise mu_L = mu_D(V_D) mu_H(V_D, V_C) mu_C(V_C) over a mu_H table.",
    )
    p.add_argument("file", help="staging TOML file (see examples/staging-example.toml)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(handler=run)
    return p


def _stage(data: dict, section: str, source: str) -> dict:
    stage = data.get(section)
    if not isinstance(stage, dict):
        raise FileError(source, message=f"missing section [{section}]")
    unknown = set(stage) - set(_STAGE_KEYS)
    if unknown:
        raise FileError(source, message=f"unknown key {section}.{sorted(unknown)[0]}; "
                               f"allowed: {', '.join(_STAGE_KEYS)}")
    try:
        planet = PLANETS[str(stage["planet"])]
        isp, delta, r_p = (float(stage[k]) for k in ("isp_s", "inert_fraction",
                                                     "parking_radius"))
    except KeyError as exc:
        raise FileError(source, message=f"{section}: missing or unknown {exc}") from None
    except (TypeError, ValueError):
        raise FileError(source, message=f"{section}: numbers expected") from None
    if not (isp > 0 and 0 <= delta < 1 and r_p >= 1):
        raise FileError(source, message=f"{section}: need isp_s > 0, 0 <= inert_fraction < 1, "
                               "parking_radius >= 1 (planet radii)")
    return {"isp_s": isp, "inert_fraction": delta, "r_parking_km": r_p * planet.radius,
            "mu_km3_s2": planet.mu}


def load_staging(path: str) -> dict:
    """The staging problem from a file, validated; a ``FileError`` if it is unusable."""
    try:
        with open(path, "rb") as handle:
            data = tomllib.load(handle)
    except OSError as exc:
        raise FileError(path, message=f"{exc.strerror}") from None
    except tomllib.TOMLDecodeError as exc:
        raise FileError(path, message=f"not valid TOML: {exc}") from None
    except UnicodeDecodeError as exc:
        raise FileError(path, message=f"not UTF-8 text ({exc.reason} at byte {exc.start})") \
            from None
    electric = data.get("electric")
    if not isinstance(electric, dict):
        raise FileError(path, message="missing section [electric]")
    try:
        v_d = np.asarray(electric["V_D_km_s"], dtype=float)
        v_c = np.asarray(electric.get("V_C_km_s", [0.0]), dtype=float)
        mu_h = np.asarray(electric["mu_H"], dtype=float).reshape(v_d.size, v_c.size)
    except KeyError as exc:
        raise FileError(path, message=f"electric: missing {exc}") from None
    except (TypeError, ValueError):
        raise FileError(path, message="electric: mu_H must be a table of numbers, one row per "
                               "V_D_km_s value and one column per V_C_km_s value") from None
    for name, speeds in (("V_D_km_s", v_d), ("V_C_km_s", v_c)):
        if not np.all(np.isfinite(speeds) & (speeds >= 0) & (speeds <= 1000)):
            raise FileError(path, message=f"electric: {name} values must lie in "
                                   "0 <= V <= 1000 km/s")
    if v_d.size < 2 or np.any(np.diff(v_d) <= 0) or np.any(np.diff(v_c) <= 0):
        raise FileError(path, message="electric: the speeds must increase (2+ values of V_D)")
    if np.any((mu_h <= 0) | (mu_h >= 1)):
        raise FileError(path, message="electric: mu_H values must lie in (0, 1)")
    capture = _stage(data, "capture", path) if "capture" in data else None
    if capture is None and v_c.size > 1:
        raise FileError(path, message="electric: without a [capture] section (a flyby) mu_H "
                               "takes one value per V_D_km_s; drop V_C_km_s or add [capture]")
    return {"V_D": v_d, "V_C": v_c if capture else None, "mu_H": mu_h,
            "departure": _stage(data, "departure", path), "capture": capture}


def run(args) -> int:
    """Solve the staging file of ``args.file``; 2 on a bad file."""
    try:
        problem = load_staging(args.file)
    except LowThrustError as exc:
        print(f"{PROG}: {exc}", file=sys.stderr)
        return 2
    r = optimum_mixed_staging(problem["V_D"], problem["V_C"], problem["mu_H"],
                              departure=problem["departure"], capture=problem["capture"])
    out = r.as_dict()
    if args.json:
        print(json.dumps(json_safe(out), allow_nan=False))
        return 0
    if not r.feasible:
        print(f"no optimum: {r.reason}")
        return 0
    print("Mixed high/low-thrust staging (Section V, Eqs. 27-29)")
    print(f"  V_D   departure hyperbolic excess speed  {r.V_D_km_s:10.4f} km/s")
    if problem["capture"]:
        print(f"  V_C   capture hyperbolic excess speed    {r.V_C_km_s:10.4f} km/s")
    print(f"  μD    departure stage net fraction       {r.mu_D:10.5f}")
    print(f"  μH    electric stage net fraction        {r.mu_H:10.5f}")
    if problem["capture"]:
        print(f"  μC    capture stage net fraction         {r.mu_C:10.5f}")
    print(f"  μL    overall net fraction               {r.mu_L:10.5f}")
    return 0
