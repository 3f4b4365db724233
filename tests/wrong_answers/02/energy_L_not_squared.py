EXERCISE = "02.energy"
FAILS = ["conserved_exact_swing", "kinetic_and_sum"]
CAUSE = 'kinetic, \\(1/2\\) m v\\^2 with v = L omega'

import numpy as np  # noqa: E402


def energy(theta, omega, m, g, L):
    """Total energy [J] of the pendulum, the shape of theta."""
    # Wrong: (1/2) m L omega^2, the bob's speed is L omega so L must be squared
    return 0.5 * m * L * np.asarray(omega) ** 2 + m * g * L * (1.0 - np.cos(theta))
