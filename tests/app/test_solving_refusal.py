"""Why a solve gave no report, as a typed value: a cancel is known by its exception, never
by the words it is said in."""

from __future__ import annotations

from lowthrust_tui.app import solving
from lowthrust_tui.engine.budget import BudgetExceeded, SolveCancelled
from lowthrust_tui.errors import LowThrustError


def test_a_cancel_is_transient_and_said_in_the_cancel_words():
    refusal = solving._refusal(SolveCancelled("cancelled"))
    assert refusal == solving.Refusal("", solving.CANCELLED, transient=True)


def test_a_refusal_in_the_cancel_words_is_not_taken_for_a_cancel():
    # the old test compared the text with CANCELLED: the same words from elsewhere were a cancel
    refusal = solving._refusal(LowThrustError(solving.CANCELLED, "mission.duration_days"))
    assert refusal == solving.Refusal("mission.duration_days", solving.CANCELLED, False)


def test_a_spent_budget_and_a_bug_are_said_and_kept():
    spent = solving._refusal(BudgetExceeded(60.0))
    assert not spent.transient and spent.why == "the solve stopped at its time budget of 60 s"
    bug = solving._refusal(ZeroDivisionError("x"))
    assert not bug.transient and bug.why.startswith("analysis failed: ZeroDivisionError")
