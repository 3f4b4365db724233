"""The seed's heat bar: table, stability, breaking it, analytical solution, convergence.

Expected values come from exact rational arithmetic written out here, from theory (von Neumann
amplification factors, orders of accuracy, the maximum principle) or from independent methods
(the matrix exponential of the semi-discrete system, the method-of-images Green's function).
"""

from __future__ import annotations

import csv
import math
from fractions import Fraction
from importlib.resources import files

import numpy as np
import pytest
from scipy.linalg import expm

from dem_edu import heat
from dem_edu.errors import SimulationDiverged, UnstableTimeStepError

# -- the seed's table ------------------------------------------------------------------------


def exact_rational_table(alpha: Fraction, levels: int = 7) -> list[list[Fraction]]:
    """Seed eq. (5) in exact fractions, one grid point at a time (the loop version)."""
    T = [Fraction(20)] * 11
    T[5] = Fraction(100)
    cols = [T[:]]
    for _ in range(levels - 1):
        T = [T[0]] + [alpha * (T[k + 1] + T[k - 1]) + (1 - 2 * alpha) * T[k]
                      for k in range(1, 10)] + [T[10]]
        cols.append(T[:])
    return cols          # cols[n-1][k-1]


def printed_table() -> list[list[str]]:
    text = (files("dem_edu") / "data" / "heat_bar_table.csv").read_text()
    return list(csv.reader(text.splitlines()))


def test_table_layout():
    tab = heat.seed_table()
    assert list(tab.k) == [1, 2, 3, 4, 5, 6] and list(tab.n) == [1, 2, 3, 4, 5, 6, 7]
    assert tab.T.shape == (6, 7)
    assert tab.alpha == pytest.approx(1e-3 * 50 / 1**2)
    assert np.all(tab.T[:, 0] == [20, 20, 20, 20, 20, 100])     # n = 1 is t = 0
    assert np.all(tab.T[0] == 20)                                # k = 1 is the boundary


def test_table_equals_exact_rational_arithmetic():
    cols = exact_rational_table(Fraction(1, 20))
    tab = heat.seed_table()
    exact = np.array([[float(cols[n][k]) for n in range(7)] for k in range(6)])
    np.testing.assert_allclose(tab.T, exact, rtol=0, atol=1e-11)


def test_printed_table_agrees_to_its_precision():
    """Every printed value is the exact value rounded to its printed digits (half a unit of the
    last place, inclusive). Two exact values are ties, 20.00225 (k=2, n=6) and 33.36525
    (k=5, n=6): the seed rounds the first up (20.0023) and the second down (33.3652), so its
    rounding is inconsistent at ties, but no printed value is an arithmetic slip."""
    cols = exact_rational_table(Fraction(1, 20))
    rows = printed_table()
    assert rows[0] == ["k"] + [f"n={n}" for n in range(1, 8)]
    ties = []
    for row in rows[1:]:
        k = int(row[0])
        for n, text in enumerate(row[1:], start=1):
            decimals = len(text.split(".")[1]) if "." in text else 0
            half_ulp = Fraction(1, 2 * 10**decimals)
            diff = abs(cols[n - 1][k - 1] - Fraction(text))
            assert diff <= half_ulp, f"k={k}, n={n}: printed {text}, exact {cols[n-1][k-1]}"
            if diff == half_ulp:
                ties.append((k, n))
    assert ties == [(2, 6), (5, 6)]


def test_table_other_dx_keeps_the_physics():
    tab = heat.seed_table(dx=0.5, levels=3)
    assert list(tab.k) == list(range(1, 12)) and tab.T.shape == (11, 3)
    assert tab.T[-1, 0] == 100 and np.all(tab.T[:-1, 0] == 20)
    a = 1e-3 * 50 / 0.25
    assert tab.T[-1, 1] == pytest.approx(2 * a * 20 + (1 - 2 * a) * 100)


# -- alpha and refusal -----------------------------------------------------------------------


