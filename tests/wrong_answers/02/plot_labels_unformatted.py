EXERCISE = "02.plot_theta"
FAILS = ["line_labels"]
CAUSE = "labels must be \\['dt = 0\\.01 s'"


def plot_theta(t_a, theta_a, dt_a, t_b, theta_b, dt_b):
    """theta(t) of two runs on one axes, labelled "dt = <dt> s"."""
    from matplotlib.figure import Figure

    fig = Figure()
    ax = fig.add_subplot()
    # Wrong: labels without the unit and without spaces ("dt=0.01")
    ax.plot(t_a, theta_a, label=f"dt={dt_a}")
    ax.plot(t_b, theta_b, label=f"dt={dt_b}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("theta [rad]")
    ax.legend()
    return fig
