EXERCISE = "01.forward_difference"
FAILS = ["exact_for_quadratic", "telescopes", "first_order", "leading_error"]
CAUSE = 'divide by h, not 2h'

import numpy as np  # noqa: E402


def forward_difference(u, h):
    """Wrong: divides by 2h, as the central difference does."""
    u = np.asarray(u, dtype=float)
    return (u[1:] - u[:-1]) / (2 * h)
