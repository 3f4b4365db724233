EXERCISE = "01.amplification_factor"
FAILS = ["limits", "one_ftcs_step"]
CAUSE = '\\|G\\|'

import numpy as np  # noqa: E402


def amplification_factor(alpha, theta):
    """Wrong: returns |G|, losing the sign that makes the zig-zag mode flip every step."""
    theta = np.asarray(theta, dtype=float)
    return np.abs(1.0 - 4.0 * alpha * np.sin(theta / 2.0) ** 2)
