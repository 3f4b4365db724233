EXERCISE = "02.energy"
FAILS = ["conserved_exact_swing", "potential_heights"]
CAUSE = 'radians'

import numpy as np  # noqa: E402


def energy(theta, omega, m, g, L):
    """Total energy [J] of the pendulum, the shape of theta."""
    # Wrong: theta treated as degrees
    return 0.5 * m * L**2 * np.asarray(omega) ** 2 + m * g * L * (1.0 - np.cos(np.radians(theta)))
