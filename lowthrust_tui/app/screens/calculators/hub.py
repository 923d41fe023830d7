"""The calculators hub (F8): the registry's calculators in a list; Enter or the digit opens
one over this screen, Esc comes back."""

from __future__ import annotations

from rich.markup import escape
from textual.app import ComposeResult
from textual.binding import Binding
from textual.screen import Screen
from textual.widgets import OptionList
from textual.widgets.option_list import Option

from lowthrust_tui.app.widgets.footer import QuietFooter
from lowthrust_tui.app.widgets.header import Header

from . import CALCULATORS

__all__ = ["CalculatorsScreen"]


class CalculatorsScreen(Screen):
    """The calculators in a list; Enter (or its digit) opens one over this screen."""

    AUTO_FOCUS = "#calc-menu"
    BINDINGS = [
        *(Binding(str(i + 1), f"open_calculator({i})", f"Calculator {i + 1}", show=False,
                  id=f"calc-open-{i + 1}") for i in range(min(len(CALCULATORS), 9))),
    ]
    HELP = ("# Calculators\n\nThe trajectory models of the handbook and its two supporting "
            "reports, each with its inputs on the left and live results (and a plot) on the "
            "right. Enter or the digit opens one; Esc comes back here.")
    DEFAULT_CSS = """
    CalculatorsScreen #calc-menu { height: 1fr; border: round $primary-muted; }
    """

    def compose(self) -> ComposeResult:
        yield Header()
        options: list = []
        for i, entry in enumerate(CALCULATORS):
            if options:
                options.append(None)  # a separator line
            text = f"[b]{i + 1}  {escape(entry.title)}[/b]\n{escape(entry.description)}"
            options.append(Option(text, id=entry.name))
        menu = OptionList(*options, id="calc-menu")
        menu.border_title = "Calculators"
        yield menu
        yield QuietFooter()

    def on_mount(self) -> None:
        self.sub_title = "Calculators"

    def on_option_list_option_selected(self, event) -> None:
        event.stop()
        self.action_open_calculator(event.option_index)

    def action_open_calculator(self, index: int) -> None:
        self.app.push_screen(CALCULATORS[index].load()())
