EXERCISE = "01.amplification_factor"
FAILS = ["limits", "one_ftcs_step"]
CAUSE = 'imaginary parts'

import numpy as np  # noqa: E402


def amplification_factor(alpha, theta):
    """Wrong: substitutes T_{k-1} with a minus sign, alpha (e^{i theta} - e^{-i theta}),
    and returns the complex result."""
    theta = np.asarray(theta, dtype=float)
    return alpha * (np.exp(1j * theta) - np.exp(-1j * theta)) + 1.0 - 2.0 * alpha
