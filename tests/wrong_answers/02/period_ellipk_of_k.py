EXERCISE = "02.exact_period"
FAILS = ["small_angle_limit", "amplitude_series", "large_amplitude"]
CAUSE = 'K at m = k'

import math  # noqa: E402

from scipy.special import ellipk  # noqa: E402


def exact_period(theta0, g, L):
    """Exact period [s] of the pendulum released from rest at theta0 [rad]."""
    # Wrong: ellipk given the modulus k; scipy's ellipk takes the parameter m = k**2
    k = math.sin(theta0 / 2)
    return 4.0 * math.sqrt(L / g) * float(ellipk(k))
