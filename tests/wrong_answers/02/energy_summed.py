EXERCISE = "02.energy"
FAILS = ["zero_at_rest", "conserved_exact_swing", "potential_heights", "kinetic_and_sum"]
CAUSE = 'is a float, expected a NumPy array'

import numpy as np  # noqa: E402


def energy(theta, omega, m, g, L):
    """Total energy [J] of the pendulum, the shape of theta."""
    # Wrong: the energies summed into one number instead of one per state
    return np.sum(0.5 * m * L**2 * np.asarray(omega) ** 2 + m * g * L * (1.0 - np.cos(theta)))
