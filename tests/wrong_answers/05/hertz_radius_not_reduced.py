EXERCISE = "05.hertz_peak"
FAILS = ["energy_balance", "max_force"]
CAUSE = 'R\\* = a a/\\(a \\+ a\\) = a/2'

import numpy as np  # noqa: E402


def hertz_peak(radius, density, youngs, poisson, v):
    """Wrong: Hertz with the sphere's radius R instead of R* = R/2."""
    m_star = 0.5 * 4.0 / 3.0 * np.pi * radius**3 * density
    E_star = youngs / (2.0 * (1.0 - poisson**2))
    K = 4.0 / 3.0 * E_star * np.sqrt(radius)
    d = (5.0 * m_star * v**2 / (4.0 * K)) ** 0.4
    return float(d), float(K * d**1.5), float(2.9432 * d / v)
