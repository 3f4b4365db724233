EXERCISE = "01.observed_order"
FAILS = ["least_squares"]
CAUSE = 'slope between the end points'

import numpy as np  # noqa: E402


def observed_order(h, error):
    """Wrong: the slope between the first and the last point, not the least-squares fit."""
    lh = np.log(np.asarray(h, dtype=float))
    le = np.log(np.abs(np.asarray(error, dtype=float)))
    return float((le[-1] - le[0]) / (lh[-1] - lh[0]))
