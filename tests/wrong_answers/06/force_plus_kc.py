EXERCISE = "06.hysteretic_force"
FAILS = ["attractive_limit"]
CAUSE = 'the sign'

import numpy as np  # noqa: E402


def hysteretic_force(delta, delta_max, k1, k2, kc):
    """Wrong: the attractive limit with the sign lost, +kc delta (a repulsive floor)."""
    d = np.asarray(delta, dtype=float)
    d0 = (1.0 - k1 / k2) * delta_max
    return np.where(d > 0.0, np.minimum(k1 * d, np.maximum(k2 * (d - d0), kc * d)), 0.0)
