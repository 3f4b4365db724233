EXERCISE = "05.linear_from_restitution"
FAILS = ["restitution"]
CAUSE = 'natural logarithm'

import numpy as np  # noqa: E402


def linear_from_restitution(e, t_c, m_star):
    """Wrong: the decimal logarithm instead of the natural one."""
    eta = -np.log10(e) / t_c
    omega = np.pi / t_c
    return float(m_star * (omega**2 + eta**2)), float(2.0 * m_star * eta)
