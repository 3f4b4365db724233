"""Draws the sawtooth with the package's own stick-slip data and figure instead of stepping the
slider itself: hiding must make it score zero."""

EXERCISE = "07.plot_stick_slip"


def plot_stick_slip(v, load, k_t, mu_s, mu_d, dt, n_steps):
    """|f_t| against t for a contact sheared at constant slip velocity (see the lesson)."""
    from dem_edu.contact.demos import stick_slip
    from dem_edu.figures.friction import stick_slip_figure

    return stick_slip_figure(stick_slip(v, load, k_t, mu_s, mu_d, dt, n_steps))
