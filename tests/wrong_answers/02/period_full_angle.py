EXERCISE = "02.exact_period"
FAILS = ["amplitude_series", "large_amplitude"]
CAUSE = 'period must grow with the amplitude'

import math  # noqa: E402

from scipy.special import ellipk  # noqa: E402


def exact_period(theta0, g, L):
    """Exact period [s] of the pendulum released from rest at theta0 [rad]."""
    # Wrong: k = sin(theta0) instead of sin(theta0 / 2)
    k = math.sin(theta0)
    return 4.0 * math.sqrt(L / g) * float(ellipk(k * k))
