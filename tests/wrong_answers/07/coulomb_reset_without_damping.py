EXERCISE = "07.coulomb_force"
FAILS = ["reset_reproduces_force"]
CAUSE = "dashpot's part"

import numpy as np  # noqa: E402


def coulomb_force(xi, v_t, load, k_t, gamma_t, mu_s, mu_d):
    """Wrong: the spring reset to -f/k_t, forgetting the dashpot's share."""
    xi, v_t, load = (np.asarray(a, dtype=float) for a in (xi, v_t, load))
    f0 = -k_t * xi - gamma_t * v_t
    size = np.linalg.norm(f0, axis=1)
    sliding = size > mu_s * load
    scale = np.where(sliding, mu_d * load / np.where(sliding, size, 1.0), 1.0)
    f = f0 * scale[:, None]
    return f, np.where(sliding[:, None], -f / k_t, xi), sliding
