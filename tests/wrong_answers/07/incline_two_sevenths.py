EXERCISE = "07.incline_acceleration"
FAILS = ["rolling_threshold", "sphere"]
CAUSE = {'sphere': 'does not slide.*roll'}

import math  # noqa: E402


def incline_acceleration(theta, mu_s, mu_d, g, rolling):
    """Wrong: the rolling threshold inverted, tan(theta) <= (2/7) mu_s."""
    th = math.radians(theta)
    slide = g * (math.sin(th) - mu_d * math.cos(th))
    if rolling:
        return 5.0 / 7.0 * g * math.sin(th) if math.tan(th) <= 2.0 / 7.0 * mu_s else slide
    return 0.0 if math.tan(th) <= mu_s else slide
