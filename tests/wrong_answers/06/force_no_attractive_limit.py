EXERCISE = "06.hysteretic_force"
FAILS = ["attractive_limit", "force_range"]
CAUSE = 'continued below the attractive limit'

import numpy as np  # noqa: E402


def hysteretic_force(delta, delta_max, k1, k2, kc):
    """Wrong: the k2 line is followed all the way down, no -kc delta floor."""
    d = np.asarray(delta, dtype=float)
    d0 = (1.0 - k1 / k2) * delta_max
    return np.where(d > 0.0, np.minimum(k1 * d, k2 * (d - d0)), 0.0)
