EXERCISE = "01.plot_convergence"
FAILS = ["axis_labels"]
CAUSE = 'x label .* should name the step h'

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_convergence(h, error_forward, error_central):
    """Wrong: the axis labels are swapped."""
    fig = Figure()
    ax = fig.add_subplot()
    ax.loglog(h, np.abs(error_forward), label="forward")
    ax.loglog(h, np.abs(error_central), label="central")
    ax.set_xlabel("|error|")
    ax.set_ylabel("step")
    ax.legend()
    return fig
