EXERCISE = "03.plot_profiles"
FAILS = ["profiles_data"]
CAUSE = {"profiles_data": r"it shows T\[8\]"}

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_profiles(x, T, levels):
    """Wrong: plots T[levels[i] + 1], one time level late (counting n from 1 as the seed's
    table does), with the right labels."""
    fig = Figure()
    ax = fig.subplots()
    for n in np.asarray(levels, dtype=int):
        ax.plot(x, T[n + 1], label=f"n = {n}")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("T [°C]")
    ax.legend()
    return fig
