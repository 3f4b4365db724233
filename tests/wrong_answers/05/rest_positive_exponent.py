EXERCISE = "05.restitution"
FAILS = ["against_ode", "bounds"]
CAUSE = "1/e: the exponent's sign"

import numpy as np  # noqa: E402


def restitution(k, gamma, m_star):
    """Wrong: e = exp(+eta t_c), the inverse of ln e = -eta t_c taken with the wrong sign."""
    eta = gamma / (2.0 * m_star)
    omega = np.sqrt(k / m_star - eta**2)
    return float(np.exp(np.pi * eta / omega))
