EXERCISE = "06.plot_loop"
FAILS = ["loop_line", "limit_lines", "axis_labels"]
CAUSE = 'swapped'

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_loop(delta, f, k1, kc):
    """Wrong: force on x and overlap on y."""
    d = np.asarray(delta, dtype=float)
    line = np.linspace(0.0, float(np.max(d)), 50)
    fig = Figure()
    ax = fig.subplots()
    ax.plot(k1 * line, line, label="k1 delta")
    ax.plot(-kc * line, line, label="-kc delta")
    ax.plot(f, d, label="f")
    ax.set_xlabel("f [N]")
    ax.set_ylabel("delta [m]")
    return fig
