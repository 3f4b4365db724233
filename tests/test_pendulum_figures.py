"""The pendulum figures plot the data the physics module computes (data checked, not pixels)."""

from __future__ import annotations

import csv
import io
import math

import numpy as np
import pytest

from dem_edu import pendulum
from dem_edu.figures import pendulum as figs


@pytest.mark.parametrize("dt", [0.01, 0.001])
def test_table_csv_is_the_computed_table_to_four_decimals(dt):
    rows = list(csv.reader(io.StringIO(figs.table_csv(dt, 10))))
    assert rows[0] == ["t", "theta", "omega", "alpha"] and len(rows) == 11
    assert [float(r[0]) for r in rows[1:]] == pytest.approx([dt * i for i in range(10)])
    # first row by hand: theta0 = pi/10, omega = 0, alpha0 = -(g/L) sin(theta0)
    assert rows[1][1:] == [f"{math.pi / 10:.4f}", "0.0000", f"{-10 * math.sin(math.pi / 10):.4f}"]
    assert all(len(c.split(".")[1]) == 4 for r in rows[1:] for c in r[1:])


def test_work_precision_figure_plots_the_curves():
    wp = pendulum.work_precision(methods=("forward_euler", "rk4"), n_per_period=(16, 32),
                                 repeats=1)
    fig = figs.work_precision_figure(wp)
    ax_time, ax_evals = fig.axes[:2]
    for ax, cost in ((ax_time, "wall_time"), (ax_evals, "n_evals")):
        assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
        for line, curve in zip(ax.get_lines(), wp.curves, strict=True):
            assert np.array_equal(line.get_xdata(), getattr(curve, cost))
            assert np.array_equal(line.get_ydata(), curve.error)


def test_seed_vs_exact_figure_draws_the_scheme_and_the_references():
    fig = figs.seed_vs_exact_figure(1.0, dts=(0.01,))
    labels = [line.get_label() for line in fig.axes[0].get_lines()]
    assert any("exact" in s for s in labels) and any("small angle" in s for s in labels)
    [scheme] = [line for line in fig.axes[0].get_lines() if "0.01" in line.get_label()]
    run = pendulum.seed_scheme(0.01, len(scheme.get_xdata()) - 1)
    assert np.array_equal(scheme.get_ydata(), run.theta)


def test_comparison_markdown_lists_each_disagreement():
    cmp = pendulum.compare_with_print(0.001)
    text = figs.comparison_markdown(cmp, only_disagreements=True)
    assert len(text.strip().splitlines()) == 2 + len(cmp.disagreements)
    assert "sign slip" in text and "truncated" in text
