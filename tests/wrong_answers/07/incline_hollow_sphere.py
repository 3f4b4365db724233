EXERCISE = "07.incline_acceleration"
FAILS = ["sphere"]
CAUSE = 'hollow'

import math  # noqa: E402


def incline_acceleration(theta, mu_s, mu_d, g, rolling):
    """Wrong: a thin-walled sphere (I = 2/3 m a^2): 3/5 g sin theta up to tan = (5/2) mu_s."""
    th = math.radians(theta)
    slide = g * (math.sin(th) - mu_d * math.cos(th))
    if rolling:
        return 0.6 * g * math.sin(th) if math.tan(th) <= 2.5 * mu_s else slide
    return 0.0 if math.tan(th) <= mu_s else slide
