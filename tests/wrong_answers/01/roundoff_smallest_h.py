EXERCISE = "01.roundoff_step"
FAILS = ["near_theory"]
CAUSE = {"near_theory": "smallest candidate"}

import numpy as np  # noqa: E402


def best_central_step(k, x0, h):
    """Wrong: assumes the error only falls as h shrinks and returns the smallest candidate."""
    return float(np.min(np.asarray(h, dtype=float)))
