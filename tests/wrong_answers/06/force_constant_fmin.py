EXERCISE = "06.hysteretic_force"
FAILS = ["attractive_limit"]
CAUSE = 'constant -kc delta_min'

import numpy as np  # noqa: E402


def hysteretic_force(delta, delta_max, k1, k2, kc):
    """Wrong: reads the seed's "until f = -kc delta_min" as a constant floor f_min below delta_min
    instead of the line -kc delta."""
    d = np.asarray(delta, dtype=float)
    d0 = (1.0 - k1 / k2) * delta_max
    dmin = (k2 - k1) / (k2 + kc) * delta_max
    f = np.minimum(k1 * d, np.maximum(k2 * (d - d0), -kc * dmin))
    return np.where(d > 0.0, f, 0.0)
