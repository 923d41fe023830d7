"""Every computed transfer has a time budget and says so when it runs out; a cancel stops it.

A spiral to 0.05 AU in 300 days took 61.5 s for one point and a three-point sweep more than
130 s with nothing said: now each public solve has a default budget
(``DEFAULT_BUDGET_S``), and a point that runs out of it is NaN with the reason "stopped at
its time budget of N s", never an exception escaping to the user. A cancel (or the caller's
own budget) raises ``SolveInterrupted`` so that the caller stops its work.
"""

import math
import threading
import time

import pytest

from lowthrust_tui.engine import transfers
from lowthrust_tui.engine.budget import BudgetExceeded, SolveCancelled, solve_budget
from lowthrust_tui.engine.planets import get_planet


@pytest.mark.parametrize("thrust", ["variable", "constant"])
def test_a_point_out_of_its_budget_is_nan_with_the_reason(thrust):
    r = transfers.min_J_transfer("earth", "jupiter", 700.0, thrust=thrust, budget_s=1e-3)
    assert not r.converged and math.isnan(r.J) and math.isnan(r.T_powered_days)
    assert r.reason == "stopped at its time budget of 0.001 s" and r.timed_out
    assert r.thrust == thrust and r.T_days == 700.0 and r.r1_au == pytest.approx(5.202887)


def test_the_default_budget_is_a_minute_and_an_ordinary_solve_fits_in_it():
    assert transfers.DEFAULT_BUDGET_S == 60.0
    r = transfers.min_J_transfer("earth", "mars", 250.0)
    assert r.converged and r.reason == "" and not r.timed_out


def test_constant_thrust_transfer_has_its_own_budget():
    r = transfers.constant_thrust_transfer(get_planet("earth").distance_au,
                                           get_planet("jupiter").distance_au, 600.0,
                                           budget_s=1e-3)
    assert not r.converged and r.reason == "stopped at its time budget of 0.001 s"
    assert r.timed_out


def test_a_sweep_answers_every_point_even_when_each_runs_out():
    tab = transfers.heliocentric_table("earth", "jupiter", "rendezvous", [600.0, 700.0],
                                       budget_s=1e-3)
    assert not tab.converged.any()
    assert tab.reason == ("stopped at its time budget of 0.001 s",) * 2
    assert tab.timed_out.all() and not tab.no_payload.any()
    assert tab.fit.reason   # no fit, a reason


def test_a_cancel_raises_and_stops_the_solve():
    stop = threading.Event()
    stop.set()
    with solve_budget(cancel=stop), pytest.raises(SolveCancelled):
        transfers.min_J_transfer("earth", "jupiter", 700.0)
    with solve_budget(cancel=stop), pytest.raises(SolveCancelled):
        transfers.heliocentric_table("earth", "jupiter", "rendezvous", [600.0, 700.0])


def test_the_callers_own_budget_running_out_raises_instead_of_a_nan():
    with solve_budget(seconds=1e-3), pytest.raises(BudgetExceeded):
        time.sleep(2e-3)
        transfers.min_J_transfer("earth", "jupiter", 700.0, thrust="constant")


def test_a_cancel_in_another_thread_ends_a_long_solve():
    """The 0.05 AU spiral (tens of seconds): a cancel set after 0.5 s ends it (the figure
    of how soon is benchmarks/bench_budget.py's; this checks that it ends, by a cancel)."""
    stop = threading.Event()
    outcome = {}

    def run():
        try:
            with solve_budget(cancel=stop):
                outcome["result"] = transfers.min_J_transfer("earth", 0.05, 300.0)
        except SolveCancelled:
            outcome["cancelled"] = True

    thread = threading.Thread(target=run)
    thread.start()
    thread.join(0.5)
    stop.set()
    thread.join(60.0)
    assert not thread.is_alive() and outcome == {"cancelled": True}
