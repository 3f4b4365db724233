EXERCISE = "07.incline_acceleration"
FAILS = ["block"]
CAUSE = 'dynamic friction mu_d, not mu_s'

import math  # noqa: E402


def incline_acceleration(theta, mu_s, mu_d, g, rolling):
    """Wrong: sliding resisted by the static coefficient, g(sin - mu_s cos)."""
    th = math.radians(theta)
    slide = g * (math.sin(th) - mu_s * math.cos(th))
    if rolling:
        return 5.0 / 7.0 * g * math.sin(th) if math.tan(th) <= 3.5 * mu_s else slide
    return 0.0 if math.tan(th) <= mu_s else slide
