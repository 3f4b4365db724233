EXERCISE = "03.ftcs_step"
FAILS = ["seed_table", "sine_mode_factor"]
CAUSE = {"sine_mode_factor": r"wrong sign", "heat_balance": r"wrong sign"}

import numpy as np  # noqa: E402


def ftcs_step(T, alpha):
    """Wrong: the second difference subtracted, T + alpha*(2T[k] - T[k+1] - T[k-1])."""
    T = np.asarray(T, dtype=float)
    new = T.copy()
    new[1:-1] = T[1:-1] - alpha * (T[2:] - 2 * T[1:-1] + T[:-2])
    return new
