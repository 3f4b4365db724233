EXERCISE = "01.observed_order"
FAILS = ["least_squares"]
CAUSE = 'least-squares slope is 1\\.027'

import numpy as np  # noqa: E402


def observed_order(h, error):
    """Wrong: the mean of the local slopes between neighbours, not the least-squares fit."""
    lh = np.log(np.asarray(h, dtype=float))
    le = np.log(np.abs(np.asarray(error, dtype=float)))
    return float(np.mean(np.diff(le) / np.diff(lh)))
