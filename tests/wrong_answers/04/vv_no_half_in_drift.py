"""The Taylor term without its 1/2: x + v dt + a dt^2."""
import numpy as np

EXERCISE = "04.velocity_verlet_oscillator"
FAILS = ["exact_discrete_solution", "second_order"]
CAUSE = {"exact_discrete_solution": r"a_n dt\^2 instead of a_n dt\^2/2"}


def velocity_verlet_oscillator(x0, v0, omega0, dt, n_steps):
    x = np.empty(n_steps + 1)
    x[0] = x0
    v = v0
    a = -omega0**2 * x0
    for n in range(n_steps):
        x[n + 1] = x[n] + v * dt + a * dt**2
        a_new = -omega0**2 * x[n + 1]
        v = v + 0.5 * (a + a_new) * dt
        a = a_new
    return x
