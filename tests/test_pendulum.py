"""The seed's pendulum: its tables against hand arithmetic, the exact solution against theory.

Every expected value is written out from the seed's eqs. (5)-(7), from the pendulum's theory
(series for the period, the ODE itself, energy) or from an independent solver (scipy's
solve_ivp); none is pasted from a run of the code under test.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from dem_edu import pendulum
from dem_edu.errors import UnstableTimeStepError
from dem_edu.integrate import METHODS

THETA0 = math.pi / 10
ALPHA0 = -10.0 * math.sin(THETA0)      # eq. (7) at t = 0 with m = 1, g = 10, L = 1
OMEGA0 = math.sqrt(10.0)               # sqrt(g/L)


def _alpha(theta: float) -> float:
    return -10.0 * math.sin(theta)


# ----------------------------------------------------------------------------- the tables

def test_first_rows_by_hand():
    """Eqs. (5)-(7) worked by hand for three steps at dt = 0.01."""
    dt = 0.01
    theta1, omega1 = THETA0 + 0.0 * dt, 0.0 + ALPHA0 * dt
    theta2, omega2 = theta1 + omega1 * dt, omega1 + _alpha(theta1) * dt
    theta3, omega3 = theta2 + omega2 * dt, omega2 + _alpha(theta2) * dt
    table = pendulum.seed_table(dt=dt, rows=4)
    assert table.t == pytest.approx([0.0, 0.01, 0.02, 0.03])
    assert table.theta == pytest.approx([THETA0, theta1, theta2, theta3], abs=1e-14)
    assert table.omega == pytest.approx([0.0, omega1, omega2, omega3], abs=1e-14)
    assert table.alpha == pytest.approx([_alpha(th) for th in (THETA0, theta1, theta2, theta3)],
                                        abs=1e-13)


def test_one_row_table_and_stability_number():
    table = pendulum.seed_table(dt=0.001, rows=1)
    assert table.t.shape == table.theta.shape == table.omega.shape == table.alpha.shape == (1,)
    assert table.theta[0] == THETA0 and table.omega[0] == 0.0
    run = pendulum.seed_scheme(0.01, 5)
    assert run.method == "forward_euler"
    assert run.stability_number == pytest.approx(OMEGA0 * 0.01)
    # forward Euler on the linearised pendulum: eigenvalues 1 +- i w0 dt
    assert run.growth_per_step == pytest.approx(math.sqrt(1.0 + (OMEGA0 * 0.01) ** 2))


@pytest.mark.parametrize("dt", [0.01, 0.001])
def test_agreeing_cells_agree_to_the_printed_precision(dt):
    cmp = pendulum.compare_with_print(dt)
    printed = pendulum.printed_table(dt)
    assert len(cmp.cells) == 3 * len(printed.t) == 30
    assert cmp.computed.t == pytest.approx(printed.t, abs=1e-12)
    agreeing = [c for c in cmp.cells if c.verdict == "agrees"]
    assert len(agreeing) >= 20
    for c in agreeing:
        assert abs(c.computed - c.printed) <= 0.5 * 10.0 ** -c.decimals + 1e-12, c
    assert all(c.verdict in pendulum.VERDICTS for c in cmp.cells)


def test_printed_precision_is_read_from_the_data():
    assert pendulum.printed_table(0.01).decimals == (4, 3, 3)    # the seed prints -3.090, -0.039
    assert pendulum.printed_table(0.001).decimals == (4, 4, 4)


# The disagreements diagnosed by hand (see the lesson).  (dt, quantity, row) -> verdict
DIAGNOSED = {
    (0.01, "omega", 1): "digit slip",
    (0.01, "omega", 4): "double rounding",
    (0.01, "omega", 8): "shifted by one step",
    (0.01, "omega", 9): "shifted by one step",
    (0.01, "alpha", 7): "double rounding",
    (0.01, "alpha", 8): "unexplained",
    (0.001, "theta", 8): "truncated",
    (0.001, "omega", 2): "sign slip",
    (0.001, "alpha", 1): "alpha from truncated theta",
}


def test_disagreements_are_exactly_the_diagnosed_ones():
    found = {(dt, c.quantity, c.row): c.verdict
             for dt in pendulum.PRINTED_DTS for c in pendulum.compare_with_print(dt).disagreements}
    assert found == DIAGNOSED


def test_dt001_omega_at_001_is_a_dropped_digit():
    c = pendulum.compare_with_print(0.01).cell("omega", 1)
    hand = 0.0 + ALPHA0 * 0.01                        # eq. (5): -0.0309017
    assert c.computed == pytest.approx(hand, abs=1e-15)
    assert f"{abs(hand):.4f}" == "0.0309" and c.printed == -0.039   # "0.0309" without its "0"


def test_dt001_omega_at_004_is_rounded_twice():
    dt = 0.01
    th1 = THETA0
    th2 = th1 + ALPHA0 * dt * dt
    th3 = th2 + (ALPHA0 + _alpha(th1)) * dt * dt
    hand = (ALPHA0 + _alpha(th1) + _alpha(th2) + _alpha(th3)) * dt      # eq. (5) summed
    c = pendulum.compare_with_print(dt).cell("omega", 4)
    assert c.computed == pytest.approx(hand, abs=1e-14)
    assert round(hand, 3) == -0.123 and round(hand, 4) == -0.1235   # once: -0.123; twice: -0.124
    assert c.printed == -0.124


def test_dt001_omega_from_008_is_one_step_late():
    cmp = pendulum.compare_with_print(0.01)
    table = pendulum.seed_table(0.01, 11)
    for row in (8, 9):
        c = cmp.cell("omega", row)
        # the printed value is omega one step later: omega^{t+dt} = omega^t + alpha^t dt
        later = table.omega[row] + table.alpha[row] * 0.01
        assert abs(c.printed - later) <= 0.00051
        assert abs(c.printed - c.computed) == pytest.approx(abs(table.alpha[row]) * 0.01,
                                                            abs=0.0006)


def test_dt001_alpha_at_008_is_not_explained_by_its_theta():
    c = pendulum.compare_with_print(0.01).cell("alpha", 8)
    theta_row = pendulum.compare_with_print(0.01).cell("theta", 8)
    assert theta_row.verdict == "agrees" and theta_row.printed == 0.3055
    # alpha from any theta that prints as 0.3055 lies in [-3.0085, -3.0072]: never -3.001
    assert -3.0086 < _alpha(0.30555) < _alpha(0.30545) < -3.0072
    assert c.printed == -3.001 and c.computed == pytest.approx(_alpha(theta_row.computed))


def test_dt0001_theta_at_0008_is_truncated():
    dt = 0.001
    # omega_n ~= n alpha0 dt (alpha changes by < 1e-3 relative in 8 steps), so
    # theta_8 = theta0 + dt (omega_1 + ... + omega_7) ~= theta0 + 28 alpha0 dt^2 = 0.3140728
    hand = THETA0 + 28 * ALPHA0 * dt * dt
    c = pendulum.compare_with_print(dt).cell("theta", 8)
    assert c.computed == pytest.approx(hand, abs=1e-8)
    assert round(hand, 4) == 0.3141 and math.floor(hand * 1e4) / 1e4 == 0.3140 == c.printed


def test_dt0001_omega_at_0002_has_the_wrong_sign():
    c = pendulum.compare_with_print(0.001).cell("omega", 2)
    hand = 2 * ALPHA0 * 0.001               # theta_1 = theta_0, so alpha_1 = alpha_0
    assert c.computed == pytest.approx(hand, abs=1e-15) and c.printed == 0.0062 == -round(hand, 4)


def test_dt0001_alpha_at_0001_used_a_truncated_theta():
    c = pendulum.compare_with_print(0.001).cell("alpha", 1)
    assert c.computed == ALPHA0             # eq. (6): theta_1 = theta_0 + 0 * dt exactly
    # -10 sin(0.3141) by its series: 0.3141 - 0.3141^3/6 + 0.3141^5/120
    x = 0.3141
    assert round(-10 * (x - x**3 / 6 + x**5 / 120), 4) == -3.0896 == c.printed


# ----------------------------------------------------------------------------- references

def test_exact_solution_starts_at_rest_and_is_symmetric():
    T = pendulum.exact_period()
    sol = pendulum.exact_solution(np.array([0.0, T / 4, T / 2, 3 * T / 4, T]))
    assert sol.theta == pytest.approx([THETA0, 0.0, -THETA0, 0.0, THETA0], abs=1e-12)
    assert sol.omega[0] == pytest.approx(0.0, abs=1e-12)
    assert sol.omega[1] < 0 < sol.omega[3]
    # energy: omega^2 / 2 = (g/L)(cos theta - cos theta0) at the bottom
    assert sol.omega[1] ** 2 / 2 == pytest.approx(10.0 * (1 - math.cos(THETA0)), rel=1e-12)


def test_exact_solution_satisfies_the_ode_by_finite_differences():
    t = np.linspace(0.0, 2.0, 41)
    h = 1e-3
    th = [pendulum.exact_solution(t + s * h).theta for s in (-1, 0, 1)]
    theta_tt = (th[0] - 2 * th[1] + th[2]) / h**2
    assert np.max(np.abs(theta_tt + 10.0 * np.sin(th[1]))) < 1e-5
    omega = pendulum.exact_solution(t).omega
    assert np.max(np.abs((th[2] - th[0]) / (2 * h) - omega)) < 1e-5


@pytest.mark.parametrize("theta0", [math.pi / 10, 2.5])
def test_exact_solution_matches_an_independent_solver(theta0):
    T = pendulum.exact_period(theta0)
    t = np.linspace(0.0, 2 * T, 50)
    ref = solve_ivp(lambda _, y: [y[1], -10.0 * math.sin(y[0])], (0.0, 2 * T), [theta0, 0.0],
                    t_eval=t, rtol=1e-11, atol=1e-12, method="DOP853")
    sol = pendulum.exact_solution(t, theta0)
    assert np.max(np.abs(sol.theta - ref.y[0])) < 1e-7
    assert np.max(np.abs(sol.omega - ref.y[1])) < 1e-7


def test_period_matches_its_series():
    T0 = 2 * math.pi * math.sqrt(1.0 / 10.0)
    assert pendulum.small_angle_period() == pytest.approx(T0, rel=1e-15)
    series = T0 * (1 + THETA0**2 / 16 + 11 * THETA0**4 / 3072)   # next term ~2e-7 relative
    assert pendulum.exact_period() == pytest.approx(series, rel=1e-6)
    assert pendulum.exact_period(2.0, g=9.81, L=2.0) > 2 * math.pi * math.sqrt(2.0 / 9.81)


def test_exact_reduces_to_small_angle_for_small_amplitude():
    theta0 = 1e-3
    t = np.linspace(0.0, 3.0, 200)
    exact = pendulum.exact_solution(t, theta0)
    small = pendulum.small_angle_solution(t, theta0)
    # phase error ~ w0 t theta0^2/16 ~ 6e-7 rad of phase at t = 3 s, times theta0
    assert np.max(np.abs(exact.theta - small.theta)) < 2e-9
    assert np.max(np.abs(exact.omega - small.omega)) < 2e-8
    assert small.period == pytest.approx(2 * math.pi / OMEGA0)


def test_small_angle_solution_is_the_seeds_cosine():
    t = np.array([0.0, 0.3, 1.1])
    sol = pendulum.small_angle_solution(t)
    assert sol.theta == pytest.approx(THETA0 * np.cos(OMEGA0 * t))
    assert sol.kind == "small-angle" and pendulum.exact_solution(t).kind == "exact"


def test_energy_is_kinetic_plus_potential():
    # at the bottom moving at 2 rad/s: 1/2 m L^2 w^2 = 2 J for m = 1, L = 1
    assert pendulum.energy(0.0, 2.0) == pytest.approx(2.0)
    assert pendulum.energy(math.pi / 2, 0.0, m=2.0, g=9.81, L=0.5) == pytest.approx(2 * 9.81 * 0.5)


# ----------------------------------------------------------------------------- integrators

EXPECTED_ORDER = {"forward_euler": 1, "semi_implicit_euler": 1, "leapfrog": 2,
                  "velocity_verlet": 2, "rk4": 4}


def test_observed_order_of_each_integrator_on_the_pendulum():
    wp = pendulum.work_precision(n_per_period=(64, 128, 256), repeats=1)
    assert [c.method for c in wp.curves] == list(METHODS)
    assert wp.period == pytest.approx(pendulum.exact_period())
    for curve in wp.curves:
        assert curve.observed_order == pytest.approx(EXPECTED_ORDER[curve.method], abs=0.15)
        assert np.all(np.diff(curve.error) < 0)
        assert curve.dt == pytest.approx(wp.period / np.array([64, 128, 256]))
        per_step = 4 if curve.method == "rk4" else 1
        assert list(curve.n_evals) == [1 + per_step * n for n in (64, 128, 256)]
        assert np.all(curve.wall_time > 0)
        assert curve.stability_number == pytest.approx(OMEGA0 * curve.dt)
    assert wp.curve("rk4").error[-1] < wp.curve("forward_euler").error[-1]


def test_period_error_is_the_max_over_the_period():
    e, run = pendulum.period_error("velocity_verlet", 100)
    exact = pendulum.exact_solution(run.t)
    assert run.t[-1] == pytest.approx(pendulum.exact_period())
    assert e == pytest.approx(np.max(np.abs(run.theta - exact.theta)))


def test_forward_euler_gains_energy_as_theory_says():
    # linearised: each step multiplies the energy by exactly 1 + (w0 dt)^2; small amplitude
    dt, n = 0.01, 600
    run = pendulum.seed_scheme(dt, n, theta0=0.01)
    E = pendulum.energy(run.theta, run.omega)
    assert np.all(np.diff(E) > 0)
    assert E[-1] / E[0] == pytest.approx((1 + (OMEGA0 * dt) ** 2) ** n, rel=1e-3)
    # the seed's own amplitude: the swing grows
    run = pendulum.seed_scheme(0.01, 1000)
    last_period = run.t > run.t[-1] - pendulum.exact_period()
    assert np.max(np.abs(run.theta[last_period])) > 1.2 * THETA0


def test_symplectic_integrators_keep_the_energy_bounded():
    for method in ("semi_implicit_euler", "leapfrog", "velocity_verlet"):
        run = pendulum.simulate(0.01, 1000, method)
        E = pendulum.energy(run.theta, run.omega)
        assert np.max(np.abs(E / E[0] - 1)) < 0.02, method


def test_leapfrog_is_refused_beyond_its_limit():
    with pytest.raises(UnstableTimeStepError) as info:
        pendulum.simulate(0.7, 10, "leapfrog")       # w0 dt = 2.21 > 2
    assert info.value.dt_max == pytest.approx(2 / OMEGA0)
    run = pendulum.simulate(0.7, 10, "leapfrog", allow_unstable=True)
    assert run.growth_per_step > 1
    assert pendulum.seed_scheme(0.7, 10).growth_per_step > 1      # never refused


@pytest.mark.parametrize("call, words", [
    (lambda: pendulum.seed_table(dt=0.0), ["dt", "0.0"]),
    (lambda: pendulum.seed_table(dt=float("nan")), ["dt", "nan"]),
    (lambda: pendulum.seed_table(rows=0), ["rows", "0"]),
    (lambda: pendulum.seed_table(rows=2.5), ["rows", "2.5"]),
    (lambda: pendulum.simulate(0.01, 10, "euler"), ["method", "euler", "rk4"]),
    (lambda: pendulum.simulate(0.01, 10, theta0=4.0), ["theta0", "4.0"]),
    (lambda: pendulum.exact_solution([0.0], g=-1.0), ["g", "-1.0"]),
    (lambda: pendulum.exact_solution([0.0, np.inf]), ["t"]),
    (lambda: pendulum.printed_table(0.02), ["dt", "0.02", "0.001"]),
    (lambda: pendulum.work_precision(n_per_period=(2, 4)), ["n_per_period", "2"]),
    (lambda: pendulum.work_precision(methods=("rk5",)), ["methods", "rk5"]),
    (lambda: pendulum.compare_with_print(0.01).cell("beta", 0), ["beta"]),
])
def test_bad_input_is_named(call, words):
    with pytest.raises(ValueError) as info:
        call()
    for w in words:
        assert w in str(info.value)


def test_seed_table_agrees_with_a_plain_loop_of_eqs_5_to_7():
    """A loop written from eqs. (5)-(7) (test-only cross-check of the vectorised integrator)."""
    dt, rows = 0.001, 25
    theta, omega, alpha = [THETA0], [0.0], [ALPHA0]
    for _ in range(rows - 1):
        omega.append(omega[-1] + alpha[-1] * dt)          # (5)
        theta.append(theta[-1] + omega[-2] * dt)           # (6): the old omega
        alpha.append(_alpha(theta[-1]))                    # (7) at the new theta
    table = pendulum.seed_table(dt=dt, rows=rows)
    assert table.theta == pytest.approx(theta, abs=1e-14)
    assert table.omega == pytest.approx(omega, abs=1e-14)
    assert table.alpha == pytest.approx(alpha, abs=1e-13)


def test_exact_solution_is_odd_in_the_release_angle():
    t = np.linspace(0.0, 4.0, 30)
    plus, minus = pendulum.exact_solution(t, 1.2), pendulum.exact_solution(t, -1.2)
    assert minus.theta == pytest.approx(-plus.theta, abs=1e-14)
    assert minus.omega == pytest.approx(-plus.omega, abs=1e-14)
    assert minus.period == plus.period
