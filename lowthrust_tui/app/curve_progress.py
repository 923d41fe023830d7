"""Progress (and cancel) of a cold computed heliocentric curve on the sizing screen (issue 9).

A mission with a computed J_H(T_H) that is not cached yet solves its trip-time nodes first
(a constant-thrust curve: several seconds). While it does, the solve worker reports each node
through :func:`lowthrust_tui.computed.reporting`; the app shows a bar above the sizing
screen's message line ("computing J_H: Earth → Mars rendezvous, constant thrust 5/14 trip
times — ctrl+x cancels") and removes it when the solve ends. ctrl+x cancels: the worker stops
after the node it is on, the nodes solved so far stay cached, and the results say so (STALE)
until the next edit solves again from where it stopped.

The app calls :func:`reporting_to` in its solve worker, :func:`show` from its
``on_curve_progress`` handler, and :func:`cancel` / :func:`building` for the binding.
"""

from __future__ import annotations

import threading
import weakref
from contextlib import contextmanager
from dataclasses import dataclass

from textual.containers import Horizontal
from textual.message import Message

__all__ = ["CANCELLED", "CurveProgress", "CurveProgressBar", "building",
           "cancel", "reporting_to", "show"]


def __getattr__(name: str):
    # lowthrust_tui.computed is imported only when a solve needs it (not at start-up)
    if name == "CurveCancelled":
        from lowthrust_tui.computed import CurveCancelled

        return CurveCancelled
    raise AttributeError(name)

#: What the results say after a cancel.
CANCELLED = ("computed heliocentric curve cancelled: the trip times solved so far are kept, "
             "the next edit goes on from them")


@dataclass(eq=False)
class CurveProgress(Message):
    """``done`` of ``total`` trip-time nodes of ``what`` solved; ``done < 0``: finished."""

    done: int
    total: int
    what: str


class CurveProgressBar(Horizontal):
    """One line: what is being computed, a bar, and the cancel key."""

    DEFAULT_CSS = """
    CurveProgressBar { height: 1; width: 1fr; }
    CurveProgressBar > Label { width: auto; margin-right: 1; }
    CurveProgressBar > ProgressBar { width: 30; }
    """

    def compose(self):
        from textual.widgets import Label, ProgressBar

        yield Label("", id="curve-progress-label")
        yield ProgressBar(total=1, show_eta=False, id="curve-progress-bar")
        yield Label("ctrl+x cancels", id="curve-progress-key")

    def update_progress(self, done: int, total: int, what: str) -> None:
        self.query_one("#curve-progress-label").update(
            f"computing J_H: {what}, {done}/{total} trip times")
        self.query_one("#curve-progress-bar").update(total=max(total, 1), progress=done)


class _State:
    def __init__(self) -> None:
        self.cancel = threading.Event()
        self.active = False
        self.bar: CurveProgressBar | None = None


_STATES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _state(app) -> _State:
    state = _STATES.get(app)
    if state is None:
        state = _STATES[app] = _State()
    return state


@contextmanager
def reporting_to(app):
    """In the solve worker: post :class:`CurveProgress` for each node of a cold curve and
    raise :class:`~lowthrust_tui.computed.CurveCancelled` there once :func:`cancel` ran."""
    from lowthrust_tui import computed

    state = _state(app)
    state.cancel.clear()
    started = []

    def listener(done: int, total: int, what: str) -> None:
        if state.cancel.is_set():
            raise computed.CurveCancelled(CANCELLED)
        started.append(True)
        state.active = True
        app.post_message(CurveProgress(done, total, what))

    try:
        with computed.reporting(listener):
            yield
    finally:
        state.active = False
        if started:
            app.post_message(CurveProgress(-1, 0, ""))


def building(app) -> bool:
    """A cold curve is being solved (the cancel key applies)."""
    return _state(app).active


def cancel(app) -> None:
    """Stop the curve being solved after its current node."""
    state = _state(app)
    if state.active:
        state.cancel.set()
        app.notify("cancelling the computed curve after the trip time being solved…",
                   timeout=3)


def show(app, message: CurveProgress) -> None:
    """Put the bar on the sizing screen (above its message line), update it, or remove it."""
    from lowthrust_tui.app.screens.sizing import SizingScreen

    state = _state(app)
    bar = state.bar
    if message.done < 0:
        state.bar = None
        if bar is not None and bar.is_attached:
            bar.remove()
        return
    if bar is not None and bar.is_attached:
        bar.update_progress(message.done, message.total, message.what)
        return
    from textual.app import ScreenStackError, UnknownModeError

    try:
        screen = app.screen
    except (ScreenStackError, UnknownModeError):  # the app is closing
        return
    if not isinstance(screen, SizingScreen):
        return  # shown when the sizing screen is back and the next node is reported
    bar = state.bar = CurveProgressBar(id="curve-progress")
    anchor = screen.query("#message-line")
    screen.mount(bar, before=anchor.first() if anchor else None)
    bar.call_after_refresh(bar.update_progress, message.done, message.total, message.what)
