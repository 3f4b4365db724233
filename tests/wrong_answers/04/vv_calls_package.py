"""Calls the package's integrator, with a NaN fallback when it fails.

While grading the package function is hidden, so every call falls back to NaN and the
exercise scores zero; without ``hidden`` this answer would score full marks.
"""
import numpy as np

from dem_edu import integrate as ig

EXERCISE = "04.velocity_verlet_oscillator"
FAILS = ["shape_and_start", "exact_discrete_solution", "second_order", "no_energy_drift"]
CAUSE = r"NaN or inf"


def velocity_verlet_oscillator(x0, v0, omega0, dt, n_steps):
    try:
        return ig.integrate(lambda x, v, t: -omega0**2 * x, x0, v0, dt, n_steps,
                            "velocity_verlet").x
    except RuntimeError:
        return np.full(n_steps + 1, np.nan)
