EXERCISE = "05.restitution"
FAILS = ["against_ode"]
CAUSE = 'e squared: the contact lasts half a period'

import numpy as np  # noqa: E402


def restitution(k, gamma, m_star):
    """Wrong: t_c = 2 pi/omega (a full period), so e comes out squared."""
    eta = gamma / (2.0 * m_star)
    omega = np.sqrt(k / m_star - eta**2)
    return float(np.exp(-eta * 2.0 * np.pi / omega))
