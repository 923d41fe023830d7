"""A Footer that rebuilds only when the keys it shows change."""

from __future__ import annotations

from textual.screen import Screen
from textual.widgets import Footer


class QuietFooter(Footer):
    """Textual's Footer recomposes on every bindings update, i.e. on every focus move
    (Input and Select cells have different hidden bindings), and its remount asks for a
    layout of the whole screen: ~3 layouts per Tab here. Moving between cells then lags
    and keys typed right after Tab can reach the previous cell. Skip the rebuild when the
    shown keys are the same."""

    _shown: tuple | None = None

    def _signature(self, screen: Screen) -> tuple:
        return tuple((b.key, b.description, b.action, enabled, tooltip)
                     for (_, b, enabled, tooltip) in screen.active_bindings.values()
                     if b.show or b.action == "app.command_palette"
                     or b.key == self.app.COMMAND_PALETTE_BINDING)

    def bindings_changed(self, screen: Screen) -> None:
        if self.is_attached and screen is self.screen and screen.app.app_focus:
            shown = self._signature(screen)
            if shown == self._shown:
                return
            self._shown = shown
        super().bindings_changed(screen)
