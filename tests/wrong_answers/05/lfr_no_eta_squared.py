EXERCISE = "05.linear_from_restitution"
FAILS = ["contact_time"]
CAUSE = 'eta\\^2 term is missing'

import numpy as np  # noqa: E402


def linear_from_restitution(e, t_c, m_star):
    """Wrong: k = m* pi^2/t_c^2, the eta^2 term dropped (the undamped spring)."""
    eta = -np.log(e) / t_c
    return float(m_star * np.pi**2 / t_c**2), float(2.0 * m_star * eta)
