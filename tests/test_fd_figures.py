"""The fd figures plot the data they claim: |error| per stencil, G(theta) per alpha."""

from __future__ import annotations

import numpy as np

from dem_edu.figures.fd import LABELS, convergence_studies, plot_convergence, plot_von_neumann


def test_convergence_lines_carry_the_errors_and_show_the_orders():
    studies = convergence_studies(h_min=1e-3, h_max=0.1, n=7)    # truncation-dominated
    fig = plot_convergence(studies)
    [ax] = fig.axes
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    lines = {line.get_label(): line for line in ax.get_lines()}
    for st in studies:
        [line] = [v for k, v in lines.items() if k.startswith(LABELS[st.scheme] + ":")]
        np.testing.assert_allclose(line.get_xdata(), st.h)
        np.testing.assert_allclose(line.get_ydata(), np.abs(st.error))
        # slopes read back from the plotted data: 1 for one-sided, 2 for centred stencils
        slope = np.polyfit(np.log(line.get_xdata()), np.log(line.get_ydata()), 1)[0]
        assert abs(slope - (1 if st.scheme in ("forward", "backward") else 2)) < 0.05
    assert any(k.startswith("slope 1") for k in lines)
    assert any(k.startswith("slope 2") for k in lines)


def test_von_neumann_lines_are_one_minus_four_alpha_sin_squared():
    fig = plot_von_neumann(alphas=(0.25, 0.6), nx=11)
    [ax] = fig.axes
    curves = [line for line in ax.get_lines() if line.get_label().startswith("α = ")]
    assert [c.get_label() for c in curves] == ["α = 0.25", "α = 0.6"]
    for a, c in zip((0.25, 0.6), curves, strict=True):
        th = np.asarray(c.get_xdata())
        np.testing.assert_allclose(c.get_ydata(), 1 - 4 * a * np.sin(th / 2) ** 2, atol=1e-12)
