EXERCISE = "03.ftcs_step"
FAILS = ["sine_mode_factor", "heat_balance"]
CAUSE = {"sine_mode_factor": r"index 9 kept its old value"}

import numpy as np  # noqa: E402


def ftcs_step(T, alpha):
    """Wrong: the slice stops one short, so the last interior point keeps its old value."""
    T = np.asarray(T, dtype=float)
    new = T.copy()
    new[1:-2] = alpha * (T[2:-1] + T[:-3]) + (1 - 2 * alpha) * T[1:-2]
    return new
