"""The app's main views, one registry line each.

A view is a :class:`~textual.screen.Screen` subclass in a module of this package. To add one
(tables, calculators...), write ``screens/NAME.py`` and add a :class:`ScreenEntry` line below:
the app gives it a key, a footer entry, a command-palette command and a mode of its own.
A screen may define ``HELP`` (Markdown) for the F1 help screen. Modules are imported only
when the view is first shown, so an entry costs nothing at start-up.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import import_module


@dataclass(frozen=True)
class ScreenEntry:
    """One main view: mode name, key(s) to show it, title, ``module:Class`` to build it."""

    name: str
    key: str
    title: str
    target: str
    description: str = ""

    def load(self):
        """The screen class (imported on first use)."""
        module, _, cls = self.target.partition(":")
        return getattr(import_module(module), cls)


SCREENS: tuple[ScreenEntry, ...] = (
    ScreenEntry("sizing", "f5", "Sizing", "lowthrust_tui.app.screens.sizing:SizingScreen",
                "Mission forms with live sizing results"),
    ScreenEntry("plots", "f6", "Plots", "lowthrust_tui.app.screens.plots:PlotsScreen",
                "μ_L, μ_w and optimum C against α_w and against mission duration"),
    ScreenEntry("tables", "f7", "Tables", "lowthrust_tui.app.screens.tables:TablesScreen",
                "Tables IV-1, IV-3, IV-4, III-1, III-3 and the planets; Enter uses a row"),
    ScreenEntry("calculators", "f8", "Calculators",
                "lowthrust_tui.app.screens.calculators:CalculatorsScreen",
                "Spirals, orbit transfer, hyperbolic offsets, approach, escape, capture"),
    ScreenEntry("sensitivity", "f10", "Sensitivity",
                "lowthrust_tui.app.screens.sensitivity:SensitivityScreen",
                "Any input swept against C, μ_w, μ_L and the masses (lowthrust sweep)"),
)
