EXERCISE = "03.plot_profiles"
FAILS = ["linear_axes"]
CAUSE = {"linear_axes": r"log in y"}

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_profiles(x, T, levels):
    """Wrong: a logarithmic temperature axis (borrowed from an error plot)."""
    fig = Figure()
    ax = fig.subplots()
    for n in np.asarray(levels, dtype=int):
        ax.semilogy(x, T[n], label=f"n = {n}")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("T [°C]")
    ax.legend()
    return fig
