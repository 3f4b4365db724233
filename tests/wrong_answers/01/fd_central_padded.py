EXERCISE = "01.forward_difference"
FAILS = ["exact_for_quadratic", "telescopes", "leading_error"]
CAUSE = "off u'\\(x_i\\) \\+ \\(h/2\\) u''"

import numpy as np  # noqa: E402


def forward_difference(u, h):
    """Wrong: a 'more accurate' central difference where possible, the forward one only at the
    last point (right length, wrong stencil)."""
    u = np.asarray(u, dtype=float)
    d = (u[1:] - u[:-1]) / h
    d[:-1] = (u[2:] - u[:-2]) / (2 * h)
    return d
