"""The vectorised bracketing solver against scipy's scalar brentq."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from lowthrust_tui.engine._common import bracket_increasing, find_root


@settings(max_examples=50, deadline=None)
@given(st.lists(st.floats(0.01, 100.0), min_size=1, max_size=20))
def test_find_root_matches_brentq(cs):
    c = np.array(cs)
    roots = find_root(lambda x: x**3 - x - c, 1.0, 10.0)
    for ci, ri in zip(c, roots):
        ref = brentq(lambda x, ci=ci: x**3 - x - ci, 1.0, 10.0, xtol=1e-14)
        assert abs(ri - ref) <= 1e-11 * ref


def test_find_root_no_sign_change_is_nan():
    roots = find_root(lambda x: x**2 + 1.0, np.array([-1.0, 0.0]), np.array([1.0, 2.0]))
    assert np.isnan(roots).all()


def test_bracket_increasing_widens_both_ways():
    target = np.array([1e-3, 1.0, 1e4])
    lo, hi, ok = bracket_increasing(lambda x: np.log(x / target), 1.0, 2.0)
    assert ok.all()
    assert (lo <= target).all() and (hi >= target).all()
