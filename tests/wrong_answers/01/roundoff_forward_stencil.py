EXERCISE = "01.roundoff_step"
FAILS = ["near_theory"]
CAUSE = {"near_theory": "centred"}

import numpy as np  # noqa: E402


def best_central_step(k, x0, h):
    """Wrong: measures the forward difference (u(x+h) - u(x)) / h instead of the central one."""
    steps = np.asarray(h, dtype=float)
    x = np.asarray(x0, dtype=float)[None, :]
    hh = steps[:, None]
    d = (np.exp(k * (x + hh)) - np.exp(k * x)) / hh
    exact = k * np.exp(k * x)
    return float(steps[np.argmin(np.mean(np.abs(d / exact - 1.0), axis=1))])
