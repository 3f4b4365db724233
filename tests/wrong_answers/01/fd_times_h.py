EXERCISE = "01.forward_difference"
FAILS = ["exact_for_quadratic", "telescopes", "first_order"]
CAUSE = "off u'\\(x_i\\) \\+ \\(h/2\\) u'' .* by up to 12\\.5"

import numpy as np  # noqa: E402


def forward_difference(u, h):
    """Wrong: multiplies the difference by h instead of dividing."""
    u = np.asarray(u, dtype=float)
    return (u[1:] - u[:-1]) * h
