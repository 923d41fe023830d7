"""Plots view (filled in below the main screen's work)."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.screen import Screen
from textual.widgets import Footer, Header, Static


class PlotsScreen(Screen):
    HELP = "## Plots\n"

    def compose(self) -> ComposeResult:
        yield Header()
        yield Static("Plots: coming")
        yield Footer()
