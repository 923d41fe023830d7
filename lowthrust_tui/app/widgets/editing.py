"""Input and Select that handle every key in the order it was typed (a keystroke is never lost).

Textual runs a focused widget's ordinary bindings only after the key has bubbled up to the
app, one message queue per ancestor, while the focused widget inserts a printable key at
once. When two keys arrive together (the app was busy for a moment: a full garbage
collection, a layout), the second is handled first: Backspace then ``2`` becomes ``2``
inserted, then deleted (``950`` + Backspace 1 Backspace 2 read ``951``).

* :class:`OrderedInput` runs its own key bindings in its own key handler, so an edit key
  and a printable key are handled in one queue, in the order typed;
* Tab and Shift+Tab are *priority* bindings: the app moves focus the moment they arrive,
  so the keys typed after them go to the new cell (and the keys before them, already
  queued for the old cell, stay there);
* :class:`OrderedSelect` is a choice cell in one widget that keeps focus while its list
  is open and handles every key itself, in its own queue: the keys typed while the list
  opens act on it in order.

Public Textual API only (``Binding(priority=True)``, ``run_action``, key handlers).
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from typing import Any

from rich.cells import cell_len
from textual import events
from textual.binding import Binding
from textual.content import Content
from textual.message import Message
from textual.widget import Widget
from textual.widgets import Input, OptionList
from textual.widgets.select import InvalidSelectValueError


def ordered(bindings) -> list[Binding]:
    """``bindings`` as priority bindings (handled on arrival, in order), not shown."""
    out = []
    for binding in bindings:
        if not isinstance(binding, Binding):
            binding = Binding(*binding)
        out.append(dataclasses.replace(binding, priority=True, show=False))
    return out


#: Tab and Shift+Tab move focus at once, so the keys after them reach the new cell
FOCUS_KEYS = [
    Binding("tab", "app.focus_next", "Focus next", show=False, priority=True),
    Binding("shift+tab", "app.focus_previous", "Focus previous", show=False, priority=True),
]


def _key_actions(cls) -> dict[str, str]:
    """key -> action of the non-priority bindings of ``cls`` and its bases (subclass wins)."""
    actions: dict[str, str] = {}
    for klass in reversed(cls.__mro__):
        for binding in klass.__dict__.get("BINDINGS", ()):
            if not isinstance(binding, Binding):
                binding = Binding(*binding)
            if binding.priority:
                continue
            for key in binding.key.split(","):
                actions[key.strip()] = binding.action
    return actions


class OrderedInput(Input):
    """An Input whose every key takes effect in the order typed."""

    BINDINGS = FOCUS_KEYS

    def __init_subclass__(cls, **kwargs) -> None:
        super().__init_subclass__(**kwargs)
        cls._KEY_ACTIONS = _key_actions(cls)

    async def on_key(self, event: events.Key) -> None:
        # Input inserted a printable key already (its handler runs first); an edit key
        # is handled here, in the same queue, instead of after bubbling to the app
        action = self._KEY_ACTIONS.get(event.key)
        if action is not None and not event.is_printable:
            event.stop()
            event.prevent_default()
            await self.run_action(action)


OrderedInput._KEY_ACTIONS = _key_actions(OrderedInput)


def page(option_list: OptionList, direction: int) -> None:
    """PageUp/PageDown in ``option_list``; before its first layout, after it.

    (``OptionList`` pages by its laid-out lines: before the first layout it has none and
    raises KeyError.)
    """
    if not option_list.is_mounted:
        return
    if option_list.size.height <= 0 or not option_list.is_on_screen:
        option_list.call_after_refresh(page, option_list, direction)
        return
    try:
        (option_list.action_page_down if direction > 0 else option_list.action_page_up)()
    except (KeyError, IndexError):  # lines still being built: once more, after a frame
        option_list.call_after_refresh(page, option_list, direction)




def fit(text: str, width: int, right: bool = False) -> str:
    """``text`` in exactly ``width`` cells: cut with an ellipsis, padded with spaces (on the
    left if ``right``). The form, the choice cells and the results panel draw with it."""
    if width <= 0:
        return ""
    if cell_len(text) > width:
        while text and cell_len(text) > width - 1:
            text = text[:-1]
        text += "…"
    pad = " " * (width - cell_len(text))
    return pad + text if right else text + pad


class ChoiceList(OptionList, can_focus=False):
    """The open list of an :class:`OrderedSelect`, drawn over the screen.

    Never focused: its cell keeps focus and moves the highlight. A click on an option
    picks it (``OptionSelected`` reaches the cell).
    """

    #: the width of its scrollbar, as the app's other scrollbars [columns]
    SCROLLBAR_COLUMNS = 1

    DEFAULT_CSS = f"""
    ChoiceList {{
        overlay: screen;
        constrain: inside none;
        height: auto;
        border: none;
        padding: 0;
        scrollbar-size-vertical: {SCROLLBAR_COLUMNS};
        background: $surface;
        color: $foreground;
        & > .option-list--option {{ padding: 0; }}
        & > .option-list--option-highlighted {{
            color: $block-cursor-foreground;
            background: $block-cursor-background;
            text-style: $block-cursor-text-style;
        }}
    }}
    """

    def on_click(self, event: events.Click) -> None:
        event.stop()  # OptionList's own handler picks; the cell must not toggle as well

    def on_option_list_option_highlighted(self, event: OptionList.OptionHighlighted) -> None:
        event.stop()  # the cell holds the highlight: nothing to tell anyone


class OrderedSelect(Widget, can_focus=True):
    """A choice in one widget, whose keys act in the order typed.

    Closed it draws its option's label and ▼; its list (:class:`ChoiceList`) is built the
    first time it opens, never at start-up (a Textual ``Select`` is ~6 widgets). The cell
    keeps focus while open and handles every key in its own queue, so keys typed while the
    list opens act on it in order. Closed: Enter, Space, Up and Down open the list. Open:
    Up/Down/Home/End/PageUp/PageDown move, Enter/Space pick, Esc closes without a change,
    a printable key jumps to the first label containing what was typed (as Select's list).
    Tab/Shift+Tab move focus at once (:data:`FOCUS_KEYS`) and the list closes. A click
    opens or closes it; a click on an option picks it.

    Setting :attr:`value` (a pick, or code) posts :class:`Changed` when the value changes,
    and once when the cell is mounted, as Textual's ``Select`` does.
    """

    #: Enter/Space/Up/Down are handled in :meth:`on_key` (in order); the binding names them
    #: in the keys panel
    BINDINGS = [Binding("enter,space,up,down", "open_list", "Open the list", show=False),
                *FOCUS_KEYS]

    DEFAULT_CSS = """
    OrderedSelect {
        height: 1;
        background: $surface;
        color: $foreground;
        pointer: pointer;
        &:focus { background-tint: $foreground 5%; }
    }
    """

    #: the rows the list shows at most (it scrolls beyond), as Select's list
    MAX_ROWS = 12
    #: seconds after which typed search text starts afresh (Select's list: 0.7 s)
    SEARCH_RESET_S = 0.7
    OPEN_KEYS = ("enter", "space", "up", "down")

    @dataclass
    class Changed(Message):
        """The value changed (picked, or set from code)."""

        select: OrderedSelect
        value: Any

        @property
        def control(self) -> OrderedSelect:
            return self.select

    def __init__(self, options, value: Any = None, **kwargs) -> None:
        super().__init__(**kwargs)
        options = list(options)
        if not options:
            raise ValueError("a choice needs at least one option")
        self.choice_labels = [str(label) for label, _value in options]
        self.choice_values = [value for _label, value in options]
        self._value = self.choice_values[0] if value is None else self._check(value)
        self._expanded = False
        self._cursor = self.index
        self._list: ChoiceList | None = None
        self._search, self._search_at = "", 0.0

    # --- value ------------------------------------------------------------------------

    def _check(self, value: Any) -> Any:
        if value not in self.choice_values:
            raise InvalidSelectValueError(f"Illegal select value {value!r}.")
        return value

    @property
    def index(self) -> int:
        """The position of the value among :attr:`choice_values`."""
        return self.choice_values.index(self._value)

    @property
    def value(self) -> Any:
        return self._value

    @value.setter
    def value(self, value: Any) -> None:
        value = self._check(value)
        if value == self._value:
            return
        self._value = value
        self._cursor = self.index
        self._show_cursor()
        self.refresh()
        if self.is_mounted:
            self.post_message(self.Changed(self, value))

    def on_mount(self) -> None:
        self.post_message(self.Changed(self, self._value))  # as Select reports its value

    def render(self) -> Content:
        arrow = "▲" if self._expanded else "▼"
        return Content.assemble(fit(self.choice_labels[self.index], self.size.width - 3),
                                (f" {arrow} ", "$foreground 50%"))

    # --- the list ---------------------------------------------------------------------

    @property
    def expanded(self) -> bool:
        """Whether the list is open."""
        return self._expanded

    @expanded.setter
    def expanded(self, expanded: bool) -> None:
        if expanded == self._expanded:
            return
        self._expanded = expanded
        self.set_class(expanded, "-expanded")
        self.refresh()
        if expanded:
            self._cursor, self._search = self.index, ""
            self._open()
        elif self._list is not None:
            self._list.display = False

    def _open(self) -> None:
        if self._list is None:
            self._list = ChoiceList(*self.choice_labels)
            self._place()
            self.mount(self._list)
        else:
            self._place()
            self._list.display = True
        self._show_cursor()
        # the cell may still be scrolling into view (keys typed right after Tab): place the
        # list again where the cell is once drawn
        self.call_after_refresh(self.on_resize)

    def _place(self) -> None:
        """Under the cell, or over it when the rows below are too few (then the side with
        more rows, scrolling)."""
        rows = min(len(self.choice_labels), self.MAX_ROWS)
        top = self.region.y
        screen = self.screen.size.height if self.is_attached else top + 1 + rows
        below, above = screen - top - 1, top
        if rows > below and above > below:
            rows = min(rows, above)
            y = -rows
        else:
            rows = min(rows, max(below, 1))
            y = 1
        styles = self._list.styles
        styles.offset = (0, y)
        styles.max_height = rows
        # room for the longest label and, when the list scrolls, its scrollbar: a label one
        # column short wraps onto a second line, and whether the list measured its lines
        # before or after its scrollbar appeared decided the scroll range (the thumb drawn
        # an eighth of a row apart from run to run)
        bar = ChoiceList.SCROLLBAR_COLUMNS if rows < len(self.choice_labels) else 0
        styles.width = max(self.size.width,
                           max(cell_len(label) for label in self.choice_labels) + 1 + bar)

    def _show_cursor(self) -> None:
        if self._list is not None and self._expanded:
            self._list.highlighted = self._cursor

    def _move(self, key: str) -> None:
        last = len(self.choice_values) - 1
        page = max(1, (self._list.scrollable_content_region.height
                       if self._list is not None and self._list.is_mounted else 0)
                   or min(last + 1, self.MAX_ROWS))
        cursor = self._cursor
        cursor = {"up": cursor - 1, "down": cursor + 1, "home": 0, "end": last,
                  "pageup": cursor - page, "pagedown": cursor + page}[key]
        self._cursor = max(0, min(last, cursor))
        self._show_cursor()

    def _type(self, character: str) -> None:
        now = time.monotonic()
        if now - self._search_at > self.SEARCH_RESET_S:
            self._search = ""
        self._search, self._search_at = self._search + character.lower(), now
        found = [(label.lower().find(self._search), i)
                 for i, label in enumerate(self.choice_labels)
                 if self._search in label.lower()]
        if found:
            self._cursor = min(found)[1]
            self._show_cursor()

    def action_open_list(self) -> None:
        self.expanded = True

    def pick(self, index: int) -> None:
        """Close the list and make option ``index`` the value."""
        self.expanded = False
        if 0 <= index < len(self.choice_values):
            self.value = self.choice_values[index]

    # --- keys and the mouse -------------------------------------------------------------

    def check_consume_key(self, key: str, character: str | None = None) -> bool:
        return self._expanded and character is not None and character.isprintable()

    def on_key(self, event: events.Key) -> None:
        key = event.key
        if not self._expanded:
            if key not in self.OPEN_KEYS:
                return  # Esc and the rest go on to the screen and the app
            self.expanded = True
        elif key in ("enter", "space"):
            self.pick(self._cursor)
        elif key == "escape":
            self.expanded = False
        elif key in ("up", "down", "home", "end", "pageup", "pagedown"):
            self._move(key)
        elif event.is_printable and event.character:
            self._type(event.character)
        else:
            return
        event.stop()
        event.prevent_default()

    def on_click(self, event: events.Click) -> None:
        event.stop()
        self.expanded = not self._expanded

    def on_option_list_option_selected(self, event: OptionList.OptionSelected) -> None:
        event.stop()
        self.pick(event.option_index)

    def on_blur(self) -> None:
        self.expanded = False

    def on_resize(self) -> None:
        if self._expanded:  # the column was resized: the list follows it
            self._place()
