"""Figures of wet-particle cohesion (Part II, the seed's "Numerical Example"), drawn from
:mod:`dem_edu.contact.cohesion`.

``liquid_bridge_force.png``  Willett's capillary force against separation for several bridge
                             volumes, scaled and in SI units, rupture distances marked
``ratchet_cycle.png``        force against overlap through load, unload, reload past δ_max and
                             separation, with the ratchet's pull-back spring (c = 0.15, the
                             seed's cohesion factor)
"""

from __future__ import annotations

import numpy as np

from dem_edu.contact.cohesion import RatchetCohesion, bridge_curves, ratchet_cycle
from dem_edu.contact.normal import overlap_path
from dem_edu.figures import Product
from dem_edu.plotting import new_figure

__all__ = ["PRODUCTS", "liquid_bridge_figure", "ratchet_cycle_figure"]

#: Bridge volumes as V* = V/R³ (R = 2R*) for the liquid-bridge figure.
V_STARS = (1e-4, 1e-3, 1e-2, 1e-1)


def liquid_bridge_figure(R_star: float = 1e-3, v_stars=V_STARS, *, surface_tension: float = 0.5,
                         contact_angle: float = 0.0, n: int = 200):
    """F/(2πRγcosθ) against s⁺ = S/sqrt(V/R) (left) and F [mN] against S [mm] (right).

    One line per bridge volume V = V*·R³ (label "V* = ..."), R = 2R* [m]; each ends at its
    rupture distance S_c (marker, then the drop to 0). Seed's γ = 0.50 N/m by default, θ [rad].
    Returns the Figure.
    """
    R = 2.0 * R_star
    volumes = np.asarray(v_stars, dtype=float) * R**3
    c = bridge_curves(volumes, R_star=R_star, surface_tension=surface_tension,
                      contact_angle=contact_angle, n=n)
    fig, (ax_s, ax_d) = new_figure(1, 2, width=9.6, height=3.9)
    from matplotlib import colormaps

    colors = colormaps["viridis"](np.linspace(0.0, 0.85, len(volumes)))
    for k, (vs, color) in enumerate(zip(v_stars, colors, strict=True)):
        label = f"V* = {vs:g}"
        y = c.F[k] / c.F0
        ax_s.plot(c.s_plus[k], y, color=color, lw=1.5, label=label)
        ax_s.plot([c.s_plus_c[k]] * 2, [y[-1], 0.0], ":", color=color, lw=1.0)
        ax_s.plot(c.s_plus_c[k], y[-1], "o", color=color, ms=4)
        ax_d.plot(1e3 * c.S[k], 1e3 * c.F[k], color=color, lw=1.5, label=label)
        ax_d.plot([1e3 * c.S_c[k]] * 2, [1e3 * c.F[k, -1], 0.0], ":", color=color, lw=1.0)
        ax_d.plot(1e3 * c.S_c[k], 1e3 * c.F[k, -1], "o", color=color, ms=4)
    ax_s.set_xscale("log")
    ax_s.set_xlim(left=1e-3)
    ax_s.set_xlabel("s⁺ = S / sqrt(V/R)")
    ax_s.set_ylabel("F / (2πRγ cosθ)")
    ax_s.set_title("Willett (2000): one curve, rupture (Lian 1993) ends it", fontsize=9)
    ax_d.set_xlabel("surface separation S [mm]")
    ax_d.set_ylabel("capillary force F [mN]")
    ax_d.set_title(f"R = 2R* = {1e3 * R:g} mm, γ = {surface_tension:g} N/m, "
                   f"θ = {contact_angle:g} rad", fontsize=9)
    for ax in (ax_s, ax_d):
        ax.set_ylim(bottom=0.0)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    return fig


def ratchet_cycle_figure(k: float = 1e5, cohesion_factor: float = 0.15, releases=(0.0, 0.5),
                         delta_max: float = 1e-5, n: int = 300):
    """Force [N] against overlap [µm] for a linear spring ``k`` [N/m] plus the ratchet.

    Path: load to ``delta_max`` [m], unload to 0.3·δ_max, reload to 1.5·δ_max, separate to a
    gap beyond release. One panel per release λ in ``releases``: the normal spring ("normal
    spring kδ"), the second spring ("ratchet -ck(δ_a - δ)") and their sum ("total"), the pull-back
    between them shaded. Returns the Figure.
    """
    fig, axes = new_figure(1, len(releases), width=4.8 * len(releases), height=3.9,
                           squeeze=False)
    for ax, lam in zip(axes[0], releases, strict=True):
        law = RatchetCohesion(k=k, cohesion_factor=cohesion_factor, release=lam)
        path = overlap_path([0.0, delta_max, 0.3 * delta_max, 1.5 * delta_max,
                             -(lam + 0.4) * 1.5 * delta_max], n)
        cyc = ratchet_cycle(law, path)
        x = 1e6 * cyc.delta
        ax.plot(x, cyc.f_normal, "--", color="0.5", lw=1.0, label="normal spring kδ")
        ax.plot(x, cyc.f_ratchet, color="tab:orange", lw=1.2, label="ratchet -ck(δ_a - δ)")
        ax.plot(x, cyc.f, color="tab:blue", lw=1.6, label="total")
        ax.fill_between(x, cyc.f, cyc.f_normal, where=cyc.anchor > 0, color="tab:orange",
                        alpha=0.15, lw=0)
        ax.axhline(0.0, color="k", lw=0.6)
        ax.axvline(0.0, color="k", lw=0.6)
        ax.set_xlabel("overlap δ [µm]")
        ax.set_ylabel("normal force f [N] (> 0 repulsive)")
        ax.set_title(f"c = {cohesion_factor:g}, λ = {lam:g}: lost "
                     f"{1e6 * cyc.released_energy:.3g} µJ, impact e = {law.restitution():.3f}",
                     fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    return fig


PRODUCTS = [
    Product(name="liquid_bridge_force.png",
            make=lambda fast: liquid_bridge_figure(n=40 if fast else 300),
            description="Willett's liquid-bridge force against separation for several volumes, "
                        "rupture distances marked"),
    Product(name="ratchet_cycle.png",
            make=lambda fast: ratchet_cycle_figure(n=60 if fast else 400),
            description="force against overlap through load, unload, reload and separation "
                        "with the ratchet's pull-back spring"),
]
