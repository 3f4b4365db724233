"""Off by one: n_steps positions returned (the last step is never taken)."""
import numpy as np

EXERCISE = "04.velocity_verlet_oscillator"
FAILS = ["shape_and_start", "exact_discrete_solution", "second_order", "no_energy_drift"]
CAUSE = {"shape_and_start": r"shape \(200,\), expected \(201,\)"}


def velocity_verlet_oscillator(x0, v0, omega0, dt, n_steps):
    x = np.empty(n_steps)
    x[0] = x0
    v = v0
    a = -omega0**2 * x0
    for n in range(n_steps - 1):
        x[n + 1] = x[n] + v * dt + 0.5 * a * dt**2
        a_new = -omega0**2 * x[n + 1]
        v = v + 0.5 * (a + a_new) * dt
        a = a_new
    return x
