"""Figures and tables of lesson 02: the seed's pendulum.

Data come from :mod:`dem_edu.pendulum` (runs, reference solutions, ``work_precision``,
``compare_with_print``); this module only draws and formats.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from dem_edu import pendulum, tables
from dem_edu.errors import require_positive
from dem_edu.figures import Product
from dem_edu.figures.integrators import LABELS
from dem_edu.plotting import new_figure, work_precision_axes

__all__ = ["PRODUCTS", "seed_vs_exact_figure", "work_precision_figure", "error_vs_dt_figure",
           "energy_growth_figure", "table_csv", "comparison_markdown", "side_by_side_markdown"]

_COLORS = {"forward_euler": "tab:red", "semi_implicit_euler": "tab:orange",
           "leapfrog": "tab:green", "velocity_verlet": "tab:blue", "rk4": "tab:purple"}
_MARKERS = {"forward_euler": "o", "semi_implicit_euler": "s", "leapfrog": "^",
            "velocity_verlet": "v", "rk4": "D"}


def seed_vs_exact_figure(periods: float = 3.0, dts=(0.01, 0.001), *,
                         theta0: float = pendulum.SEED_THETA0) -> Figure:
    """θ(t) of the seed's scheme at each Δt [s] against the exact and small-angle solutions.

    Top: θ [rad] over ``periods`` exact periods.  Bottom: the scheme's error θ_n - θ(t_n)
    against the exact solution (it grows: the forward scheme gains energy every step).
    """
    periods = require_positive("periods", periods)
    T = pendulum.exact_period(theta0)
    t_end = periods * T
    fig, (ax, ax_err) = new_figure(2, 1, width=8.0, height=6.4, sharex=True)
    t = np.linspace(0.0, t_end, 2000)
    ax.plot(t, pendulum.exact_solution(t, theta0).theta, color="k", lw=2.5, alpha=0.6,
            label="exact (Jacobi sn)")
    ax.plot(t, pendulum.small_angle_solution(t, theta0).theta, color="0.5", ls=":", lw=1.5,
            label=r"small angle $\theta_0\cos\omega_0 t$")
    for dt, color in zip(dts, ("tab:red", "tab:orange", "tab:brown"), strict=False):
        run = pendulum.seed_scheme(dt, max(1, math.ceil(t_end / dt)), theta0=theta0)
        exact = pendulum.exact_solution(run.t, theta0)
        label = f"seed scheme, Δt = {dt:g} s"
        ax.plot(run.t, run.theta, color=color, lw=1.2, label=label)
        ax_err.plot(run.t, run.theta - exact.theta, color=color, lw=1.2, label=label)
    ax.set_ylabel(r"$\theta$ [rad]")
    ax.set_title(f"The seed's pendulum, θ0 = {theta0:.4f} rad: eqs. (5)-(7) against the "
                 "exact solution")
    ax.legend(loc="upper left", fontsize=8, ncols=2)
    ax_err.axhline(0.0, color="k", lw=0.5)
    ax_err.set_xlabel("t [s]")
    ax_err.set_ylabel(r"$\theta_n - \theta(t_n)$ [rad]")
    ax_err.legend(loc="upper left", fontsize=8)
    for a in (ax, ax_err):
        a.grid(True, alpha=0.3)
    return fig


def work_precision_figure(wp: pendulum.WorkPrecision) -> Figure:
    """Error over one period against cost: wall time [s] (left) and evaluations of α (right)."""
    fig, (ax_time, ax_evals) = new_figure(1, 2, width=11.0, height=4.4)
    error_label = r"max$_n|\theta_n - \theta(t_n)|$ over one period [rad]"
    work_precision_axes(ax_time, cost_label="wall time [s] (median)", error_label=error_label)
    work_precision_axes(ax_evals, cost_label="evaluations of α (n_evals)",
                        error_label=error_label)
    for c in wp.curves:
        style = {"color": _COLORS[c.method], "marker": _MARKERS[c.method], "ms": 4}
        ax_time.plot(c.wall_time, c.error, label=LABELS[c.method], **style)
        ax_evals.plot(c.n_evals, c.error, label=LABELS[c.method], **style)
    ax_time.set_title("speed against accuracy: wall time")
    ax_evals.set_title("speed against accuracy: right-hand-side evaluations")
    ax_evals.legend(fontsize=8)
    fig.suptitle(f"pendulum, θ0 = {wp.theta0:.4f} rad, one period T = {wp.period:.4f} s")
    return fig


def error_vs_dt_figure(wp: pendulum.WorkPrecision) -> Figure:
    """Error over one period against Δt [s], with each integrator's observed order."""
    fig, ax = new_figure(1, 1, width=7.0, height=4.8)
    work_precision_axes(ax, cost_label="Δt [s]",
                        error_label=r"max$_n|\theta_n - \theta(t_n)|$ [rad]")
    for c in wp.curves:
        ax.plot(c.dt, c.error, color=_COLORS[c.method], marker=_MARKERS[c.method], ms=4,
                label=f"{LABELS[c.method]} (order {c.observed_order:.2f})")
    ax.set_title("error over one period against the time step")
    ax.legend(fontsize=8)
    return fig


