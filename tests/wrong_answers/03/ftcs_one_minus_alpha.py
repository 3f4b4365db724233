EXERCISE = "03.ftcs_step"
FAILS = ["seed_table", "sine_mode_factor", "heat_balance"]
CAUSE = {"sine_mode_factor": r"weights .* must sum to 1"}

import numpy as np  # noqa: E402


def ftcs_step(T, alpha):
    """Wrong: the centre weight 1 - alpha instead of 1 - 2 alpha."""
    T = np.asarray(T, dtype=float)
    new = T.copy()
    new[1:-1] = alpha * (T[2:] + T[:-2]) + (1 - alpha) * T[1:-1]
    return new
