EXERCISE = "02.plot_theta"
FAILS = ["line_data", "line_labels", "axis_labels_scales"]
CAUSE = '2 axes, expected exactly one'


def plot_theta(t_a, theta_a, dt_a, t_b, theta_b, dt_b):
    """theta(t) of two runs on one axes, labelled "dt = <dt> s"."""
    # Wrong: the package's figure of the seed's scheme (its own runs, two axes, extra lines;
    # hidden while grading); if that is refused, one axes per run, unlabelled
    from matplotlib.figure import Figure

    from dem_edu.figures.pendulum import seed_vs_exact_figure

    try:
        return seed_vs_exact_figure(dts=(dt_a, dt_b))
    except Exception:
        fig = Figure()
        ax_a, ax_b = fig.subplots(2, 1)
        ax_a.plot(t_a, theta_a)
        ax_b.plot(t_b, theta_b)
        return fig
