"""The calculators hub (F8): the registry's calculators in a list; Enter or the digit opens
one over this screen, Esc comes back.

When the screen is too low for every calculator with its description (80x24), the list
shows the titles only and the highlighted one's description sits in a panel below it."""

from __future__ import annotations

from rich.markup import escape
from textual.app import ComposeResult
from textual.binding import Binding
from textual.screen import Screen
from textual.widgets import OptionList, Static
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
    CalculatorsScreen.-compact #calc-menu { height: auto; max-height: 1fr; }
    CalculatorsScreen #calc-detail {
        display: none; height: auto; border: round $primary-muted; padding: 0 1;
        color: $text-muted;
    }
    CalculatorsScreen.-compact #calc-detail { display: block; }
    """
    #: below this height the list shows titles only, with the description panel
    COMPACT_BELOW = 36

    _compact: bool | None = None

    def compose(self) -> ComposeResult:
        yield Header()
        menu = OptionList(id="calc-menu")
        menu.border_title = "Calculators"
        yield menu
        yield Static("", id="calc-detail")
        yield QuietFooter()

    def _options(self, compact: bool) -> list:
        options: list = []
        for i, entry in enumerate(CALCULATORS):
            if compact:
                options.append(Option(f"[b]{i + 1}[/b]  {escape(entry.title)}", id=entry.name))
                continue
            if options:
                options.append(None)  # a separator line
            text = f"[b]{i + 1}  {escape(entry.title)}[/b]\n{escape(entry.description)}"
            options.append(Option(text, id=entry.name))
        return options

    def _fit(self) -> None:
        """Titles only (and the panel) when the full list would not fit the height."""
        compact = self.size.height < self.COMPACT_BELOW
        if compact == self._compact:
            return
        self._compact = compact
        self.set_class(compact, "-compact")
        menu = self.query_one("#calc-menu", OptionList)
        highlighted = menu.highlighted_option.id if menu.highlighted_option else None
        menu.set_options(self._options(compact))
        menu.highlighted = next((i for i, o in enumerate(menu.options)
                                 if o.id == highlighted), 0)

    def on_mount(self) -> None:  # the header keeps the file's name and ● (no sub-title)
        self._fit()

    def on_resize(self) -> None:
        self._fit()

    def on_option_list_option_highlighted(self, event) -> None:
        entry = next((e for e in CALCULATORS if e.name == event.option.id), None)
        if entry is not None:
            self.query_one("#calc-detail", Static).update(
                f"[b]{escape(entry.title)}[/b]: {escape(entry.description)}")

    def on_option_list_option_selected(self, event) -> None:
        event.stop()
        index = next(i for i, e in enumerate(CALCULATORS) if e.name == event.option.id)
        self.action_open_calculator(index)

    def action_open_calculator(self, index: int) -> None:
        self.app.push_screen(CALCULATORS[index].load()())
