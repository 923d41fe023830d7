"""LowThrustApp: the spreadsheet-style sizing app.

The app owns the state: the committed field values (``values``, flat ``section.key`` ->
validated value), the cells that hold refused text (``invalid``), the last good report and
whether it is stale. Screens show that state and report what the user does. Solving runs
in an exclusive thread worker that posts :class:`Solved` / :class:`Unsolvable`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from textual import work
from textual.app import App, SystemCommand
from textual.binding import Binding
from textual.message import Message
from textual.reactive import var
from textual.screen import Screen

from lowthrust_tui import schema
from lowthrust_tui.app import bridge
from lowthrust_tui.app.screens import SCREENS
from lowthrust_tui.app.screens.dialogs import PathDialog, UnsavedDialog

#: Solves faster than this (seconds) run on every keystroke; slower ones are debounced.
FAST_SOLVE_S = 0.03
DEBOUNCE_S = 0.06


@dataclass(eq=False)
class Solved(Message):
    """A report for the mission of request ``seq``."""

    seq: int
    report: dict
    seconds: float


@dataclass(eq=False)
class Unsolvable(Message):
    """The mission of request ``seq`` can't be analysed: ``path`` names the field."""

    seq: int
    path: str
    message: str


def _screen_bindings() -> list[Binding]:
    return [Binding(e.key, f"show_screen('{e.name}')", e.title, tooltip=e.description,
                    id=f"screen-{e.name}") for e in SCREENS]


