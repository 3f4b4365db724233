EXERCISE = "05.linear_from_restitution"
FAILS = ["restitution"]
CAUSE = 'factor 2'

import numpy as np  # noqa: E402


def linear_from_restitution(e, t_c, m_star):
    """Wrong: gamma = -m* ln(e)/t_c (MercuryDPM's form, meant for m = 2 m*, used with m*)."""
    gamma = -m_star * np.log(e) / t_c
    eta = gamma / (2.0 * m_star)
    omega = np.pi / t_c
    return float(m_star * (omega**2 + eta**2)), float(gamma)
