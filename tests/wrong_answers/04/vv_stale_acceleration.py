"""The acceleration is never refreshed: a_(n+1) is taken equal to a_n (the old position)."""
import numpy as np

EXERCISE = "04.velocity_verlet_oscillator"
FAILS = ["exact_discrete_solution", "second_order"]
CAUSE = {"exact_discrete_solution": r"kicked with the old acceleration only",
         "no_energy_drift": r"old acceleration only"}


def velocity_verlet_oscillator(x0, v0, omega0, dt, n_steps):
    x = np.empty(n_steps + 1)
    x[0] = x0
    v = v0
    for n in range(n_steps):
        a = -omega0**2 * x[n]
        x[n + 1] = x[n] + v * dt + 0.5 * a * dt**2
        a_new = -omega0**2 * x[n]
        v = v + 0.5 * (a + a_new) * dt
    return x
