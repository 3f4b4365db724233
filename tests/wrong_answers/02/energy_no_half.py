EXERCISE = "02.energy"
FAILS = ["conserved_exact_swing", "kinetic_and_sum"]
CAUSE = 'kinetic, \\(1/2\\) m v\\^2'

import numpy as np  # noqa: E402


def energy(theta, omega, m, g, L):
    """Total energy [J] of the pendulum, the shape of theta."""
    # Wrong: the 1/2 of the kinetic energy forgotten
    return m * L**2 * np.asarray(omega) ** 2 + m * g * L * (1.0 - np.cos(theta))
