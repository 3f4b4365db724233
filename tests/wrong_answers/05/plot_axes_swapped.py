EXERCISE = "05.plot_force_overlap"
FAILS = ["loop_data"]
CAUSE = 'axes are swapped'

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_force_overlap(k, gamma, m_star, v0):
    """Wrong: force on x and overlap on y (labels follow the data)."""
    eta = gamma / (2.0 * m_star)
    omega = np.sqrt(k / m_star - eta**2)
    t = np.linspace(0.0, np.pi / omega, 201)
    delta = v0 / omega * np.exp(-eta * t) * np.sin(omega * t)
    delta_dot = v0 * np.exp(-eta * t) * (np.cos(omega * t) - eta / omega * np.sin(omega * t))
    fig = Figure()
    ax = fig.subplots()
    ax.plot(k * delta + gamma * delta_dot, delta, label="f")
    ax.plot(k * delta, delta, label="k delta")
    ax.set_xlabel("f [N]")
    ax.set_ylabel("delta [m]")
    ax.legend()
    return fig
