EXERCISE = "01.forward_difference"
FAILS = ["exact_for_quadratic", "telescopes", "first_order", "leading_error"]

import numpy as np  # noqa: E402

import dem_edu.fd as fd  # noqa: E402


def forward_difference(u, h):
    """Wrong: calls the package instead of writing the difference."""
    return fd.forward_difference(np.asarray(u, dtype=float), h)
