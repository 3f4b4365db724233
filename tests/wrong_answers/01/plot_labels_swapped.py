EXERCISE = "01.plot_convergence"
FAILS = ["line_data", "slopes"]
CAUSE = 'labels swapped'

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_convergence(h, error_forward, error_central):
    """Wrong: the line labels are swapped."""
    fig = Figure()
    ax = fig.add_subplot()
    ax.loglog(h, np.abs(error_forward), label="central")
    ax.loglog(h, np.abs(error_central), label="forward")
    ax.set_xlabel("h")
    ax.set_ylabel("|error|")
    ax.legend()
    return fig