def energy_growth_figure(runs) -> Figure:
    """E/E0 against t [s] for each :class:`~dem_edu.pendulum.PendulumRun` (log scale)."""
    fig, ax = new_figure(1, 1, width=7.5, height=4.4)
    for run in runs:
        E = pendulum.energy(run.theta, run.omega, g=run.g, L=run.L)
        ax.plot(run.t, E / E[0], color=_COLORS.get(run.method),
                label=f"{LABELS[run.method]}, Δt = {run.dt:g} s "
                      f"(growth/step {run.growth_per_step:.6f})")
    ax.set_yscale("log")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("E / E0")
    ax.set_title("energy of the swing: the seed's forward scheme gains energy every step")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def table_csv(dt: float = 0.01, rows: int = 10) -> str:
    """The seed's table computed at Δt = ``dt`` [s]: header ``t,theta,omega,alpha``, 4 decimals."""
    return tables.pendulum_table(dt=dt, rows=rows)


def comparison_markdown(cmp: pendulum.TableComparison, *, only_disagreements: bool = False) -> str:
    """A Markdown table of the printed and computed values with each verdict and its reason."""
    head = ["| t [s] | quantity | printed | computed | verdict | why |",
            "| --- | --- | ---: | ---: | --- | --- |"]
    cells = cmp.disagreements if only_disagreements else cmp.cells
    cells = sorted(cells, key=lambda c: (c.row, c.quantity))
    body = [f"| {c.t:g} | {c.quantity} | {c.printed:.{c.decimals}f} | {c.computed:.5f} | "
            f"{c.verdict} | {c.explanation} |" for c in cells]
    return "\n".join(head + body) + "\n"


def side_by_side_markdown(cmp: pendulum.TableComparison) -> str:
    """A Markdown table: per row t, then θ, ω, α as printed and as computed (disagreements bold)."""
    head = ["| t [s] | θ printed | θ computed | ω printed | ω computed | α printed | α computed |",
            "| --- " + "| ---: " * 6 + "|"]
    body = []
    for row, t in enumerate(cmp.computed.t):
        parts = [f"{t:g}"]
        for q in ("theta", "omega", "alpha"):
            c = cmp.cell(q, row)
            mark = "" if c.verdict == "agrees" else "**"
            parts += [f"{mark}{c.printed:.{c.decimals}f}{mark}", f"{c.computed:.{c.decimals + 2}f}"]
        body.append("| " + " | ".join(parts) + " |")
    return "\n".join(head + body) + "\n"


def _work_precision(fast: bool) -> pendulum.WorkPrecision:
    if fast:
        return pendulum.work_precision(n_per_period=(16, 32, 64, 128), repeats=1)
    return pendulum.work_precision(repeats=5)


PRODUCTS = [
    Product(name="pendulum_seed_vs_exact.png",
            make=lambda fast: seed_vs_exact_figure(2.0 if fast else 5.0),
            description="the seed's scheme at dt = 0.01 s and 0.001 s against the exact and "
                        "small-angle solutions"),
    Product(name="pendulum_work_precision.png",
            make=lambda fast: work_precision_figure(_work_precision(fast)),
            description="pendulum: error at one period against wall time and against "
                        "evaluations of alpha, per integrator"),
    Product(name="pendulum_error_vs_dt.png",
            make=lambda fast: error_vs_dt_figure(_work_precision(fast)),
            description="pendulum: error at one period against dt, with observed orders"),
    Product(name="pendulum_energy.png",
            make=lambda fast: energy_growth_figure(
                [pendulum.simulate(0.01, 1000 if fast else 4000, m)
                 for m in ("forward_euler", "semi_implicit_euler", "velocity_verlet")]),
            description="pendulum energy: the seed's scheme grows, symplectic methods stay "
                        "bounded"),
    Product(name="pendulum_table_dt0.01.csv", make=lambda fast: table_csv(0.01, 10),
            description="the seed's pendulum table computed at dt = 0.01 s"),
    Product(name="pendulum_table_dt0.001.csv", make=lambda fast: table_csv(0.001, 10),
            description="the seed's pendulum table computed at dt = 0.001 s"),
]
