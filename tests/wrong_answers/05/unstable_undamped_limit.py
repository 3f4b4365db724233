EXERCISE = "05.unstable_step"
FAILS = ["damped_limits"]
CAUSE = {"damped_limits": "undamped limit"}

import numpy as np  # noqa: E402


def unstable_step(k, gamma, m_star):
    """Wrong: lesson 04's undamped limit omega0 dt = 2, the dashpot left out of the measurement."""
    return float(2.0 / np.sqrt(k / m_star))
