"""Planet constants: the table loads, names its sources, and agrees with known derived values."""

import math

import pytest

from lowthrust_tui.engine import PLANETS
from lowthrust_tui.engine.planets import Planet, get_planet, planet_mu_radius

NAMES = ["Sun", "Mercury", "Venus", "Earth", "Mars", "Jupiter", "Saturn", "Uranus", "Neptune",
         "Pluto"]


def test_all_bodies_present_in_order():
    assert list(PLANETS) == NAMES
    for name in NAMES:
        body = PLANETS[name]
        assert isinstance(body, Planet)
        assert body.mu > 0 and body.radius > 0 and body.source


def test_lookup_is_case_insensitive():
    assert PLANETS["earth"] is PLANETS["EARTH"] is PLANETS[" Earth "]
    assert "jupiter" in PLANETS and "Vulcan" not in PLANETS


def test_unknown_planet_raises_value_error():
    with pytest.raises(ValueError, match="unknown planet"):
        get_planet("Vulcan")
    with pytest.raises(ValueError):
        planet_mu_radius(42.0)


def test_explicit_pair_and_name_are_interchangeable():
    mu, radius = planet_mu_radius("earth")
    assert planet_mu_radius((mu, radius)) == (mu, radius)
    assert planet_mu_radius(PLANETS["Earth"]) == (mu, radius)


def test_derived_quantities_match_textbook_values():
    earth = PLANETS["Earth"]
    # circular speed at the surface 7.905 km/s, surface gravity 9.798 m/s^2 (GM/R^2)
    assert earth.surface_circular_speed == pytest.approx(7.9054, abs=1e-4)
    assert earth.surface_gravity * 1000 == pytest.approx(9.798, abs=1e-3)
    # Sun/(Earth+Moon) = 328900.56 (IAU), Sun/Jupiter system = 1047.3486 (IAU 2009)
    assert 1 / earth.mass_ratio == pytest.approx(328900.56, rel=1e-6)
    assert 1 / PLANETS["Jupiter"].mass_ratio == pytest.approx(1047.3486, rel=1e-6)
    # Kepler's third law with the mean distances: Jupiter's period 11.86 years
    sun = PLANETS["Sun"]
    au = 149597870.7
    period = 2 * math.pi * math.sqrt((PLANETS["Jupiter"].distance_au * au) ** 3 / sun.mu)
    assert period / (365.25 * 86400) == pytest.approx(11.86, abs=0.01)


def test_planets_are_frozen():
    with pytest.raises(AttributeError):
        PLANETS["Mars"].mu = 1.0
