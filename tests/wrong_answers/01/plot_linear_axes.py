EXERCISE = "01.plot_convergence"
FAILS = ["log_axes"]
CAUSE = 'log-log axes'

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_convergence(h, error_forward, error_central):
    """Wrong: linear axes (ax.plot), on which the power laws are not straight lines."""
    fig = Figure()
    ax = fig.add_subplot()
    ax.plot(h, np.abs(error_forward), "o-", label="forward")
    ax.plot(h, np.abs(error_central), "s-", label="central")
    ax.set_xlabel("h")
    ax.set_ylabel("|error|")
    ax.legend()
    return fig
