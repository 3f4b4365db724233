EXERCISE = "02.exact_period"
FAILS = ["amplitude_series", "large_amplitude"]
CAUSE = 'must follow 1 \\+ theta0\\^2/16 \\+ 11 theta0\\^4/3072'

import math  # noqa: E402


def exact_period(theta0, g, L):
    """Exact period [s] of the pendulum released from rest at theta0 [rad]."""
    # Wrong: the first correction of the series taken as exact, T0 (1 + theta0^2/16)
    return 2.0 * math.pi * math.sqrt(L / g) * (1.0 + theta0**2 / 16.0)
