EXERCISE = "01.forward_difference"
FAILS = ["exact_for_quadratic", "telescopes", "first_order", "leading_error"]
CAUSE = 'wrong sign'

import numpy as np  # noqa: E402


def forward_difference(u, h):
    """Wrong: the stencil's sign is flipped, u[i] - u[i+1]."""
    u = np.asarray(u, dtype=float)
    return (u[:-1] - u[1:]) / h