class LowThrustApp(App):
    """Size an electric-propulsion spacecraft by typing into handbook-style forms."""

    CSS_PATH = str(Path(__file__).with_name("app.tcss"))
    TITLE = "lowthrust"
    MODES = {e.name: (lambda e=e: e.load()()) for e in SCREENS}

    BINDINGS = [
        Binding("f1,ctrl+g", "help", "Help", tooltip="Describe this screen in handbook terms",
                id="help"),
        Binding("ctrl+s,f2", "save", "Save", tooltip="Save the mission file", id="save"),
        Binding("f3", "save_as", "Save as", tooltip="Save the mission under a new name",
                id="save-as", show=False),
        Binding("ctrl+o,f4", "open", "Open", tooltip="Open a mission file", id="open"),
        Binding("ctrl+r", "export", "Export", id="export",
                tooltip="Export the results as Markdown, CSV or JSON"),
        Binding("ctrl+y", "copy_results", "Copy", id="copy-results",
                tooltip="Copy the results to the clipboard (Markdown)"),
        *_screen_bindings(),
    ]

    #: bumped whenever the report, the invalid cells or the mission problem change
    revision = var(0)
    #: bumped when the committed values are replaced wholesale (a file was opened)
    generation = var(0)
    #: paths whose committed values were set from outside the form (a table row)
    cell_updates = var((), always_update=True)

    def __init__(self, mission_path: str | Path | None = None) -> None:
        super().__init__()
        self.path: Path | None = None
        #: the shipped preset shown (opened unsaved: Save asks for a name), if any
        self.preset_name: str | None = bridge.PRESET_NAME
        self.report: dict | None = None
        self.invalid: dict[str, str] = {}
        self.problem: bridge.MissionProblem | None = None
        self.last_solve_seconds = 0.0
        self._seq = 0
        self._preview: tuple[str, Any] | None = None
        self._debounce = None
        self._startup_notes: list[tuple[str, str]] = []
        mission, saved = self._initial(mission_path)
        self.values: dict[str, Any] = bridge.flatten(mission)
        self.saved_values: dict[str, Any] = dict(self.values) if saved else {}

    def _initial(self, mission_path):
        if mission_path is not None:
            path = Path(mission_path)
            if path.exists() and bridge.shipped_preset_name(path) is not None:
                # the CLI passes a preset's file path: never save over the shipped file
                mission_path = bridge.shipped_preset_name(path)
                path = Path(mission_path)
            if path.exists():
                try:
                    mission = bridge.load_mission(path)
                except bridge.FileProblem as error:
                    self._startup_notes.append(("error", f"Could not open: {error}"))
                else:
                    self.path = path
                    return mission, True
            elif (preset := bridge.preset_named(str(mission_path))) is not None:
                try:  # a preset by name: opened unsaved, so Save asks where
                    self.preset_name = preset.stem
                    return bridge.load_mission(preset), True
                except bridge.FileProblem as error:
                    self._startup_notes.append(("error", f"Could not open: {error}"))
            else:
                self.path = path
                self._startup_notes.append(
                    ("information", f"{path} does not exist yet: starting from the preset; "
                                    "Save creates it."))
                return self._preset(), False
        return self._preset(), True

    def _preset(self) -> dict:
        preset = bridge.preset_path()
        if preset is not None:
            try:
                return bridge.load_mission(preset)
            except bridge.FileProblem as error:
                self._startup_notes.append(("error", f"Preset unreadable: {error}"))
        return schema.defaults()

    # --- lifecycle ---------------------------------------------------------------------

    def on_mount(self) -> None:
        self._update_title()
        self.switch_mode("sizing")
        for severity, text in self._startup_notes:
            self.notify(text, severity=severity, timeout=10)
        # the sizing screen asks for the first solve once it has painted (first_solve);
        # the timer is a fallback should another view come first
        self.set_timer(1.0, self.first_solve)

    def first_solve(self) -> None:
        """Solve once the form is on screen (the first solve imports scipy: paint first)."""
        if self._seq == 0:
            self.solve_now()

    @property
    def dirty(self) -> bool:
        """Committed values differ from the file."""
        return self.values != self.saved_values

    def _update_title(self) -> None:
        if self.path is not None:
            name = self.path.name
        elif self.preset_name is not None and bridge.preset_named(self.preset_name):
            name = f"{self.preset_name} (preset, not saved)"
        else:
            name = "new mission (not saved)"
        self.sub_title = f"{name}{' ●' if self.dirty else ''}"

    def mission(self) -> dict:
        """The committed mission as a nested dict (only validated values)."""
        return bridge.nest(self.values)

    # --- editing (called by the screens) -----------------------------------------------

    def preview(self, path: str, value: Any, text: str = "") -> None:
        """A valid keystroke: show results for it without committing."""
        was_invalid = self.invalid.pop(path, None) is not None
        previous = self._preview
        if value == self.values.get(path):
            self._preview = None
            if previous is None and not was_invalid:
                return
        else:
            self._preview = (path, value)
        if was_invalid:
            self._changed()
        self._schedule()

    def commit(self, path: str, value: Any) -> None:
        """Make ``value`` (None: blank) the committed value of ``path`` and solve."""
        was_invalid = self.invalid.pop(path, None) is not None
        unchanged = value == self.values.get(path) and self._preview is None
        self._preview = None
        if value is None:
            self.values.pop(path, None)
        else:
            self.values[path] = value
        self._update_title()
        if unchanged and not was_invalid and self.problem is None and self.report is not None:
            return
        self._changed()
        self.solve_now()

    def mark_invalid(self, path: str, why: str) -> None:
        """A cell holds refused text: the results stay, marked stale."""
        if self.invalid.get(path) == why:
            return
        self.invalid[path] = why
        self._preview = None
        self._changed()

    def revert(self, path: str) -> None:
        """Esc: forget the cell's edits; results for the committed mission again."""
        self.invalid.pop(path, None)
        self._preview = None
        self._changed()
        self.solve_now()

    @property
    def stale(self) -> bool:
        return bool(self.invalid) or self.problem is not None

    def stale_why(self) -> str:
        if self.invalid:
            path, why = next(iter(self.invalid.items()))
            field = schema.FIELDS_BY_PATH[path]
            more = f" (+{len(self.invalid) - 1} more)" if len(self.invalid) > 1 else ""
            return f"{field.label}: {why}{more}"
        if self.problem is not None:
            field = schema.FIELDS_BY_PATH.get(self.problem.path)
            label = field.label if field else self.problem.path
            return f"{label}: {self.problem.message}"
        return ""

    @property
    def solving(self) -> bool:
        """A solve is waiting (debounce) or running."""
        return self._debounce is not None or any(
            w.group == "solve" and not w.is_finished for w in self.workers)

    def _changed(self) -> None:
        self.revision += 1

    # --- solving -----------------------------------------------------------------------

    def _schedule(self) -> None:
        if self._debounce is not None:
            self._debounce.stop()
            self._debounce = None
        if self.last_solve_seconds < FAST_SOLVE_S:
            self.solve_now()
        else:
            self._debounce = self.set_timer(DEBOUNCE_S, self.solve_now)

    def solve_now(self) -> None:
        """Solve the committed mission (plus the cell being typed in) off the UI thread."""
        if self._debounce is not None:
            self._debounce.stop()
            self._debounce = None
        values = dict(self.values)
        if self._preview is not None:
            path, value = self._preview
            if value is None:
                values.pop(path, None)
            else:
                values[path] = value
        self._seq += 1
        self._solve(self._seq, bridge.nest(values))

    @work(thread=True, exclusive=True, group="solve")
    def _solve(self, seq: int, mission: dict) -> None:
        start = time.perf_counter()
        try:
            report = bridge.solve(mission)
        except bridge.MissionProblem as problem:
            self.post_message(Unsolvable(seq, problem.path, problem.message))
            return
        except Exception as error:  # noqa: BLE001 - a bug must not kill the UI
            self.post_message(Unsolvable(seq, "", f"analysis failed: {error!r}"))
            return
        self.post_message(Solved(seq, report, time.perf_counter() - start))

    def on_solved(self, message: Solved) -> None:
        self.last_solve_seconds = message.seconds
        if message.seq != self._seq:
            return
        self.report = message.report
        self.problem = None
        self._changed()

    def on_unsolvable(self, message: Unsolvable) -> None:
        if message.seq != self._seq:
            return
        self.problem = bridge.MissionProblem(message.path, message.message)
        self._changed()

    def apply_values(self, path_values: dict[str, Any]) -> list[str]:
        """Commit several values at once (a table row); returns the refusals."""
        refused, applied = [], []
        for path, value in path_values.items():
            field = schema.FIELDS_BY_PATH.get(path)
            if field is None:
                refused.append(f"{path}: not a mission-file field")
                continue
            try:
                self.values[path] = field.validate(value)
            except schema.FieldError as error:
                refused.append(str(error))
                continue
            self.invalid.pop(path, None)
            applied.append(path)
        self._preview = None
        self._update_title()
        self.cell_updates = tuple(applied)
        self._changed()
        self.solve_now()
        return refused

    def on_use_table_row(self, message) -> None:
        """A row chosen in the tables view: put it in the mission, show the sizing."""
        refused = self.apply_values(dict(message.path_values))
        shown = ", ".join(f"{schema.FIELDS_BY_PATH[p].label} = {v}"
                          for p, v in message.path_values.items()
                          if p in schema.FIELDS_BY_PATH)
        if refused:
            self.notify("Not used: " + "; ".join(refused), severity="error", timeout=8)
        else:
            self.notify(f"Mission: {shown}", timeout=5)
        if self.current_mode != "sizing":
            self.switch_mode("sizing")

    # --- screens -----------------------------------------------------------------------

    def action_show_screen(self, name: str) -> None:
        if self.current_mode != name:
            self.switch_mode(name)

    def action_help(self) -> None:
        from lowthrust_tui.app.screens.help import HelpScreen

        if isinstance(self.screen, HelpScreen):
            self.pop_screen()
            return
        self.push_screen(HelpScreen(getattr(self.screen, "HELP", "")))

    # --- files -------------------------------------------------------------------------

    def _commit_pending(self) -> None:
        """A valid value still being typed counts as typed: Save and the guard see it."""
        if self._preview is not None:
            self.commit(*self._preview)

    def _guard(self, doing: str, proceed: Callable[[], Any]) -> None:
        """Run ``proceed`` now, or after asking save/discard/cancel when edits are unsaved."""
        self._commit_pending()
        if not self.dirty:
            proceed()
            return

        def answered(choice: str | None) -> None:
            if choice == "save":
                self._save(then=proceed)
            elif choice == "discard":
                proceed()

        self.push_screen(UnsavedDialog(doing), answered)

    async def action_quit(self) -> None:
        self._guard("quitting", self.exit)

    def action_save(self) -> None:
        self._save()

    def action_save_as(self) -> None:
        self._save_as()

    def _save(self, then: Callable[[], Any] | None = None) -> None:
        self._commit_pending()
        if self.path is None:
            self._save_as(then)
        elif self.save_to(self.path) and then is not None:
            then()

    def _save_as(self, then: Callable[[], Any] | None = None) -> None:
        default = str(self.path) if self.path else str(Path.cwd() / "mission.toml")

        def chosen(text: str | None) -> None:
            if text and self.save_to(Path(text).expanduser()) and then is not None:
                then()

        self.push_screen(PathDialog("Save the mission as", default, "Save"), chosen)

    def save_to(self, path: Path) -> bool:
        """Write the committed mission to ``path``; on failure say so and keep the edits."""
        try:
            bridge.save_mission(self.mission(), path)
        except (bridge.FileProblem, OSError) as error:
            text = str(error)
            self.notify(f"Not saved: {text}\nYour edits are kept.", severity="error",
                        timeout=10, title="Save failed")
            return False
        self.path = Path(path)
        self.saved_values = dict(self.values)
        self._update_title()
        if self.invalid:
            cells = ", ".join(schema.FIELDS_BY_PATH[p].label for p in self.invalid)
            self.notify(f"Saved {path}, with the last valid values of: {cells}",
                        severity="warning", timeout=8)
        else:
            self.notify(f"Saved {path}", timeout=4)
        return True

    def action_open(self) -> None:
        def ask() -> None:
            default = str(self.path.parent) + "/" if self.path else str(Path.cwd()) + "/"
            self.push_screen(PathDialog("Open a mission file", default, "Open"),
                             lambda text: text and self.open_path(Path(text).expanduser()))

        self._guard("opening another mission", ask)

    def open_path(self, path: Path) -> bool:
        """Load ``path`` into the form; on failure say why and change nothing."""
        try:
            mission = bridge.load_mission(path)
        except bridge.FileProblem as error:
            self.notify(f"Not opened: {error}", severity="error", timeout=10,
                        title="Open failed")
            return False
        self.preset_name = bridge.shipped_preset_name(path)
        self.path = None if self.preset_name else Path(path)  # a preset: Save asks where
        self.values = bridge.flatten(mission)
        self.saved_values = dict(self.values)
        self.invalid.clear()
        self.problem = None
        self._preview = None
        self._update_title()
        self.generation += 1
        self._changed()
        self.solve_now()
        return True

    # --- output ------------------------------------------------------------------------

    def results_text(self, fmt: str) -> str | None:
        if self.report is None:
            self.notify("No results yet", severity="warning")
            return None
        return bridge.export_text(self.report, fmt)

    def action_export(self, fmt: str = "markdown") -> None:
        stem = self.path.with_suffix("") if self.path else Path.cwd() / "mission"
        default = f"{stem}-results{bridge.EXPORT_FORMATS[fmt]}"

        def chosen(text: str | None) -> None:
            if text:
                self.export_to(Path(text).expanduser())

        self.push_screen(PathDialog("Export the results to (.md, .csv or .json)", default,
                                    "Export"), chosen)

    def export_to(self, path: Path) -> bool:
        """Write the results in the format the suffix names."""
        by_suffix = {v: k for k, v in bridge.EXPORT_FORMATS.items()} | {".markdown": "markdown"}
        fmt = by_suffix.get(path.suffix.lower())
        if fmt is None:
            self.notify(f"Not exported: {path.suffix or 'no suffix'} is not .md, .csv or .json",
                        severity="error")
            return False
        text = self.results_text(fmt)
        if text is None:
            return False
        try:
            path.write_text(text, encoding="utf-8")
        except OSError as error:
            self.notify(f"Not exported: {path}: {error.strerror or error}", severity="error")
            return False
        stale = " (results are STALE: an input is invalid)" if self.stale else ""
        self.notify(f"Exported {path}{stale}", severity="warning" if stale else "information")
        return True

    def action_copy_results(self) -> None:
        text = self.results_text("markdown")
        if text is not None:
            self.copy_to_clipboard(text)
            self.notify("Results copied to the clipboard (Markdown)")

    # --- command palette ---------------------------------------------------------------

    def _keys(self, binding_id: str) -> str:
        for binding in self.BINDINGS:
            if isinstance(binding, Binding) and binding.id == binding_id:
                return f" ({binding.key.replace(',', ' or ')})"
        return ""

    def get_system_commands(self, screen: Screen) -> Iterable[SystemCommand]:
        yield from super().get_system_commands(screen)
        yield SystemCommand("Open mission", "Open a mission file" + self._keys("open"),
                            self.action_open)
        yield SystemCommand("Save mission", "Save the mission file" + self._keys("save"),
                            self.action_save)
        yield SystemCommand("Save mission as", "Save under a new name" + self._keys("save-as"),
                            self.action_save_as)
        for fmt, title in (("markdown", "Markdown"), ("csv", "CSV"), ("json", "JSON")):
            yield SystemCommand(f"Export results as {title}",
                                f"Write the results to a {bridge.EXPORT_FORMATS[fmt]} file",
                                lambda fmt=fmt: self.action_export(fmt))
        yield SystemCommand("Copy results", "Copy the results to the clipboard (Markdown)"
                            + self._keys("copy-results"), self.action_copy_results)
        yield SystemCommand("Help", "Describe this screen in handbook terms"
                            + self._keys("help"), self.action_help)
        for entry in SCREENS:
            yield SystemCommand(f"Show {entry.title}", entry.description
                                + self._keys(f"screen-{entry.name}"),
                                lambda name=entry.name: self.action_show_screen(name))
