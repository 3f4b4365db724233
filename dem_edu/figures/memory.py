r"""Figures of lesson 06: memory effects of Luding's adhesive elasto-plastic normal law.

Seed, "Adhesive, elasto-plastic normal contact model" and "Memory effects": loading on
:math:`k_1\delta`, un/reloading on :math:`k_2(\delta - \delta_0)`, the attractive limit
:math:`-k_c\delta`, with the memory :math:`\delta_{max}`. Every curve of force against overlap
is computed by the law the engine uses (:class:`dem_edu.contact.normal.LudingNormal` through
:func:`dem_edu.contact.normal.trace_force`); the dashed lines are the law's branches
(:func:`dem_edu.contact.normal.luding_branches`, ``LudingNormal.k2``). This module only draws.

Products: ``memory_loops.png`` (load, unload, reload past δ_max, pull into attraction, reload
from the attractive branch, leave the contact) and ``memory_k2.png`` (k2 against δ_max up to the
plastic flow limit δ*, for several kp including the elastic limit kp = k1, and the restitution
:math:`e = \sqrt{k_1/k_2}` of a plastic impact).
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from dem_edu.contact.normal import LudingNormal, luding_branches, overlap_path, trace_force
from dem_edu.errors import require_int, require_positive
from dem_edu.figures import Product
from dem_edu.plotting import new_figure

__all__ = ["PRODUCTS", "LESSON_LAW", "R_STAR", "LOOP_WAYPOINTS", "loop_trace",
           "memory_loops_figure", "memory_k2_figure"]

#: The lesson's law: k1 = 1e5 N/m, kp = 5e5 N/m, kc = 2e4 N/m, φ_f = 0.05 (no dashpot: the
#: quasi-static loop).
LESSON_LAW = LudingNormal(k1=1.0e5, kp=5.0e5, kc=2.0e4, phi_f=0.05)
#: Effective radius [m] (two equal spheres of radius 2 mm): δ* = (5/4)·0.05·2 mm = 125 µm.
R_STAR = 1.0e-3
#: The overlap path as fractions of δ*: load to 0.4, unload part-way, reload past δ_max to 0.7,
#: unload deep into attraction (0.2 < δ_min), reload to 0.3 from the attractive branch, leave.
LOOP_WAYPOINTS = (0.0, 0.4, 0.3, 0.7, 0.2, 0.3, -0.05)

_UM = 1.0e6      # m -> µm for the axes


def loop_trace(law: LudingNormal = LESSON_LAW, *, R_star: float = R_STAR,
               waypoints=LOOP_WAYPOINTS, n_per_segment: int = 200):
    """The force along the piecewise-linear path δ = waypoints · δ*(R*) [m], traced by the law.

    Returns :class:`dem_edu.contact.normal.ForceTrace` (``delta`` (n,) [m], ``f`` (n,) [N],
    ``history`` (n,) δ_max [m]). For kp = k1 (δ* = ∞) the waypoints are taken in units of
    φ_f·2R* instead.
    """
    R_star = require_positive("R_star", R_star)
    n = require_int("n_per_segment", n_per_segment, minimum=1)
    d_star = float(law.delta_star(R_star))
    scale = d_star if np.isfinite(d_star) else law.phi_f * 2.0 * R_star
    path = overlap_path(np.asarray(waypoints, dtype=float) * scale, n)
    return trace_force(law, path, R_star=R_star)


def memory_loops_figure(law: LudingNormal = LESSON_LAW, *, R_star: float = R_STAR,
                        waypoints=LOOP_WAYPOINTS, n_per_segment: int = 200) -> Figure:
    r"""Force against overlap along a load/unload/reload path (the seed's memory-effect loops).

    Solid: f(δ) [N] from :func:`loop_trace` (the engine's law). Dashed: the loading line
    :math:`k_1\delta`, the attractive limit :math:`-k_c\delta` and, for each memory value the
    path reverses at, the un/reloading line :math:`k_2(\delta_{max})(\delta - \delta_0)` from
    δ_min to δ_max; markers at δ0 (zero force) and at (δ_min, f_min = -k_c δ_min).
    δ on the x axis in µm.
    """
    tr = loop_trace(law, R_star=R_star, waypoints=waypoints, n_per_segment=n_per_segment)
    d, f, memory = tr.delta, tr.f, tr.history
    fig, ax = new_figure(1, 1, width=7.6, height=5.0)
    top = float(np.max(d))
    grid = np.linspace(0.0, 1.05 * top, 50)
    ax.plot(grid * _UM, law.k1 * grid, color="0.35", ls="--", lw=1.2,
            label=r"loading $k_1\delta$")
    ax.plot(grid * _UM, -law.kc * grid, color="tab:purple", ls="--", lw=1.2,
            label=r"attractive limit $-k_c\delta$")
    # the memory values the path rested at (unchanged for more than two points)
    values = []
    for m in memory[memory > 0.0]:
        if not values or not np.isclose(m, values[-1], rtol=1e-9, atol=0.0):
            values.append(float(m))
    rested = [m for m in values if np.count_nonzero(np.isclose(memory, m, rtol=1e-9)) > 2]
    for i, m in enumerate(rested):
        b = luding_branches(m, law, R_star=R_star)
        line = np.linspace(float(b.delta_min), m, 30)
        ax.plot(line * _UM, float(b.k2) * (line - float(b.delta0)), color="tab:orange",
                ls="--", lw=1.0,
                label=r"un/reloading $k_2(\delta_{max})(\delta-\delta_0)$" if i == 0 else None)
        ax.plot(float(b.delta0) * _UM, 0.0, "o", color="tab:orange", ms=4,
                label=r"$\delta_0$, zero force" if i == 0 else None)
        ax.plot(float(b.delta_min) * _UM, float(b.f_min), "s", color="tab:purple", ms=4,
                label=r"$(\delta_{min}, -k_c\delta_{min})$" if i == 0 else None)
    ax.plot(d * _UM, f, color="tab:blue", lw=2.0, label="Luding law along the path")
    ax.annotate("start", (0.0, 0.0), xytext=(6, 10), textcoords="offset points", fontsize=8)
    ax.axhline(0.0, color="k", lw=0.5)
    d_star = float(law.delta_star(R_star))
    ax.set_xlabel(r"overlap $\delta$ [µm]")
    ax.set_ylabel(r"normal force $f$ [N]")
    ax.set_title(f"Memory effects: k1 = {law.k1:g}, kp = {law.kp:g}, kc = {law.kc:g} N/m, "
                 f"δ* = {d_star * _UM:.4g} µm", fontsize=10)
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(True, alpha=0.3)
    return fig


def memory_k2_figure(k1: float = LESSON_LAW.k1, kps=(1.0e5, 2.0e5, 5.0e5, 1.0e6), *,
                     kc: float = LESSON_LAW.kc, phi_f: float = LESSON_LAW.phi_f,
                     R_star: float = R_STAR, n: int = 200) -> Figure:
    r"""k2(δ_max) and the plastic restitution :math:`\sqrt{k_1/k_2}` for several kp.

    Left: :math:`k_2 = k_1 + (k_p - k_1)\,\delta_{max}/\delta^*` up to
    :math:`\delta^* = \frac{k_p}{k_p - k_1}\varphi_f\,2R^*`, then kp (the fluid limit), from
    ``LudingNormal.k2``; δ* marked by a dotted line per kp; kp = k1 is the flat elastic limit.
    Right: :math:`e = \sqrt{k_1/k_2(\delta_{max})}`, the restitution of a plastic impact that
    reached δ_max (kc = 0, no dashpot). ``kps`` [N/m], each >= k1; δ_max in µm on x.
    """
    k1 = require_positive("k1", k1)
    n = require_int("n", n, minimum=2)
    laws = [LudingNormal(k1=k1, kp=kp, kc=kc, phi_f=phi_f) for kp in kps]
    finite = [float(law.delta_star(R_star)) for law in laws if not law.elastic]
    d_top = 1.3 * (max(finite) if finite else phi_f * 2.0 * R_star)
    dmax = np.linspace(0.0, d_top, n)
    fig, (ax_k, ax_e) = new_figure(1, 2, width=10.0, height=4.4)
    colors = ("0.3", "tab:green", "tab:blue", "tab:red", "tab:brown", "tab:olive")
    for law, color in zip(laws, colors * 3, strict=False):
        k2 = law.k2(dmax, R_star)
        label = ("kp = k1 (elastic limit)" if law.elastic else f"kp = {law.kp / k1:g} k1")
        ax_k.plot(dmax * _UM, k2 / k1, color=color, lw=1.8, label=label)
        ax_e.plot(dmax * _UM, np.sqrt(k1 / k2), color=color, lw=1.8, label=label)
        if not law.elastic:
            ds = float(law.delta_star(R_star)) * _UM
            for a in (ax_k, ax_e):
                a.axvline(ds, color=color, ls=":", lw=1.0)
            ax_k.annotate(r"$\delta^*$", (ds, law.kp / k1), xytext=(3, -12),
                          textcoords="offset points", fontsize=8, color=color)
    ax_k.set_xlabel(r"memory $\delta_{max}$ [µm]")
    ax_k.set_ylabel(r"$k_2/k_1$ [-]")
    ax_k.set_title(r"$k_2(\delta_{max})$ up to the plastic flow limit $\delta^*$", fontsize=10)
    ax_e.set_xlabel(r"memory $\delta_{max}$ [µm]")
    ax_e.set_ylabel(r"$e = \sqrt{k_1/k_2}$ [-]")
    ax_e.set_title("restitution of a plastic impact (kc = 0, no dashpot)", fontsize=10)
    ax_e.set_ylim(0.0, 1.05)
    for a in (ax_k, ax_e):
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    return fig


def _loops(fast: bool) -> Figure:
    return memory_loops_figure(n_per_segment=40 if fast else 400)


def _k2(fast: bool) -> Figure:
    return memory_k2_figure(n=40 if fast else 400)


PRODUCTS = [
    Product(name="memory_loops.png", make=_loops,
            description="Luding's law along a load/unload/reload path into attraction, with "
                        "the k1, k2(δ_max) and -kc lines (seed, Memory effects)"),
    Product(name="memory_k2.png", make=_k2,
            description="k2 against δ_max up to the plastic flow limit δ*, the kp = k1 elastic "
                        "limit, and the plastic restitution sqrt(k1/k2)"),
]
