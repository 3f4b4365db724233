EXERCISE = "06.hysteretic_force"
FAILS = ["unloading_branch", "zero_at_delta0"]
CAUSE = 'delta0 must lie between'

import numpy as np  # noqa: E402


def hysteretic_force(delta, delta_max, k1, k2, kc):
    """Wrong: delta0 = (1 - k2/k1) delta_max, the unloading line shifted the wrong way."""
    d = np.asarray(delta, dtype=float)
    d0 = (1.0 - k2 / k1) * delta_max
    return np.where(d > 0.0, np.minimum(k1 * d, np.maximum(k2 * (d - d0), -kc * d)), 0.0)
