EXERCISE = "14.hertz_restitution"
FAILS = ["matches_hertz_collision", "round_trip"]
CAUSE = "-alpha/sqrt 5"

import math  # noqa: E402


def hertz_restitution(alpha):
    """Wrong: beta = -alpha/5 (the square root of 5 taken as 5)."""
    beta = -alpha / 5.0
    return math.exp(beta * math.pi / math.sqrt(1.0 - beta**2))
