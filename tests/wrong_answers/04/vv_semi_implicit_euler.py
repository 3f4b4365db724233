"""Semi-implicit Euler handed in as velocity Verlet: bounded energy, but first order."""
import numpy as np

EXERCISE = "04.velocity_verlet_oscillator"
FAILS = ["exact_discrete_solution", "second_order"]
CAUSE = {"exact_discrete_solution": r"semi-implicit Euler's positions"}


def velocity_verlet_oscillator(x0, v0, omega0, dt, n_steps):
    x = np.empty(n_steps + 1)
    x[0] = x0
    v = v0
    for n in range(n_steps):
        v = v - omega0**2 * x[n] * dt
        x[n + 1] = x[n] + v * dt
    return x
