EXERCISE = "06.least_bouncy_impact"
FAILS = ["restitution"]
CAUSE = {"restitution": "energy ratio"}

import math  # noqa: E402


def least_bouncy_impact(radius, density, k1, kp, phi_f):
    """Wrong: the restitution taken as the returned fraction of the energy, k1/kp, not its root."""
    m_star = 0.5 * 4.0 / 3.0 * math.pi * radius**3 * density
    d_star = kp / (kp - k1) * phi_f * radius
    return d_star * math.sqrt(k1 / m_star), k1 / kp
