EXERCISE = "05.plot_force_overlap"
FAILS = ["loop_data", "end_pull"]
CAUSE = 'undamped frequency'

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_force_overlap(k, gamma, m_star, v0):
    """Wrong: the undamped frequency sqrt(k/m*) in the solution and in t_c."""
    eta = gamma / (2.0 * m_star)
    omega = np.sqrt(k / m_star)
    t = np.linspace(0.0, np.pi / omega, 201)
    delta = v0 / omega * np.exp(-eta * t) * np.sin(omega * t)
    delta_dot = v0 * np.exp(-eta * t) * (np.cos(omega * t) - eta / omega * np.sin(omega * t))
    fig = Figure()
    ax = fig.subplots()
    ax.plot(delta, k * delta + gamma * delta_dot, label="f")
    ax.plot(delta, k * delta, label="k delta")
    ax.set_xlabel("delta [m]")
    ax.set_ylabel("f [N]")
    ax.legend()
    return fig
