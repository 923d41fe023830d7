"""Solving the mission in the background: when to solve, the solve job, what is kept.

Mixed into :class:`~lowthrust_tui.app.app.LowThrustApp`. Every valid keystroke and every
commit asks for a solve (:meth:`Solving.schedule`); one solve runs at a time and keystrokes
that come faster than the solver coalesce into one solve of the latest input as soon as
the running one ends (no fixed debounce). A solve is a job on the app's runner
(:mod:`lowthrust_tui.app.jobs`) tagged with the session generation it was asked for; its
report is kept only when that generation is still current (``MissionSession.accept``), so
a result for an outdated input never reaches the screen.

A cold computed heliocentric curve reports each trip-time node it solves: the app's
``solve_progress`` (what, done, total) follows them and the sizing screen shows it as a
bar; ctrl+x cancels the solve (the nodes solved so far stay cached, the results say so,
STALE, until the next edit goes on from them).
"""

from __future__ import annotations

import gc
import time
from dataclasses import dataclass
from typing import NamedTuple

from lowthrust_tui.app.jobs import JobOwner
from lowthrust_tui.app.messages import JobDone, JobFailed, JobProgress
from lowthrust_tui.errors import LowThrustError

__all__ = ["CANCELLED", "CurveProgress", "PENDING_SHOWN_AFTER_S", "SLOW_SOLVE_S", "Solving"]

#: a solve slower than this [s] starts after the typed character is drawn
SLOW_SOLVE_S = 0.015
#: a solve for edited inputs slower than this [s] marks the results PENDING (a keystroke's
#: solve takes ~35 ms: nothing flickers; a cold computed curve takes seconds)
PENDING_SHOWN_AFTER_S = 0.25

#: what the results say after ctrl+x
CANCELLED = ("computed heliocentric curve cancelled: the trip times solved so far are kept, "
             "the next edit goes on from them")


@dataclass(frozen=True)
class CurveProgress:
    """``done`` of ``total`` trip-time nodes of ``what`` (a computed case) solved."""

    done: int
    total: int
    what: str


def solve_report(mission: dict, split_cache: dict, progress=None) -> dict:
    """The report dict of :func:`lowthrust_tui.analysis.solve` (in the solve's thread)."""
    from lowthrust_tui import analysis  # numpy and the engine: off the first frame's path

    return analysis.solve(mission, split_cache=split_cache, progress=progress).to_dict()


class Solving(JobOwner):
    """The app's solving: :meth:`schedule`, :meth:`solve_now`, the solve job's end."""

    last_solve_seconds = 0.0
    _solves = 0
    _in_flight = 0  # solves asked for and not answered yet
    _pending = False  # an input changed while a solve ran

    @property
    def solving(self) -> bool:
        """A solve is waiting or running."""
        return self._pending or bool(self._in_flight)

    def first_solve(self) -> None:
        """Solve once the form is on screen (the first solve imports scipy: paint first)."""
        if self._solves == 0:
            self.solve_now()

    def schedule(self) -> None:
        """Solve now, or, while a solve runs, once it ends."""
        if self._in_flight:
            self._pending = True
        elif self.last_solve_seconds > SLOW_SOLVE_S:
            # a slow solve (the iterative AM optimum, ~0.1 s) would hold the interpreter
            # while the typed character is drawn: draw it first, then solve
            self._pending = True
            self._in_flight += 1
            self.call_after_refresh(self._solve_after_refresh)
        else:
            self.solve_now()

    def _solve_after_refresh(self) -> None:
        self._in_flight -= 1
        if self._pending and not self._in_flight:
            self.solve_now()

    def solve_now(self) -> None:
        """Solve the committed mission (plus the cell being typed in) off the UI thread."""
        self._pending = False
        self._in_flight += 1
        self._solves += 1
        request = self.session.request()
        job = self.jobs.start(self, "solve", solve_report, request.mission,
                              self._split_cache)
        job.generation = request.generation
        self._solve_started = time.monotonic()
        self.set_timer(PENDING_SHOWN_AFTER_S, self._pending_check)

    # --- results for other inputs: PENDING ----------------------------

    pending_shown = False
    _solve_started = 0.0

    def _pending_check(self) -> None:
        """Each solve's timer: mark PENDING when the solve running now (not an earlier
        one's) has taken long enough and the results are for other inputs."""
        slow = time.monotonic() - self._solve_started >= 0.9 * PENDING_SHOWN_AFTER_S
        if slow and self.session.pending and self.solving and not self.pending_shown:
            self.pending_shown = True
            self.changed()

    def _pending_seen(self) -> None:
        """A solve answered: the PENDING mark goes once the results are the inputs'."""
        if self.pending_shown and not self.session.pending:
            self.pending_shown = False
            self.changed()
        elif self.session.pending and self.solving:
            self.set_timer(PENDING_SHOWN_AFTER_S, self._pending_check)

    @property
    def results_pending(self) -> bool:
        """The results shown are marked PENDING (a solve for newer inputs is slow)."""
        return self.pending_shown and self.session.pending

    def _solve_ended(self) -> None:
        self.solve_progress = None
        self._in_flight = max(0, self._in_flight - 1)
        if self._pending and not self._in_flight:
            self.solve_now()

    def action_cancel_curve(self) -> None:
        """ctrl+x: stop the cold curve being solved after the node it is on."""
        self._pending = False  # a solve queued meanwhile would only start the curve again
        if self.solve_progress is not None and self.jobs.cancel(self, "solve"):
            self.notify("cancelling the computed curve…", timeout=3)

    # --- the solve job's messages ------------------------------------------------------

    def job_progress(self, message: JobProgress) -> None:
        if message.job.name == "solve":
            self.solve_progress = CurveProgress(message.done, message.total, message.what)

    def job_done(self, message: JobDone) -> None:
        if message.job.name != "solve":
            return
        self.last_solve_seconds = message.seconds
        self._solve_ended()
        if self.session.accept(message.job.generation, message.result):
            self.changed()
            if not gc.isenabled():
                self.call_after_refresh(self.collect_again)
            self.freeze_heap("first-results")
        self._pending_seen()

    def job_failed(self, message: JobFailed) -> None:
        if message.job.name != "solve":
            return
        self._solve_ended()
        refusal = _refusal(message.error)
        # a cancel is said until the inputs move on: the next build then shows PENDING,
        # not "the next edit goes on from them"
        if self.session.reject(message.job.generation, refusal.path, refusal.why,
                               transient=refusal.transient):
            self.changed()
        self._pending_seen()


class Refusal(NamedTuple):
    """Why a solve gave no report: the field ``path`` it names ('' for none), ``why`` in
    words, and ``transient`` for a cancel (said until the inputs move on)."""

    path: str
    why: str
    transient: bool = False


def _refusal(error: BaseException) -> Refusal:
    """The :class:`Refusal` of a solve that ended in ``error``."""
    from lowthrust_tui.jobs import BudgetExceeded, Cancelled

    if isinstance(error, Cancelled):
        return Refusal("", CANCELLED, transient=True)
    if isinstance(error, BudgetExceeded):
        return Refusal("", f"the solve {error}")
    if isinstance(error, LowThrustError):
        return Refusal(error.path or "", error.message)
    return Refusal("", f"analysis failed: {error!r}")  # a bug: said, never a crash
