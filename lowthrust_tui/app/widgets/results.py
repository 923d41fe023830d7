"""The live results panel: trajectory block and one column per system variation.

Every number sits in a Static with id ``result-<variation>-<quantity>`` (quantity names as
in ``lowthrust solve --json``), labelled and formatted by the result schema
(:mod:`lowthrust_tui.quantities`).
"""

from __future__ import annotations

from typing import Any

from textual.app import ComposeResult
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.markup import escape
from textual.widgets import Label, Static

from lowthrust_tui.quantities import (
    VARIATION_TITLES,
    VARIATIONS,
    quantity,
    trajectory_keys,
    variation_keys,
)


class ResultsPanel(VerticalScroll, can_focus=False):
    """Shows a report dict; keeps the last one and marks it stale on request."""

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.trajectory_keys = trajectory_keys()
        self.variation_keys = variation_keys()

    def compose(self) -> ComposeResult:
        yield Label("Results", id="results-status", classes="results-title")
        with Vertical(id="trajectory-block"):
            for key in self.trajectory_keys:
                q = quantity("trajectory", key)
                with Horizontal(classes=f"result-row row-trajectory-{key}"):
                    yield Label(q.symbol, classes="result-symbol")
                    yield Static("—", id=f"result-trajectory-{key}", classes="result-value")
                    yield Label(q.unit, classes="result-unit")
                    yield Label(q.label, classes="result-label", markup=False)
        yield Static("", id="result-trajectory-profile", classes="result-note")
        with Horizontal(id="variations"):
            with Vertical(classes="variation-labels"):
                yield Label("", classes="variation-head")
                for key in self.variation_keys:
                    q = quantity("A", key)
                    text = f"{q.symbol} [dim]{q.unit}[/]" if q.unit else q.symbol
                    cell = Label(text, classes=f"result-symbol q-{key}")
                    cell.tooltip = q.label
                    yield cell
            for variation in VARIATIONS:
                with Vertical(classes="variation", id=f"variation-{variation}"):
                    head = Label(variation, classes="variation-head",
                                 id=f"result-{variation}-head")
                    head.tooltip = VARIATION_TITLES[variation]
                    yield head
                    for key in self.variation_keys:
                        yield Static("—", id=f"result-{variation}-{key}",
                                     classes=f"result-value q-{key}")
        yield Static("", id="results-reasons", classes="result-note")
        yield Static("", id="results-warnings", classes="result-note")

    def on_mount(self) -> None:
        for variation in VARIATIONS[1:]:
            self.query_one(f"#variation-{variation}").display = False
        # widget lookups once: show() runs on every keystroke
        self._by_id = {w.id: w for w in self.query("*") if w.id}
        self._rows = {key: list(self.query(f".q-{key}")) for key in self.variation_keys}
        self._trajectory_rows = {key: self.query_one(f".row-trajectory-{key}")
                                 for key in self.trajectory_keys}
        self._text: dict[str, str] = {}

    def _put(self, widget_id: str, text: str, layout: bool = True) -> Static:
        widget = self._by_id[widget_id]
        old = self._text.get(widget_id)
        if old != text:
            self._text[widget_id] = text
            # a layout (of the whole screen) only when the note's height can change
            widget.update(text, layout=layout and self._height_may_change(widget, old, text))
        return widget

    @staticmethod
    def _height_may_change(widget, old: str | None, new: str) -> bool:
        if old is None or not old or not new:
            return True
        width = widget.content_size.width
        fits = all(len(line) < width for line in (old + "\n" + new).split("\n"))
        return not fits or old.count("\n") != new.count("\n")

    @staticmethod
    def _display(widget, shown: bool) -> None:
        if widget.display != shown:
            widget.display = shown

    def _mark_sources(self, sources: dict) -> None:
        """Say where J_H came from: a computed J_H is marked "computed" (issue 9)."""
        if "J_H" not in self._trajectory_rows:
            return
        source = str(sources.get("J_H", ""))
        label = self._trajectory_rows["J_H"].query_one(".result-label", Label)
        text = quantity("trajectory", "J_H").label
        computed = source.startswith("computed")
        text = f"{text}, computed" if computed else text
        if str(label.content) != text:
            label.update(text)
        cell = self._by_id["result-trajectory-J_H"]
        cell.set_class(computed, "-computed")
        tip = source or None
        if cell.tooltip != tip:
            cell.tooltip = tip

    def show(self, report: dict[str, Any] | None, stale: bool, why: str = "") -> None:
        """Display ``report`` (None: nothing yet); ``stale`` greys it and says why."""
        self.set_class(stale, "-stale")
        if stale:
            self._put("results-status",
                      "Results [b]STALE[/]: " + escape(why or "an input is invalid"),
                      layout=False)  # a fixed two-line title
        else:
            self._put("results-status", "Results", layout=False)
        if report is None:
            return
        trajectory = report.get("trajectory", {})
        for key in self.trajectory_keys:
            self._put(f"result-trajectory-{key}",
                      quantity("trajectory", key).format(trajectory.get(key)), layout=False)
            self._display(self._trajectory_rows[key], key in trajectory)
        self._mark_sources(trajectory.get("sources") or {})
        profile = trajectory.get("profile", "")
        self._put("result-trajectory-profile", f"profile: {escape(profile)}" if profile else "")
        shown = [v for v in VARIATIONS if report.get(v)]
        width = max(42, 17 + 10 * len(shown))
        if self.styles.width is None or self.styles.width.value != width:
            self.styles.width = width
        present = set()
        reasons = []
        for variation in VARIATIONS:
            block = report.get(variation)
            column = self._by_id[f"variation-{variation}"]
            self._display(column, bool(block))
            if not block:
                continue
            feasible = bool(block.get("feasible", True))
            head = self._put(f"result-{variation}-head",
                             variation if feasible else f"{variation} ✗")
            head.set_class(not feasible, "-infeasible")
            reason = block.get("reason", "")
            if not feasible:
                reasons.append(f"[b]{variation}[/] infeasible: {escape(reason)}")
            for key in self.variation_keys:
                if key in block:
                    present.add(key)
                cell = self._put(f"result-{variation}-{key}",
                                 quantity(variation, key).format(block.get(key)), layout=False)
                tip = reason if not feasible else None
                if cell.tooltip != tip:
                    cell.tooltip = tip
        for key in self.variation_keys:
            for widget in self._rows[key]:
                self._display(widget, key in present)
        self._put("results-reasons", "\n".join(reasons))
        warnings = report.get("warnings", [])
        self._put("results-warnings", "\n".join(f"[b]⚠[/] {escape(w)}" for w in warnings))
