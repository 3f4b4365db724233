EXERCISE = "06.least_bouncy_impact"
FAILS = ["speed"]
CAUSE = {"speed": "speed of each sphere"}

import math  # noqa: E402


def least_bouncy_impact(radius, density, k1, kp, phi_f):
    """Wrong: returns the speed each sphere has (collide's `speed`), half the relative one."""
    m_star = 0.5 * 4.0 / 3.0 * math.pi * radius**3 * density
    d_star = kp / (kp - k1) * phi_f * radius
    return 0.5 * d_star * math.sqrt(k1 / m_star), math.sqrt(k1 / kp)
