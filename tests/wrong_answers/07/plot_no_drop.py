EXERCISE = "07.plot_stick_slip"
FAILS = ["stick_slip_rule"]
CAUSE = 'slips: \\|f\\| = mu_d F'

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_stick_slip(v, load, k_t, mu_s, mu_d, dt, n_steps):
    """Wrong: a slipping contact held at mu_s F (no drop to dynamic friction)."""
    t = dt * np.arange(1, n_steps + 1)
    f = np.minimum(k_t * v * t, mu_s * load)
    fig = Figure()
    ax = fig.subplots()
    ax.plot(t, f, label="f_t")
    ax.plot([0.0, n_steps * dt], [mu_s * load] * 2, label="mu_s F")
    ax.plot([0.0, n_steps * dt], [mu_d * load] * 2, label="mu_d F")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("|f_t| [N]")
    return fig
