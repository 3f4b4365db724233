EXERCISE = "14.hertz_restitution"
FAILS = ["matches_hertz_collision", "round_trip"]
CAUSE = "e > 1"

import math  # noqa: E402


def hertz_restitution(alpha):
    """Wrong: beta = +alpha/sqrt 5, so e > 1 (a contact that gains energy)."""
    beta = alpha / math.sqrt(5.0)
    return math.exp(beta * math.pi / math.sqrt(1.0 - beta**2))
