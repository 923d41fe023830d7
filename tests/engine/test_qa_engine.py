"""QA: the engine's public functions with NaN, zero and negative inputs answer (NaN), they
don't hang or raise."""

import math
import signal

import numpy as np
import pytest

from lowthrust_tui import engine


@pytest.fixture
def deadline():
    """Fail (instead of hanging the suite) when a call takes more than 20 s."""
    def expired(*_):
        raise TimeoutError("call did not return within 20 s")
    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(20)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, previous)


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_coast_corrected_escape_with_a_non_finite_rotation_is_nan(deadline, bad):
    c = engine.coast_corrected_escape(0.01, bad, 1.0)
    assert all(math.isnan(v) for v in c.as_dict().values())


def test_coast_corrected_escape_array_with_a_nan_keeps_the_good_points(deadline):
    c = engine.coast_corrected_escape(0.01, np.array([30.0, np.nan]), 1.0)
    good = engine.coast_corrected_escape(0.01, 30.0, 1.0)
    assert c.rotation_deg[0] == pytest.approx(good.rotation_deg)
    assert np.isnan(c.rotation_deg[1])
