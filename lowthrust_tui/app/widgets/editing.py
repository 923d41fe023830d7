"""Input and Select that handle every key in the order it was typed (issue 10 item 1).

Textual runs a focused widget's ordinary bindings only after the key has bubbled up to the
app, one message queue per ancestor, while the focused widget inserts a printable key at
once. When two keys arrive together (the app was busy for a moment: a full garbage
collection, a layout), the second is handled first: Backspace then ``2`` becomes ``2``
inserted, then deleted (issue 10: ``950`` + Backspace 1 Backspace 2 read ``951``).

* :class:`OrderedInput` runs its own key bindings in its own key handler, so an edit key
  and a printable key are handled in one queue, in the order typed;
* Tab and Shift+Tab are *priority* bindings: the app moves focus the moment they arrive,
  so the keys typed after them go to the new cell (and the keys before them, already
  queued for the old cell, stay there);
* :class:`OrderedSelect` handles its keys as priority bindings, also while its list opens.

Public Textual API only (``Binding(priority=True)``, ``run_action``, ``check_action``).
"""

from __future__ import annotations

import dataclasses

from textual import events
from textual.binding import Binding
from textual.widgets import Input, OptionList, Select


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
    raises KeyError, issue 11 defect 1.)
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


class OrderedSelect(Select):
    """A Select whose keys act in the order typed, also while its list opens.

    Closed: Enter, Space, Up and Down open the list. Open: the keys move in the list and
    Enter/Space pick, Esc closes, whether or not the list has taken focus yet.
    """

    BINDINGS = [
        *(Binding(key, f"cell_key('{key}')", show=False, priority=True)
          for key in ("enter", "space", "up", "down", "home", "end", "pageup", "pagedown",
                      "escape")),
        *FOCUS_KEYS,
    ]

    #: keys that mean something only while the list is open
    OPEN_ONLY = ("home", "end", "pageup", "pagedown", "escape")

    def __init__(self, options, **kwargs) -> None:
        options = list(options)
        super().__init__(options, **kwargs)
        self.choice_values = [value for _prompt, value in options]

    def check_action(self, action: str, parameters) -> bool | None:
        if action == "cell_key" and parameters and parameters[0] in self.OPEN_ONLY:
            return self.expanded
        return super().check_action(action, parameters)

    def _list(self) -> OptionList:
        return self.query_one(OptionList)

    def action_cell_key(self, key: str) -> None:
        if not self.expanded:
            self.action_show_overlay()
            return
        options = self._list()
        if key in ("enter", "space"):
            index = options.highlighted
            self.expanded = False
            self.focus()
            if index is not None and 0 <= index < len(self.choice_values):
                self.value = self.choice_values[index]
        elif key == "escape":
            self.expanded = False
            self.focus()
        elif key in ("pageup", "pagedown") and options.size.height <= 0:
            # the list opened this very moment: a page is more than it holds
            (options.action_last if key == "pagedown" else options.action_first)()
        elif key in ("pageup", "pagedown"):
            page(options, 1 if key == "pagedown" else -1)
        else:
            {"up": options.action_cursor_up, "down": options.action_cursor_down,
             "home": options.action_first, "end": options.action_last}[key]()
