EXERCISE = "02.exact_period"
FAILS = ["small_angle_limit", "amplitude_series", "large_amplitude"]
CAUSE = 'half the period'

import math  # noqa: E402

from scipy.special import ellipk  # noqa: E402


def exact_period(theta0, g, L):
    """Exact period [s] of the pendulum released from rest at theta0 [rad]."""
    # Wrong: 2 sqrt(L/g) K instead of 4 sqrt(L/g) K (half a period)
    k = math.sin(theta0 / 2)
    return 2.0 * math.sqrt(L / g) * float(ellipk(k * k))
