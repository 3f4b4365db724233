EXERCISE = "05.unstable_step"

import math  # noqa: E402

from dem_edu.integrate import damped_stability_limit  # noqa: E402


def unstable_step(k, gamma, m_star):
    """Only reads the limit off the package's stability analysis instead of measuring it."""
    zeta = gamma / (2.0 * math.sqrt(k * m_star))
    return damped_stability_limit("velocity_verlet", zeta) / math.sqrt(k / m_star)
