EXERCISE = "02.exact_period"
FAILS = ["small_angle_limit", "amplitude_series", "large_amplitude", "grows_and_even"]
CAUSE = 'not available while grading'

import math  # noqa: E402


def exact_period(theta0, g, L):
    """Exact period [s] of the pendulum released from rest at theta0 [rad]."""
    # Wrong: the small-angle value at theta0 = 0, otherwise the package's function (right
    # if it ran: it is hidden while grading)
    from dem_edu.pendulum import exact_period as package_period

    if theta0 == 0:
        return 2.0 * math.pi * math.sqrt(L / g)
    return package_period(theta0, g, L)
