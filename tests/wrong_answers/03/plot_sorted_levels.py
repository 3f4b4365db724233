EXERCISE = "03.plot_profiles"
FAILS = ["line_per_level", "profiles_data"]
CAUSE = {"line_per_level": r"in the order given"}

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_profiles(x, T, levels):
    """Wrong: sorts the levels (and drops repeats) instead of keeping the order given."""
    fig = Figure()
    ax = fig.subplots()
    for n in np.unique(levels):
        ax.plot(x, T[n], label=f"n = {n}")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("T [°C]")
    ax.legend()
    return fig
