EXERCISE = "00.forward_difference"
FAILS = ["first_order"]
CAUSE = {"first_order": r"observed order 2\.\d+, expected 1"}

import numpy as np  # noqa: E402


def forward_difference(u, h):
    """Wrong: a central difference (second order) padded at the start: not what was asked."""
    u = np.asarray(u, dtype=float)
    d = np.empty(u.size - 1)
    d[1:] = (u[2:] - u[:-2]) / (2 * h)
    d[0] = (-3 * u[0] + 4 * u[1] - u[2]) / (2 * h)
    return d