@pytest.mark.parametrize("dt, dx, alpha", [
    (25, 1, 0.025), (50, 1, 0.05), (500, 1, 0.5), (50, 0.5, 0.2),
    (50, 1 / 3, 0.45), (25, 1 / 3, 0.225)])
def test_six_cases_alpha(dt, dx, alpha):
    assert heat.alpha_number(1e-3, dt, dx) == pytest.approx(alpha, rel=1e-12)


def test_six_cases_are_all_stable_and_run_to_t_final():
    runs = heat.six_cases()
    assert [(r.dt, r.dx) for r in runs] == list(heat.SIX_CASES)
    for r in runs:
        assert r.stable and r.t[-1] == pytest.approx(1500.0)
        assert r.T.min() >= 20 - 1e-12 and r.T.max() <= 100 + 1e-12


def test_marginal_case_runs_and_flips():
    """alpha = 1/2 exactly: one step by hand, T_6 = 0.5*(20+20) + 0*100 = 20, T_5 = 60."""
    r = heat.ftcs(dt=500.0, dx=1.0, nt=3)
    assert r.alpha == 0.5
    assert r.T[1, 5] == pytest.approx(20.0) and r.T[1, 4] == pytest.approx(60.0)
    # at dx = 1/3 m the marginal dt = (1/9)/(2e-3) = 500/9 s is not exactly representable
    r = heat.ftcs(dt=500 / 9, dx=1 / 3, nt=2)
    assert r.alpha == pytest.approx(0.5)


def test_refusal_names_alpha_limit_and_largest_dt():
    with pytest.raises(UnstableTimeStepError) as info:
        heat.ftcs(dt=600.0)
    err = info.value
    assert err.name == "alpha" and err.value == pytest.approx(0.6) and err.limit == 0.5
    assert err.dt_max == pytest.approx(1.0**2 / (2 * 1e-3))          # 500 s
    for word in ("alpha", "0.6", "0.5", "500"):
        assert word in str(err)
    with pytest.raises(UnstableTimeStepError):
        heat.seed_table(dt=510.0)
    with pytest.raises(UnstableTimeStepError) as info:
        heat.ftcs(dt=60.0, dx=1 / 3)
    assert info.value.dt_max == pytest.approx((1 / 9) / 2e-3)


def test_largest_stable_dt():
    assert heat.largest_stable_dt(1e-3, 0.5) == pytest.approx(0.25 / 2e-3)
    assert heat.largest_stable_dt(1e-3, 1.0) == pytest.approx(500.0)


def test_alpha_max_matches_von_neumann_derivation():
    stability = pytest.importorskip("dem_edu.fd.stability")
    assert float(stability.ftcs_von_neumann().alpha_max) == heat.ALPHA_MAX


# -- breaking it -----------------------------------------------------------------------------


def dt_for(alpha: float, dx: float = 1.0) -> float:
    return alpha * dx**2 / 1e-3


def test_alpha_049_bounded_and_maximum_principle():
    r = heat.ftcs(dt=dt_for(0.49), nt=400)
    assert r.T.min() >= 20.0 - 1e-12 and r.T.max() <= 100.0 + 1e-12
    # every step is a convex combination, so the spread can only shrink
    spread = r.T.max(axis=1) - r.T.min(axis=1)
    assert np.all(np.diff(spread) <= 1e-12)


def test_alpha_051_violates_maximum_principle_but_does_not_grow():
    r = heat.ftcs(dt=dt_for(0.51), nt=400, allow_unstable=True)
    # first step at the centre by hand: 2*0.51*20 + (1 - 1.02)*100 = 18.4 < 20
    assert r.T[1, 5] == pytest.approx(2 * 0.51 * 20 + (1 - 2 * 0.51) * 100)
    assert r.T.min() < 20.0
    # below the grid's growth threshold 0.5126 no mode grows: |G_9| = |1 - 2.04 sin^2(9pi/20)|
    g9 = abs(1 - 4 * 0.51 * math.sin(9 * math.pi / 20)**2)
    assert g9 < 1
    assert np.abs(r.T[-1] - 20).max() < np.abs(r.T[0] - 20).max()


