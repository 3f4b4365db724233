EXERCISE = "01.observed_order"
FAILS = ["exact_power_law", "sign_ignored", "least_squares"]
CAUSE = 'for error = C h\\^1\\.5 the order is 1\\.5; got 1\\.3'

import numpy as np  # noqa: E402


def observed_order(h, error):
    """Wrong: returns polyfit's second coefficient, the intercept log C, not the slope."""
    lh = np.log(np.asarray(h, dtype=float))
    le = np.log(np.abs(np.asarray(error, dtype=float)))
    return float(np.polyfit(lh, le, 1)[1])
