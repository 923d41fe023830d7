"""Planet constants for the trajectory calculations (Section IV; one table, sources named).

The values live in ``data/planets.csv`` (gravitational parameters from JPL DE440, equatorial
radii from IAU WGCCRE 2015, mean distances from JPL's J2000 elements); the file header names
every source. The handbook (1968) used the constants of its time: see ``docs/trajectories.md``
for what reproduces its tables (for example Table IV-4 needs an Earth surface circular speed of
7.9096 km/s, 0.05 % above the modern 7.9054 km/s).
"""

from __future__ import annotations

import csv
import functools
import io
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from importlib import resources

__all__ = ["PLANETS", "Planet", "get_planet", "planet_mu_radius"]


@dataclass(frozen=True)
class Planet:
    """One body of the table.

    Attributes
    ----------
    name : str
    mu : float
        Gravitational parameter used for planetocentric motion [km^3/s^2].
    radius : float
        Equatorial radius [km].
    distance_au : float
        Mean heliocentric distance (semi-major axis) [AU]; 0 for the Sun.
    mass_ratio : float
        Planet-system / Sun mass ratio (the Breakwell-Rauch perturbation parameter) [-].
    system_mu : float
        Gravitational parameter of the planet with its satellites [km^3/s^2].
    source : str
        Where ``mu`` comes from.
    """

    name: str
    mu: float
    radius: float
    distance_au: float
    mass_ratio: float
    system_mu: float
    source: str

    @property
    def surface_gravity(self) -> float:
        """mu / radius^2 [km/s^2]."""
        return self.mu / self.radius**2

    @property
    def surface_circular_speed(self) -> float:
        """sqrt(mu / radius) [km/s]."""
        return (self.mu / self.radius) ** 0.5


class _CaseInsensitive(Mapping):
    """Read-only mapping with case-insensitive string keys (keys keep their spelling)."""

    def __init__(self, items: dict[str, Planet]):
        self._items = dict(items)
        self._folded = {key.casefold(): key for key in items}

    def __getitem__(self, key: str) -> Planet:
        return self._items[self._folded[str(key).strip().casefold()]]

    def __iter__(self) -> Iterator[str]:
        return iter(self._items)

    def __len__(self) -> int:
        return len(self._items)

    def __contains__(self, key: object) -> bool:
        return isinstance(key, str) and key.strip().casefold() in self._folded

    def __repr__(self) -> str:
        return f"PLANETS({', '.join(self._items)})"


@functools.cache
def _load() -> _CaseInsensitive:
    text = resources.files("lowthrust_tui.engine").joinpath("data/planets.csv").read_text("utf-8")
    rows = csv.DictReader(line for line in io.StringIO(text) if not line.startswith("#"))
    sun_mu = None
    raw = []
    for row in rows:
        raw.append(row)
        if row["name"] == "Sun":
            sun_mu = float(row["mu"])
    planets = {}
    for row in raw:
        planets[row["name"]] = Planet(
            name=row["name"],
            mu=float(row["mu"]),
            radius=float(row["radius"]),
            distance_au=float(row["distance_au"]),
            mass_ratio=float(row["system_mu"]) / sun_mu,
            system_mu=float(row["system_mu"]),
            source=row["mu_source"],
        )
    return _CaseInsensitive(planets)


#: name -> :class:`Planet` (Sun, Mercury ... Pluto); lookups are case-insensitive.
PLANETS = _load()


def get_planet(name: str) -> Planet:
    """The :class:`Planet` called ``name`` (case-insensitive); ValueError if unknown.

    >>> get_planet("earth").radius
    6378.1366
    """
    if isinstance(name, Planet):
        return name
    try:
        return PLANETS[name]
    except KeyError:
        raise ValueError(f"unknown planet {name!r}; choose one of {', '.join(PLANETS)}") from None


def planet_mu_radius(planet) -> tuple[float, float]:
    """(mu_p [km^3/s^2], radius [km]) of a planet name, a :class:`Planet` or a (mu_p, radius) pair.

    >>> planet_mu_radius((398600.0, 6378.0))
    (398600.0, 6378.0)
    >>> round(planet_mu_radius("Mars")[1], 2)
    3396.19
    """
    if isinstance(planet, str | Planet):
        body = get_planet(planet)
        return body.mu, body.radius
    try:
        mu, radius = planet
    except (TypeError, ValueError):
        raise ValueError(
            f"planet must be a name or a (mu_p, radius) pair, got {planet!r}"
        ) from None
    return float(mu), float(radius)
