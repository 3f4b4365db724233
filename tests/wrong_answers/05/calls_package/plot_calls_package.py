EXERCISE = "05.plot_force_overlap"

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from dem_edu.contact.parameters import linear_collision  # noqa: E402


def plot_force_overlap(k, gamma, m_star, v0):
    """Takes eta, omega and t_c from the package's closed form."""
    c = linear_collision(k, gamma, m_star)
    t = np.linspace(0.0, c.t_c, 201)
    delta = v0 / c.omega * np.exp(-c.eta * t) * np.sin(c.omega * t)
    delta_dot = v0 * np.exp(-c.eta * t) * (np.cos(c.omega * t)
                                           - c.eta / c.omega * np.sin(c.omega * t))
    fig = Figure()
    ax = fig.subplots()
    ax.plot(delta, k * delta + gamma * delta_dot, label="f")
    ax.plot(delta, k * delta, label="k delta")
    ax.set_xlabel("delta [m]")
    ax.set_ylabel("f [N]")
    return fig
