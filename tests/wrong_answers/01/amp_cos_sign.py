EXERCISE = "01.amplification_factor"
FAILS = ["limits", "one_ftcs_step"]
CAUSE = 'theta = 0 .*must be 1'

import numpy as np  # noqa: E402


def amplification_factor(alpha, theta):
    """Wrong: e^{i theta} + e^{-i theta} taken as -2 cos theta: 1 - 2 alpha (1 + cos theta)."""
    theta = np.asarray(theta, dtype=float)
    return 1.0 - 2.0 * alpha * (1.0 + np.cos(theta))
