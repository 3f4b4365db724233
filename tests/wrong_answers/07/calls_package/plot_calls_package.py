EXERCISE = "07.plot_stick_slip"

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from dem_edu.contact.tangential import TangentialFriction, spring_slider  # noqa: E402


def plot_stick_slip(v, load, k_t, mu_s, mu_d, dt, n_steps):
    """Steps the package's slider."""
    law = TangentialFriction(k=k_t, mu_s=mu_s, mu_d=mu_d)
    xi, n, u, f = np.zeros((1, 3)), np.array([[0, 0, 1.0]]), np.array([[v, 0, 0]]), []
    for _ in range(n_steps):
        r = spring_slider(law, xi, u, np.array([load]), dt, n=n)
        xi = r.xi
        f.append(float(np.linalg.norm(r.f[0])))
    t = dt * np.arange(1, n_steps + 1)
    fig = Figure()
    ax = fig.subplots()
    ax.plot(t, f, label="f_t")
    ax.plot([0.0, n_steps * dt], [mu_s * load] * 2, label="mu_s F")
    ax.plot([0.0, n_steps * dt], [mu_d * load] * 2, label="mu_d F")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("|f_t| [N]")
    return fig
