EXERCISE = "01.amplification_factor"
FAILS = ["limits", "one_ftcs_step"]
CAUSE = 'factor 2 is missing'

import numpy as np  # noqa: E402


def amplification_factor(alpha, theta):
    """Wrong: 1 - alpha (1 - cos theta), a factor 2 lost from 2 alpha (1 - cos theta)."""
    theta = np.asarray(theta, dtype=float)
    return 1.0 - alpha * (1.0 - np.cos(theta))
