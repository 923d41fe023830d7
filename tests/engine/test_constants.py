"""The engine's physical constants and canonical units, defined once (engine/constants.py)."""

import math
import re
from pathlib import Path

import pytest

import lowthrust_tui.engine as engine
from lowthrust_tui.engine import constants as k
from lowthrust_tui.engine.planets import get_planet

ENGINE = Path(engine.__file__).parent


def test_the_sun_of_the_planet_table_is_the_constant():
    """DE440's GM_sun as the planet table carries it (more digits) and as the solvers use it."""
    assert get_planet("sun").mu == pytest.approx(k.MU_SUN_KM3_S2, rel=1e-11)


def test_canonical_units_from_first_principles():
    # a circular orbit of 1 AU has period 2π TU: one sidereal-ish year (μ_sun alone)
    assert 2 * math.pi * k.TU_DAYS == pytest.approx(365.2568983, rel=1e-4)
    # Earth's circular speed 29.78 km/s; speed = distance / time
    assert k.VU_KM_S == pytest.approx(k.DU_KM / k.TU_S, rel=1e-14)
    assert k.VU_M_S == pytest.approx(1e3 * k.VU_KM_S, rel=1e-15)
    # acceleration = speed / time, J = acceleration² × time
    assert k.AU_M_S2 == pytest.approx(k.VU_M_S / k.TU_S, rel=1e-14)
    assert k.JU_M2_S3 == pytest.approx(k.AU_M_S2**2 * k.TU_S, rel=1e-15)
    assert k.JT_TO_KM2_S2 == 0.0864 and k.GAMMA2_PER_ALPHA_J == 1 / 2000


def test_no_engine_module_writes_a_constant_out_again():
    """AU, GM_sun, the day in seconds and g0 appear as numbers only in constants.py."""
    pattern = re.compile(r"149[_,]?597[_,]?870|1\.327124|1\.3271244|(?<![\d.])86[_]?400(?![\d])"
                         r"|9\.80665|0\.0864(?!\d)")
    offenders = []
    for path in ENGINE.rglob("*.py"):
        if path.name == "constants.py":
            continue
        for number, line in enumerate(path.read_text().splitlines(), 1):
            code = line.split("#")[0]
            if pattern.search(code) and not _in_docstring(path, number):
                offenders.append(f"{path.relative_to(ENGINE)}:{number}: {line.strip()}")
    assert not offenders, "\n".join(offenders)


def test_the_miss_of_a_hit_and_the_year_are_defined_once():
    """MISS_KM_PER_AU and MISS_M_S were defined in four solvers, the year of 365.25 days in
    solar_power and written out in the transfer-sweep calculator."""
    assignment = re.compile(r"^\s*(MISS_KM_PER_AU|MISS_M_S|DAYS_PER_YEAR)\s*[:=]")
    year = re.compile(r"(?<![\d.])365\.25(?!\d)")
    offenders = []
    for path in ENGINE.parent.rglob("*.py"):
        if path.name == "constants.py" and path.parent == ENGINE:
            continue
        for number, line in enumerate(path.read_text().splitlines(), 1):
            code = line.split("#")[0]
            if (assignment.search(code) or year.search(code)) \
                    and not _in_docstring(path, number):
                offenders.append(f"{path.relative_to(ENGINE.parent)}:{number}: {line.strip()}")
    assert not offenders, "\n".join(offenders)
    assert (k.MISS_KM_PER_AU, k.MISS_M_S, k.DAYS_PER_YEAR) == (1000.0, 1.0, 365.25)
    assert engine.DAYS_PER_YEAR is k.DAYS_PER_YEAR


def _in_docstring(path: Path, number: int) -> bool:
    """True when line ``number`` of ``path`` lies inside a string literal (a docstring)."""
    import ast

    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str) \
                and node.lineno <= number <= node.end_lineno:
            return True
    return False


def test_constants_are_engine_names():
    assert engine.AU_KM is k.AU_KM and engine.TU_DAYS is k.TU_DAYS
