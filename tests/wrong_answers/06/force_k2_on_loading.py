EXERCISE = "06.hysteretic_force"
FAILS = ["loading_branch", "force_range"]
CAUSE = 'beyond delta_max you stay on the k2 line'

import numpy as np  # noqa: E402


def hysteretic_force(delta, delta_max, k1, k2, kc):
    """Wrong: no k1 cap, so beyond delta_max the force keeps rising along k2."""
    d = np.asarray(delta, dtype=float)
    d0 = (1.0 - k1 / k2) * delta_max
    return np.where(d > 0.0, np.maximum(k2 * (d - d0), -kc * d), 0.0)
