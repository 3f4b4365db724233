EXERCISE = "01.plot_convergence"
FAILS = ["line_data", "slopes"]
CAUSE = 'x data are not the steps h'

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_convergence(h, error_forward, error_central):
    """Wrong: x = 1/h (the number of steps per unit length) instead of h."""
    n = 1.0 / np.asarray(h, dtype=float)
    fig = Figure()
    ax = fig.add_subplot()
    ax.loglog(n, np.abs(error_forward), label="forward")
    ax.loglog(n, np.abs(error_central), label="central")
    ax.set_xlabel("1/h")
    ax.set_ylabel("|error|")
    return fig
