"""The integrator figures plot the data they claim (read back from the axes), from theory."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dem_edu.figures.integrators import LABELS, plot_energy, plot_error_vs_cost, plot_stability
from dem_edu.integrate import METHODS, energy_history, oscillator_error_vs_cost, stability_curves


def test_energy_history_rows_follow_theory():
    h, n = 0.2, 50
    hist = energy_history(omega0=2.0, dt=h / 2.0, n_steps=n)
    assert hist.energy.shape == (len(METHODS), n + 1)
    assert hist.stability_number == pytest.approx(h)
    fe = hist.energy[METHODS.index("forward_euler")]
    np.testing.assert_allclose(fe / fe[0], (1 + h * h) ** np.arange(n + 1), rtol=1e-11)
    rk = hist.energy[METHODS.index("rk4")]
    np.testing.assert_allclose(rk / rk[0], (1 - h**6 / 72 + h**8 / 576) ** np.arange(n + 1),
                               rtol=1e-11)


def test_energy_figure_plots_the_relative_energy():
    hist = energy_history(omega0=1.0, dt=0.1, n_steps=30)
    fig = plot_energy(hist)
    left, right = fig.axes[:2]
    assert len(left.get_lines()) == len(METHODS)
    for line, m, row in zip(left.get_lines(), METHODS, hist.energy, strict=True):
        assert line.get_label().startswith(LABELS[m])
        np.testing.assert_allclose(line.get_ydata(), row / row[0])
        np.testing.assert_allclose(line.get_xdata(), hist.t)
    labels = [ln.get_label() for ln in right.get_lines() if not ln.get_label().startswith("_")]
    assert LABELS["forward_euler"] not in labels and LABELS["velocity_verlet"] in labels


def test_stability_figure_plots_growth_with_limits():
    h = np.linspace(0.0, 3.5, 36)
    curves = stability_curves(h)
    fig = plot_stability(curves)
    ax = fig.axes[0]
    lines = [ln for ln in ax.get_lines() if ln.get_label() in LABELS.values()]
    assert [ln.get_label() for ln in lines] == [LABELS[m] for m in METHODS]
    fe = np.asarray(lines[METHODS.index("forward_euler")].get_ydata())
    np.testing.assert_allclose(fe, np.sqrt(1 + h**2), rtol=1e-9)
    # vertical limit markers at ω0Δt = 2 and 2√2
    vertical = sorted({float(ln.get_xdata()[0]) for ln in ax.get_lines()
                       if len(set(ln.get_xdata())) == 1 and len(ln.get_xdata()) == 2})
    assert vertical == pytest.approx([2.0, 2 * math.sqrt(2)])


def test_stability_curves_reject_negative_steps():
    with pytest.raises(ValueError, match="omega0_dt"):
        stability_curves([0.1, -0.2])


def test_energy_history_refuses_unknown_method():
    with pytest.raises(ValueError, match="method"):
        energy_history(methods=("euler",))


def test_error_vs_cost_orders_and_counts():
    data = oscillator_error_vs_cost(METHODS, (128, 256, 512), repeats=1)
    expected = {"forward_euler": 1, "semi_implicit_euler": 1, "leapfrog": 2,
                "velocity_verlet": 2, "rk4": 4}
    for m, p, ev in zip(data.methods, data.order, data.n_evals, strict=True):
        assert p == pytest.approx(expected[m], abs=0.1)
        per_step = 4 if m == "rk4" else 1
        np.testing.assert_array_equal(ev, 1 + per_step * np.array([128, 256, 512]))
    fig = plot_error_vs_cost(data)
    line = fig.axes[0].get_lines()[METHODS.index("rk4")]
    np.testing.assert_allclose(line.get_ydata(), data.error[METHODS.index("rk4")])


def test_error_vs_cost_needs_two_counts():
    with pytest.raises(ValueError, match="n_per_period"):
        oscillator_error_vs_cost(n_per_period=(16,))
    with pytest.raises(ValueError, match="n_per_period"):
        oscillator_error_vs_cost(n_per_period=(2, 16))
