EXERCISE = "01.observed_order"
FAILS = ["exact_power_law", "sign_ignored", "least_squares"]
CAUSE = 'nan'

import numpy as np  # noqa: E402


def observed_order(h, error):
    """Wrong: log of the signed error (NaN where the error is negative), NaNs dropped."""
    lh = np.log(np.asarray(h, dtype=float))
    with np.errstate(invalid="ignore"):
        le = np.log(np.asarray(error, dtype=float))
    ok = np.isfinite(le)
    if ok.sum() < 2:
        return float("nan")
    return float(np.polyfit(lh[ok], le[ok], 1)[0])
