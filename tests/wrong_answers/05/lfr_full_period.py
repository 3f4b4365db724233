EXERCISE = "05.linear_from_restitution"
FAILS = ["contact_time", "elastic_limit"]
CAUSE = 'half a period, not a full period'

import numpy as np  # noqa: E402


def linear_from_restitution(e, t_c, m_star):
    """Wrong: omega = 2 pi/t_c, as if the contact lasted a full period."""
    eta = -np.log(e) / t_c
    omega = 2.0 * np.pi / t_c
    return float(m_star * (omega**2 + eta**2)), float(2.0 * m_star * eta)
