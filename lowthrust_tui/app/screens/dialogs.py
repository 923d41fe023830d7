"""Small modal dialogs: a path prompt and the unsaved-changes question."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.screen import ModalScreen
from textual.widgets import Button, Input, Label

from lowthrust_tui.app.widgets.editing import OrderedInput


class PathDialog(ModalScreen[str | None]):
    """Ask for a file path; dismisses with the path, or None on cancel."""

    BINDINGS = [Binding("escape", "cancel", "Cancel", id="dialog-cancel")]

    def __init__(self, title: str, value: str = "", action: str = "OK") -> None:
        super().__init__()
        self.title_text = title
        self.value = value
        self.action_label = action

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            yield Label(self.title_text, classes="dialog-title")
            yield OrderedInput(self.value, id="path-input", placeholder="path/to/mission.toml")
            with Horizontal(classes="dialog-buttons"):
                yield Button(self.action_label, variant="primary", id="path-ok")
                yield Button("Cancel", id="path-cancel")

    def on_input_submitted(self, event: Input.Submitted) -> None:
        event.stop()
        self._finish()

    def on_button_pressed(self, event: Button.Pressed) -> None:
        event.stop()
        if event.button.id == "path-ok":
            self._finish()
        else:
            self.dismiss(None)

    def _finish(self) -> None:
        text = self.query_one("#path-input", Input).value.strip()
        self.dismiss(text or None)

    def action_cancel(self) -> None:
        self.dismiss(None)


class UnsavedDialog(ModalScreen[str]):
    """Unsaved edits: dismisses with "save", "discard" or "cancel"."""

    BINDINGS = [Binding("escape", "choose('cancel')", "Cancel", id="dialog-cancel")]

    def __init__(self, doing: str) -> None:
        super().__init__()
        self.doing = doing

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            yield Label(f"The mission has unsaved edits. Save them before {self.doing}?",
                        classes="dialog-title")
            with Horizontal(classes="dialog-buttons"):
                yield Button("Save", variant="primary", id="unsaved-save")
                yield Button("Discard", variant="error", id="unsaved-discard")
                yield Button("Cancel", id="unsaved-cancel")

    def on_mount(self) -> None:
        self.query_one("#unsaved-save", Button).focus()

    def on_button_pressed(self, event: Button.Pressed) -> None:
        event.stop()
        self.dismiss(event.button.id.removeprefix("unsaved-"))

    def action_choose(self, choice: str) -> None:
        self.dismiss(choice)
