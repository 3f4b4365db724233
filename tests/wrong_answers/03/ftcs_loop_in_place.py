EXERCISE = "03.ftcs_step"
FAILS = ["vectorised", "inputs_unchanged"]
CAUSE = {"vectorised": r"not vectorised", "inputs_unchanged": r"changed its input argument 'T'"}


def ftcs_step(T, alpha):
    """Wrong on the rules, right in the values: a Python loop over the grid points, writing
    the new values into the caller's array."""
    old = T.copy()
    for k in range(1, T.size - 1):
        T[k] = alpha * (old[k + 1] + old[k - 1]) + (1 - 2 * alpha) * old[k]
    return T
