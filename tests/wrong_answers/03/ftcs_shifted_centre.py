EXERCISE = "03.ftcs_step"
FAILS = ["seed_table", "sine_mode_factor"]
CAUSE = {"sine_mode_factor": r"T\[k-1\], T\[k\], T\[k\+1\] of the same k"}

import numpy as np  # noqa: E402


def ftcs_step(T, alpha):
    """Wrong: an off-by-one slice, the centre term taken from the right neighbour T[2:]."""
    T = np.asarray(T, dtype=float)
    new = T.copy()
    new[1:-1] = alpha * (T[2:] + T[:-2]) + (1 - 2 * alpha) * T[2:]
    return new
