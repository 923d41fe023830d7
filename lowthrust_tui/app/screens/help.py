"""F1 help: the current screen described in handbook terms, generated from the schema."""

from __future__ import annotations

import functools

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import Screen
from textual.widgets import Header, Markdown, Static

from lowthrust_tui import quantities, schema
from lowthrust_tui.app.widgets.footer import QuietFooter


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def inputs_markdown() -> str:
    """Every input: symbol, name, unit, allowed values, meaning, reference."""
    lines = ["## Inputs", ""]
    for section in schema.SECTIONS:
        lines += [f"### {schema.SECTION_TITLES.get(section, section)}", "",
                  "| symbol | name | unit | allowed | meaning | ref. |",
                  "|---|---|---|---|---|---|"]
        for f in schema.section_fields(section):
            need = " (required)" if f.required else "" if f.default is not None else \
                " (optional)"
            lines.append("| " + " | ".join(_cell(x) for x in (
                f.symbol, f.label + need, f.unit, f.range_text(), f.help, f.reference)) + " |")
        lines.append("")
    return "\n".join(lines)


def results_markdown() -> str:
    """Every result quantity: symbol, unit, meaning and equation (the result schema's)."""
    return quantities.results_markdown()


#: column widths of the help tables (characters); "meaning" takes what is left
WIDTHS = {"symbol": 7, "name": 26, "quantity": 30, "unit": 10, "allowed": 18, "ref.": 12}


def _table(title: str, header: tuple[str, ...], rows: list[tuple[str, ...]]):
    from rich.table import Table
    from rich.text import Text

    table = Table(title=title, title_justify="left", title_style="bold", expand=True,
                  show_lines=False, header_style="bold", pad_edge=False)
    for name in header:  # fixed widths, the meaning takes the rest
        width = WIDTHS.get(name)
        table.add_column(name, overflow="fold", width=width, ratio=None if width else 1)
    for row in rows:
        table.add_row(*(Text(str(cell)) for cell in row))  # text, not markup
    return table


@functools.cache
def tables_renderable():
    """The results and inputs as Rich tables, built once (the same content as
    :func:`results_markdown` and :func:`inputs_markdown`; a Markdown table is a widget per
    cell, far too slow to build for ~60 rows)."""
    from rich.console import Group
    from rich.text import Text

    results = [(q.symbol, f"{q.label} ({q.key})", q.unit, q.meaning) for q in (
        *(quantities.quantity("trajectory", k) for k in quantities.trajectory_keys()),
        *(quantities.quantity("A", k) for k in quantities.variation_keys()))]
    parts = [_table("Results", ("symbol", "quantity", "unit", "meaning"), results),
             Text("Variations: " + "; ".join(quantities.VARIATION_TITLES.values()) + ".\n"
                  "Infeasible cases show their reason in place of the numbers.\n")]
    for section in schema.SECTIONS:
        rows = []
        for f in schema.section_fields(section):
            need = " (required)" if f.required else "" if f.default is not None else \
                " (optional)"
            rows.append((f.symbol, f.label + need, f.unit, f.range_text(), f.help,
                         f.reference))
        parts.append(_table(f"Inputs: {schema.SECTION_TITLES.get(section, section)}",
                            ("symbol", "name", "unit", "allowed", "meaning", "ref."), rows))
        parts.append("")
    return Group(*parts)


class HelpScreen(Screen):
    """Help for the screen it was opened from, then the results and inputs."""

    BINDINGS = [Binding("escape,f1,q", "close", "Close help", id="help-close")]

    def __init__(self, screen_help: str = "") -> None:
        super().__init__()
        self.screen_help = screen_help

    def compose(self) -> ComposeResult:
        yield Header()
        with VerticalScroll(id="help-body"):
            if self.screen_help:
                yield Markdown(self.screen_help)
            yield Static(tables_renderable(), id="help-tables")
        yield QuietFooter()

    def action_close(self) -> None:
        self.dismiss()
