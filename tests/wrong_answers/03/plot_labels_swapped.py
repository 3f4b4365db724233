EXERCISE = "03.plot_profiles"
FAILS = ["axis_labels"]
CAUSE = {"axis_labels": r"position on x, temperature on y"}

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_profiles(x, T, levels):
    """Wrong: the x and y axis labels swapped."""
    fig = Figure()
    ax = fig.subplots()
    for n in np.asarray(levels, dtype=int):
        ax.plot(x, T[n], label=f"n = {n}")
    ax.set_xlabel("T [°C]")
    ax.set_ylabel("x [m]")
    ax.legend()
    return fig
