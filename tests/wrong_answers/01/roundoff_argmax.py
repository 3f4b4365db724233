EXERCISE = "01.roundoff_step"
FAILS = ["near_theory"]
CAUSE = {"near_theory": "argmax"}

import numpy as np  # noqa: E402


def best_central_step(k, x0, h):
    """Wrong: np.argmax where np.argmin is meant."""
    steps = np.asarray(h, dtype=float)
    x = np.asarray(x0, dtype=float)[None, :]
    hh = steps[:, None]
    d = (np.exp(k * (x + hh)) - np.exp(k * (x - hh))) / (2.0 * hh)
    exact = k * np.exp(k * x)
    return float(steps[np.argmax(np.mean(np.abs(d / exact - 1.0), axis=1))])
