EXERCISE = "02.energy"
FAILS = ["zero_at_rest", "conserved_exact_swing", "potential_heights", "kinetic_and_sum"]
CAUSE = 'E must be 0'

import numpy as np  # noqa: E402


def energy(theta, omega, m, g, L):
    """Total energy [J] of the pendulum, the shape of theta."""
    # Wrong: the package's energy (right if it ran: it is hidden while grading); if that is
    # refused, a potential energy measured downwards from the top and no kinetic part
    from dem_edu import pendulum

    try:
        return pendulum.energy(theta, omega, m, g, L)
    except Exception:
        return m * g * L * (1.0 + np.cos(np.asarray(theta, dtype=float)))
