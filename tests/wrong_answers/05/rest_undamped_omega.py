EXERCISE = "05.restitution"
FAILS = ["against_ode"]
CAUSE = 'undamped frequency'

import numpy as np  # noqa: E402


def restitution(k, gamma, m_star):
    """Wrong: omega = sqrt(k/m*), the damped frequency's eta^2 forgotten."""
    eta = gamma / (2.0 * m_star)
    return float(np.exp(-np.pi * eta / np.sqrt(k / m_star)))
