EXERCISE = "03.ftcs_step"
FAILS = ["seed_table", "sine_mode_factor", "heat_balance"]
CAUSE = {"vectorised": r"not vectorised", "inputs_unchanged": r"changed its input argument 'T'"}

import numpy as np  # noqa: E402


def ftcs_step(T, alpha):
    """Wrong: updates the array in place while sweeping, so T[k-1] is already the new value
    (a Gauss-Seidel sweep, not FTCS; it also modifies the input)."""
    T = np.asarray(T, dtype=float)
    for k in range(1, T.size - 1):
        T[k] = alpha * (T[k + 1] + T[k - 1]) + (1 - 2 * alpha) * T[k]
    return T
