"""Stencils: exact on the polynomials they must be exact for, axis handling, bad input."""

from __future__ import annotations

import numpy as np
import pytest

from dem_edu.fd import (
    STENCILS,
    backward_difference,
    central_difference,
    central_second_difference,
    derivative,
    difference_points,
    forward_difference,
    second_derivative,
)


def test_forward_backward_on_a_line_are_exact():
    x = np.linspace(0.0, 2.0, 9)
    h = x[1] - x[0]
    u = 3.0 * x - 1.0                      # u' = 3 everywhere
    np.testing.assert_allclose(forward_difference(u, h), 3.0, rtol=1e-12)
    np.testing.assert_allclose(backward_difference(u, h), 3.0, rtol=1e-12)


def test_values_and_points_by_hand():
    # u = x^2 at x = 0..4, h = 1: forward (u[1:]-u[:-1]) = 1, 3, 5, 7 (= 2x + h at x[:-1]),
    # backward same numbers labelled at x[1:] (= 2x - h there), central 2x at x[1:-1].
    x = np.arange(5.0)
    u = x**2
    np.testing.assert_allclose(forward_difference(u, 1.0), [1, 3, 5, 7])
    np.testing.assert_allclose(backward_difference(u, 1.0), [1, 3, 5, 7])
    np.testing.assert_allclose(2 * difference_points(x, "forward") + 1, [1, 3, 5, 7])
    np.testing.assert_allclose(2 * difference_points(x, "backward") - 1, [1, 3, 5, 7])
    np.testing.assert_allclose(central_difference(u, 1.0), 2 * difference_points(x, "central"))
    np.testing.assert_allclose(central_second_difference(u, 1.0), [2, 2, 2])


def test_central_exact_for_quadratic_second_exact_for_cubic():
    x = np.linspace(-1.0, 1.0, 21)
    h = x[1] - x[0]
    u = x**3 - 2 * x**2 + x
    # central difference of a cubic: u'(x) + h^2/6 u''' = 3x^2 - 4x + 1 + h^2
    np.testing.assert_allclose(central_difference(u, h), 3 * x[1:-1]**2 - 4 * x[1:-1] + 1 + h**2,
                               atol=1e-12)
    np.testing.assert_allclose(central_second_difference(u, h), 6 * x[1:-1] - 4, atol=1e-10)


def test_axis_argument():
    x = np.linspace(0.0, 1.0, 11)
    h = x[1] - x[0]
    u2 = np.stack([x**2, 2 * x**2, 3 * x**2])          # shape (3, 11)
    d0 = central_second_difference(u2.T, h, axis=0)      # shape (9, 3)
    assert d0.shape == (9, 3)
    np.testing.assert_allclose(d0, np.array([2.0, 4.0, 6.0])[None, :] * np.ones((9, 1)),
                               atol=1e-9)
    np.testing.assert_allclose(central_second_difference(u2, h), d0.T)
    assert forward_difference(u2, h, axis=-1).shape == (3, 10)


def test_callables_match_arrays_and_are_vectorised():
    x = np.linspace(0.1, 1.0, 5)
    h = 1e-3
    for scheme in ("forward", "backward", "central"):
        d = derivative(np.sin, x, h, scheme)
        assert d.shape == x.shape
        np.testing.assert_allclose(d, np.cos(x), atol=1e-3)
    np.testing.assert_allclose(second_derivative(np.exp, x, 1e-3), np.exp(x), rtol=1e-5)
    assert isinstance(derivative(np.sin, 0.3, 1e-3), float)
    # the callable forward difference at x equals the array one on a grid starting at x
    grid = 0.3 + h * np.arange(2)
    assert derivative(np.sin, 0.3, h, "forward") == pytest.approx(
        forward_difference(np.sin(grid), h)[0], rel=1e-12)


def test_table_weights_are_consistent():
    # sum of weights is 0 (constants have zero derivative); first moment equals d! for d = 1,
    # second moment / 2 equals 1 for d = 2 (Taylor series, hand calculation)
    for s in STENCILS.values():
        assert sum(s.weights) == 0
        m1 = sum(w * o for w, o in zip(s.weights, s.offsets, strict=True))
        m2 = sum(w * o**2 for w, o in zip(s.weights, s.offsets, strict=True))
        if s.order == 1:
            assert m1 == 1
        else:
            assert (m1, m2 / 2) == (0, 1)


@pytest.mark.parametrize("h", [0.0, -1.0, float("nan"), float("inf")])
def test_bad_h(h):
    with pytest.raises(ValueError, match="h = "):
        forward_difference(np.arange(4.0), h)
    with pytest.raises(ValueError, match="h = "):
        derivative(np.sin, 1.0, h)


def test_bad_scheme_and_too_few_samples():
    with pytest.raises(ValueError, match="scheme = 'upwind'"):
        derivative(np.sin, 1.0, 0.1, "upwind")
    with pytest.raises(ValueError, match="scheme = 'central_second'"):
        derivative(np.sin, 1.0, 0.1, "central_second")
    with pytest.raises(ValueError, match="at least 3"):
        central_second_difference(np.array([1.0, 2.0]), 0.1)
    with pytest.raises(ValueError, match="at least 2"):
        forward_difference(np.array([1.0]), 0.1)
    with pytest.raises(ValueError, match="u = "):
        forward_difference(np.array(["a", "b"]), 0.1)
    with pytest.raises(ValueError, match="f = "):
        derivative(3.0, 1.0, 0.1)
