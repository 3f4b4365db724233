EXERCISE = "05.unstable_step"
FAILS = ["damped_limits"]
CAUSE = {"damped_limits": "semi-implicit Euler"}

import numpy as np  # noqa: E402


def unstable_step(k, gamma, m_star):
    """Wrong: the textbook DEM bound 2(sqrt(1 + zeta^2) - zeta)/omega0 copied from a reference,
    which holds for semi-implicit Euler, not for velocity Verlet's predicted-velocity dashpot."""
    omega0 = np.sqrt(k / m_star)
    zeta = gamma / (2.0 * np.sqrt(k * m_star))
    return float(2.0 * (np.sqrt(1.0 + zeta**2) - zeta) / omega0)
