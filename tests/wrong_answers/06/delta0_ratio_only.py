EXERCISE = "06.delta0"
FAILS = ["through_peak", "elastic_limit"]
CAUSE = 'delta_max - delta0'


def delta0(delta_max, k1, k2):
    """Wrong: the ratio alone, (k1/k2) delta_max (delta_max - delta0 instead of delta0)."""
    return float(k1 / k2 * delta_max)
