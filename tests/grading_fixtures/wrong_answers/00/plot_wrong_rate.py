EXERCISE = "00.plot_decay"
FAILS = ["exact_line"]
CAUSE = r"off exp\(-k t\)"

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_decay(k, t_end):
    """Wrong: plots exp(-t) whatever k."""
    t = np.linspace(0.0, t_end, 50)
    fig = Figure()
    ax = fig.add_subplot()
    ax.plot(t, np.exp(-t), label="exact")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("y")
    return fig
