EXERCISE = "01.central_second_difference"
FAILS = ["exact_for_cubic", "difference_of_differences"]
CAUSE = "at index 7 .*expected u'' = 9\\.6"

import numpy as np  # noqa: E402


def central_second_difference(u, h):
    """Wrong: np.gradient applied twice is the wide stencil (u[i+2] - 2u[i] + u[i-2]) / (4h^2)
    inside and something else next to the ends."""
    u = np.asarray(u, dtype=float)
    return np.gradient(np.gradient(u, h), h)[1:-1]
