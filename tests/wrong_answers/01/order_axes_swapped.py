EXERCISE = "01.observed_order"
FAILS = ["exact_power_law", "sign_ignored", "least_squares"]
CAUSE = 'other way round'

import numpy as np  # noqa: E402


def observed_order(h, error):
    """Wrong: fits log h against log|e| (the axes swapped), which gives 1/p."""
    lh = np.log(np.asarray(h, dtype=float))
    le = np.log(np.abs(np.asarray(error, dtype=float)))
    return float(np.polyfit(le, lh, 1)[0])
