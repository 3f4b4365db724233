EXERCISE = "07.plot_stick_slip"
FAILS = ["step_times"]
CAUSE = 't = k dt'

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_stick_slip(v, load, k_t, mu_s, mu_d, dt, n_steps):
    """Wrong: the force after step k plotted at (k - 1) dt (an off-by-one time level)."""
    xi, f = 0.0, np.empty(n_steps)
    for k in range(n_steps):
        xi += v * dt
        if k_t * xi <= mu_s * load:
            f[k] = k_t * xi
        else:
            f[k] = mu_d * load
            xi = f[k] / k_t
    t = dt * np.arange(n_steps)
    fig = Figure()
    ax = fig.subplots()
    ax.plot(t, f, label="f_t")
    ax.plot([0.0, n_steps * dt], [mu_s * load] * 2, label="mu_s F")
    ax.plot([0.0, n_steps * dt], [mu_d * load] * 2, label="mu_d F")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("|f_t| [N]")
    return fig
