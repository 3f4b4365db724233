EXERCISE = "00.forward_difference"
FAILS = ["exact_for_linear", "leading_term"]
CAUSE = {"leading_term": r"expected \+1/2"}

import numpy as np  # noqa: E402


def forward_difference(u, h):
    """Wrong: divides by 2h as a central difference would."""
    u = np.asarray(u, dtype=float)
    return (u[1:] - u[:-1]) / (2 * h)
