"""SymPy truncation errors against hand-derived Taylor coefficients and measured errors."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from dem_edu.fd.truncation import (
    convergence_study,
    observed_order,
    optimal_step,
    roundoff_estimate,
    taylor_expansion,
    truncation_error,
)

x, h = sp.symbols("x h", real=True)
u = sp.Function("u")

# Hand derivation (seed, "Truncation Error"): subtract the Taylor rows and divide by h.
#   forward  (u(x+h)-u(x))/h - u'  = +h/2 u'' + h^2/6 u''' + ...
#   backward (u(x)-u(x-h))/h - u'  = -h/2 u'' + h^2/6 u''' - ...
#   central  (u(x+h)-u(x-h))/2h - u' = h^2/6 u''' + h^4/120 u^(5) + ...
#   second   (u(x+h)-2u+u(x-h))/h^2 - u'' = h^2/12 u'''' + h^4/360 u^(6) + ...
HAND = {
    "forward": (1, sp.Rational(1, 2), 2),
    "backward": (1, sp.Rational(-1, 2), 2),
    "central": (2, sp.Rational(1, 6), 3),
    "central_second": (2, sp.Rational(1, 12), 4),
}


@pytest.mark.parametrize("scheme", list(HAND))
def test_sympy_leading_term_matches_hand_derivation(scheme):
    te = truncation_error(scheme)
    p, C, q = HAND[scheme]
    assert (te.order, te.coefficient, te.derivative_order) == (p, C, q)
    assert sp.simplify(te.leading_term - C * h**p * sp.Derivative(u(x), (x, q))) == 0


def test_next_terms_of_the_series():
    assert truncation_error("central").series.coeff(h, 4) == sp.Derivative(u(x), (x, 5)) / 120
    assert truncation_error("central_second").series.coeff(h, 4) == \
        sp.Derivative(u(x), (x, 6)) / 360
    assert truncation_error("central").series.coeff(h, 3) == 0


def test_taylor_rows_of_the_seed():
    # u(x-h) = u - h u' + h^2/2 u'' - h^3/6 u''': the h^2 term is +1/2 in both rows
    back = taylor_expansion(-1, 4)
    fwd = taylor_expansion(1, 4)
    assert back.coeff(h, 2) == fwd.coeff(h, 2) == sp.Derivative(u(x), (x, 2)) / 2
    assert back.coeff(h, 3) == -fwd.coeff(h, 3)


@pytest.mark.parametrize("function", ["sin", "exp"])
@pytest.mark.parametrize("scheme", list(HAND))
def test_observed_order_and_coefficient_match_sympy(scheme, function):
    te = truncation_error(scheme)
    h_vals = np.geomspace(0.1, 0.1 / 32, 6)             # truncation dominates here
    study = convergence_study(scheme, h_vals, function=function, x0=0.7)
    fit = observed_order(study.h, study.error)            # all points, no masking
    assert fit.order == pytest.approx(te.order, abs=0.05)
    # e / h^p -> C u^(q)(x0); u^(q) of sin/exp at 0.7 written out by hand
    derivs = {"sin": [np.sin, np.cos, lambda t: -np.sin(t), lambda t: -np.cos(t)],
              "exp": [np.exp] * 4}[function]
    uq = derivs[te.derivative_order % 4](0.7)
    expected = float(te.coefficient) * uq
    measured = study.error[-1] / study.h[-1] ** te.order
    assert measured == pytest.approx(expected, rel=0.03)
    assert study.predicted_coefficient == pytest.approx(expected, rel=1e-12)


def test_observed_order_of_exact_power_laws():
    hh = np.array([0.4, 0.2, 0.1, 0.05])
    r = observed_order(hh, 3.0 * hh**1.5)
    assert r.order == pytest.approx(1.5, abs=1e-12)
    assert r.coefficient == pytest.approx(3.0, rel=1e-12)
    np.testing.assert_allclose(r.local, 1.5)
    assert observed_order(hh, -hh**2).order == pytest.approx(2.0)   # sign ignored


def test_roundoff_takes_over_at_tiny_h():
    h_vals = np.geomspace(1e-2, 1e-12, 21)
    study = convergence_study("central", h_vals)
    err = np.abs(study.error)
    i_min = int(np.argmin(err))
    assert 0 < i_min < len(h_vals) - 1
    assert err[-1] > 100 * err[i_min]                     # error grows again as h -> 1e-12
    assert not study.fit_mask[-1] and study.fit_mask[0]
    # the best step is near eps^(1/3) for central, eps^(1/2) for forward (orders of magnitude)
    eps = np.finfo(float).eps
    assert 0.1 < optimal_step("central") / eps ** (1 / 3) < 10
    assert 0.1 < optimal_step("forward") / eps ** (1 / 2) < 10
    assert roundoff_estimate("central_second", 1e-4) == pytest.approx(4 * eps / 1e-8)


def test_bad_input():
    with pytest.raises(ValueError, match="scheme = 'upwind'"):
        truncation_error("upwind")
    with pytest.raises(ValueError, match="error = "):
        observed_order([0.1, 0.05], [0.0, 1e-3])
    with pytest.raises(ValueError, match="h = "):
        observed_order([0.1, -0.05], [1e-2, 1e-3])
    with pytest.raises(ValueError, match="shape"):
        observed_order([0.1, 0.05, 0.02], [1e-2, 1e-3])
    with pytest.raises(ValueError, match="function = 'tan'"):
        convergence_study("central", [0.1, 0.05], function="tan")
    with pytest.raises(ValueError, match="h = "):
        convergence_study("central", [0.1])
