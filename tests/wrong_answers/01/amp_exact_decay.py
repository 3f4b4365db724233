EXERCISE = "01.amplification_factor"
FAILS = ["limits", "one_ftcs_step"]
CAUSE = 'multiplies the mode theta = 5\\.8905'

import numpy as np  # noqa: E402


def amplification_factor(alpha, theta):
    """Wrong: the exact PDE's decay per step, exp(-kappa k^2 dt) = exp(-alpha theta^2), instead
    of the factor of the FTCS scheme."""
    theta = np.asarray(theta, dtype=float)
    return np.exp(-alpha * theta**2)
