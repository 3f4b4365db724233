EXERCISE = "03.plot_profiles"
FAILS = ["profiles_data"]
CAUSE = {"profiles_data": r"column T\[:, 7\] \(a row is one time level\)"}

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_profiles(x, T, levels):
    """Wrong: plots the columns T[:, n] (one grid point's history) instead of the rows
    (runs only when T happens to be square)."""
    fig = Figure()
    ax = fig.subplots()
    for n in np.asarray(levels, dtype=int):
        ax.plot(x, T[:, n], label=f"n = {n}")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("T [°C]")
    ax.legend()
    return fig
