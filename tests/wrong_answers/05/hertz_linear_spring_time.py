EXERCISE = "05.hertz_peak"
FAILS = ["against_ode"]
CAUSE = 'linear spring with the tangent stiffness'

import numpy as np  # noqa: E402


def hertz_peak(radius, density, youngs, poisson, v):
    """Wrong: t_c = pi sqrt(m*/k) with the tangent stiffness k = dF/d(delta) at delta_max, as
    if the Hertz spring were a linear one."""
    m_star = 0.5 * 4.0 / 3.0 * np.pi * radius**3 * density
    R_star = 0.5 * radius
    E_star = youngs / (2.0 * (1.0 - poisson**2))
    K = 4.0 / 3.0 * E_star * np.sqrt(R_star)
    d = (5.0 * m_star * v**2 / (4.0 * K)) ** 0.4
    k = 1.5 * K * np.sqrt(d)
    return float(d), float(K * d**1.5), float(np.pi * np.sqrt(m_star / k))
