EXERCISE = "01.central_second_difference"
FAILS = ["exact_for_cubic", "leading_error", "second_order", "difference_of_differences"]
CAUSE = 'divide by h\\*\\*2, not h'

import numpy as np  # noqa: E402


def central_second_difference(u, h):
    """Wrong: divides by h, not h**2."""
    u = np.asarray(u, dtype=float)
    return (u[2:] - 2.0 * u[1:-1] + u[:-2]) / h
