EXERCISE = "05.restitution"
FAILS = ["against_ode"]
CAUSE = 'factor 1/2'

import numpy as np  # noqa: E402


def restitution(k, gamma, m_star):
    """Wrong: eta = gamma/m* (the factor 1/2 of eta = gamma/(2 m*) lost)."""
    eta = gamma / m_star
    omega = np.sqrt(np.abs(k / m_star - eta**2))
    return float(np.exp(-np.pi * eta / omega))
