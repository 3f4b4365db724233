EXERCISE = "01.central_second_difference"
FAILS = ["exact_for_cubic", "leading_error", "second_order", "difference_of_differences"]
CAUSE = "got 0, expected u''"

import numpy as np  # noqa: E402


def central_second_difference(u, h):
    """Wrong: an off-by-one loop range, range(1, n - 2), leaves the last interior value 0."""
    u = np.asarray(u, dtype=float)
    n = u.size
    d = np.zeros(n - 2)
    for i in range(1, n - 2):
        d[i - 1] = (u[i + 1] - 2.0 * u[i] + u[i - 1]) / h**2
    return d
