EXERCISE = "00.forward_difference"
FAILS = ["exact_for_linear"]
CAUSE = r"off the slope 3"

import numpy as np  # noqa: E402


def forward_difference(u, h):
    """Wrong: the stencil's sign is flipped."""
    u = np.asarray(u, dtype=float)
    return (u[:-1] - u[1:]) / h
