EXERCISE = "05.hertz_peak"
FAILS = ["energy_balance"]
CAUSE = 'E\\* = E/\\(2\\(1 - nu\\^2\\)\\)'

import numpy as np  # noqa: E402


def hertz_peak(radius, density, youngs, poisson, v):
    """Wrong: E* = E/(1 - nu^2), the rigid-wall value, for two equally soft spheres."""
    m_star = 0.5 * 4.0 / 3.0 * np.pi * radius**3 * density
    R_star = 0.5 * radius
    E_star = youngs / (1.0 - poisson**2)
    K = 4.0 / 3.0 * E_star * np.sqrt(R_star)
    d = (5.0 * m_star * v**2 / (4.0 * K)) ** 0.4
    return float(d), float(K * d**1.5), float(2.9432 * d / v)
