"""Figures and the table of the heat-bar lesson (lesson 03), drawn from :mod:`dem_edu.heat`.

``heat_six_cases.png``      the seed's six temperature evolutions (its "Temperature Evolution")
``heat_break_it.png``       FTCS at α = 0.49, 0.51 and 0.6: the maximum principle, then growth
``heat_work_precision.png`` error at t = 1500 s against cost (grid-point updates, wall time)
``heat_bar_table.csv``      the seed's table, its layout, 4 decimals
"""

from __future__ import annotations

import math

import numpy as np

from dem_edu import heat, tables
from dem_edu.fd.stability import amplification_factor, ftcs_grid_modes
from dem_edu.figures import Product
from dem_edu.plotting import new_figure, work_precision_axes

__all__ = ["PRODUCTS", "break_it_figure", "profiles_figure", "six_cases_figure", "table_csv",
           "work_precision_figure"]


def _case_title(r: heat.HeatResult) -> str:
    dx = f"1/{round(1 / r.dx)}" if r.dx < 1 else f"{r.dx:g}"
    tag = " (marginal)" if math.isclose(r.alpha, heat.ALPHA_MAX) else ""
    return f"dt = {r.dt:g} s, dx = {dx} m: α = {r.alpha:.3g}{tag}"


def profiles_figure(result: heat.HeatResult, every: float = 300.0, ax=None):
    """Temperature profiles T(x) [°C] of one run at the times t = 0, every, 2·every, ... [s].

    Draws one line per time (label "t = ... s") into ``ax`` (or a new figure); returns the
    Figure.
    """
    if ax is None:
        fig, ax = new_figure(width=5.0, height=3.6)
    else:
        fig = ax.figure
    step = max(1, round(every / result.dt))
    levels = list(range(0, result.t.size, step))
    if levels[-1] != result.t.size - 1:
        levels.append(result.t.size - 1)
    colors = _colors(len(levels))
    for c, n in zip(colors, levels, strict=True):
        ax.plot(result.x, result.T[n], "-o", ms=2.5, lw=1.2, color=c,
                label=f"t = {result.t[n]:g} s")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("T [°C]")
    ax.set_title(_case_title(result), fontsize=9)
    ax.grid(True, alpha=0.3)
    return fig


def _colors(n: int):
    from matplotlib import colormaps

    return colormaps["viridis"](np.linspace(0.0, 0.9, n))


def six_cases_figure(fast: bool = False):
    """The seed's six (Δt, Δx) cases run to its t_final = 1500 s, profiles every 300 s."""
    runs = heat.six_cases()
    fig, axes = new_figure(2, 3, width=13.0, height=7.0, sharey=True)
    for ax, r in zip(axes.flat, runs, strict=True):
        profiles_figure(r, every=300.0, ax=ax)
    axes.flat[0].legend(fontsize=7)
    fig.suptitle("FTCS heat bar, the seed's six cases (L = 10 m, κ = 1e-3 m²/s)")
    return fig


