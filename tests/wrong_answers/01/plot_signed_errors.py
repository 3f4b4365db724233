EXERCISE = "01.plot_convergence"
FAILS = ["line_data"]
CAUSE = 'signed errors'

from matplotlib.figure import Figure  # noqa: E402


def plot_convergence(h, error_forward, error_central):
    """Wrong: plots the signed errors (log axes silently drop the negative ones)."""
    fig = Figure()
    ax = fig.add_subplot()
    ax.loglog(h, error_forward, label="forward")
    ax.loglog(h, error_central, label="central")
    ax.set_xlabel("h")
    ax.set_ylabel("error")
    return fig
