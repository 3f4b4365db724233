EXERCISE = "00.euler_decay"
FAILS = ["euler_recursion", "first_order"]
CAUSE = {"euler_recursion": r"index 1: got 1\.8, expected 1\.2"}

import numpy as np  # noqa: E402


def euler_decay(y0, k, dt, n):
    """Wrong: the sign of the rate (growth instead of decay)."""
    return y0 * (1.0 + k * dt) ** np.arange(n + 1)
