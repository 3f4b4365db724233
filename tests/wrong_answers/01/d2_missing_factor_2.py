EXERCISE = "01.central_second_difference"
FAILS = ["exact_for_cubic", "leading_error", "second_order", "difference_of_differences"]
CAUSE = 'second difference is exact; at index 0'

import numpy as np  # noqa: E402


def central_second_difference(u, h):
    """Wrong: the centre weight is -1 instead of -2."""
    u = np.asarray(u, dtype=float)
    return (u[2:] - u[1:-1] + u[:-2]) / h**2