def break_it_figure(fast: bool = False, alphas=(0.49, 0.51, 0.6), nt: int | None = None):
    """FTCS on the seed's grid (Δx = 1 m) at ``alphas``: profiles (top) and the amplitude
    max|T - 20| and the highest grid mode's amplitude against step, with von Neumann's
    |G(9π/10)|ⁿ (bottom)."""
    nt = (40 if fast else 120) if nt is None else nt
    fig, axes = new_figure(2, len(alphas), width=4.2 * len(alphas), height=7.0)
    theta9 = 9 * math.pi / 10
    for j, a in enumerate(alphas):
        r = heat.ftcs(dt=a * 1.0**2 / heat.SEED.kappa, nt=nt, allow_unstable=True)
        ax = axes[0, j]
        for c, n in zip(_colors(4), (0, 1, 5, 20), strict=True):
            if n <= nt:
                ax.plot(r.x, r.T[n], "-o", ms=2.5, color=c, label=f"n = {n}")
        ax.axhline(20.0, color="k", lw=0.8, ls=":")
        ax.set_title(f"α = {a:g}" + (" (refused unless allow_unstable)" if a > 0.5 else ""),
                     fontsize=9)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("T [°C]")
        lo, hi = r.T[: min(21, nt + 1)].min(), r.T[: min(21, nt + 1)].max()
        ax.set_ylim(min(lo, 15.0) - 5, max(hi, 100.0) + 5)
        ax.legend(fontsize=7)
        ax = axes[1, j]
        amp = np.abs(r.T - 20.0).max(axis=1)
        c9 = np.abs(heat.mode_amplitudes(r)[:, -1])
        g = abs(float(amplification_factor(a, theta9)))
        n = np.arange(nt + 1)
        ax.semilogy(n, amp, label="max |T - 20| (FTCS)")
        ax.semilogy(n, c9, label="|c₉|, highest grid mode (FTCS)")
        ax.semilogy(n, c9[0] * g**n, "k--", lw=0.9, label=f"|G(9π/10)|ⁿ|c₉⁰|, |G| = {g:.3f}")
        ax.set_xlabel("step n")
        ax.set_ylabel("amplitude [°C]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("Breaking FTCS: α = 1/2 is von Neumann's bound; the 11-point grid's highest "
                 f"mode grows only above α = {ftcs_grid_modes(0.5, 11).alpha_growth:.4f}")
    return fig


def work_precision_figure(fast: bool = False):
    """Error at t = 1500 s (max-norm against the Fourier series) against grid-point updates and
    wall time, one line per α, over Δx = 1 .. 1/16 m (1 .. 1/4 m when ``fast``)."""
    dxs = (1.0, 1 / 2, 1 / 4) if fast else (1.0, 1 / 2, 1 / 4, 1 / 8, 1 / 16)
    alphas = (0.1, 0.45) if fast else (0.05, 0.1, 1 / 6, 0.25, 0.45)
    wp = heat.work_precision(dxs=dxs, alphas=alphas, repeats=1 if fast else 5)
    fig, axes = new_figure(1, 2, width=11.0, height=4.2)
    work_precision_axes(axes[0], cost_label="grid-point updates nt·(nx - 2)",
                        error_label="max |T - T_exact| at t = 1500 s [°C]")
    work_precision_axes(axes[1], cost_label="wall time [s] (median)",
                        error_label="max |T - T_exact| at t = 1500 s [°C]")
    for c, a in zip(_colors(len(alphas)), alphas, strict=True):
        sel = np.isclose(wp.alpha, a, rtol=0.05)
        order = np.argsort(wp.updates[sel])
        axes[0].plot(wp.updates[sel][order], wp.error[sel][order], "-o", color=c,
                     label=f"α ≈ {a:.3g}")
        axes[1].plot(wp.seconds[sel][order], wp.error[sel][order], "-o", color=c,
                     label=f"α ≈ {a:.3g}")
    u = np.array([wp.updates.min(), wp.updates.max()], dtype=float)
    ref = wp.error.max() * (u / u[0]) ** (-2 / 3)
    axes[0].plot(u, ref, "k:", label="slope -2/3 (error ∝ Δx², cost ∝ Δx⁻³)")
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7)
    fig.suptitle("FTCS heat bar: work-precision (the seed's spike as a 1 m hat, fixed problem)")
    return fig


def table_csv(fast: bool = False) -> str:
    """The seed's table (k = 1..6, n = 1..7) as CSV with 4 decimals."""
    return tables.heat_table()


PRODUCTS = [
    Product(name="heat_six_cases.png", make=six_cases_figure,
            description="the seed's six FTCS temperature evolutions of the heat bar"),
    Product(name="heat_break_it.png", make=break_it_figure,
            description="FTCS at alpha = 0.49, 0.51, 0.6: maximum principle, then growth"),
    Product(name="heat_work_precision.png", make=work_precision_figure,
            description="heat bar: error against grid-point updates and wall time"),
    Product(name="heat_bar_table.csv", make=table_csv,
            description="the seed's heat-bar table recomputed (k = 1..6, n = 1..7)"),
]
