EXERCISE = "05.unstable_step"
FAILS = ["undamped_limit"]
CAUSE = {"undamped_limit": "too strict"}

import numpy as np  # noqa: E402

from dem_edu.integrate import velocity_verlet_step  # noqa: E402


def unstable_step(k, gamma, m_star):
    """Wrong: calls a step unstable as soon as |x| exceeds its start once, so the bounded
    oscillation of a stable undamped step (and round-off at x = 1) already counts as growth."""
    omega0 = np.sqrt(k / m_star)
    dt = np.linspace(0.2, 2.2, 501) / omega0

    def accel(x, v, t):
        return -(k * x + gamma * v) / m_star

    x, v = np.ones_like(dt), np.zeros_like(dt)
    a = accel(x, v, 0.0)
    worst = np.zeros_like(dt)
    with np.errstate(all="ignore"):
        for _ in range(500):
            x, v, a = velocity_verlet_step(x, v, a, accel, 0.0, dt)
            worst = np.maximum(worst, np.abs(x) + np.abs(v) / omega0)
    grows = ~(worst <= 1.0)
    first = int(np.argmax(grows)) if grows.any() else dt.size
    return float(dt[max(first - 1, 0)])
