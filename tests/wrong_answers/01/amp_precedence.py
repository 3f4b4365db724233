EXERCISE = "01.amplification_factor"
FAILS = ["limits", "one_ftcs_step"]
CAUSE = 'unchanged by the step'

import numpy as np  # noqa: E402


def amplification_factor(alpha, theta):
    """Wrong: operator precedence, sin(theta)**2 / 2 instead of sin(theta / 2)**2."""
    theta = np.asarray(theta, dtype=float)
    return 1.0 - 4.0 * alpha * np.sin(theta) ** 2 / 2
