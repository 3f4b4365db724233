EXERCISE = "00.euler_decay"
FAILS = ["euler_recursion"]
CAUSE = r"at y0 = 1\.5, k = 2, dt = 0\.1, index 10: got 0\.20132\d, expected 0\.16106\d"

import numpy as np  # noqa: E402


def euler_decay(y0, k, dt, n):
    """Wrong: one step too few (an off-by-one time level)."""
    y = np.empty(n + 1)
    y[0] = y0
    for j in range(n - 1):
        y[j + 1] = y[j] - dt * k * y[j]
    y[n] = y[n - 1]
    return y
