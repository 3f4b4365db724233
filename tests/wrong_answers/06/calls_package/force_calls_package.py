EXERCISE = "06.hysteretic_force"

import numpy as np  # noqa: E402

from dem_edu.contact import luding_force  # noqa: E402


def hysteretic_force(delta, delta_max, k1, k2, kc):
    """Wrong: the package's law with kp = k2 and delta* = delta_max."""
    d = np.asarray(delta, dtype=float)
    from types import SimpleNamespace
    law = SimpleNamespace(k1=k1, kp=k2, kc=kc, gamma=0.0, elastic=k1 == k2,
                          delta_star=lambda R: np.full(np.shape(R), delta_max),
                          k2=lambda m, R: np.full(np.shape(m), k2))
    return luding_force(d, np.zeros_like(d), np.full(d.shape, delta_max), law, R_star=1.0).f
