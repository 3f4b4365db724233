"""Figures of lesson 07: stick-slip in time, friction on an incline, rolling and torsion
resistance.

Data come from :mod:`dem_edu.contact.demos` (``stick_slip``, ``incline_sweep``,
``rolling_resistance_stop``, ``torsion_spin_down``); this module only draws.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from dem_edu.contact.demos import (
    InclineSweep,
    RollingStop,
    SpinDown,
    StickSlip,
    incline_sweep,
    rolling_resistance_stop,
    stick_slip,
    torsion_spin_down,
)
from dem_edu.figures import Product
from dem_edu.plotting import new_figure

__all__ = ["PRODUCTS", "plot_incline", "plot_rolling_resistance", "incline_figure",
           "rolling_resistance_figure", "stick_slip_figure", "stick_slip_product"]


def stick_slip_figure(*runs: StickSlip) -> Figure:
    """One axes per run (stacked): |f_t| [N] after each step against t [s] (line "|f_t|",
    the steps that slipped marked, line "slipped"), and the constant limits "mu_s F" and
    "mu_d F" over [0, n_steps Δt]; the title gives v, u* and the mean friction |f_t|/F over the
    second half of the run."""
    if not runs:
        raise ValueError("runs = () is not allowed: give at least one StickSlip")
    fig, axes = new_figure(len(runs), 1, width=7.5, height=3.0 * len(runs) + 0.4)
    axes = np.atleast_1d(axes)
    for ax, run in zip(axes, runs, strict=True):
        ends = [0.0, float(run.t[-1])]
        ax.plot(run.t, run.f_t, ".-", color="tab:blue", ms=3, lw=1.0, label="|f_t|")
        ax.plot(run.t[run.sliding], run.f_t[run.sliding], "o", color="tab:red", mfc="none",
                ms=5, label="slipped")
        ax.plot(ends, [run.static_limit] * 2, "--", color="k", label="mu_s F")
        ax.plot(ends, [run.dynamic_limit] * 2, ":", color="k", label="mu_d F")
        regime = "re-sticks (v < u*)" if run.v < run.resticking_speed else "slides (v > u*)"
        ax.set_title(rf"$v$ = {run.v:g} m/s, $u^*$ = {run.resticking_speed:.3g} m/s: "
                     rf"{regime}; mean $|f_t|/F$ = {run.mean_friction:.3f}", fontsize=10)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("|f_t| [N]")
        ax.set_ylim(0.0, 1.15 * run.static_limit)
        ax.legend(fontsize=8, loc="lower right")
        ax.grid(alpha=0.3)
    return fig


def stick_slip_product(fast: bool = False) -> Figure:
    """A slider (F = 1 N, k_t = 2000 N/m, μ_s = 0.5, μ_d = 0.4, Δt = 1 ms, u* = 0.05 m/s)
    pulled below u* (the force saws between μ_d F and μ_s F) and above it (it slides at
    μ_d F). The runs are cheap; ``fast`` only shortens them."""
    n = 80 if fast else 160
    return stick_slip_figure(stick_slip(0.0107, 1.0, 2.0e3, 0.5, 0.4, 1.0e-3, n),
                             stick_slip(0.1, 1.0, 2.0e3, 0.5, 0.4, 1.0e-3, n // 2))


def plot_incline(sweep: InclineSweep) -> Figure:
    """Measured down-slope acceleration against θ for a block and a free sphere, the two
    theory curves, and the thresholds tanθ = μ_s and tanθ = (7/2)μ_s marked."""
    fig, ax = new_figure(1, 1, width=7.0, height=4.6)
    ax.plot(sweep.theta_fine, sweep.block_theory, color="tab:red",
            label=r"block theory: 0, then $g(\sin\theta - \mu_d\cos\theta)$")
    ax.plot(sweep.theta_fine, sweep.sphere_theory, color="tab:blue",
            label=r"sphere theory: $\frac{5}{7}g\sin\theta$, then slip")
    ax.plot(sweep.theta, sweep.block, "s", color="tab:red", mfc="none", ms=7,
            label="block (rotation locked), measured")
    ax.plot(sweep.theta, sweep.sphere, "o", color="tab:blue", mfc="none", ms=7,
            label="free sphere, measured")
    ax.axvline(sweep.friction_angle, color="tab:red", ls=":",
               label=rf"$\tan\theta = \mu_s$ ({sweep.friction_angle:.1f}°)")
    ax.axvline(sweep.rolling_limit, color="tab:blue", ls=":",
               label=rf"$\tan\theta = \frac{{7}}{{2}}\mu_s$ ({sweep.rolling_limit:.1f}°)")
    ax.set_xlabel(r"incline angle $\theta$ [deg]")
    ax.set_ylabel(r"down-slope acceleration [m/s$^2$]")
    ax.set_title(rf"Released at rest: $\mu_s = {sweep.mu_s:g}$, $\mu_d = {sweep.mu_d:g}$")
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(alpha=0.3)
    return fig


def plot_rolling_resistance(stop: RollingStop, spin: SpinDown) -> Figure:
    """Left: a rolling sphere's speed against t under rolling resistance, with the theory line
    v0 - (5/7)μ_r g t and the stopping point. Right: a spin about the normal decaying under
    torsion resistance, with ω0 - (5/2)μ_o g t/a. After the stop the loaded spring (ξ = μF/k)
    recoils and the sphere rocks in it: the springs are elastic and carry no viscosity here."""
    fig, (ax_r, ax_o) = new_figure(1, 2, width=11.0, height=4.2)
    run = stop.run
    ax_r.plot(run.t, run.v[:, 0], color="tab:blue", label="measured $v_x$")
    t = np.linspace(0.0, stop.theory_time, 50)
    ax_r.plot(t, stop.v0 - stop.theory_deceleration * t, "--", color="k",
              label=r"theory $v_0 - \frac{5}{7}\mu_r g t$")
    ax_r.plot([stop.theory_time], [0.0], "kx", ms=9,
              label=f"theory stop: {stop.theory_time * 1e3:.1f} ms, "
                    f"{stop.theory_distance * 1e3:.2f} mm")
    ax_r.plot([stop.stop_time], [0.0], "o", color="tab:blue", mfc="none", ms=9,
              label=f"measured stop: {stop.stop_time * 1e3:.1f} ms, "
                    f"{stop.stop_distance * 1e3:.2f} mm")
    ax_r.set_xlabel("t [s]")
    ax_r.set_ylabel("centre speed $v_x$ [m/s]")
    ax_r.set_title(rf"Rolling resistance $\mu_r = {stop.mu_r:g}$ ($L = R^* = a$)")
    ax_r.legend(fontsize=8)
    ax_r.grid(alpha=0.3)
    run = spin.run
    ax_o.plot(run.t, run.omega[:, 2], color="tab:green", label=r"measured $\omega_z$")
    t = np.linspace(0.0, spin.theory_time, 50)
    ax_o.plot(t, spin.omega0 - spin.theory_deceleration * t, "--", color="k",
              label=r"theory $\omega_0 - \frac{5}{2}\mu_o g t/a$")
    ax_o.set_xlabel("t [s]")
    ax_o.set_ylabel(r"spin about the normal $\omega_z$ [rad/s]")
    ax_o.set_title(rf"Torsion resistance $\mu_o = {spin.mu_o:g}$")
    ax_o.legend(fontsize=8)
    ax_o.grid(alpha=0.3)
    return fig


def incline_figure(fast: bool = False) -> Figure:
    """The incline sweep (μ_s = 0.3, μ_d = 0.25); ``fast`` uses 4 angles and short runs."""
    if fast:
        sweep = incline_sweep([10.0, 30.0, 40.0, 55.0], duration=0.02)
    else:
        sweep = incline_sweep(np.arange(2.5, 71.0, 2.5), duration=0.15)
    return plot_incline(sweep)


def rolling_resistance_figure(fast: bool = False) -> Figure:
    """Rolling resistance stop and torsion spin-down; ``fast`` uses larger coefficients
    (shorter runs)."""
    if fast:
        return plot_rolling_resistance(rolling_resistance_stop(0.05, mu_r=0.2),
                                       torsion_spin_down(10.0, mu_o=0.2))
    return plot_rolling_resistance(rolling_resistance_stop(0.1, mu_r=0.05),
                                   torsion_spin_down(20.0, mu_o=0.05))


PRODUCTS = [
    Product(name="stick_slip.png", make=stick_slip_product,
            description="A spring-slider pulled at constant speed: below u* = "
                        "(μ_s - μ_d)F/(k_t Δt) the force saws between μ_d F and μ_s F, above "
                        "it the contact slides at μ_d F."),
    Product(name="friction_incline.png", make=incline_figure,
            description="Block and sphere released on an incline: measured acceleration "
                        "against the angle, with the stick/slide and roll/slip theories and "
                        "their thresholds tanθ = μ_s and tanθ = (7/2)μ_s."),
    Product(name="rolling_resistance.png", make=rolling_resistance_figure,
            description="A rolling sphere stopped by rolling resistance and a spin about the "
                        "normal decayed by torsion resistance, against constant-torque "
                        "theory."),
]
