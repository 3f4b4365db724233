EXERCISE = "03.ftcs_step"
FAILS = ["dirichlet_ends", "sine_mode_factor"]
CAUSE = {"dirichlet_ends": r"no np\.roll", "sine_mode_factor": r"end values changed"}

import numpy as np  # noqa: E402


def ftcs_step(T, alpha):
    """Wrong: np.roll updates every point, the ends too (a periodic bar, not held ends)."""
    T = np.asarray(T, dtype=float)
    return alpha * (np.roll(T, -1) + np.roll(T, 1)) + (1 - 2 * alpha) * T
