EXERCISE = "07.incline_acceleration"
CAUSE = 'degrees'

import math  # noqa: E402


def incline_acceleration(theta, mu_s, mu_d, g, rolling):
    """Wrong: theta used as radians although it is given in degrees."""
    th = theta
    slide = g * (math.sin(th) - mu_d * math.cos(th))
    if rolling:
        return 5.0 / 7.0 * g * math.sin(th) if math.tan(th) <= 3.5 * mu_s else slide
    return 0.0 if math.tan(th) <= mu_s else slide
