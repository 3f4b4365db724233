EXERCISE = "06.plot_loop"
FAILS = ["limit_lines"]
CAUSE = 'the sign'

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_loop(delta, f, k1, kc):
    """Wrong: the attractive limit drawn as +kc delta."""
    d = np.asarray(delta, dtype=float)
    line = np.linspace(0.0, float(np.max(d)), 50)
    fig = Figure()
    ax = fig.subplots()
    ax.plot(line, k1 * line, label="k1 delta")
    ax.plot(line, kc * line, label="-kc delta")
    ax.plot(d, f, label="f")
    ax.set_xlabel("delta [m]")
    ax.set_ylabel("f [N]")
    return fig
