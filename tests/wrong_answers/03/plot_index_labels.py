EXERCISE = "03.plot_profiles"
FAILS = ["line_per_level"]
CAUSE = {"line_per_level": r"expected \['n = 7', 'n = 2', 'n = 0'\]"}

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_profiles(x, T, levels):
    """Wrong: each line labelled with its position i in the list, not with its level."""
    fig = Figure()
    ax = fig.subplots()
    for i, n in enumerate(np.asarray(levels, dtype=int)):
        ax.plot(x, T[n], label=f"n = {i}")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("T [°C]")
    ax.legend()
    return fig