def test_alpha_06_grows_at_the_highest_grid_mode_rate():
    r = heat.ftcs(dt=dt_for(0.6), nt=200, allow_unstable=True)
    amp = np.abs(r.T - 20).max(axis=1)
    assert amp[-1] > 1e20 * amp[0]
    g9 = abs(1 - 4 * 0.6 * math.sin(9 * math.pi / 20)**2)      # 1.3413, the fastest mode
    rate = (amp[-1] / amp[-51]) ** (1 / 50)
    assert rate == pytest.approx(g9, rel=1e-6)


def test_divergence_is_caught_with_its_step():
    with pytest.raises(SimulationDiverged) as info:
        heat.ftcs(dt=dt_for(0.6), nt=5000, allow_unstable=True)
    # the highest mode (amplitude 16 at t = 0, |G_9| = 1.3413) reaches 1.8e308 at
    # n = ln(1.8e308/16)/ln(1.3413) ~ 2408; the stencil's sums overflow a step or two earlier
    assert 2380 < info.value.step < 2450


# -- analytical solution and convergence -----------------------------------------------------


def green_images(x, t, kappa=1e-3, L=10.0):
    """Method of images: the hat 80*max(0, 1-|xi-5|) spread by the heat kernel, odd images."""
    xi = np.linspace(4.0, 6.0, 40001)
    u0 = 80.0 * np.clip(1 - np.abs(xi - 5.0), 0, None)
    s = 4 * kappa * t
    total = np.zeros_like(x)
    for n in range(-3, 4):
        kern = (np.exp(-(x[:, None] - xi + 2 * n * L)**2 / s)
                - np.exp(-(x[:, None] + xi + 2 * n * L)**2 / s))
        total += np.trapezoid(kern * u0, xi, axis=1) / math.sqrt(math.pi * s)
    return 20.0 + total


def test_analytical_matches_method_of_images():
    x0 = heat.grid(10.0, 1.0)
    T0 = heat.initial_profile(x0)
    x = np.linspace(0, 10, 41)
    for t in (50.0, 1500.0, 20000.0):
        np.testing.assert_allclose(heat.analytical(x, [t], x0, T0)[0], green_images(x, t),
                                   atol=1e-6)


def test_analytical_at_t0_is_the_interpolant_and_ends_are_held():
    x0 = heat.grid(10.0, 1.0)
    T0 = heat.initial_profile(x0)
    x = np.linspace(0, 10, 101)
    T = heat.analytical(x, [0.0, 1e-6, 300.0], x0, T0)
    np.testing.assert_allclose(T[0], 20 + 80 * np.clip(1 - np.abs(x - 5), 0, None))
    np.testing.assert_allclose(T[1], T[0], atol=0.05)           # continuous as t -> 0
    assert T[2, 0] == pytest.approx(20) and T[2, -1] == pytest.approx(20)


def test_second_order_in_dx_at_fixed_alpha():
    """Error ~ Dx^2 (with Dt = alpha Dx^2/kappa): halving Dx divides the error by 4."""
    x0 = heat.grid(10.0, 1.0)
    T0 = heat.initial_profile(x0)
    errors = []
    for dx in (1 / 2, 1 / 4, 1 / 8):
        nt = round(1500 / dt_for(0.25, dx))
        r = heat.ftcs(dt=1500 / nt, dx=dx, nt=nt, width=1.0)
        errors.append(heat.max_error(r, x0, T0)[-1])
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    np.testing.assert_allclose(orders, 2.0, atol=0.1)


