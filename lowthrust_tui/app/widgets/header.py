"""A Header whose title update survives its screen closing mid-update."""

from __future__ import annotations

from textual import events
from textual.css.query import NoMatches
from textual.dom import NoScreen
from textual.widget import Widget
from textual.widgets import Header as TextualHeader
from textual.widgets._header import HeaderTitle

__all__ = ["Header"]


class Header(TextualHeader):
    """Textual's Header watches the app's and the screen's title and sub-title and updates
    its HeaderTitle child from the watcher, catching only NoScreen. A screen opened and
    closed in one burst of keys (a calculator from the palette, closed by Escape before it
    settles) leaves the watcher running after the header's children are gone, and the next
    title change crashed the app with NoMatches. This one ignores that case too."""

    def _on_mount(self, event: events.Mount) -> None:
        event.prevent_default()  # instead of Header._on_mount's watchers
        Widget._on_mount(self, event)

        async def set_title() -> None:
            try:
                self.query_one(HeaderTitle).update(self.format_title())
            except (NoScreen, NoMatches):
                pass  # closed (or not composed yet): nothing to show the title in

        for owner in (self.app, self.screen):
            self.watch(owner, "title", set_title)
            self.watch(owner, "sub_title", set_title)
