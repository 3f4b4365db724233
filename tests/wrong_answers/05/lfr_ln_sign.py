EXERCISE = "05.linear_from_restitution"
FAILS = ["restitution"]
CAUSE = 'sign of ln e'

import numpy as np  # noqa: E402


def linear_from_restitution(e, t_c, m_star):
    """Wrong: eta = ln(e)/t_c, the sign of the logarithm lost (a negative dashpot)."""
    eta = np.log(e) / t_c
    omega = np.pi / t_c
    return float(m_star * (omega**2 + eta**2)), float(2.0 * m_star * eta)
