"""Von Neumann factor of FTCS against the update applied to Fourier modes, and its limits."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from dem_edu.fd import central_second_difference
from dem_edu.fd.stability import amplification_factor, ftcs_grid_modes, ftcs_von_neumann


def ftcs_periodic(T, alpha):
    """T^{n+1}_k = alpha (T_{k+1} + T_{k-1}) + (1 - 2 alpha) T_k on a periodic grid."""
    return alpha * (np.roll(T, -1, axis=-1) + np.roll(T, 1, axis=-1)) + (1 - 2 * alpha) * T


@pytest.mark.parametrize("alpha", [0.1, 0.25, 0.5, 0.7])
def test_G_equals_one_step_of_ftcs_on_a_fourier_mode(alpha):
    N = 32
    k = np.arange(N)
    m = np.arange(N)
    theta = 2 * np.pi * m / N                            # every mode a periodic grid of N holds
    modes = np.exp(1j * k[None, :] * theta[:, None])     # shape (N modes, N points)
    ratio = ftcs_periodic(modes, alpha) / modes       # same factor at every point
    np.testing.assert_allclose(ratio, ratio[:, :1] * np.ones((1, N)), atol=1e-12)
    np.testing.assert_allclose(ratio[:, 0].real, amplification_factor(alpha, theta), atol=1e-12)
    np.testing.assert_allclose(ratio[:, 0].imag, 0.0, atol=1e-12)


def test_symbolic_G_and_limit():
    vn = ftcs_von_neumann()
    a, t = sp.symbols("alpha theta")
    G = vn.G.subs({sp.Symbol("alpha", nonnegative=True): a, sp.Symbol("theta", real=True): t})
    # hand: alpha (e^{i t} + e^{-i t}) + 1 - 2 alpha = 1 - 2 alpha (1 - cos t) = 1 - 4a sin^2(t/2)
    assert sp.simplify(G - (1 - 2 * a * (1 - sp.cos(t)))) == 0
    assert vn.alpha_max == sp.Rational(1, 2)
    assert isinstance(vn.alpha_max, sp.Rational)
    assert sp.simplify(vn.G_min.subs(sp.Symbol("alpha", nonnegative=True), a) - (1 - 4 * a)) == 0


def test_stability_limit_numerically():
    theta = np.linspace(0, np.pi, 2001)
    assert np.max(np.abs(amplification_factor(0.5, theta))) <= 1 + 1e-15
    assert np.max(np.abs(amplification_factor(0.5 + 1e-6, theta))) > 1


def test_dirichlet_grid_modes_match_the_update():
    nx = 11
    alpha = 0.3
    gm = ftcs_grid_modes(alpha, nx)
    k = np.arange(nx)
    for m, (th, G) in enumerate(zip(gm.theta, gm.G, strict=True), start=1):
        T = np.sin(m * np.pi * k / (nx - 1))                  # zero at both ends
        T_new = T[1:-1] + alpha * central_second_difference(T, 1.0)   # dx = 1, alpha = k dt/dx^2
        np.testing.assert_allclose(T_new, G * T[1:-1], atol=1e-12)
        assert th == pytest.approx(m * np.pi / (nx - 1))


def test_seed_grid_growth_threshold():
    gm = ftcs_grid_modes(0.5, 11)
    # hand: theta_max = 9 pi / 10, threshold 1/(2 sin^2(9 pi / 20)) = 0.51254...
    assert gm.theta_max == pytest.approx(9 * np.pi / 10)
    assert gm.alpha_growth == pytest.approx(1 / (2 * np.sin(9 * np.pi / 20) ** 2))
    assert gm.alpha_growth == pytest.approx(0.5125, abs=1e-4)
    assert not ftcs_grid_modes(0.51, 11).growing          # beyond von Neumann, still bounded
    assert ftcs_grid_modes(0.52, 11).growing
    assert ftcs_grid_modes(0.6, 11).G_max_mode < -1
    assert gm.alpha_von_neumann == 0.5


def test_bad_input():
    with pytest.raises(ValueError, match="alpha = -0.1"):
        ftcs_grid_modes(-0.1, 11)
    with pytest.raises(ValueError, match="nx = 2"):
        ftcs_grid_modes(0.3, 2)
    with pytest.raises(ValueError, match="alpha"):
        amplification_factor(float("nan"), 1.0)
