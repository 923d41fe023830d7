"""The live results panel: trajectory block and one column per system variation.

Every number sits in a Static with id ``result-<variation>-<quantity>`` (quantity names as
in ``lowthrust solve --json``), formatted with the analysis's ``QUANTITIES`` formats.
"""

from __future__ import annotations

from typing import Any

from textual.app import ComposeResult
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.markup import escape
from textual.widgets import Label, Static

from lowthrust_tui.app import bridge


class ResultsPanel(VerticalScroll, can_focus=False):
    """Shows a report dict; keeps the last one and marks it stale on request."""

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.table = bridge.quantities()
        self.trajectory_keys = bridge.trajectory_keys(self.table)
        self.variation_keys = bridge.variation_keys(self.table)

    def compose(self) -> ComposeResult:
        yield Label("Results", id="results-status", classes="results-title")
        with Vertical(id="trajectory-block"):
            for key in self.trajectory_keys:
                symbol, label, unit, _ = bridge.quantity("trajectory", key, self.table)
                with Horizontal(classes=f"result-row row-trajectory-{key}"):
                    yield Label(symbol, classes="result-symbol")
                    yield Static("—", id=f"result-trajectory-{key}", classes="result-value")
                    yield Label(unit, classes="result-unit")
                    yield Label(label, classes="result-label", markup=False)
        yield Static("", id="result-trajectory-profile", classes="result-note")
        with Horizontal(id="variations"):
            with Vertical(classes="variation-labels"):
                yield Label("", classes="variation-head")
                for key in self.variation_keys:
                    symbol, label, unit, _ = bridge.quantity("A", key, self.table)
                    text = f"{symbol} [dim]{unit}[/]" if unit else symbol
                    cell = Label(text, classes=f"result-symbol q-{key}")
                    cell.tooltip = label
                    yield cell
            for variation in bridge.VARIATIONS:
                with Vertical(classes="variation", id=f"variation-{variation}"):
                    head = Label(variation, classes="variation-head",
                                 id=f"result-{variation}-head")
                    head.tooltip = bridge.VARIATION_TITLES[variation]
                    yield head
                    for key in self.variation_keys:
                        yield Static("—", id=f"result-{variation}-{key}",
                                     classes=f"result-value q-{key}")
        yield Static("", id="results-reasons", classes="result-note")
        yield Static("", id="results-warnings", classes="result-note")

    def on_mount(self) -> None:
        for variation in bridge.VARIATIONS[1:]:
            self.query_one(f"#variation-{variation}").display = False

    def show(self, report: dict[str, Any] | None, stale: bool, why: str = "") -> None:
        """Display ``report`` (None: nothing yet); ``stale`` greys it and says why."""
        status = self.query_one("#results-status", Label)
        self.set_class(stale, "-stale")
        if stale:
            status.update("Results [b]STALE[/]: " + escape(why or "an input is invalid"))
        else:
            status.update("Results")
        if report is None:
            return
        trajectory = report.get("trajectory", {})
        for key in self.trajectory_keys:
            fmt = bridge.quantity("trajectory", key, self.table)[3]
            self.query_one(f"#result-trajectory-{key}", Static).update(
                bridge.format_number(trajectory.get(key), fmt))
            row = self.query_one(f".row-trajectory-{key}")
            row.display = key in trajectory
        profile = trajectory.get("profile", "")
        self.query_one("#result-trajectory-profile", Static).update(
            f"profile: {profile}" if profile else "")
        present = set()
        reasons = []
        for variation in bridge.VARIATIONS:
            block = report.get(variation)
            column = self.query_one(f"#variation-{variation}")
            column.display = bool(block)
            if not block:
                continue
            feasible = bool(block.get("feasible", True))
            head = self.query_one(f"#result-{variation}-head", Label)
            head.update(variation if feasible else f"{variation} ✗")
            head.set_class(not feasible, "-infeasible")
            reason = block.get("reason", "")
            if not feasible:
                reasons.append(f"[b]{variation}[/] infeasible: {escape(reason)}")
            for key in self.variation_keys:
                cell = self.query_one(f"#result-{variation}-{key}", Static)
                if key in block:
                    present.add(key)
                fmt = bridge.quantity(variation, key, self.table)[3]
                cell.update(bridge.format_number(block.get(key), fmt))
                cell.tooltip = reason if not feasible else None
        for key in self.variation_keys:
            for widget in self.query(f".q-{key}"):
                widget.display = key in present
        self.query_one("#results-reasons", Static).update("\n".join(reasons))
        warnings = report.get("warnings", [])
        self.query_one("#results-warnings", Static).update(
            "\n".join(f"[b]⚠[/] {escape(w)}" for w in warnings))
