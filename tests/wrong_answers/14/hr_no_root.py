EXERCISE = "14.hertz_restitution"
FAILS = ["matches_hertz_collision", "round_trip"]
CAUSE = "sqrt\\(1 - beta\\^2\\) is missing"

import math  # noqa: E402


def hertz_restitution(alpha):
    """Wrong: ln e = beta pi, the square root of 1 - beta^2 forgotten."""
    return math.exp(-alpha / math.sqrt(5.0) * math.pi)