def test_first_order_in_dt_against_the_semi_discrete_solution():
    """Fixing the grid, FTCS converges to exp(t A) T0 (A = kappa/Dx^2 tridiag(1, -2, 1))
    at first order in Dt: the time error alone."""
    dx, kappa, t_final = 1.0, 1e-3, 1500.0
    n = 9
    A = kappa / dx**2 * (np.diag(-2 * np.ones(n)) + np.diag(np.ones(n - 1), 1)
                         + np.diag(np.ones(n - 1), -1))
    u0 = np.zeros(n)
    u0[4] = 80.0
    exact = 20.0 + expm(t_final * A) @ u0
    errors = []
    for dt in (100.0, 50.0, 25.0, 12.5):
        r = heat.ftcs(dt=dt, dx=dx, nt=round(t_final / dt))
        errors.append(np.abs(r.T[-1, 1:-1] - exact).max())
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    np.testing.assert_allclose(orders, 1.0, atol=0.1)


def test_work_precision_data():
    wp = heat.work_precision(dxs=(1 / 2, 1 / 4), alphas=(0.25,), repeats=1)
    assert wp.error.shape == wp.updates.shape == wp.seconds.shape == (2,)
    assert np.all(wp.alpha <= 0.25 + 1e-12)
    nt = np.round(1500 / wp.dt)
    np.testing.assert_array_equal(wp.updates, nt * (10 / wp.dx - 1))
    assert wp.error[1] < wp.error[0] / 3                         # ~ Dx^2
    assert np.all(wp.seconds > 0)


# -- bad input -------------------------------------------------------------------------------


@pytest.mark.parametrize("kwargs, words", [
    (dict(dt=0.0), ["dt", "0"]),
    (dict(dt=-50.0), ["dt", "-50"]),
    (dict(dx=0.0), ["dx", "0"]),
    (dict(dx=-1.0), ["dx", "-1"]),
    (dict(L=0.0), ["L", "0"]),
    (dict(L=-10.0), ["L", "-10"]),
    (dict(dt=float("nan")), ["dt", "nan"]),
    (dict(kappa=float("nan")), ["kappa", "nan"]),
    (dict(T_c=float("nan")), ["T_c", "nan"]),
    (dict(dx=3.0), ["dx", "3", "L = 10", "divide"]),
    (dict(dx=0.3), ["dx", "0.3", "divide"]),
    (dict(dx=2.0), ["dx", "2", "even"]),                  # 5 intervals: no centre grid point
    (dict(nt=-1), ["nt", "-1"]),
    (dict(nt=2.5), ["nt", "2.5"]),
])
def test_bad_input_is_refused_clearly(kwargs, words):
    with pytest.raises(ValueError) as info:
        heat.ftcs(**kwargs)
    assert not isinstance(info.value, UnstableTimeStepError)
    for word in words:
        assert word in str(info.value)


def test_dx_one_third_is_accepted_despite_rounding():
    r = heat.ftcs(dx=1 / 3, nt=1)
    assert r.x.size == 31 and r.x[15] == pytest.approx(5.0) and r.T[0, 15] == 100


def test_bad_levels():
    with pytest.raises(ValueError, match="levels"):
        heat.seed_table(levels=0)


def test_each_grid_mode_is_multiplied_by_its_von_neumann_factor():
    """c_m^{n+1} = G_m c_m^n with G_m = 1 - 4 alpha sin^2(m pi / 20) on the seed's grid."""
    for a in (0.05, 0.49, 0.6):
        r = heat.ftcs(dt=dt_for(a), nt=10, allow_unstable=True)
        c = heat.mode_amplitudes(r)
        m = np.arange(1, 10)
        G = 1 - 4 * a * np.sin(m * np.pi / 20) ** 2
        np.testing.assert_allclose(c[1:], c[:-1] * G, rtol=1e-9, atol=1e-9)
    # the spike's modes at t = 0 by hand: (2/10) * 80 * sin(m pi / 2) -> 16, 0, -16, 0, ...
    np.testing.assert_allclose(c[0], 16 * np.sin(m * np.pi / 2), atol=1e-12)
