EXERCISE = "01.forward_difference"
FAILS = ["exact_for_quadratic", "telescopes", "first_order", "leading_error"]
CAUSE = 'shape \\(9,\\), expected \\(8,\\)'

import numpy as np  # noqa: E402


def forward_difference(u, h):
    """Wrong: np.gradient returns n values (central inside, one-sided at the ends), not n - 1
    forward differences."""
    return np.gradient(np.asarray(u, dtype=float), h)
