EXERCISE = "05.hertz_peak"
FAILS = ["energy_balance", "max_force", "against_ode"]
CAUSE = 'm\\* = m/2'

import numpy as np  # noqa: E402


def hertz_peak(radius, density, youngs, poisson, v):
    """Wrong: m* = m, the mass of one sphere, instead of m/2 for two equal spheres."""
    m_star = 4.0 / 3.0 * np.pi * radius**3 * density
    R_star = 0.5 * radius
    E_star = youngs / (2.0 * (1.0 - poisson**2))
    K = 4.0 / 3.0 * E_star * np.sqrt(R_star)
    d = (5.0 * m_star * v**2 / (4.0 * K)) ** 0.4
    return float(d), float(K * d**1.5), float(2.9432 * d / v)
