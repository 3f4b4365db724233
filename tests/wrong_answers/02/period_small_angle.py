EXERCISE = "02.exact_period"
FAILS = ["amplitude_series", "large_amplitude", "grows_and_even"]
CAUSE = 'small-angle period'

import math  # noqa: E402


def exact_period(theta0, g, L):
    """Exact period [s] of the pendulum released from rest at theta0 [rad]."""
    # Wrong: the small-angle period, whatever the amplitude
    return 2.0 * math.pi * math.sqrt(L / g)
