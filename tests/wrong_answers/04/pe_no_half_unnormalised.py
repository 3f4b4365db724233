"""Both halves dropped and no division by E_0: right only when omega0 = 1."""
import numpy as np
from matplotlib.figure import Figure

EXERCISE = "04.plot_energy"
FAILS = ["forward_euler_growth", "velocity_verlet_bounded"]
CAUSE = {"forward_euler_growth": r"divide by the initial energy"}


def plot_energy(omega0, dt, n_steps):
    t = dt * np.arange(n_steps + 1)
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
        ax.plot(t, v**2 + omega0**2 * x**2, label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("E / E0")
    ax.set_yscale("log")
    ax.legend()
    return fig
