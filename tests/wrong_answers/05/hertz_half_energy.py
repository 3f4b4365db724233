EXERCISE = "05.hertz_peak"
FAILS = ["energy_balance"]
CAUSE = 'integral of K delta\\^\\(3/2\\)'

import numpy as np  # noqa: E402


def hertz_peak(radius, density, youngs, poisson, v):
    """Wrong: the stored energy taken as 1/2 K delta^(5/2) (the linear spring's 1/2) instead of
    the integral 2/5 K delta^(5/2)."""
    m_star = 0.5 * 4.0 / 3.0 * np.pi * radius**3 * density
    R_star = 0.5 * radius
    E_star = youngs / (2.0 * (1.0 - poisson**2))
    K = 4.0 / 3.0 * E_star * np.sqrt(R_star)
    d = (m_star * v**2 / K) ** 0.4
    return float(d), float(K * d**1.5), float(2.9432 * d / v)
