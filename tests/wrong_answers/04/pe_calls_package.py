"""Takes the energies from the package's energy_history, with an empty figure when it fails.

While grading the package function is hidden, so every call returns an empty figure and the
exercise scores zero; without ``hidden`` this answer would score full marks.
"""
from matplotlib.figure import Figure

from dem_edu.integrate import energy_history

EXERCISE = "04.plot_energy"
FAILS = ["lines_and_time", "axis_labels", "forward_euler_growth", "velocity_verlet_bounded"]
CAUSE = r"0 lines"


def plot_energy(omega0, dt, n_steps):
    fig = Figure()
    ax = fig.subplots()
    try:
        history = energy_history(omega0, dt, n_steps, ("forward_euler", "velocity_verlet"))
    except RuntimeError:
        return fig
    for row, label in zip(history.energy, ("forward Euler", "velocity Verlet"), strict=True):
        ax.plot(history.t, row / row[0], label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("E / E0")
    return fig
