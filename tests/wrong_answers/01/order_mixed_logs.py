EXERCISE = "01.observed_order"
FAILS = ["exact_power_law", "sign_ignored", "least_squares"]
CAUSE = 'same logarithm'

import numpy as np  # noqa: E402


def observed_order(h, error):
    """Wrong: log10 of the error but the natural log of h (the slope shrinks by ln 10)."""
    lh = np.log(np.asarray(h, dtype=float))
    le = np.log10(np.abs(np.asarray(error, dtype=float)))
    return float(np.polyfit(lh, le, 1)[0])
