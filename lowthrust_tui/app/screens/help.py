"""F1 help: the current screen described in handbook terms, generated from the schema."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import Screen
from textual.widgets import Header, Markdown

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


class HelpScreen(Screen):
    """Help for the screen it was opened from, then the inputs and results."""

    BINDINGS = [Binding("escape,f1,q", "close", "Close help", id="help-close")]

    def __init__(self, screen_help: str = "") -> None:
        super().__init__()
        self.screen_help = screen_help

    def compose(self) -> ComposeResult:
        yield Header()
        with VerticalScroll(id="help-body"):
            yield Markdown("\n\n".join(
                part for part in (self.screen_help, results_markdown(), inputs_markdown())
                if part))
        yield QuietFooter()

    def action_close(self) -> None:
        self.dismiss()
