"""Figures of lesson 04: energy behaviour and stability of the time integrators.

Data come from :mod:`dem_edu.integrate` (``energy_history``, ``stability_curves``); this module
only draws.  The pendulum's work-precision diagram belongs to :mod:`dem_edu.figures.pendulum`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter

from dem_edu.figures import Product
from dem_edu.integrate import (
    METHODS,
    EnergyHistory,
    OscillatorCost,
    StabilityCurves,
    energy_history,
    oscillator_error_vs_cost,
    stability_curves,
)
from dem_edu.plotting import new_figure, work_precision_axes

__all__ = ["PRODUCTS", "LABELS", "plot_energy", "plot_stability", "plot_error_vs_cost",
           "energy_figure", "stability_figure", "error_vs_cost_figure"]

#: Display names of the methods, used as line labels everywhere.
LABELS = {
    "forward_euler": "forward Euler",
    "semi_implicit_euler": "semi-implicit Euler",
    "leapfrog": "leapfrog",
    "velocity_verlet": "velocity Verlet",
    "rk4": "RK4",
}

_STYLE = {
    "forward_euler": {"color": "tab:red"},
    "semi_implicit_euler": {"color": "tab:orange"},
    "leapfrog": {"color": "tab:green", "lw": 3.0, "alpha": 0.5},
    "velocity_verlet": {"color": "tab:blue", "ls": "--"},
    "rk4": {"color": "tab:purple"},
}


def plot_energy(history: EnergyHistory) -> Figure:
    """E/E0 against t for each method: all on a log scale (left), the bounded ones (right).

    Left: forward Euler's growth by (1 + (ω0Δt)²) per step against the others' flat lines.
    Right: the relative energy error E/E0 - 1 of the methods that do not blow up.
    """
    fig, (ax_all, ax_zoom) = new_figure(1, 2, width=11.0, height=4.2)
    e0 = history.energy[:, :1]
    rel = history.energy / e0
    for m, row, rho in zip(history.methods, rel, history.growth_per_step, strict=True):
        ax_all.plot(history.t, row, label=f"{LABELS[m]} (ρ = {rho:.4f})", **_STYLE[m])
        if m != "forward_euler":
            ax_zoom.plot(history.t, row - 1.0, label=LABELS[m], **_STYLE[m])
    ax_all.set_yscale("log")
    ax_all.set_xlabel("t [s]")
    ax_all.set_ylabel("E / E0")
    ax_all.set_title(f"undamped oscillator, ω0Δt = {history.stability_number:.3g}")
    ax_all.legend(fontsize=8)
    ax_zoom.axhline(0.0, color="k", lw=0.5)
    ax_zoom.set_xlabel("t [s]")
    ax_zoom.set_ylabel("E / E0 - 1")
    ax_zoom.set_title("bounded (symplectic) vs slowly dissipating (RK4)")
    ax_zoom.legend(fontsize=8)
    return fig


def plot_stability(curves: StabilityCurves) -> Figure:
    """Growth per step ρ(G) against ω0Δt for each method, with each finite limit marked."""
    fig, ax = new_figure(width=7.0, height=4.5)
    for m, row in zip(curves.methods, curves.growth, strict=True):
        ax.plot(curves.omega0_dt, row, label=LABELS[m], **_STYLE[m])
    ax.axhline(1.0, color="k", lw=0.8)
    marked = set()
    for limit in curves.limits:
        if limit > 0 and limit not in marked:
            marked.add(limit)
            ax.axvline(limit, color="0.4", ls=":", lw=1.2)
            name = "2" if np.isclose(limit, 2.0) else "2√2"
            ax.annotate(f"ω0Δt = {name}", (limit, 1.0), xytext=(4, 40),
                        textcoords="offset points", rotation=90, fontsize=8, color="0.3")
    ax.set_yscale("log")
    ax.set_xlabel("ω0Δt [-]")
    ax.set_ylabel("growth per step ρ(G) [-]")
    ax.set_title("stability on x'' = -ω0² x: ρ ≤ 1 is stable")
    ax.text(0.02, 0.03, "semi-implicit Euler, leapfrog and velocity Verlet share one curve",
            transform=ax.transAxes, fontsize=8, color="0.3")
    ax.legend(fontsize=8)
    return fig


def plot_error_vs_cost(data: OscillatorCost) -> Figure:
    """Work-precision on the oscillator: error over a period against evaluations and wall time."""
    fig, (ax_evals, ax_wall) = new_figure(1, 2, width=11.0, height=4.2)
    work_precision_axes(ax_evals, cost_label="evaluations of a(x, v, t) per period",
                        error_label="max error over one period [m]")
    work_precision_axes(ax_wall, cost_label="wall time per period [s]",
                        error_label="max error over one period [m]")
    for m, err, ev, wall, p in zip(data.methods, data.error, data.n_evals, data.wall_time,
                                   data.order, strict=True):
        style = {**_STYLE[m], "marker": "o", "ms": 4}
        ax_evals.plot(ev, err, label=f"{LABELS[m]} (order {p:.2f})", **style)
        ax_wall.plot(wall, err, label=LABELS[m], **style)
    ax_wall.xaxis.set_minor_formatter(NullFormatter())  # a short decade: major labels only
    ax_evals.set_title(f"oscillator, ω0 = {data.omega0:g} rad/s, one period")
    ax_evals.legend(fontsize=8)
    ax_wall.legend(fontsize=8)
    return fig


def energy_figure(fast: bool = False) -> Figure:
    """Energy vs time on the oscillator, ω0Δt = 0.1, 10 periods (2 in the fast version)."""
    n_steps = 126 if fast else 628
    return plot_energy(energy_history(omega0=1.0, dt=0.1, n_steps=n_steps, methods=METHODS))


def stability_figure(fast: bool = False) -> Figure:
    """Growth per step vs ω0Δt in [0, 3.5] for every method."""
    h = np.linspace(0.0, 3.5, 71 if fast else 351)
    return plot_stability(stability_curves(h, METHODS))


def error_vs_cost_figure(fast: bool = False) -> Figure:
    """Error against cost on the oscillator, 8 to 1024 steps per period (to 64 when fast)."""
    counts = (8, 16, 32, 64) if fast else (8, 16, 32, 64, 128, 256, 512, 1024)
    return plot_error_vs_cost(oscillator_error_vs_cost(METHODS, counts, repeats=1 if fast else 5))


PRODUCTS = [
    Product(name="integrators_energy.png", make=energy_figure,
            description="Energy against time on the undamped oscillator for each integrator"),
    Product(name="integrators_stability.png", make=stability_figure,
            description="Growth per step against ω0Δt for each integrator, limits marked"),
    Product(name="integrators_error_vs_cost.png", make=error_vs_cost_figure,
            description="Oscillator error over one period against evaluations and wall time"),
]
