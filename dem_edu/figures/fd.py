"""Figures of lesson 01: convergence of the stencils and von Neumann's amplification factor.

Data come from :mod:`dem_edu.fd.truncation` (``convergence_study``) and
:mod:`dem_edu.fd.stability` (``amplification_factor``, ``ftcs_grid_modes``); this module only
draws. The lesson calls these same functions.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from dem_edu.fd.stability import amplification_factor, ftcs_grid_modes
from dem_edu.fd.truncation import ConvergenceStudy, convergence_study, optimal_step
from dem_edu.figures import Product
from dem_edu.plotting import new_figure

__all__ = ["LABELS", "PRODUCTS", "convergence_figure", "convergence_studies",
           "plot_convergence", "plot_von_neumann", "von_neumann_figure"]

#: Display names of the stencils, used as line labels everywhere.
LABELS = {
    "forward": "forward (u(x+h)-u(x))/h",
    "backward": "backward (u(x)-u(x-h))/h",
    "central": "central (u(x+h)-u(x-h))/2h",
    "central_second": "second (u(x+h)-2u+u(x-h))/h²",
}

_STYLE = {
    "forward": {"color": "tab:red", "marker": "o"},
    "backward": {"color": "tab:orange", "marker": "x", "ls": "--"},
    "central": {"color": "tab:blue", "marker": "s"},
    "central_second": {"color": "tab:green", "marker": "^"},
}

SCHEMES = ("forward", "backward", "central", "central_second")


def convergence_studies(h_min: float = 1e-12, h_max: float = 1.0, n: int = 25,
                        function: str = "sin", x0: float = 1.0) -> list[ConvergenceStudy]:
    """One :class:`ConvergenceStudy` per stencil on ``n`` log-spaced steps in [h_min, h_max]."""
    h = np.geomspace(h_max, h_min, n)
    return [convergence_study(s, h, function=function, x0=x0) for s in SCHEMES]


def plot_convergence(studies: list[ConvergenceStudy], *, reference_slopes: bool = True) -> Figure:
    """|error| against h on log-log axes, one line per stencil, with h¹ and h² guides.

    Each line is labelled with the stencil and its fitted order (truncation-dominated steps
    only); dotted guides show slopes 1 and 2; a vertical tick marks each stencil's optimal step
    (truncation = round-off).
    """
    fig, ax = new_figure(width=7.0, height=5.0)
    for st in studies:
        err = np.abs(st.error)
        keep = err > 0
        ax.plot(st.h[keep], err[keep], label=f"{LABELS[st.scheme]}: order {st.fit.order:.2f}",
                ms=4, **_STYLE[st.scheme])
    if reference_slopes and studies:
        h = studies[0].h
        h_ref = h[h >= 1e-4]
        if h_ref.size >= 2:
            scale = max(np.abs(s.error[0]) for s in studies)
            for p, ls in ((1, ":"), (2, "-.")):
                ax.plot(h_ref, 2 * scale * (h_ref / h_ref[0]) ** p, color="gray", ls=ls, lw=1,
                        label=f"slope {p} (∝ h^{p})")
    for st in studies:
        ax.axvline(optimal_step(st.scheme, st.function, st.x0), color=_STYLE[st.scheme]["color"],
                   lw=0.6, alpha=0.5)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("step h")
    ax.set_ylabel("|error| = |D_h u - u⁽ᵈ⁾|")
    fn = studies[0].function if studies else "u"
    x0 = studies[0].x0 if studies else 0.0
    ax.set_title(f"truncation error falls as h^p, round-off grows as 1/h^d  (u = {fn}(x), "
                 f"x = {x0:g})", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper center")
    return fig


def convergence_figure(fast: bool = False) -> Figure:
    """The stencils' convergence on sin(x) at x = 1, from h = 1 down to 1e-12 (round-off)."""
    return plot_convergence(convergence_studies(n=13 if fast else 45))


def plot_von_neumann(alphas=(0.25, 0.5, 0.5125, 0.6), nx: int = 11) -> Figure:
    """FTCS amplification factor G(θ) = 1 - 4α sin²(θ/2) for several α, with the |G| = 1 band.

    Markers show the modes a Dirichlet bar of ``nx`` points holds (θ_m = mπ/(nx-1)); the
    highest one, θ_max = (nx-2)π/(nx-1), is the first to leave the band as α grows.
    """
    fig, ax = new_figure(width=7.0, height=4.5)
    theta = np.linspace(0.0, np.pi, 400)
    ax.axhspan(-1.0, 1.0, color="tab:green", alpha=0.08, label="|G| ≤ 1 (bounded)")
    for a in alphas:
        (line,) = ax.plot(theta, amplification_factor(a, theta), label=f"α = {a:g}")
        gm = ftcs_grid_modes(a, nx)
        ax.plot(gm.theta, gm.G, ls="none", marker="o", ms=4, color=line.get_color())
    gm = ftcs_grid_modes(alphas[0], nx)
    ax.axvline(gm.theta_max, color="gray", ls=":", lw=1,
               label=f"θ_max = {nx - 2}π/{nx - 1} (nx = {nx}): growth above α = "
                     f"{gm.alpha_growth:.4f}")
    ax.axhline(-1.0, color="k", lw=0.8)
    ax.set_xlabel("θ = wavenumber · Δx [rad]")
    ax.set_ylabel("amplification factor G per step")
    ax.set_title("von Neumann analysis of FTCS: stable for all θ iff α ≤ 1/2", fontsize=10)
    ax.set_xlim(0, np.pi)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    return fig


def von_neumann_figure(fast: bool = False) -> Figure:
    """G(θ) of FTCS at α = 0.25, 0.5, 0.5125 and 0.6 with the seed's 11-point grid's modes."""
    return plot_von_neumann()


PRODUCTS = [
    Product(name="fd_convergence.png", make=convergence_figure,
            description="error against h for forward, backward, central and second "
                        "differences on sin(x): slopes 1 and 2, then round-off at tiny h"),
    Product(name="fd_von_neumann.png", make=von_neumann_figure,
            description="FTCS amplification factor G(θ) for several α with the modes of the "
                        "seed's 11-point bar"),
]
