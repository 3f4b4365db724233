EXERCISE = "06.delta0"
FAILS = ["through_peak", "inside_range"]
CAUSE = 'upside down'


def delta0(delta_max, k1, k2):
    """Wrong: the ratio upside down, (1 - k2/k1) delta_max (negative for k2 > k1)."""
    return float((1.0 - k2 / k1) * delta_max)
