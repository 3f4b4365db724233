"""Time axis off by one step: t = (n + 1) dt."""
import numpy as np
from matplotlib.figure import Figure

EXERCISE = "04.plot_energy"
FAILS = ["lines_and_time"]
CAUSE = {"lines_and_time": r"off t_n = n dt"}


def plot_energy(omega0, dt, n_steps):
    t = dt * np.arange(1, n_steps + 2)
    fig = Figure()
    ax = fig.subplots()
    for label in ("forward Euler", "velocity Verlet"):
        x = np.empty(n_steps + 1)
        v = np.empty(n_steps + 1)
        x[0], v[0] = 1.0, 0.0
        for n in range(n_steps):
            a = -omega0**2 * x[n]
            if label == "forward Euler":
                x[n + 1] = x[n] + v[n] * dt
                v[n + 1] = v[n] + a * dt
            else:
                x[n + 1] = x[n] + v[n] * dt + 0.5 * a * dt**2
                v[n + 1] = v[n] + 0.5 * (a - omega0**2 * x[n + 1]) * dt
        energy = 0.5 * v**2 + 0.5 * omega0**2 * x**2
        ax.plot(t, energy / energy[0], label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("E / E0")
    ax.set_yscale("log")
    ax.legend()
    return fig
