"""The LGL nodes, weights, differentiation matrix and interpolator of the direct method,
against polynomials they must reproduce exactly."""

import numpy as np
import pytest

from lowthrust_tui.engine.transfers.nlp import lgl, lgl_interpolator


@pytest.mark.parametrize("n", [5, 20, 36, 52])
def test_lgl_integrates_and_differentiates_polynomials_exactly(n):
    x, w, D = lgl(n)
    assert x[0] == -1.0 and x[-1] == 1.0 and np.all(np.diff(x) > 0)
    # Gauss-Lobatto quadrature is exact to degree 2n − 3
    for k in (0, 2, 2 * n - 4):
        assert w @ x**k == pytest.approx(2.0 / (k + 1), rel=1e-11)
    p = x ** (n - 1) - 3 * x**2
    assert D @ p == pytest.approx((n - 1) * x ** (n - 2) - 6 * x, abs=1e-8 * n * n)


@pytest.mark.parametrize("n", [5, 20, 36, 52])
def test_the_interpolator_reproduces_a_polynomial_of_degree_n_minus_1(n):
    x = lgl(n)[0]
    coeffs = np.random.default_rng(n).normal(size=(n, 2))
    values = np.polynomial.polynomial.polyval(x, coeffs).T  # (n, 2)
    t = np.linspace(-1.0, 1.0, 97)
    exact = np.polynomial.polynomial.polyval(t, coeffs).T
    assert lgl_interpolator(n, values)(t) == pytest.approx(exact, abs=1e-10 * np.abs(exact).max())


def test_the_interpolator_gives_the_same_bits_every_time():
    """scipy's own weights come from a random permutation of the nodes: not these."""
    x = lgl(36)[0]
    values = np.column_stack((np.cos(3 * x), np.sin(3 * x)))
    t = np.linspace(-1.0, 1.0, 101)
    first = lgl_interpolator(36, values)(t)
    assert all(np.array_equal(first, lgl_interpolator(36, values)(t)) for _ in range(5))
