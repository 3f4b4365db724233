EXERCISE = "02.plot_theta"
FAILS = ["axis_labels_scales"]
CAUSE = 'must be linear'


def plot_theta(t_a, theta_a, dt_a, t_b, theta_b, dt_b):
    """theta(t) of two runs on one axes, labelled "dt = <dt> s"."""
    from matplotlib.figure import Figure

    fig = Figure()
    ax = fig.add_subplot()
    # Wrong: a logarithmic theta axis (the negative half of each swing disappears)
    ax.plot(t_a, theta_a, label=f"dt = {dt_a:g} s")
    ax.plot(t_b, theta_b, label=f"dt = {dt_b:g} s")
    ax.set_yscale("log")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("theta [rad]")
    ax.legend()
    return fig
