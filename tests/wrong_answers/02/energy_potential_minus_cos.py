EXERCISE = "02.energy"
FAILS = ["zero_at_rest", "potential_heights"]
CAUSE = 'E must be 0'

import numpy as np  # noqa: E402


def energy(theta, omega, m, g, L):
    """Total energy [J] of the pendulum, the shape of theta."""
    # Wrong: potential -m g L cos(theta), zero at the pivot's height, not at the bottom
    return 0.5 * m * L**2 * np.asarray(omega) ** 2 - m * g * L * np.cos(theta)
